// The position vector (Ortsvektor, 2.1) of a point P = (x1, x2, x3): the arrow from O to P, and its
// length by Pythagoras twice. The foot point P0 = (x1, 0, x3) in the x1x3-plane (y is up) has the
// distance d = sqrt(x1² + x3²) from O; the triangle O P0 P has its right angle at P0, so
// |x|² = d² + x2² = x1² + x2² + x3².
import { Vec3 } from '../../math';
import { Demo, type Dispose, figureHeader, formatNumber, formatShort, formatVector, PHONG_SHADERS } from '../../gl';
import { COLORS, Scene } from './scene';

/** "3²", and "(−2)²" for a negative number: a square as the readout writes it. */
const square = (v: number) => (formatShort(v, 3).startsWith('−') ? `(${formatShort(v, 3)})²` : `${formatShort(v, 3)}²`);

export const header = figureHeader({ aspect: 4 / 3, shaders: { phong: PHONG_SHADERS } });

export function mount(figure: HTMLElement): Dispose {
  const demo = new Demo(figure, header);
  const scene = new Scene(demo, { mode: '3d', extent: 5.5, center: new Vec3(1.5, 1, 2), azimuth: -45, elevation: 25, snap: 0.5, limit: 5 });
  const P = scene.handle('P', new Vec3(3, 2, 4));
  const construction = demo.toggle({ label: 'Konstruktion nach Pythagoras', value: true });

  const foot = () => new Vec3(P.value.x, 0, P.value.z);          // P0 in the x1x3-plane
  const d2 = () => P.value.x ** 2 + P.value.z ** 2;               // d² = x1² + x3²
  const length2 = () => d2() + P.value.y ** 2;                    // |x|² = d² + x2²
  demo.readout({ label: 'P', value: () => formatVector(P.value, 1) });
  demo.readout({ label: 'P₀', value: () => formatVector(foot(), 1) });
  demo.readout({
    label: 'd = √(x₁² + x₃²)',
    value: () => `√(${square(P.value.x)} + ${square(P.value.z)}) = √${formatShort(d2(), 4)} = ${formatNumber(Math.sqrt(d2()), 3)}`,
  });
  demo.readout({
    label: '|x| = √(d² + x₂²)',
    value: () => `√(${formatShort(d2(), 4)} + ${square(P.value.y)}) = √${formatShort(length2(), 4)} = ${formatNumber(Math.sqrt(length2()), 3)}`,
  });
  demo.describe(() => `Punkt P ${formatVector(P.value, 1)} mit Ortsvektor x, Fusspunkt P₀ ${formatVector(foot(), 1)} in der x₁x₃-Ebene; `
    + `d = ${formatNumber(Math.sqrt(d2()), 3)}, Länge |x| = ${formatNumber(Math.sqrt(length2()), 3)}`);

  return demo.start({
    init(gl) {
      scene.init(gl, header.shaders.phong);
    },
    display(gl, frame) {
      scene.begin(gl, frame.width, frame.height);
      scene.axes(gl, 5);
      const O = Vec3.ZERO, p = P.value, p0 = foot(), q = new Vec3(p.x, 0, 0);
      // The mark of a right angle at `corner` between the directions u and v; none when one is zero.
      const rightAngle = (corner: Vec3, u: Vec3, v: Vec3) => {
        if (u.length() < 1e-9 || v.length() < 1e-9) return;
        const s = Math.min(0.35, 0.4 * u.length(), 0.4 * v.length());
        const a = u.normalize().scale(s), b = v.normalize().scale(s);
        scene.polyBand(gl, [corner.add(a), corner.add(a).add(b), corner.add(b)], COLORS.white, 1.5);
      };
      scene.arrow(gl, O, p, COLORS.a, 4);
      if (construction.value) {
        scene.band(gl, O, q, COLORS.grey, 2);                 // leg x1 on the x1-axis
        scene.band(gl, q, p0, COLORS.grey, 2);                // leg x3, parallel to the x3-axis
        scene.band(gl, O, p0, COLORS.green, 3);               // d = |OP0|
        scene.band(gl, p0, p, COLORS.e, 3);                   // x2 = |P0P|
        rightAngle(q, O.subtract(q), p0.subtract(q));         // first Pythagoras: d² = x1² + x3²
        rightAngle(p0, O.subtract(p0), p.subtract(p0));       // second: |x|² = d² + x2²
        scene.dot(gl, p0, COLORS.green, 5);
        scene.label(gl, p0.scale(0.5), 'd', COLORS.green);
        scene.label(gl, p0.add(p).scale(0.5), 'x₂', COLORS.e);
        scene.label(gl, p0, 'P₀', COLORS.green);
      }
      // The edges of the box with the corners O and P.
      const corner = (i: number) => new Vec3(i & 1 ? p.x : 0, i & 2 ? p.y : 0, i & 4 ? p.z : 0);
      for (let i = 0; i < 8; i++) {
        for (const bit of [1, 2, 4]) if (!(i & bit)) scene.dashed(gl, corner(i), corner(i | bit), COLORS.grey);
      }
      scene.handleMarks(gl);
      scene.label(gl, p, 'P', COLORS.a);
      scene.label(gl, p.scale(0.55), 'x', COLORS.a);
      scene.label(gl, O, 'O', COLORS.grey);
      if (construction.value) {
        // The two right triangles, translucent, last: O Q P0 in the x1x3-plane and O P0 P.
        scene.polygon(gl, [O, q, p0], [...COLORS.green, 0.14]);
        scene.polygon(gl, [O, p0, p], [...COLORS.e, 0.14]);
      }
    },
  });
}
