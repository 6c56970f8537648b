// Euler angles (4.7): first alpha about the y-axis, then beta about the z-axis, then gamma about
// the y-axis, all about the fixed absolute axes: R = R2(gamma) R3(beta) R2(alpha) (first map on
// the right, 4.7). The line k where the xz-plane meets the turned x'z'-plane; the undo sequence
// -gamma, -beta, -alpha in reverse order, since (AB)^-1 = B^-1 A^-1 (3.7).
import { eulerYZY, Mat3, Vec3 } from '../../math';
import {
  Demo, type Dispose, drawArrow, drawOutline, drawPolygon, drawSegment, figureHeader, formatNumber, formatVector, initShaders, MAP_COLORS, note, orbitSliders, PHONG_SHADERS, shade, slot, thinArrow, Transform, VertexArray,
} from '../../gl';
import { beginScene } from './scene';

const STEPS = [
  'Ausgangslage',
  '1. um die y-Achse mit α',
  '2. um die z-Achse mit β',
  '3. um die y-Achse mit γ: ganze Drehung',
  'Rückdrehung 1: um die y-Achse mit −γ',
  'Rückdrehung 2: um die z-Achse mit −β',
  'Rückdrehung 3: um die y-Achse mit −α: wieder die Ausgangslage',
];

export const header = figureHeader({ aspect: 4 / 3, shaders: { phong: PHONG_SHADERS } });

export function mount(figure: HTMLElement): Dispose {
  const demo = new Demo(figure, header);
  const alpha = demo.slider({ label: 'α (y-Achse)', min: -180, max: 180, value: 40, unit: '°' });
  const beta = demo.slider({ label: 'β (z-Achse)', min: -180, max: 180, value: 35, unit: '°' });
  const gamma = demo.slider({ label: 'γ (y-Achse)', min: -180, max: 180, value: 60, unit: '°' });
  const step = demo.slider({ label: 'Schritt', min: 0, max: 6, value: 3 });
  const view = orbitSliders(demo, { azimuth: 35, elevation: 25 });
  // Each step turns about a fixed axis, so its matrix multiplies from the left (4.7).
  const turns = () => [
    Mat3.rotateY(alpha.value), Mat3.rotateZ(beta.value), Mat3.rotateY(gamma.value),
    Mat3.rotateY(-gamma.value), Mat3.rotateZ(-beta.value), Mat3.rotateY(-alpha.value),
  ];
  const current = () => turns().slice(0, step.value).reduce((R, T) => R.preMultiply(T), Mat3.identity());
  const R = () => eulerYZY(alpha.value, beta.value, gamma.value);
  // k: the xz-plane (normal e2) meets the x'z'-plane (normal R e2) in the direction e2 x R e2.
  const k = () => new Vec3(0, 1, 0).cross(current().column(1));
  demo.matrix({ label: 'R (Schritt)', size: 3, decimals: 3, value: current });
  demo.matrix({ label: 'R₂(γ)R₃(β)R₂(α)', size: 3, decimals: 3, value: R });
  const stepNote = note();
  slot(figure, 'readouts').prepend(stepNote);
  demo.readout({ label: 'Gerade k', value: () => (k().length() < 1e-6 ? 'unbestimmt (die Ebenen fallen zusammen)' : `Richtung ${formatVector(k().normalize(), 3)}`) });
  demo.describe(() => `Euler-Winkel α ${formatNumber(alpha.value, 0)}°, β ${formatNumber(beta.value, 0)}°, γ ${formatNumber(gamma.value, 0)}°; ${STEPS[step.value]}`);

  demo.addReadout({ update: () => { stepNote.textContent = `Schritt ${step.value}: ${STEPS[step.value]}`; } });

  let vArray: VertexArray;
  let transform: Transform;
  const O = new Vec3(0, 0, 0);
  const square = (e1: Vec3, e3: Vec3, s: number) => [e1.scale(s).add(e3.scale(s)), e1.scale(-s).add(e3.scale(s)), e1.scale(-s).add(e3.scale(-s)), e1.scale(s).add(e3.scale(-s))];

  return demo.start({
    init(gl) {
      const program = initShaders(gl, ...header.shaders.phong);
      vArray = new VertexArray(gl, program, 512);
      transform = new Transform(gl, program);
    },
    display(gl, frame) {
      beginScene(gl, transform, vArray, view, 2.2, frame.width, frame.height, 1.8);
      const M = current();
      const colors = [MAP_COLORS.e1, MAP_COLORS.e2, MAP_COLORS.e3];
      for (let j = 0; j < 3; j++) drawArrow(gl, vArray, O, M.column(j).scale(1.4), thinArrow(colors[j]!, 0.14));   // x', y', z'
      const kk = k();
      if (kk.length() > 1e-6) {
        const d = kk.normalize().scale(2);
        drawSegment(gl, vArray, d.negate(), d, MAP_COLORS.accent);
      }
      gl.enable(gl.BLEND);
      gl.blendFunc(gl.SRC_ALPHA, gl.ONE_MINUS_SRC_ALPHA);
      gl.depthMask(false);
      const xz = square(new Vec3(1, 0, 0), new Vec3(0, 0, 1), 1.6);
      drawPolygon(gl, vArray, xz, MAP_COLORS.original, 0.18);
      drawOutline(gl, vArray, xz, MAP_COLORS.gridImage);
      const turned = square(M.column(0), M.column(2), 1.2);   // the x'z'-plane
      drawPolygon(gl, vArray, turned, shade(MAP_COLORS.e3, 0.9), 0.3);
      drawOutline(gl, vArray, turned, MAP_COLORS.e3);
      gl.depthMask(true);
    },
  });
}
