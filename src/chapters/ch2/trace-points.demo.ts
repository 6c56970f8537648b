// Trace points (Spurpunkte, 2.1 example 3): where the line x = a + t (b - a) pierces the three
// coordinate planes. The notes' A = (2, 5, 10), B = (6, 1, 4) give S = (26/3, -5/3, 0) in the x1x2-plane.
import { type CoordinatePlane, pointOnLine, tracePoint, Vec3 } from '../../math';
import { Demo, type Dispose, figureHeader, formatNumber, formatVector, PHONG_SHADERS } from '../../gl';
import { type Color, COLORS, Scene } from './scene';

const PLANES: { plane: CoordinatePlane; name: string; condition: string; color: Color }[] = [
  { plane: 'x1x2', name: 'x₁x₂-Ebene', condition: 'x₃ = 0', color: [0.3, 0.55, 1] },
  { plane: 'x1x3', name: 'x₁x₃-Ebene', condition: 'x₂ = 0', color: [0.35, 0.85, 0.35] },
  { plane: 'x2x3', name: 'x₂x₃-Ebene', condition: 'x₁ = 0', color: [0.95, 0.3, 0.25] },
];
const SIZE = 14;   // the planes are drawn as squares 0..SIZE

export const header = figureHeader({ aspect: 4 / 3, shaders: { phong: PHONG_SHADERS } });

export function mount(figure: HTMLElement): Dispose {
  const demo = new Demo(figure, header);
  const scene = new Scene(demo, { mode: '3d', extent: 12, center: new Vec3(4, 3.5, 4.5), azimuth: 40, elevation: 25 });
  const coordinate = (label: string, value: number) => demo.slider({ label, min: -10, max: 10, step: 0.5, value });
  const a = [coordinate('A: x₁', 2), coordinate('A: x₂', 5), coordinate('A: x₃', 10)];
  const b = [coordinate('B: x₁', 6), coordinate('B: x₂', 1), coordinate('B: x₃', 4)];
  const A = () => new Vec3(a[0]!.value, a[1]!.value, a[2]!.value);
  const B = () => new Vec3(b[0]!.value, b[1]!.value, b[2]!.value);
  // Each plane: its trace point with the parameter t, or null when the line is parallel to it.
  const traces = () => PLANES.map((p) => {
    const d = B().subtract(A());
    if (d.length() === 0) return { ...p, hit: null };
    try {
      return { ...p, hit: tracePoint(A(), d, p.plane) };
    } catch {
      return { ...p, hit: null };          // parallel to this plane: no trace point
    }
  });
  for (const [i, p] of PLANES.entries()) {
    demo.readout({
      label: `Spurpunkt ${p.name} (${p.condition})`,
      value: () => {
        const hit = traces()[i]!.hit;
        if (A().equals(B(), 0)) return 'A = B: keine Gerade';
        return hit ? `t = ${formatNumber(hit.t, 3)}, S = ${formatVector(hit.point, 2)}` : 'keiner, die Gerade ist parallel zur Ebene';
      },
    });
  }
  demo.readout({ label: 'Gerade', value: () => `x = ${formatVector(A(), 1)} + t · ${formatVector(B().subtract(A()), 1)}` });
  demo.describe(() => `Gerade durch A ${formatVector(A(), 1)} und B ${formatVector(B(), 1)}; `
    + traces().map((p) => `${p.name}: ${p.hit ? formatVector(p.hit.point, 2) : 'kein Spurpunkt'}`).join('; '));

  return demo.start({
    init(gl) {
      scene.init(gl, header.shaders.phong);
    },
    display(gl, frame) {
      scene.begin(gl, frame.width, frame.height);
      scene.axes(gl, SIZE);
      const corners = (f: (u: number, v: number) => Vec3) => [f(-2, -2), f(SIZE, -2), f(SIZE, SIZE), f(-2, SIZE)];
      const planeCorners = {
        x1x2: corners((u, v) => new Vec3(u, v, 0)),
        x1x3: corners((u, v) => new Vec3(u, 0, v)),
        x2x3: corners((u, v) => new Vec3(0, u, v)),
      };
      const found = traces();
      const ts = [0, 1, ...found.flatMap((p) => (p.hit ? [p.hit.t] : []))];
      const tMin = Math.max(-6, Math.min(...ts) - 0.3), tMax = Math.min(6, Math.max(...ts) + 0.3);
      if (!A().equals(B(), 0)) scene.band(gl, pointOnLine(A(), B(), tMin), pointOnLine(A(), B(), tMax), COLORS.c, 2.5);
      scene.dot(gl, A(), COLORS.white, 5);
      scene.dot(gl, B(), COLORS.white, 5);
      for (const p of found) {
        if (p.hit) {
          scene.dot(gl, p.hit.point, p.color, 7);
          scene.ring(gl, p.hit.point, COLORS.white, 9);
        }
      }
      // The translucent planes last, so the points behind them still show.
      for (const p of PLANES) scene.polygon(gl, planeCorners[p.plane], [p.color[0], p.color[1], p.color[2], 0.13]);
      scene.label(gl, A(), 'A');
      scene.label(gl, B(), 'B');
      for (const p of found) if (p.hit) scene.label(gl, p.hit.point, `S (${p.condition})`, p.color);
    },
  });
}
