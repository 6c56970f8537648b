// Depth in NDC (6.1): the graph of z_n = (f+n)/(f-n) + 2fn/(f-n) · 1/z over the distance -z.
// Ten equal slices of the z_n range are marked with the depths they stand for: most of them
// crowd just behind the near plane, and the more so the smaller near is compared with far.
import { Mat4, Vec3 } from '../../math';
import {
  beginView, Demo, type Dispose, drawVertices, figureHeader, formatNumber, initShaders, Labels, PHONG_SHADERS, Transform, VertexArray,
} from '../../gl';
import { distanceForDepth, ndcDepth } from './depth';

export const header = figureHeader({ aspect: 16 / 9, shaders: { phong: PHONG_SHADERS } });

export function mount(figure: HTMLElement): Dispose {
  const demo = new Demo(figure, header);
  const near = demo.slider({ label: 'near', min: 0.1, max: 10, step: 0.1, value: 1 });
  const far = demo.slider({ label: 'far', min: 11, max: 100, step: 1, value: 50 });
  const half = () => distanceForDepth(0, near.value, far.value);
  demo.readout({ label: 'zₙ = 0 (die Hälfte des Bereichs) schon beim Abstand', value: () => `2fn/(f+n) = ${formatNumber(half(), 2)}` });
  demo.readout({ label: 'Anteil der Tiefe von near bis dort', value: () => `${formatNumber((100 * (half() - near.value)) / (far.value - near.value), 1)} %` });
  demo.readout({ label: 'zₙ in der Mitte zwischen near und far', value: () => formatNumber(ndcDepth(-(near.value + far.value) / 2, near.value, far.value), 3) });
  demo.describe(() => `Tiefe zₙ über dem Abstand für near ${formatNumber(near.value, 1)} und far ${formatNumber(far.value, 0)}; `
    + `die Hälfte der zₙ-Werte liegt vor dem Abstand ${formatNumber(half(), 2)}`);

  let vArray: VertexArray;
  let transform: Transform;
  const labels = new Labels(demo.overlay);

  return demo.start({
    init(gl) {
      const program = initShaders(gl, ...header.shaders.phong);
      vArray = new VertexArray(gl, program, 2048);
      transform = new Transform(gl, program);
    },
    display(gl, frame) {
      beginView(gl, { x: 0, y: 0, width: frame.width, height: frame.height }, [0.08, 0.09, 0.12]);
      labels.clear();
      const [n, f] = [near.value, far.value];
      // Plot coordinates: x = distance -z from 0 to f, y = z_n from -1 to 1, with a margin.
      const mx = f * 0.08, my = 0.25;
      transform.setP(gl, Mat4.ortho(-mx, f + mx * 1.2, -1 - my, 1 + my * 0.6, -1, 1));
      drawVertices(gl, vArray, gl.LINES, [new Vec3(0, -1 - my * 0.5, 0), new Vec3(0, 1 + my * 0.4, 0), new Vec3(0, 0, 0), new Vec3(f + mx * 0.3, 0, 0)], [0.7, 0.7, 0.7]);
      drawVertices(gl, vArray, gl.LINES, [new Vec3(n, -1, 0), new Vec3(n, 1, 0), new Vec3(f, -1, 0), new Vec3(f, 1, 0)], [0.45, 0.45, 0.5]);
      // Ten equal slices of z_n and the distances they belong to.
      for (let k = 0; k <= 10; k++) {
        const zn = -1 + 0.2 * k;
        const d = distanceForDepth(zn, n, f);
        drawVertices(gl, vArray, gl.LINES, [new Vec3(n, zn, 0), new Vec3(d, zn, 0), new Vec3(d, zn, 0), new Vec3(d, -1 - my * 0.4, 0)], [0.3, 0.45, 0.7]);
      }
      const curve: Vec3[] = [];
      for (let i = 0; i <= 400; i++) {
        const d = n + ((f - n) * i) / 400;
        curve.push(new Vec3(d, ndcDepth(-d, n, f), 0));
      }
      vArray.setColor(1, 0.85, 0.2);
      vArray.rewindBuffer(gl);
      for (const p of curve) vArray.putVertex(p.x, p.y, p.z);
      vArray.copyBuffer(gl);
      vArray.drawArrays(gl, gl.LINE_STRIP);
      const h = half();
      drawVertices(gl, vArray, gl.LINES, [new Vec3(h, -1, 0), new Vec3(h, 0, 0)], [1, 0.4, 0.3]);
      labels.put(gl, transform, 'zₙ', new Vec3(0, 1 + my * 0.3, 0));
      labels.put(gl, transform, '−z', new Vec3(f + mx * 0.4, 0.05, 0));
      labels.put(gl, transform, '+1', new Vec3(-mx * 0.9, 1, 0));
      labels.put(gl, transform, '−1', new Vec3(-mx * 0.9, -1, 0));
      labels.put(gl, transform, 'near', new Vec3(n, -1 - my * 0.75, 0), { color: new Vec3(0.8, 0.8, 0.8), align: 'center' });
      labels.put(gl, transform, 'far', new Vec3(f, -1 - my * 0.75, 0), { color: new Vec3(0.8, 0.8, 0.8), align: 'center' });
      labels.put(gl, transform, 'zₙ = 0', new Vec3(h, 0.02, 0), { color: new Vec3(1, 0.5, 0.4) });
    },
  });
}
