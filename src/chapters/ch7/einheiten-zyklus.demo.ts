// The products of the units i, j, k (7.1) on the circle i → j → k → i. Left: the circle; the way
// from the first factor to the second is drawn, and going on in the same direction reaches the
// product: along the arrows the third unit, against them its negative; a unit with itself is -1.
// Right: the basis vectors e1, e2, e3 of R³ and the cross product of the two factors' vectors,
// which is the vector part of the quaternion product (7.3 for pure quaternions).
import { Mat4, Quaternion, Vec3 } from '../../math';
import {
  Demo, type Dispose, drawArrow, drawDisc, drawFlatArrow, drawPoint, drawRing, drawThickLine, drawVertices, figureHeader, fitWindow, formatQuaternion, initShaders, Labels,
  orbitSliders, PHONG_SHADERS, type RGB, screenFacing, shade, sideBySide, Transform, VertexArray, viewTitle,
} from '../../gl';
import { arrowStyle, BLUE, GREEN, GREY, RED, rotationArc, YELLOW } from './scene';
import { basisVector, CYCLE, crossText, next, productQuaternion, productText, type Unit, unitProduct } from './einheiten-zyklus';

const UNITS: Record<Unit, string> = { i: 'i', j: 'j', k: 'k' };
const COLOR: Record<Unit, RGB> = { i: RED, j: GREEN, k: BLUE };   // i = e1, j = e2, k = e3
/** Where a unit sits on the circle (degrees): i at the top, then clockwise j and k. */
const ANGLE: Record<Unit, number> = { i: 90, j: -30, k: 210 };
const GAP = 16;   // degrees an arc stays away from a unit

export const header = figureHeader({ aspect: 2, shaders: { phong: PHONG_SHADERS } });

export function mount(figure: HTMLElement): Dispose {
  const demo = new Demo(figure, header);
  const first = demo.radio<Unit>({ label: 'Erster Faktor', options: UNITS, value: 'j' });
  const second = demo.radio<Unit>({ label: 'Zweiter Faktor', options: UNITS, value: 'k' });
  const { azimuth, elevation } = orbitSliders(demo, { azimuth: 35, elevation: 20 });

  const a = () => first.value;
  const b = () => second.value;
  const way = () => (a() === b() ? 'derselbe Faktor zweimal' : next(a()) === b() ? `${a()} → ${b()}: in Pfeilrichtung` : `${a()} → ${b()}: gegen die Pfeilrichtung`);
  const pure = (u: Unit) => Quaternion.fromVector(basisVector(u));
  demo.readout({ label: 'Quaternionenprodukt (7.1)', value: () => productText(a(), b()) });
  demo.readout({ label: 'Weg auf dem Kreis', value: way });
  demo.readout({ label: 'Vektorprodukt', value: () => crossText(a(), b()) });
  demo.readout({ label: 'Probe mit (7.2)', value: () => formatQuaternion(pure(a()).multiply(pure(b()))) });
  demo.describe(() => `${productText(a(), b())}, ${way()}; das Vektorprodukt der Basisvektoren ist ${crossText(a(), b())}; Ansicht von Azimut ${azimuth.value}°, Elevation ${elevation.value}°`);

  const labels = new Labels(demo.overlay);
  let vArray: VertexArray;
  let transform: Transform;
  let size = { width: 2, height: 1 };

  /** The point of the unit circle at angleDeg. */
  const at = (angleDeg: number) => new Vec3(Math.cos((angleDeg * Math.PI) / 180), Math.sin((angleDeg * Math.PI) / 180), 0);
  /** The arc of the unit circle from angle `from` to angle `to` (either way round). */
  const arc = (from: number, to: number, n = 32) => Array.from({ length: n + 1 }, (_, k) => at(from + ((to - from) * k) / n));

  function drawCircle(gl: WebGL2RenderingContext, view: { x: number; y: number; width: number; height: number }) {
    gl.viewport(view.x, view.y, view.width, view.height);
    const w = fitWindow(view, 1.55, 'shorter');
    transform.resetM(gl);
    transform.setV(gl, Mat4.identity());
    transform.setP(gl, Mat4.ortho(w.left, w.right, w.bottom, w.top, -1, 1));
    const facing = screenFacing(Mat4.identity(), (w.right - w.left) / Math.max(1, demo.canvas.clientWidth * (view.width / size.width)));
    viewTitle(gl, labels, transform, 'Quaternionenprodukt');

    // The circle i → j → k → i: three arcs clockwise, each with its arrow head.
    for (const u of CYCLE) {
      const points = arc(ANGLE[u] - GAP, ANGLE[u] - 120 + GAP);
      vArray.setColor(...GREY);
      drawThickLine(gl, vArray, points.slice(0, -2), facing, 1.5);
      drawFlatArrow(gl, vArray, points[points.length - 3]!, points[points.length - 1]!, facing, 1.5);
    }

    // The way from the first factor to the second (thick), then on in the same direction to the product (dashed).
    const p = unitProduct(a(), b());
    if (p.unit !== null) {
      const turn = p.sign > 0 ? -120 : 120;     // clockwise along the arrows, counter-clockwise against them
      const dir = Math.sign(turn);
      const leg = arc(ANGLE[a()] + dir * GAP, ANGLE[a()] + turn - dir * GAP);
      vArray.setColor(...YELLOW);
      drawThickLine(gl, vArray, leg.slice(0, -2), facing, 4);
      drawFlatArrow(gl, vArray, leg[leg.length - 3]!, leg[leg.length - 1]!, facing, 4);
      const onward = arc(ANGLE[b()] + dir * GAP, ANGLE[b()] + turn - dir * GAP, 16);
      for (let k = 0; k + 3 < onward.length; k += 2) drawThickLine(gl, vArray, onward.slice(k, k + 2), facing, 2.5);   // dashes
      drawFlatArrow(gl, vArray, onward[onward.length - 3]!, onward[onward.length - 1]!, facing, 2.5);
      drawRing(gl, vArray, at(ANGLE[p.unit]), facing, 17, 2.5);
      labels.put(gl, transform, `${p.sign < 0 ? '−' : '+'}${p.unit}`, at(ANGLE[p.unit]).scale(0.68), { color: new Vec3(...YELLOW), align: 'center' });
    } else {
      vArray.setColor(...YELLOW);
      drawRing(gl, vArray, at(ANGLE[a()]), facing, 17, 2.5);
    }
    labels.put(gl, transform, productText(a(), b()), Vec3.ZERO, { color: new Vec3(...YELLOW), align: 'center' });

    // The units as coloured discs, the two factors larger.
    for (const u of CYCLE) {
      const chosen = u === a() || u === b();
      vArray.setColor(...(chosen ? COLOR[u] : shade(COLOR[u], 0.6)));
      drawDisc(gl, vArray, at(ANGLE[u]), facing, chosen ? 12 : 9);
      labels.put(gl, transform, u, at(ANGLE[u]), { color: new Vec3(1, 1, 1), align: 'center' });
    }
  }

  function drawVectors(gl: WebGL2RenderingContext, view: { x: number; y: number; width: number; height: number }) {
    gl.viewport(view.x, view.y, view.width, view.height);
    const w = fitWindow(view, 1.45, 'shorter', 0.15, 0.1);   // a little room on the right for the labels
    transform.resetM(gl);
    transform.setP(gl, Mat4.ortho(w.left, w.right, w.bottom, w.top, -100, 100));
    transform.lookAt2(gl, 8, azimuth.value, elevation.value);
    viewTitle(gl, labels, transform, 'Vektorprodukt in ℝ³');
    gl.enable(gl.DEPTH_TEST);

    // e1, e2, e3; the vectors of the two factors bright, the other one dim.
    const p = unitProduct(a(), b());
    for (const u of CYCLE) {
      const chosen = u === a() || u === b();
      const e = basisVector(u);
      drawArrow(gl, vArray, Vec3.ZERO, e, arrowStyle(chosen ? COLOR[u] : shade(COLOR[u], 0.5), 0.08));
      labels.put(gl, transform, `e${{ i: '₁', j: '₂', k: '₃' }[u]}`, e.scale(1.12), { color: new Vec3(...COLOR[u]) });
    }
    // The cross product: the vector part of the quaternion product (0 for a unit with itself),
    // with the turn from the first vector to the second about it (right-hand rule).
    const product = productQuaternion(p).vector();
    if (product.length() > 0) {
      drawArrow(gl, vArray, Vec3.ZERO, product.scale(1.25), arrowStyle(YELLOW, 0.1));
      labels.put(gl, transform, crossText(a(), b()).split(' = ')[0]!, product.scale(0.5), { color: new Vec3(...YELLOW) });
      const ea = basisVector(a()).scale(0.45);
      const turn = rotationArc((angleDeg) => Mat4.rotate(angleDeg, product), ea, 90, 24);
      drawVertices(gl, vArray, gl.LINE_STRIP, turn, YELLOW);
      drawArrow(gl, vArray, turn[turn.length - 5]!, turn[turn.length - 1]!, arrowStyle(YELLOW, 0.05));
    } else {
      vArray.setColor(...YELLOW);
      drawPoint(gl, vArray, Vec3.ZERO, 0.05);   // the zero vector: only a point
      labels.put(gl, transform, '0⃗', Vec3.ZERO, { color: new Vec3(...YELLOW) });
    }
  }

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
      const [left, right] = sideBySide(size.width, size.height, 0);
      labels.clear();
      gl.clearColor(0, 0, 0, 1);
      gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
      drawCircle(gl, left);
      drawVectors(gl, right);
    },
  });
}
