// A unit quaternion as a rotation (7.11-7.16): any typed quaternion is normalised and read as
// angle and axis (7.11); the vector x is turned three ways, by the quaternion product
// q·x·q̄ (7.12), by Rodrigues' formula (7.14) and by the matrix of q (7.16): the same numbers.
import { Mat4, Quaternion, toRadians, Vec3 } from '../../math';
import {
  Demo, type Dispose, drawArrow, drawVertices, figureHeader, fitOrtho, formatNumber, formatQuaternion, formatShort, formatVector, initShaders, Labels, orbitSliders, PHONG_SHADERS, Transform, VertexArray,
} from '../../gl';
import { arrowStyle, drawWorldAxes, GREEN, RED, rotationArc, WHITE, YELLOW } from './scene';

export const header = figureHeader({ aspect: 4 / 3, shaders: { phong: PHONG_SHADERS } });

export function mount(figure: HTMLElement): Dispose {
  const demo = new Demo(figure, header);
  const qs = [0.866, 0.5, 0, 0].map((value, i) =>
    demo.slider({ label: `q${['₀', '₁', '₂', '₃'][i]}`, min: -1, max: 1, step: 0.001, value }));
  const xs = [0, 1.5, 0].map((value, i) => demo.slider({ label: `x${['₁', '₂', '₃'][i]}`, min: -2, max: 2, step: 0.1, value }));
  const { azimuth, elevation } = orbitSliders(demo, { azimuth: 30, elevation: 20 });
  demo.button({ label: 'Beispiel 1: q = (0,866; 0,5; 0; 0)', onClick: () => [0.866, 0.5, 0, 0].forEach((v, i) => (qs[i]!.value = v)) });
  demo.button({ label: 'Beispiel 3: q = (−0,911; 0,2; 0,2; 0,3)', onClick: () => [-0.911, 0.2, 0.2, 0.3].forEach((v, i) => (qs[i]!.value = v)) });

  const typed = () => new Quaternion(...(qs.map((s) => s.value) as [number, number, number, number]));
  const valid = () => typed().norm() > 0;    // any nonzero quaternion normalises to a rotation
  const q = () => (valid() ? typed().normalize() : Quaternion.identity());
  const x = () => new Vec3(xs[0]!.value, xs[1]!.value, xs[2]!.value);
  // (7.11) phi = 2 arccos(q0), n = q / |q|; the identity (q = (+-1, 0)) has any axis.
  const angleAxis = () => q().toAxisAngle();
  const byProduct = () => q().rotate(x());                          // (7.12) q·x·q̄
  const byMatrix = () => q().toMat3().transform(x());               // (7.16)
  const byRodrigues = () => {                                       // (7.14)
    const { angle, axis: n } = angleAxis();
    const c = Math.cos(toRadians(angle));
    const s = Math.sin(toRadians(angle));
    return x().scale(c).add(n.cross(x()).scale(s)).add(n.scale((1 - c) * n.dot(x())));
  };

  demo.readout({ label: '|q|', value: () => (valid() ? formatShort(typed().norm(), 6) : 'q = 0 stellt keine Drehung dar') });
  demo.readout({ label: 'q / |q|', value: () => formatQuaternion(q()) });
  demo.readout({ label: 'φ = 2·arccos(q₀)', value: () => `${formatNumber(angleAxis().angle, 2)}°` });
  demo.readout({ label: 'n⃗ = q⃗ / |q⃗|', value: () => formatVector(angleAxis().axis, 4, 'short') });
  demo.readout({ label: 'q·x·q̄ (7.12)', value: () => formatVector(byProduct(), 4, 'short') });
  demo.readout({ label: 'Rodrigues (7.14)', value: () => formatVector(byRodrigues(), 4, 'short') });
  demo.readout({ label: 'R·x (7.16)', value: () => formatVector(byMatrix(), 4, 'short') });
  demo.readout({ label: 'grösste Abweichung', value: () => formatShort(Math.max(byProduct().distance(byMatrix()), byProduct().distance(byRodrigues())), 12) });
  demo.matrix({ label: 'R (7.16)', size: 3, decimals: 4, value: () => q().toMat3() });
  demo.describe(() => `Drehung um ${formatShort(angleAxis().angle, 2)}° um ${formatVector(angleAxis().axis, 3, 'short')}; x = ${formatVector(x(), 2, 'short')} wird zu ${formatVector(byProduct(), 3, 'short')}`);

  const labels = new Labels(demo.overlay);
  let vArray: VertexArray;
  let transform: Transform;

  return demo.start({
    init(gl) {
      const program = initShaders(gl, ...header.shaders.phong);
      vArray = new VertexArray(gl, program, 4096);
      transform = new Transform(gl, program);
    },
    reshape(gl, width, height) {
      transform.setP(gl, fitOrtho({ width, height }, 2.4, -100, 100, 'shorter'));
    },
    display(gl) {
      gl.clearColor(0, 0, 0, 1);
      gl.enable(gl.DEPTH_TEST);
      gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
      transform.lookAt2(gl, 8, azimuth.value, elevation.value);
      labels.clear();
      drawWorldAxes(gl, vArray, 2, labels, transform);
      const { angle, axis } = angleAxis();
      const n = axis.scale(2.2);
      drawArrow(gl, vArray, n.negate(), n, arrowStyle(YELLOW, 0.2));                     // rotation axis
      // The tip of x travels on a circle about the axis; its foot is the projection on n.
      const foot = axis.scale(axis.dot(x()));
      drawVertices(gl, vArray, gl.LINES, [foot, x()], WHITE);
      drawVertices(gl, vArray, gl.LINE_STRIP, rotationArc((a) => Mat4.rotate(a, axis), x(), angle), WHITE);
      drawArrow(gl, vArray, Vec3.ZERO, x(), arrowStyle(RED, 0.15));                    // x
      drawArrow(gl, vArray, Vec3.ZERO, byProduct(), arrowStyle(GREEN, 0.15));          // its image
      labels.put(gl, transform, 'n⃗', n, { color: new Vec3(...YELLOW) });
      labels.put(gl, transform, 'x⃗', x(), { color: new Vec3(...RED) });
      labels.put(gl, transform, 'R x⃗', byProduct(), { color: new Vec3(...GREEN) });
    },
  });
}
