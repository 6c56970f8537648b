// The three coordinate systems (1.1): the Welt-System (fixed), the Objekt-System (moved by
// M, here a translation followed by a rotation about its own y-axis) and the Kamera-System
// (placed by V with azimuth, elevation and distance). Seen either by an outside observer, who
// also sees the camera and its viewing volume, or through the camera itself.
import { Mat4 } from '../../math';
import { Demo, type Dispose, figureHeader, fitWindow, formatNumber, initShaders, Labels, orbitSliders, PHONG_SHADERS, Transform, VertexArray } from '../../gl';
import { drawCamera, drawObject, drawWorld, observerProjection, observerView } from './scene';

export const header = figureHeader({ aspect: 4 / 3, shaders: { phong: PHONG_SHADERS } });

export function mount(figure: HTMLElement): Dispose {
  const demo = new Demo(figure, header);
  const view = demo.radio({ label: 'Ansicht', options: { observer: 'Beobachter von aussen', camera: 'Blick der Kamera' }, value: 'observer' });
  const phi = demo.slider({ label: 'Objekt: Drehung φ um y', min: -180, max: 180, value: 30, unit: '°' });
  const tx = demo.slider({ label: 'Objekt: Verschiebung x', min: -3, max: 3, step: 0.1, value: 1.5 });
  const tz = demo.slider({ label: 'Objekt: Verschiebung z', min: -3, max: 3, step: 0.1, value: 0.5 });
  const { azimuth, elevation } = orbitSliders(demo, { azimuth: 30, elevation: 20, elevationRange: [-89, 89], labels: ['Kamera: Azimut', 'Kamera: Elevation'], drag: false });
  const dist = demo.slider({ label: 'Kamera: Distanz', min: 3, max: 10, step: 0.1, value: 6 });
  const labels = new Labels(demo.overlay);
  let size = { width: 4, height: 3 };              // the canvas, set by reshape

  // M: the Objekt-System is moved to (tx, 0, tz) and turned about its own y-axis.
  const modelMatrix = () => Mat4.translate(tx.value, 0, tz.value).postMultiply(Mat4.rotate(phi.value, 0, 1, 0));
  const viewMatrix = () => Mat4.lookAt2(dist.value, azimuth.value, elevation.value);
  const cameraProjection = () => {
    const b = fitWindow(size, 3.5);
    return Mat4.ortho(b.left, b.right, b.bottom, b.top, 0.5, 12);
  };

  let vArray: VertexArray;
  let transform: Transform;
  demo.matrix({ label: 'M', value: modelMatrix });
  demo.matrix({ label: 'V', value: viewMatrix });
  demo.describe(() => `${view.value === 'observer' ? 'Blick von aussen auf' : 'Blick der Kamera auf'} Welt-, Objekt- und Kamera-System; `
    + `Objekt-System um ${formatNumber(phi.value, 0)}° gedreht und nach (${formatNumber(tx.value, 1)}; 0; ${formatNumber(tz.value, 1)}) verschoben; `
    + `Kamera mit Azimut ${formatNumber(azimuth.value, 0)}°, Elevation ${formatNumber(elevation.value, 0)}°, Distanz ${formatNumber(dist.value, 1)}`);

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
      const observer = view.value === 'observer';
      transform.setP(gl, observer ? observerProjection(size) : cameraProjection());
      transform.setV(gl, observer ? observerView(35, 25, 18) : viewMatrix());
      transform.resetM(gl);
      transform.setLightPosition(gl, 4, 8, 6);            // light in the Welt-System

      drawWorld(gl, vArray, transform, labels);             // the Welt-System
      drawObject(gl, vArray, transform, modelMatrix(), labels);   // the Objekt-System and its object
      if (observer) drawCamera(gl, vArray, transform, viewMatrix(), cameraProjection(), labels);
    },
  });
}
