// Interpolation of rotations (7.5). Two key orientations R0, R1 of the body, each set by three
// angles (first about x, then y, then z). Left: the body at t, the keys as pale ghosts, and the
// path of the tip of its x-axis for t = 0, 0.05, ..., 1. Right: the plane of q0 and q1 in R^4:
// the unit circle, the SLERP arc (7.17) with its points at even angles, the chord of the linear
// interpolation and its points pushed back onto the circle (NLERP), which bunch at the ends.
import { EPSILON, isNegligible, Mat4, Quaternion, Vec3 } from '../../math';
import {
  Demo, type Dispose, drawVertices, figureHeader, fitOrtho, formatQuaternion, formatShort, initShaders, Labels, orbitSliders, PHONG_SHADERS, type RGB, sideBySide, Transform, VertexArray,
} from '../../gl';
import {
  angleBetween, eulerQuaternion, interpolatedMatrix, keys, lerp, lerpEuler, type EulerAngles, type Method, nlerp, planeCoordinates,
  rotationAngleBetween,
} from './interpolation';
import { drawBody, drawWorldAxes, GREY, WHITE, YELLOW } from './scene';

const METHODS: Record<Method, string> = {
  slerp: 'SLERP', nlerp: 'NLERP', matrix: 'Matrix linear', euler: 'Winkel linear',
};
const CYAN: RGB = [0.3, 0.9, 1];

export const header = figureHeader({ aspect: 2, shaders: { phong: PHONG_SHADERS } });

export function mount(figure: HTMLElement): Dispose {
  const demo = new Demo(figure, header, { animated: true });
  const t = demo.slider({ label: 't', min: 0, max: 1, step: 0.01, value: 0.3 });
  const method = demo.radio({ label: 'Interpolation', options: METHODS, value: 'slerp' });
  const ghosts = demo.toggle({ label: 'Lagen 0 und 1 zeigen', value: false });
  const shortest = demo.toggle({ label: 'kürzerer Weg: −q₁ statt q₁, falls q₀·q₁ < 0', value: false });
  const angle = (label: string, value: number) => demo.slider({ label, min: -180, max: 180, value, unit: '°' });
  const k0 = [angle('Lage 0: um x', 0), angle('Lage 0: um y', 0), angle('Lage 0: um z', 0)];
  const k1 = [angle('Lage 1: um x', 90), angle('Lage 1: um y', 0), angle('Lage 1: um z', 150)];
  const { azimuth, elevation } = orbitSliders(demo, { azimuth: 30, elevation: 20 });

  const euler = (s: typeof k0): EulerAngles => ({ x: s[0]!.value, y: s[1]!.value, z: s[2]!.value });
  const key = () => keys(euler(k0), euler(k1), shortest.value);
  const collinear = () => planeCoordinates(key().q0, key().q1, key().q0) === null;
  const matrixAt = (m: Method, s: number) => interpolatedMatrix(m, euler(k0), euler(k1), s, shortest.value);
  // The orientation at t as a quaternion, for the three methods that have one.
  const quaternionAt = (m: Method, s: number): Quaternion | null => {
    const { q0, q1 } = key();
    if (m === 'slerp') return Quaternion.slerp(q0, q1, s);
    if (m === 'nlerp') return collinear() ? q0 : nlerp(q0, q1, s);
    if (m === 'euler') return eulerQuaternion(lerpEuler(euler(k0), euler(k1), s));
    return null;
  };
  const turned = (s: number) => {
    const q = quaternionAt(method.value, s);
    return q ? rotationAngleBetween(key().q0, q) : null;
  };

  demo.readout({ label: 'q₀', value: () => formatQuaternion(key().q0) });
  demo.readout({ label: 'q₁', value: () => formatQuaternion(key().q1) });
  demo.readout({ label: 'φ = arccos(q₀·q₁)', value: () => (collinear() ? 'q₀, q₁ kollinear (sin φ = 0): R(t) = R₀ für alle t' : `${formatShort(angleBetween(key().q0, key().q1), 2)}°`) });
  demo.readout({ label: 'q(t)', value: () => { const q = quaternionAt(method.value, t.value); return q ? formatQuaternion(q) : 'keine Drehung, kein Quaternion'; } });
  demo.readout({ label: '|(1−t)·q₀ + t·q₁|', value: () => formatShort(lerp(key().q0, key().q1, t.value).norm(), 4) });
  demo.readout({ label: 'Drehwinkel seit Lage 0', value: () => {
    const a = turned(t.value);
    const total = turned(1);
    if (a === null || total === null) return '– (R(t) ist keine Drehung)';
    return !isNegligible(total, 360, EPSILON) ? `${formatShort(a, 2)}° = ${formatShort(a / total, 3)} · ${formatShort(total, 2)}°` : `${formatShort(a, 2)}°`;
  } });
  demo.readout({ label: 'det R(t)', value: () => formatShort(matrixAt(method.value, t.value).determinant(), 4) });
  demo.matrix({ label: 'R(t)', size: 3, decimals: 3, value: () => matrixAt(method.value, t.value) });
  demo.describe(() => `${METHODS[method.value]} bei t = ${formatShort(t.value, 2)}: Drehwinkel gegenüber Lage 0 ${turned(t.value) === null ? 'nicht definiert' : `${formatShort(turned(t.value)!, 1)}°`}, det R(t) = ${formatShort(matrixAt(method.value, t.value).determinant(), 3)}`);

  const labels = new Labels(demo.overlay);
  let vArray: VertexArray;
  let transform: Transform;
  let size = { width: 2, height: 1 };
  const samples = Array.from({ length: 21 }, (_, i) => i / 20);
  const tip = new Vec3(1.3, 0, 0);

  function mark(gl: WebGL2RenderingContext, p: Vec3, r: number, color: RGB) {
    drawVertices(gl, vArray, gl.LINES, [p.add(new Vec3(-r, 0, 0)), p.add(new Vec3(r, 0, 0)), p.add(new Vec3(0, -r, 0)), p.add(new Vec3(0, r, 0)),
      p.add(new Vec3(0, 0, -r)), p.add(new Vec3(0, 0, r))], color);
  }

  function drawBodies(gl: WebGL2RenderingContext) {
    transform.lookAt2(gl, 8, azimuth.value, elevation.value);
    transform.resetM(gl);
    transform.setLightPosition(gl, 2, 6, 8);
    drawWorldAxes(gl, vArray, 1.8, labels, transform);
    const path = samples.map((s) => matrixAt(method.value, s).transform(tip));
    drawVertices(gl, vArray, gl.LINE_STRIP, path, GREY);
    for (const p of path) mark(gl, p, 0.04, WHITE);
    mark(gl, matrixAt(method.value, t.value).transform(tip), 0.1, YELLOW);
    transform.setShadingLevel(gl, 1);
    for (const s of ghosts.value ? [0, 1] : []) {
      transform.setM(gl, Mat4.affine(matrixAt('slerp', s)));
      drawBody(gl, vArray, 0.2);
    }
    transform.setM(gl, Mat4.affine(matrixAt(method.value, t.value)));   // the body at t
    drawBody(gl, vArray);
    transform.setShadingLevel(gl, 0);
  }

  function drawPlane(gl: WebGL2RenderingContext) {
    transform.setV(gl, Mat4.identity());
    transform.resetM(gl);
    const { q0, q1 } = key();
    const circle = Array.from({ length: 97 }, (_, i) => new Vec3(Math.cos((i * Math.PI) / 48), Math.sin((i * Math.PI) / 48), 0));
    drawVertices(gl, vArray, gl.LINE_STRIP, circle, GREY);
    drawVertices(gl, vArray, gl.LINES, [new Vec3(-1.2, 0, 0), new Vec3(1.2, 0, 0), new Vec3(0, -1.2, 0), new Vec3(0, 1.2, 0)], [0.3, 0.3, 0.3]);
    const at = (q: Quaternion) => { const p = planeCoordinates(q0, q1, q); return p ? new Vec3(p.x, p.y, 0) : new Vec3(1, 0, 0); };
    if (collinear()) {
      mark(gl, new Vec3(1, 0, 0), 0.08, YELLOW);
      return;
    }
    drawVertices(gl, vArray, gl.LINES, [Vec3.ZERO, at(q0), Vec3.ZERO, at(q1)], WHITE);           // q0 and q1
    labels.put(gl, transform, 'q₀', at(q0).scale(1.12), { align: 'center' });
    labels.put(gl, transform, 'q₁', at(q1).scale(1.14), { align: 'center' });
    labels.put(gl, transform, 'φ', at(Quaternion.slerp(q0, q1, 0.5)).scale(0.3), { align: 'center', color: new Vec3(...YELLOW) });
    drawVertices(gl, vArray, gl.LINE_STRIP, samples.map((s) => at(Quaternion.slerp(q0, q1, s))), YELLOW);       // the arc of (7.17)
    drawVertices(gl, vArray, gl.LINE_STRIP, [at(q0), at(q1)], GREY);                                            // the chord
    for (let i = 0; i <= 10; i++) {
      const s = i / 10;
      mark(gl, at(Quaternion.slerp(q0, q1, s)), 0.03, YELLOW);
      mark(gl, at(lerp(q0, q1, s)), 0.025, GREY);
      mark(gl, at(nlerp(q0, q1, s)).scale(1.06), 0.025, CYAN);   // just outside the circle, to be told apart
    }
    const q = quaternionAt(method.value, t.value);
    if (q) {
      const p = at(q);
      drawVertices(gl, vArray, gl.LINES, [Vec3.ZERO, p], method.value === 'euler' ? WHITE : YELLOW);
      mark(gl, p, 0.07, method.value === 'nlerp' ? CYAN : YELLOW);
    }
    mark(gl, at(lerp(q0, q1, t.value)), 0.06, GREY);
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
    display(gl, frame) {
      if (frame.dt > 0) {
        // Back and forth in 6 seconds.
        const phase = (frame.time / 3) % 2;
        t.value = Math.round((phase < 1 ? phase : 2 - phase) * 100) / 100;
      }
      const [left, right] = sideBySide(size.width, size.height, 0);
      labels.clear();
      gl.clearColor(0, 0, 0, 1);
      gl.enable(gl.DEPTH_TEST);
      gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
      gl.viewport(left.x, left.y, left.width, left.height);     // left: the body
      transform.setP(gl, fitOrtho(left, 2, -100, 100, 'shorter'));
      drawBodies(gl);
      gl.viewport(right.x, right.y, right.width, right.height); // right: the plane of q0 and q1
      gl.clear(gl.DEPTH_BUFFER_BIT);
      transform.setP(gl, fitOrtho(right, 1.3, -100, 100, 'shorter'));
      drawPlane(gl);
    },
  });
}
