// Affine maps with homogeneous coordinates (4.8). Translation: T(v) moves a point (w = 1) but
// not a normal (w = 0), since the translation column meets w. Rotation about an axis through p
// that misses the origin: first T(-p), then the rotation about the parallel axis through the
// origin, then T(p); the whole map is T(p) R T(-p) (the first map on the right).
import { Mat4, rotationAboutPoint, Vec3, Vec4 } from '../../math';
import {
  Demo, type Dispose, drawArrow, drawDot, drawVertices, figureHeader, formatNumber, formatVector, initShaders, LETTER_F, LETTER_F_TRIANGLES, MAP_COLORS, note, orbitSliders, PHONG_SHADERS, shade, slot, thinArrow, Transform, VertexArray,
} from '../../gl';
import { drawDashed } from './draw';
import { beginScene } from './scene';

const STEPS = ['Ausgangslage', '1. T(−p): die Achse geht durch den Nullpunkt', '2. Drehung um die Achse durch den Nullpunkt', '3. T(p): die Achse zurück an ihren Ort'];

export const header = figureHeader({ aspect: 4 / 3, shaders: { phong: PHONG_SHADERS } });

export function mount(figure: HTMLElement): Dispose {
  const demo = new Demo(figure, header);
  const mode = demo.radio({ label: 'Beispiel', options: { translation: 'Translation von Punkt und Normale', achse: 'Drehung um eine Achse durch p' }, value: 'translation', onChange: () => show() });
  const v1 = demo.slider({ label: 'v₁', min: -2, max: 2, step: 0.1, value: 1.2 });
  const v2 = demo.slider({ label: 'v₂', min: -2, max: 2, step: 0.1, value: 0.8 });
  const v3 = demo.slider({ label: 'v₃', min: -2, max: 2, step: 0.1, value: -0.5 });
  const phi = demo.slider({ label: 'Drehwinkel φ', min: -180, max: 180, value: 90, unit: '°' });
  const step = demo.slider({ label: 'Schritt', min: 0, max: 3, value: 3 });
  const view = orbitSliders(demo, { azimuth: 30, elevation: 25 });
  function show() {
    for (const s of [v1, v2, v3]) s.element.style.display = mode.value === 'translation' ? '' : 'none';
    for (const s of [phi, step]) s.element.style.display = mode.value === 'achse' ? '' : 'none';
  }
  show();

  const p = new Vec3(1.2, 0, 0.6);              // the axis passes through p ...
  const axis = new Vec3(0, 1, 0);               // ... parallel to the y-axis
  const point = new Vec4(-0.8, 0.4, 0.4, 1);    // a point: w = 1
  const normal = new Vec4(0, 0.8, 0.6, 0);      // a normal: w = 0
  const T = () => Mat4.translate(v1.value, v2.value, v3.value);
  // The steps of the rotation about the axis through p; each new step multiplies from the left.
  const parts = () => [Mat4.translate(p.negate()), Mat4.rotate(phi.value, axis), Mat4.translate(p)];
  const stepMatrix = () => parts().slice(0, step.value).reduce((M, S) => M.preMultiply(S), Mat4.identity());
  const current = () => (mode.value === 'translation' ? T() : stepMatrix());
  demo.matrix({ label: 'A', decimals: 2, value: current });
  demo.matrix({ label: 'T(p)·R·T(−p)', decimals: 2, value: () => rotationAboutPoint(phi.value, axis, p) });
  const text = note();
  slot(figure, 'readouts').prepend(text);
  const f4 = (v: Vec4) => formatVector(v, 2);
  demo.describe(() => (mode.value === 'translation'
    ? `Translation um (${[v1.value, v2.value, v3.value].map((c) => formatNumber(c, 1)).join('; ')}): der Punkt wird verschoben, die Normale nicht`
    : `Drehung um die Achse durch p um ${formatNumber(phi.value, 0)}°, ${STEPS[step.value]}`));

  demo.addReadout({
    update() {
      const A = current();
      text.textContent = mode.value === 'translation'
        ? `A·(x, 1) = ${f4(A.transform(point))}: der Punkt wandert um v.  A·(n, 0) = ${f4(A.transform(normal))}: die Normale bleibt, wie sie ist.`
        : `Schritt ${step.value}: ${STEPS[step.value]}`;
    },
  });

  let vArray: VertexArray;
  let transform: Transform;
  const O = new Vec3(0, 0, 0);
  const xyz = (v: Vec4) => new Vec3(v.x, v.y, v.z);
  // The letter F standing upright next to the axis, in the plane z = 0.6.
  const place = (q: Vec3) => new Vec3(0.3 + 0.8 * q.x, 0.8 * q.y - 0.4, 0.6);

  return demo.start({
    init(gl) {
      const program = initShaders(gl, ...header.shaders.phong);
      vArray = new VertexArray(gl, program, 512);
      transform = new Transform(gl, program);
    },
    display(gl, frame) {
      beginScene(gl, transform, vArray, view, 2.4, frame.width, frame.height, 1.8);
      const A = current();
      if (mode.value === 'translation') {
        const moved = A.transform(point);
        const n = A.transform(normal);
        drawDot(gl, vArray, xyz(point), shade(MAP_COLORS.point, 0.5), 0.06);
        drawArrow(gl, vArray, xyz(point), xyz(point).add(xyz(normal)), thinArrow(shade(MAP_COLORS.accent, 0.5), 0.1));
        drawDashed(gl, vArray, xyz(point), xyz(moved), MAP_COLORS.gridImage);
        drawArrow(gl, vArray, O, new Vec3(v1.value, v2.value, v3.value), thinArrow(MAP_COLORS.violet, 0.1));   // v
        drawDot(gl, vArray, xyz(moved), MAP_COLORS.point, 0.07);
        drawArrow(gl, vArray, xyz(moved), xyz(moved).add(xyz(n)), thinArrow(MAP_COLORS.accent, 0.12));
        return;
      }
      // Where the axis is after the steps done so far (it moves with T(-p) and back with T(p)).
      const through = step.value === 1 || step.value === 2 ? O : p;
      drawDashed(gl, vArray, through.add(axis.scale(-1.8)), through.add(axis.scale(1.8)), MAP_COLORS.accent);
      drawDot(gl, vArray, p, MAP_COLORS.accent, 0.05);
      drawVertices(gl, vArray, gl.LINE_LOOP, LETTER_F.map(place), MAP_COLORS.original);
      gl.enable(gl.BLEND);
      gl.blendFunc(gl.SRC_ALPHA, gl.ONE_MINUS_SRC_ALPHA);
      drawVertices(gl, vArray, gl.TRIANGLES, LETTER_F_TRIANGLES.map((q) => A.transform(place(q))), MAP_COLORS.image, 0.7);
      drawVertices(gl, vArray, gl.LINE_LOOP, LETTER_F.map((q) => A.transform(place(q))), MAP_COLORS.image);
    },
  });
}
