// A local system on the Earth (5.2, example 3). The place P is given by longitude and latitude
// (Zürich by default); its Lage-Matrix is M = R2(alpha) · R1(90° - beta) · T(0, r_E, 0). The
// satellite Astra stands above the equator; its absolute coordinates are taken into the local
// system with x' = M⁻¹ · x (5.1), and azimuth and elevation are read off there.
import { Mat4, Vec3 } from '../../math';
import {
  beginView, Demo, type Dispose, drawAxes, drawCube, drawSphere, drawVertices, figureHeader, fitPerspective, formatNumber, formatVector, initShaders, Labels, orbitSliders, PHONG_SHADERS, Transform, VertexArray,
} from '../../gl';
import { lookAtSatellite, ortsMatrix, R_EARTH, satellitePosition } from './erde';
import { circle } from './scene';

const R_ASTRA = 42050;   // km from the centre of the Earth (height 35680 km)
const KM = 1 / 1000;     // the picture is drawn in units of 1000 km

export const header = figureHeader({ aspect: 16 / 10, shaders: { phong: PHONG_SHADERS } });

export function mount(figure: HTMLElement): Dispose {
  const demo = new Demo(figure, header);
  const alpha = demo.slider({ label: 'Länge α von P (Ost)', min: -180, max: 180, step: 0.01, value: 8.55, unit: '°' });
  const beta = demo.slider({ label: 'Breite β von P (Nord)', min: -90, max: 90, step: 0.01, value: 47.38, unit: '°' });
  const alphaA = demo.slider({ label: 'Länge α_A von Astra', min: -180, max: 180, step: 0.1, value: 19.2, unit: '°' });
  const { azimuth, elevation } = orbitSliders(demo, { azimuth: 60, elevation: 20, elevationRange: [-89, 89], labels: ['Azimut (Ansicht)', 'Elevation (Ansicht)'] });

  const M = () => ortsMatrix(alpha.value, beta.value);
  const astra = () => satellitePosition(alphaA.value, R_ASTRA);
  const blick = () => lookAtSatellite(M(), astra());
  const km = (p: Vec3) => `${formatVector(p, 0)} km`;
  demo.matrix({ label: 'M = R₂·R₁·T', value: M, decimals: 3 });
  demo.readout({ label: 'Astra absolut x', value: () => km(astra()) });
  demo.readout({ label: 'Astra lokal x′ = M⁻¹·x', value: () => km(blick().local) });
  demo.readout({ label: 'Azimut φ (von Süden gegen Osten), tan φ = x′/z′', value: () => `${formatNumber(blick().azimuth, 2)}°` });
  demo.readout({ label: 'Elevation θ, tan θ = y′/√(x′² + z′²)', value: () => `${formatNumber(blick().elevation, 2)}°` });
  demo.readout({ label: 'Sichtbar', value: () => (blick().elevation > 0 ? 'ja, über dem Horizont' : 'nein, unter dem Horizont') });
  demo.describe(() => `Ort auf ${formatNumber(alpha.value)}° Länge, ${formatNumber(beta.value)}° Breite; Astra auf ${formatNumber(alphaA.value, 1)}° Länge: `
    + `Azimut ${formatNumber(blick().azimuth, 2)}°, Elevation ${formatNumber(blick().elevation, 2)}°`);

  let vArray: VertexArray;
  let transform: Transform;
  const labels = new Labels(demo.overlay);

  return demo.start({
    init(gl) {
      const program = initShaders(gl, ...header.shaders.phong);
      vArray = new VertexArray(gl, program, 8192);
      transform = new Transform(gl, program);
    },
    reshape(gl, width, height) {
      transform.setP(gl, fitPerspective({ width, height }, 0.5, 1, 400));
    },
    display(gl, frame) {
      beginView(gl, { x: 0, y: 0, width: frame.width, height: frame.height }, [0.02, 0.03, 0.07]);
      gl.enable(gl.DEPTH_TEST);
      labels.clear();
      transform.resetM(gl);
      transform.lookAt2(gl, 95, azimuth.value, elevation.value);
      transform.setLightPosition(gl, 60, 40, 80);
      transform.scaleM(gl, KM, KM, KM);   // from here on: coordinates in km

      // The Earth with equator, the meridian of longitude 0 and the meridian and parallel of P.
      transform.setShadingLevel(gl, 1);
      vArray.setColor(0.25, 0.45, 0.85);
      drawSphere(gl, vArray, Vec3.ZERO, R_EARTH * 0.995, 32, 16);
      transform.setShadingLevel(gl, 0);
      const O = Vec3.ZERO;
      circle(gl, vArray, O, Vec3.E1, Vec3.E3, R_EARTH, [0.9, 0.9, 0.9]);   // equator
      const b = (beta.value * Math.PI) / 180;
      circle(gl, vArray, new Vec3(0, R_EARTH * Math.sin(b), 0), Vec3.E1, Vec3.E3, R_EARTH * Math.cos(b), [0.6, 0.75, 1]);
      const a = (alpha.value * Math.PI) / 180;
      circle(gl, vArray, O, new Vec3(Math.sin(a), 0, Math.cos(a)), Vec3.E2, R_EARTH, [0.6, 0.75, 1]);
      circle(gl, vArray, O, Vec3.E3, Vec3.E2, R_EARTH, [0.5, 0.5, 0.55]);   // meridian of longitude 0 (+z)
      drawVertices(gl, vArray, gl.LINES, [new Vec3(0, -1.4 * R_EARTH, 0), new Vec3(0, 1.4 * R_EARTH, 0)], [0.8, 0.8, 0.8]);   // Earth's axis
      circle(gl, vArray, O, Vec3.E1, Vec3.E3, R_ASTRA, [0.35, 0.35, 0.4], 128);   // geostationary orbit

      // Astra, and the line of sight from P to it.
      const s = astra();
      const p = M().transform(Vec3.ZERO);
      drawCube(gl, vArray, s, 900, [1, 0.85, 0.2]);
      labels.put(gl, transform, 'Astra', s, { color: new Vec3(1, 0.85, 0.2) });
      labels.put(gl, transform, 'P', p);
      labels.put(gl, transform, 'N', new Vec3(0, 1.4 * R_EARTH, 0));
      drawVertices(gl, vArray, gl.LINES, [p, s], [1, 0.85, 0.2]);

      // The local system in P: x' east (red), y' up (green), z' south (blue), drawn 12 000 km long.
      transform.pushM();
      transform.multM(gl, M());
      transform.setShadingLevel(gl, 1);
      drawAxes(gl, vArray, { length: 12000, names: ['x′ Ost', 'y′ oben', 'z′ Süd'], labels, transform });
      transform.setShadingLevel(gl, 0);
      transform.popM(gl);
      transform.setM(gl, Mat4.scale(KM, KM, KM));
    },
  });
}
