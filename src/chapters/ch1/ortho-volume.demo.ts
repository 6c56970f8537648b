// The orthographic viewing volume (1.3): the box xleft <= x <= xright, ybottom <= y <= ytop,
// znear <= -z <= zfar of the Kamera-System. Left: an outside observer sees the camera and the
// box; right: the camera's picture, where everything outside the box is cut off (clipping).
import { Mat4, Vec3 } from '../../math';
import {
  beginView, Demo, type Dispose, drawBox, drawSphere, figureHeader, formatNumber, initShaders, Labels, PHONG_SHADERS, sideBySide, Transform, VertexArray,
} from '../../gl';
import { drawCamera, drawWorld, observerProjection } from './scene';

export const header = figureHeader({ aspect: 2, shaders: { phong: PHONG_SHADERS } });

export function mount(figure: HTMLElement): Dispose {
  const demo = new Demo(figure, header);
  const xleft = demo.slider({ label: 'xleft', min: -5, max: -0.2, step: 0.1, value: -2 });
  const xright = demo.slider({ label: 'xright', min: 0.2, max: 5, step: 0.1, value: 2 });
  const ybottom = demo.slider({ label: 'ybottom', min: -5, max: -0.2, step: 0.1, value: -2 });
  const ytop = demo.slider({ label: 'ytop', min: 0.2, max: 5, step: 0.1, value: 2 });
  const znear = demo.slider({ label: 'znear', min: -4, max: 12, step: 0.1, value: 3 });
  const zfar = demo.slider({ label: 'zfar', min: -4, max: 16, step: 0.1, value: 9 });
  const labels = new Labels(demo.overlay);
  const V = Mat4.lookAt2(6, 0, 0);   // the camera at (0, 0, 6), looking along -z

  const valid = () => znear.value < zfar.value;
  // P maps the box onto the cube [-1, 1]^3 (the clipping volume).
  const P = () => Mat4.ortho(xleft.value, xright.value, ybottom.value, ytop.value, znear.value, zfar.value);
  demo.matrix({ label: 'P', value: () => (valid() ? P() : Mat4.identity()) });
  demo.readout({
    label: 'Sichtbereich',
    value: () => (valid()
      ? `${formatNumber(xleft.value, 1)} ≤ x ≤ ${formatNumber(xright.value, 1)}, ${formatNumber(ybottom.value, 1)} ≤ y ≤ ${formatNumber(ytop.value, 1)}, `
        + `${formatNumber(znear.value, 1)} ≤ −z ≤ ${formatNumber(zfar.value, 1)}`
      : 'leer: znear muss kleiner als zfar sein'),
  });
  demo.describe(() => (valid()
    ? `Quader des Sichtbereichs von x ${formatNumber(xleft.value, 1)} bis ${formatNumber(xright.value, 1)}, y ${formatNumber(ybottom.value, 1)} bis ${formatNumber(ytop.value, 1)}, `
      + `Abstand ${formatNumber(znear.value, 1)} bis ${formatNumber(zfar.value, 1)}; rechts das Kamerabild, abgeschnitten am Quader`
    : 'Der Sichtbereich ist leer, weil znear nicht kleiner als zfar ist; das Kamerabild bleibt dunkel'));

  let vArray: VertexArray;
  let transform: Transform;

  function drawScene(gl: WebGL2RenderingContext) {
    transform.resetM(gl);
    transform.setShadingLevel(gl, 1);
    vArray.setColor(0.85, 0.35, 0.3);
    drawSphere(gl, vArray, new Vec3(0, 0, 0), 1);
    vArray.setColor(0.3, 0.6, 0.9);
    drawBox(gl, vArray, new Vec3(-2.6, -1.5, -4), new Vec3(-1.2, 0.5, -2.6));   // far behind, left
    vArray.setColor(0.4, 0.8, 0.4);
    drawBox(gl, vArray, new Vec3(1, 0.4, 1.5), new Vec3(2.2, 1.6, 2.7));         // in front, right
  }

  return demo.start({
    init(gl) {
      const program = initShaders(gl, ...header.shaders.phong);
      vArray = new VertexArray(gl, program, 4096);
      transform = new Transform(gl, program);
    },
    display(gl, frame) {
      // the observer on the left half, the camera's picture 2 px right of it
      const [left, right] = sideBySide(frame.width, frame.height, 2, Math.floor(frame.width / 2));
      gl.enable(gl.DEPTH_TEST);
      gl.clearColor(0.05, 0.05, 0.08, 1);
      gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
      labels.clear();

      // Left: the outside observer sees the scene, the camera and its viewing volume.
      gl.viewport(left.x, left.y, left.width, left.height);
      transform.setP(gl, observerProjection(left));
      transform.setV(gl, Mat4.lookAt(new Vec3(12, 7, 11), new Vec3(0, 0, 1.5), Vec3.E2));
      transform.resetM(gl);
      transform.setLightPosition(gl, 4, 8, 6);
      drawWorld(gl, vArray, transform, labels, 2);
      drawScene(gl);
      if (valid()) drawCamera(gl, vArray, transform, V, P(), labels);

      // Right: the camera's picture, M = I, V, P; the box fills the whole viewport.
      beginView(gl, right, [0, 0, 0], { clip: false });
      if (!valid()) return;
      transform.setP(gl, P());
      transform.setV(gl, V);
      transform.resetM(gl);
      transform.setLightPosition(gl, 4, 8, 6);
      drawWorld(gl, vArray, transform, undefined, 2);
      drawScene(gl);
    },
  });
}
