// Rotation in the plane (5.2, example 2): S' is the absolute system S turned by phi, M = R(phi).
// A fixed point P keeps its coordinates x in S; in S' it has x' = R(-phi) · x (5.1), read off as
// the feet of the dashed perpendiculars on the axes of S and of S'. A point Q turned with S'
// (Q = R(phi) · x) has in S' the coordinates P has in S: the observer in S' sees P turned by -phi.
import { Mat4, Vec3 } from '../../math';
import {
  beginView, Demo, type Dispose, drawArrow, drawDashedLine, drawDot, drawVertices, figureHeader, formatNumber, formatVector, initShaders, Labels, MAP_COLORS, MatrixView,
  PHONG_SHADERS, planeView, PointerHandles, type RGB, screenFacing, shade, slot, thinArrow, Transform, VertexArray,
} from '../../gl';
import { axesOf, fromRotatedSystem, inRotatedSystem, inverseRows, lageMatrix } from './drehung-ebene';

const R = 4.8;               // the window: [-R, R] across the shorter side
const AXIS = 4.4;            // half length of the drawn axes
const POINT: RGB = [1, 0.9, 0.2];      // P, yellow as in the other figures of the chapter
const TURNED: RGB = MAP_COLORS.violet; // Q, the point turned with S'

export const header = figureHeader({ aspect: 4 / 3, shaders: { phong: PHONG_SHADERS } });

export function mount(figure: HTMLElement): Dispose {
  const demo = new Demo(figure, header);
  const phi = demo.slider({ label: 'Drehwinkel φ von S′', min: -180, max: 180, value: 30, unit: '°', keys: ['ArrowLeft', 'ArrowRight'] });
  const px = demo.slider({ label: 'P: x', min: -4, max: 4, step: 0.1, value: 3 });
  const py = demo.slider({ label: 'P: y', min: -4, max: 4, step: 0.1, value: 1 });
  const turned = demo.toggle({ label: 'Punkt mitdrehen', value: false, onChange: () => showTurned() });

  const x = () => new Vec3(px.value, py.value, 0);
  const xPrime = () => inRotatedSystem(phi.value, x());           // x' = R(-φ) · x   (5.1)
  const q = () => fromRotatedSystem(phi.value, x());              // Q = R(φ) · x: turned with S'
  const pt = (v: Vec3) => formatVector(v, 2, 'fixed', 2);
  const view = new MatrixView('R(−φ)', 4, () => inverseRows(phi.value));
  slot(figure, 'readouts').prepend(view.element);
  demo.addReadout(view);
  demo.readout({ label: 'x (in S)', value: () => pt(x()) });
  demo.readout({ label: 'x′ = R(−φ)·x (in S′)', value: () => pt(xPrime()) });
  const qReadouts = [
    demo.readout({ label: 'Q = R(φ)·x (in S)', value: () => pt(q()) }),
    demo.readout({ label: 'Q in S′', value: () => pt(inRotatedSystem(phi.value, q())) }),
  ];
  function showTurned() {
    for (const r of qReadouts) r.element.hidden = !turned.value;
  }
  showTurned();
  demo.describe(() => `S′ um ${formatNumber(phi.value, 0)}° gedreht; P hat in S die Koordinaten ${pt(x())}, in S′ ${pt(xPrime())}`
    + (turned.value ? `; der mitgedrehte Punkt Q liegt in S bei ${pt(q())} und hat in S′ die Koordinaten ${pt(x())}` : ''));

  // Drag P: a press within 0.5 of it grabs it, P follows the pointer on a 0.1 grid.
  let bounds = planeView(4, 3, R);
  const handles = new PointerHandles(demo, {
    view: () => ({ matrix: Mat4.ortho(bounds.left, bounds.right, bounds.bottom, bounds.top, -1, 1) }),
    radius: { units: 0.5 },
    drag: 'absolute',
  });
  handles.add({
    get: x,
    set: (p) => {
      px.value = Math.round(p.x * 10) / 10;
      py.value = Math.round(p.y * 10) / 10;
    },
  });

  const labels = new Labels(demo.overlay);
  let vArray: VertexArray;
  let transform: Transform;
  const O = Vec3.ZERO;

  return demo.start({
    init(gl) {
      const program = initShaders(gl, ...header.shaders.phong);
      vArray = new VertexArray(gl, program, 1024);
      transform = new Transform(gl, program);
    },
    display(gl, frame) {
      bounds = planeView(frame.width, frame.height, R);
      transform.ortho(gl, bounds.left, bounds.right, bounds.bottom, bounds.top, -1, 1);
      beginView(gl, { x: 0, y: 0, width: frame.width, height: frame.height }, [0.08, 0.09, 0.12]);
      labels.clear();
      // Dashes 6 CSS pixels long: one pixel is (right - left) / the canvas' CSS width.
      const facing = screenFacing(Mat4.identity(), (bounds.right - bounds.left) / Math.max(1, demo.canvas.clientWidth));
      const dashed = (A: Vec3, B: Vec3, color: RGB) => {
        vArray.setColor(...color);
        drawDashedLine(gl, vArray, A, B, facing, 6);
      };
      const label = (text: string, p: Vec3, color: RGB) => labels.put(gl, transform, text, p, { color: new Vec3(...color) });

      // The absolute system S: x- and y-axis in grey.
      const grey = MAP_COLORS.axis;
      drawArrow(gl, vArray, Vec3.E1.scale(-AXIS), Vec3.E1.scale(AXIS), thinArrow(grey, 0.25));
      drawArrow(gl, vArray, Vec3.E2.scale(-AXIS), Vec3.E2.scale(AXIS), thinArrow(grey, 0.25));
      label('x', Vec3.E1.scale(AXIS), grey);
      label('y', Vec3.E2.scale(AXIS), grey);

      // S' turned by φ: its axes are the columns of M = R(φ), x' red, y' green.
      const [e1, e2] = axesOf(phi.value);
      drawArrow(gl, vArray, e1.scale(-AXIS), e1.scale(AXIS), thinArrow(MAP_COLORS.e1, 0.25));
      drawArrow(gl, vArray, e2.scale(-AXIS), e2.scale(AXIS), thinArrow(MAP_COLORS.e2, 0.25));
      label('x′', e1.scale(AXIS), MAP_COLORS.e1);
      label('y′', e2.scale(AXIS), MAP_COLORS.e2);

      // The angle φ from the x-axis to the x'-axis, an arc of radius 1.
      const arc: Vec3[] = [];
      for (let k = 0; k <= 40; k++) arc.push(lageMatrix((phi.value * k) / 40).transform(Vec3.E1));
      drawVertices(gl, vArray, gl.LINE_STRIP, arc, MAP_COLORS.accent);
      if (Math.abs(phi.value) >= 8) label('φ', lageMatrix(phi.value / 2).transform(Vec3.E1.scale(1.15)), MAP_COLORS.accent);

      // P and its coordinates: the feet of the perpendiculars on the axes of S ...
      const P = x();
      const xp = xPrime();
      dashed(P, new Vec3(P.x, 0, 0), grey);
      dashed(P, new Vec3(0, P.y, 0), grey);
      label(`x = ${formatNumber(P.x, 1)}`, new Vec3(P.x, 0, 0), grey);
      label(`y = ${formatNumber(P.y, 1)}`, new Vec3(0, P.y, 0), grey);
      // ... and on the axes of S': x' · e1' and y' · e2' (x' = R(-φ) · x, 5.1).
      dashed(P, e1.scale(xp.x), MAP_COLORS.e1);
      dashed(P, e2.scale(xp.y), MAP_COLORS.e2);
      drawDot(gl, vArray, e1.scale(xp.x), MAP_COLORS.e1, 0.06);
      drawDot(gl, vArray, e2.scale(xp.y), MAP_COLORS.e2, 0.06);
      label(`x′ = ${formatNumber(xp.x, 2)}`, e1.scale(xp.x), MAP_COLORS.e1);
      label(`y′ = ${formatNumber(xp.y, 2)}`, e2.scale(xp.y), MAP_COLORS.e2);

      if (turned.value) {
        // Q = R(φ) · x went round with S' on the circle through P: in S' it has P's old coordinates.
        const Q = q();
        const path: Vec3[] = [];
        for (let k = 0; k <= 40; k++) path.push(fromRotatedSystem((phi.value * k) / 40, P));
        drawVertices(gl, vArray, gl.LINE_STRIP, path, shade(TURNED, 0.6));
        dashed(Q, e1.scale(P.x), TURNED);
        dashed(Q, e2.scale(P.y), TURNED);
        label(`x′ = ${formatNumber(P.x, 1)}`, e1.scale(P.x), TURNED);
        label(`y′ = ${formatNumber(P.y, 1)}`, e2.scale(P.y), TURNED);
        drawDot(gl, vArray, Q, TURNED, 0.1);
        label('Q', Q, TURNED);
      }

      drawDot(gl, vArray, O, MAP_COLORS.point, 0.06);
      drawDot(gl, vArray, P, POINT, 0.1);
      label('P', P, POINT);
    },
  });
}
