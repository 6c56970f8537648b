// Quaternion calculator (7.1-7.3): two quaternions a and b, the products a·b and b·a side by
// side (7.2), conjugate, norm and inverse (7.8). The picture shows the vector parts as arrows:
// a·b and b·a have the same scalar part and differ only by 2 a×b in the vector part (7.3).
import { Quaternion, Vec3 } from '../../math';
import {
  Demo, type Dispose, drawArrow, figureHeader, fitOrtho, formatQuaternion, formatShort, initShaders, Labels, orbitSliders, PHONG_SHADERS, Transform, VertexArray,
} from '../../gl';
import { arrowStyle, BLUE, drawWorldAxes, GREEN, RED, WHITE, YELLOW } from './scene';

export const header = figureHeader({ aspect: 4 / 3, shaders: { phong: PHONG_SHADERS } });

export function mount(figure: HTMLElement): Dispose {
  const demo = new Demo(figure, header);
  const part = (name: string, i: number, value: number) =>
    demo.slider({ label: `${name}${['₀', '₁', '₂', '₃'][i]}`, min: -10, max: 10, step: 0.1, value, decimals: 3 });
  const aS = [3, 1, 4, 5].map((v, i) => part('a', i, v));
  const bS = [2, 3, 1, 2].map((v, i) => part('b', i, v));
  const { azimuth, elevation } = orbitSliders(demo, { azimuth: 35, elevation: 20 });
  const set = (sliders: typeof aS, values: number[]) => values.forEach((v, i) => (sliders[i]!.value = v));
  demo.button({ label: 'Beispiel 7.2: a = (3; 1; 4; 5), b = (2; 3; 1; 2)', onClick: () => { set(aS, [3, 1, 4, 5]); set(bS, [2, 3, 1, 2]); } });
  demo.button({ label: 'Beispiel 7.3: a = (3; 5; 2; 1)', onClick: () => set(aS, [3, 5, 2, 1]) });

  const a = () => new Quaternion(...(aS.map((s) => s.value) as [number, number, number, number]));
  const b = () => new Quaternion(...(bS.map((s) => s.value) as [number, number, number, number]));
  // (7.8) q^-1 = conj(q) / |q|^2, shown both as a fraction and in decimals.
  const inverse = (q: Quaternion, name: string) => {
    const n2 = q.dot(q);
    if (n2 === 0) return `${name} = 0 hat kein Inverses`;
    return `${formatQuaternion(q.conjugate(), 3)} / ${formatShort(n2, 3)} = ${formatQuaternion(q.inverse(), 4)}`;
  };
  demo.readout({ label: 'a·b', value: () => formatQuaternion(a().multiply(b()), 3) });
  demo.readout({ label: 'b·a', value: () => formatQuaternion(b().multiply(a()), 3) });
  demo.readout({ label: 'a·b − b·a = (0; 2 a⃗×b⃗)', value: () => formatQuaternion(a().multiply(b()).add(b().multiply(a()).scale(-1)), 3) });
  demo.readout({ label: 'ā', value: () => formatQuaternion(a().conjugate(), 3) });
  demo.readout({ label: '|a|', value: () => formatShort(a().norm(), 4) });
  demo.readout({ label: 'a⁻¹', value: () => inverse(a(), 'a') });
  demo.readout({ label: 'b̄', value: () => formatQuaternion(b().conjugate(), 3) });
  demo.readout({ label: '|b|', value: () => formatShort(b().norm(), 4) });
  demo.readout({ label: 'b⁻¹', value: () => inverse(b(), 'b') });
  demo.describe(() => `a = ${formatQuaternion(a(), 3)}, b = ${formatQuaternion(b(), 3)}, a·b = ${formatQuaternion(a().multiply(b()), 3)}, b·a = ${formatQuaternion(b().multiply(a()), 3)}`);

  const labels = new Labels(demo.overlay);
  let vArray: VertexArray;
  let transform: Transform;
  let size = { width: 1, height: 1 };

  return demo.start({
    init(gl) {
      const program = initShaders(gl, ...header.shaders.phong);
      vArray = new VertexArray(gl, program, 4096);
      transform = new Transform(gl, program);
    },
    reshape(_gl, width, height) {
      size = { width, height };
    },
    display(gl) {
      const ab = a().multiply(b()).vector();
      const ba = b().multiply(a()).vector();
      const vectors = [a().vector(), b().vector(), ab, ba];
      // The view grows with the longest arrow, so every vector part stays in the picture.
      // The camera stands at 3r; near and far enclose the ball of radius r about the origin.
      const r = 1.15 * Math.max(1, ...vectors.map((v) => v.length()));
      transform.setP(gl, fitOrtho(size, r, 2 * r, 4 * r, 'shorter'));
      gl.clearColor(0, 0, 0, 1);
      gl.enable(gl.DEPTH_TEST);
      gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
      transform.lookAt2(gl, 3 * r, azimuth.value, elevation.value);
      labels.clear();
      drawWorldAxes(gl, vArray, 0.8 * r, labels, transform);
      const o = Vec3.ZERO;
      drawArrow(gl, vArray, o, vectors[0]!, arrowStyle(RED, 0.06 * r));
      drawArrow(gl, vArray, o, vectors[1]!, arrowStyle(GREEN, 0.06 * r));
      drawArrow(gl, vArray, o, ab, arrowStyle(YELLOW, 0.06 * r));
      drawArrow(gl, vArray, o, ba, arrowStyle(WHITE, 0.06 * r));
      // The difference of the two products, 2 a x b, from the tip of b·a to the tip of a·b.
      drawArrow(gl, vArray, ba, ab, arrowStyle(BLUE, 0.04 * r));
      const names = ['a⃗', 'b⃗', 'a·b', 'b·a'];
      const colors = [RED, GREEN, YELLOW, WHITE];
      vectors.forEach((v, i) => v.length() > 0 && labels.put(gl, transform, names[i]!, v, { color: new Vec3(...colors[i]!) }));
    },
  });
}
