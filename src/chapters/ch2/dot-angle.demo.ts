// Dot product and angle (2.2.2): a.b = |a| |b| cos(phi) (2.6), phi = arccos(a.b / (|a| |b|)) (2.9).
// The sign of a.b tells acute (> 0), right (= 0, 2.7) and obtuse (< 0) angles apart.
import { EPSILON, isNegligible, Vec3 } from '../../math';
import { Demo, type Dispose, figureHeader, formatNumber, formatVector, PHONG_SHADERS } from '../../gl';
import { COLORS, Scene } from './scene';

export const header = figureHeader({ aspect: 4 / 3, shaders: { phong: PHONG_SHADERS } });

export function mount(figure: HTMLElement): Dispose {
  const demo = new Demo(figure, header);
  const scene = new Scene(demo, { mode: '2d', extent: 5, snap: 0.1, limit: 4.5 });
  const a = scene.handle('a', new Vec3(3, 1, 0));
  const b = scene.handle('b', new Vec3(1, 2.5, 0));

  const dot = () => a.value.dot(b.value);
  const degenerate = () => a.value.length() === 0 || b.value.length() === 0;
  const phi = () => a.value.angle(b.value);                              // (2.9), degrees
  // a · b = 0 up to rounding, against |a| |b|: cos phi is zero.
  const rightAngle = (d: number) => isNegligible(d, a.value.length() * b.value.length(), EPSILON);
  const kind = () => {
    const d = dot();
    if (rightAngle(d)) return 'rechter Winkel, a ⊥ b';                // (2.7)
    return d > 0 ? 'spitzer Winkel' : 'stumpfer Winkel';
  };
  demo.readout({ label: 'a', value: () => formatVector(a.value, 1, 'fixed', 2) });
  demo.readout({ label: 'b', value: () => formatVector(b.value, 1, 'fixed', 2) });
  demo.readout({
    label: 'a · b = a₁b₁ + a₂b₂',
    value: () => `${formatNumber(a.value.x, 1)} · ${formatNumber(b.value.x, 1)} + ${formatNumber(a.value.y, 1)} · ${formatNumber(b.value.y, 1)} = ${formatNumber(dot(), 2)}`,
  });
  demo.readout({
    label: '|a| |b| cos φ',
    value: () => degenerate() ? 'nicht definiert (Nullvektor)'
      : `${formatNumber(a.value.length(), 3)} · ${formatNumber(b.value.length(), 3)} · ${formatNumber(Math.cos((phi() * Math.PI) / 180), 3)} = ${formatNumber(a.value.length() * b.value.length() * Math.cos((phi() * Math.PI) / 180), 2)}`,
  });
  demo.readout({ label: 'φ', value: () => degenerate() ? 'nicht definiert (Nullvektor)' : `${formatNumber(phi(), 2)}°, ${kind()}` });
  demo.describe(() => degenerate() ? 'Einer der Vektoren ist der Nullvektor, der Winkel ist nicht definiert'
    : `a = ${formatVector(a.value, 1, 'fixed', 2)}, b = ${formatVector(b.value, 1, 'fixed', 2)}, Skalarprodukt ${formatNumber(dot(), 2)}, Winkel ${formatNumber(phi(), 1)}°, ${kind()}`);

  return demo.start({
    init(gl) {
      scene.init(gl, header.shaders.phong);
    },
    display(gl, frame) {
      scene.begin(gl, frame.width, frame.height);
      scene.axes(gl, 5);
      const A = a.value, B = b.value;
      if (!degenerate()) {
        const d = dot();
        const right = rightAngle(d);
        const color = right ? COLORS.white : d > 0 ? COLORS.green : COLORS.a;
        if (right) {
          // The right-angle mark: a small square in the corner.
          const u = A.normalize().scale(0.45), v = B.normalize().scale(0.45);
          scene.polyBand(gl, [u, u.add(v), v], color, 2);
        } else {
          scene.arc(gl, Vec3.ZERO, A, B, 0.9, color, { fill: [color[0], color[1], color[2], 0.25] });
        }
        const mid = A.normalize().add(B.normalize());
        const at = mid.length() > 1e-6 ? mid.normalize().scale(1.25) : new Vec3(0, 1.25, 0);
        scene.label(gl, at, `φ = ${formatNumber(phi(), 1)}°`, color);
      }
      scene.arrow(gl, Vec3.ZERO, A, COLORS.a);
      scene.arrow(gl, Vec3.ZERO, B, COLORS.b);
      scene.handleMarks(gl);
      scene.label(gl, A, 'a', COLORS.a);
      scene.label(gl, B, 'b', COLORS.b);
    },
  });
}
