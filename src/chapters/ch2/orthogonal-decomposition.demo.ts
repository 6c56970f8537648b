// Orthogonal decomposition (2.2.3): a = a1 + a2 with a1 = (a.b / b.b) b along b and a2 = a - a1
// perpendicular to b (2.11). Initial state: the notes' a = (5, 1, -3), b = (2, 3, 1), t = 10/14.
import { orthogonalDecomposition, Vec3 } from '../../math';
import { Demo, type Dispose, figureHeader, formatNumber, formatVector, PHONG_SHADERS } from '../../gl';
import { COLORS, Scene } from './scene';

export const header = figureHeader({ aspect: 4 / 3, shaders: { phong: PHONG_SHADERS } });

export function mount(figure: HTMLElement): Dispose {
  const demo = new Demo(figure, header);
  const scene = new Scene(demo, { mode: '3d', extent: 6, center: new Vec3(1.5, 0.5, 0), azimuth: 25, elevation: 20, snap: 0.5, limit: 6 });
  const a = scene.handle('a', new Vec3(5, 1, -3));
  const b = scene.handle('b', new Vec3(2, 3, 1));

  const parts = () => (b.value.length() === 0 ? null : orthogonalDecomposition(a.value, b.value));   // (2.11)
  const none = 'nicht definiert: b ist der Nullvektor';
  demo.readout({ label: 'a', value: () => formatVector(a.value, 1) });
  demo.readout({ label: 'b', value: () => formatVector(b.value, 1) });
  demo.readout({
    label: 't = a·b / b·b',
    value: () => (parts() ? `${formatNumber(a.value.dot(b.value), 2)} / ${formatNumber(b.value.dot(b.value), 2)} = ${formatNumber(parts()!.t, 4)}` : none),
  });
  demo.readout({ label: 'a₁ = t b', value: () => (parts() ? formatVector(parts()!.parallel, 3) : none) });
  demo.readout({ label: 'a₂ = a − a₁', value: () => (parts() ? formatVector(parts()!.perpendicular, 3) : none) });
  demo.readout({ label: 'Kontrolle a₂ · b', value: () => (parts() ? formatNumber(parts()!.perpendicular.dot(b.value), 6) : none) });
  demo.describe(() => (parts()
    ? `a = ${formatVector(a.value, 1)} zerlegt bezüglich b = ${formatVector(b.value, 1)}: a₁ = ${formatVector(parts()!.parallel, 2)}, a₂ = ${formatVector(parts()!.perpendicular, 2)}`
    : none));

  return demo.start({
    init(gl) {
      scene.init(gl, header.shaders.phong);
    },
    display(gl, frame) {
      scene.begin(gl, frame.width, frame.height);
      scene.axes(gl, 5);
      const A = a.value, B = b.value, p = parts();
      if (p) {
        const u = B.normalize();
        scene.line(gl, u.scale(-8), u.scale(8), COLORS.grey);      // the line of b
        scene.dashed(gl, A, p.parallel, COLORS.grey);
        if (p.perpendicular.length() > 1e-6 && p.parallel.length() > 1e-6) {
          // Right-angle mark at the tip of a1.
          const s = 0.4, v = p.perpendicular.normalize().scale(s), w = p.parallel.normalize().scale(-s);
          scene.polyBand(gl, [p.parallel.add(w), p.parallel.add(w).add(v), p.parallel.add(v)], COLORS.white, 1.5);
        }
        scene.arrow(gl, Vec3.ZERO, p.parallel, COLORS.d, 5);
        scene.arrow(gl, p.parallel, A, COLORS.green, 4);
        scene.label(gl, p.parallel.scale(0.5), 'a₁', COLORS.d);
        scene.label(gl, p.parallel.add(A).scale(0.5), 'a₂', COLORS.green);
      }
      scene.arrow(gl, Vec3.ZERO, A, COLORS.a, 3);
      scene.arrow(gl, Vec3.ZERO, B, COLORS.b, 3);
      scene.handleMarks(gl);
      scene.label(gl, A, 'a', COLORS.a);
      scene.label(gl, B, 'b', COLORS.b);
    },
  });
}
