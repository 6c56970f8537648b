// The ModelView transformation (1.2): one point P of the object has three sets of coordinates,
// x in the Objekt-System, X = M·x in the Welt-System (1.1) and x' = V·X in the Kamera-System
// (1.2). The point does not move: only its coordinates change with the systems.
import { Mat4, Vec3, Vec4 } from '../../math';
import { Demo, type Dispose, drawPoint, figureHeader, fitWindow, formatVector, initShaders, Labels, orbitSliders, PHONG_SHADERS, Transform, VertexArray } from '../../gl';
import { drawCamera, drawObject, drawWorld, observerProjection, observerView } from './scene';

export const header = figureHeader({ aspect: 4 / 3, shaders: { phong: PHONG_SHADERS } });

export function mount(figure: HTMLElement): Dispose {
  const demo = new Demo(figure, header);
  const px = demo.slider({ label: 'P: x', min: -1, max: 2, step: 0.1, value: 1 });
  const py = demo.slider({ label: 'P: y', min: -1, max: 2, step: 0.1, value: 0.8 });
  const pz = demo.slider({ label: 'P: z', min: -1, max: 2, step: 0.1, value: 1 });
  const phi = demo.slider({ label: 'Objekt: Drehung φ um y', min: -180, max: 180, value: 30, unit: '°' });
  const tx = demo.slider({ label: 'Objekt: Verschiebung x', min: -3, max: 3, step: 0.1, value: 1.5 });
  const { azimuth, elevation } = orbitSliders(demo, { azimuth: 30, elevation: 20, elevationRange: [-89, 89], labels: ['Kamera: Azimut', 'Kamera: Elevation'], drag: false });
  const labels = new Labels(demo.overlay);
  let size = { width: 4, height: 3 };              // the canvas, set by reshape

  const M = () => Mat4.translate(tx.value, 0, 0).postMultiply(Mat4.rotate(phi.value, 0, 1, 0));
  const V = () => Mat4.lookAt2(6, azimuth.value, elevation.value);
  const x = () => new Vec4(px.value, py.value, pz.value, 1);   // homogeneous, w = 1
  const X = () => M().transform(x());                           // (1.1)
  const xEye = () => V().transform(X());                        // (1.2)
  const show = (v: Vec4) => formatVector(v, 2);

  demo.readout({ label: 'x (Objekt-System)', value: () => show(x()) });
  demo.readout({ label: 'X = M · x (Welt-System)', value: () => show(X()) });
  demo.readout({ label: "x' = V · X (Kamera-System)", value: () => show(xEye()) });
  demo.matrix({ label: 'M', value: M });
  demo.matrix({ label: 'V', value: V });
  demo.describe(() => `Punkt P mit Objekt-Koordinaten ${show(x())}, Welt-Koordinaten ${show(X())} und Kamera-Koordinaten ${show(xEye())}`);

  let vArray: VertexArray;
  let transform: Transform;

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
      gl.clearColor(0.05, 0.05, 0.08, 1);
      gl.enable(gl.DEPTH_TEST);
      gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
      labels.clear();
      transform.setP(gl, observerProjection(size));       // seen from outside
      transform.setV(gl, observerView(35, 25, 18));
      transform.resetM(gl);
      transform.setLightPosition(gl, 4, 8, 6);
      drawWorld(gl, vArray, transform, labels);
      drawObject(gl, vArray, transform, M(), labels);

      // P is given in object coordinates: drawn with the current M, it lands at X = M x.
      transform.setShadingLevel(gl, 0);
      vArray.setColor(1, 0.3, 0.8);
      const p = new Vec3(px.value, py.value, pz.value);
      drawPoint(gl, vArray, p, 0.09);
      labels.put(gl, transform, 'P', p, { color: new Vec3(1, 0.45, 0.85) });

      const b = fitWindow(size, 3.5);
      drawCamera(gl, vArray, transform, V(), Mat4.ortho(b.left, b.right, b.bottom, b.top, 0.5, 12), labels);
    },
  });
}
