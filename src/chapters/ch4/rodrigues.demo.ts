// Rotation about an arbitrary axis through the origin (4.5): the axis a by two angles, the
// angle phi, a point x and its parts x0 = (x · a) a, u = x - x0, v = a x x; x' = x0 + cos phi u
// + sin phi v lies on the circle about the axis. x' is computed by (4.9) and by the matrix
// (4.11); the trace gives the angle back (4.12).
import { Mat3, Vec3 } from '../../math';
import {
  Demo, type Dispose, drawArrow, drawDot, drawVertices, figureHeader, formatNumber, formatVector, initShaders, MAP_COLORS, orbitSliders, PHONG_SHADERS, thinArrow, Transform, VertexArray,
} from '../../gl';
import { circlePoints, drawDashed } from './draw';
import { angleFromTrace, decompose, rodrigues } from './rodrigues';
import { beginScene, direction } from './scene';

export const header = figureHeader({ aspect: 4 / 3, shaders: { phong: PHONG_SHADERS } });

export function mount(figure: HTMLElement): Dispose {
  const demo = new Demo(figure, header);
  const aAz = demo.slider({ label: 'Achse: Azimut', min: -180, max: 180, value: 45, unit: '°' });
  const aEl = demo.slider({ label: 'Achse: Elevation', min: -90, max: 90, step: 0.01, value: 35, unit: '°' });
  const phi = demo.slider({ label: 'Drehwinkel φ', min: -180, max: 180, value: 100, unit: '°' });
  const x1 = demo.slider({ label: 'x₁', min: -2, max: 2, step: 0.1, value: 1.6 });
  const x2 = demo.slider({ label: 'x₂', min: -2, max: 2, step: 0.1, value: 0.2 });
  const x3 = demo.slider({ label: 'x₃', min: -2, max: 2, step: 0.1, value: -0.4 });
  const view = orbitSliders(demo, { azimuth: 20, elevation: 15 });
  const a = () => direction(aAz.value, aEl.value);
  const x = () => new Vec3(x1.value, x2.value, x3.value);
  const R = () => Mat3.rotate(phi.value, a());   // (4.11)
  const f = (v: Vec3) => formatVector(v, 3);
  demo.matrix({ label: 'R(φ, a)', size: 3, decimals: 4, value: R });
  demo.readout({ label: 'a', value: () => f(a()) });
  demo.readout({ label: "x' nach (4.9)", value: () => f(rodrigues(x(), a(), phi.value)) });
  demo.readout({ label: "x' = R · x", value: () => f(R().transform(x())) });
  demo.readout({ label: 'Spur R = 1 + 2 cos φ', value: () => `${formatNumber(R().trace(), 4)}, also |φ| = ${formatNumber(angleFromTrace(R()), 1)}°` });
  demo.describe(() => `Drehung von x um die Achse ${f(a())} um ${formatNumber(phi.value, 0)}°; Bild x' = ${f(R().transform(x()))}`);

  let vArray: VertexArray;
  let transform: Transform;
  const O = new Vec3(0, 0, 0);

  return demo.start({
    init(gl) {
      const program = initShaders(gl, ...header.shaders.phong);
      vArray = new VertexArray(gl, program, 512);
      transform = new Transform(gl, program);
    },
    display(gl, frame) {
      beginScene(gl, transform, vArray, view, 2.4, frame.width, frame.height, 1.6);
      const { x0, u, v } = decompose(x(), a());
      const xr = rodrigues(x(), a(), phi.value);
      drawDashed(gl, vArray, a().scale(-2.3), a().scale(2.3), MAP_COLORS.accent);   // the axis
      drawArrow(gl, vArray, O, a(), thinArrow(MAP_COLORS.accent, 0.12));
      drawArrow(gl, vArray, O, x0, thinArrow(MAP_COLORS.original, 0.1));
      drawArrow(gl, vArray, x0, x0.add(u), thinArrow(MAP_COLORS.e1, 0.1));
      drawArrow(gl, vArray, x0, x0.add(v), thinArrow(MAP_COLORS.e2, 0.1));
      // The circle of x: the arc from x to x' violet, the rest grey.
      const [from, to] = phi.value >= 0 ? [phi.value, 360] : [0, 360 + phi.value];
      drawVertices(gl, vArray, gl.LINE_STRIP, circlePoints(x0, u, v, 0, phi.value, 48), MAP_COLORS.violet);
      drawVertices(gl, vArray, gl.LINE_STRIP, circlePoints(x0, u, v, from, to, 64), MAP_COLORS.gridImage);
      drawArrow(gl, vArray, O, x(), thinArrow(MAP_COLORS.point, 0.12));
      drawArrow(gl, vArray, O, xr, thinArrow(MAP_COLORS.violet, 0.12));
      drawDashed(gl, vArray, x0, xr, MAP_COLORS.violet, 0.06);   // u' = cos phi u + sin phi v
      drawDot(gl, vArray, x0, MAP_COLORS.original, 0.04);
    },
  });
}
