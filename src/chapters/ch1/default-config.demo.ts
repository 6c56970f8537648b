// The default configuration (1.4): M = V = P = I. The three systems coincide, the camera looks
// along -z, and the viewing volume is the cube [-1, 1]^3: points are projected orthogonally onto
// the xy-plane, so z does not change the picture, as long as the figure stays inside the cube.
import { Mat4, Vec3 } from '../../math';
import {
  beginView, Demo, type Dispose, drawAxes, drawWireBox, figureHeader, formatNumber, initShaders, Labels, PHONG_SHADERS, sideBySide, Transform, VertexArray,
} from '../../gl';
import { observerProjection, observerView, VOLUME_COLOR } from './scene';

export const header = figureHeader({ aspect: 2, shaders: { phong: PHONG_SHADERS } });

export function mount(figure: HTMLElement): Dispose {
  const demo = new Demo(figure, header);
  const z = demo.slider({ label: 'z der Figur', min: -1.5, max: 1.5, step: 0.05, value: 0 });
  const tilt = demo.slider({ label: 'Neigung um die x-Achse', min: -80, max: 80, value: 0, unit: '°' });
  const labels = new Labels(demo.overlay);
  const I = Mat4.identity();
  // The figure's Lage: lifted to height z, tilted about the x-axis.
  const figureM = () => Mat4.translate(0, 0, z.value).postMultiply(Mat4.rotate(tilt.value, 1, 0, 0));
  demo.matrix({ label: 'M', value: () => I });
  demo.matrix({ label: 'V', value: () => I });
  demo.matrix({ label: 'P', value: () => I });
  demo.readout({
    label: 'Figur',
    value: () => (Math.abs(z.value) <= 1 ? `in der Ebene z = ${formatNumber(z.value, 2)}, innerhalb des Würfels` : `in der Ebene z = ${formatNumber(z.value, 2)}, ausserhalb des Würfels: abgeschnitten`),
  });
  demo.describe(() => `Dreieck in der Ebene z = ${formatNumber(z.value, 2)}, um ${formatNumber(tilt.value, 0)}° geneigt; links von aussen mit dem Würfel von −1 bis 1, rechts das Bild der Default-Konfiguration`);

  let vArray: VertexArray;
  let transform: Transform;

  function zeichneDreieck(gl: WebGL2RenderingContext) {
    const s = 1.2, h = 0.5 * s * Math.sqrt(3);   // the triangle of MyFirst2D (1.8.3)
    vArray.rewindBuffer(gl);
    vArray.setColor(1, 0, 0);
    vArray.putVertex(-s / 2, -h / 3, 0);
    vArray.setColor(0, 1, 0);
    vArray.putVertex(s / 2, -h / 3, 0);
    vArray.setColor(0, 0, 1);
    vArray.putVertex(0, (2 * h) / 3, 0);
    vArray.copyBuffer(gl);
    vArray.drawArrays(gl, gl.TRIANGLES);
  }

  return demo.start({
    init(gl) {
      const program = initShaders(gl, ...header.shaders.phong);
      vArray = new VertexArray(gl, program, 2048);
      transform = new Transform(gl, program);
    },
    display(gl, frame) {
      // the observer on the left half, the camera's picture 2 px right of it
      const [left, right] = sideBySide(frame.width, frame.height, 2, Math.floor(frame.width / 2));
      gl.enable(gl.DEPTH_TEST);
      gl.clearColor(0.05, 0.05, 0.08, 1);
      gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
      labels.clear();

      // Left: from outside, the cube [-1, 1]^3 and the figure in it.
      gl.viewport(left.x, left.y, left.width, left.height);
      transform.setP(gl, observerProjection(left));
      transform.setV(gl, observerView(40, 25, 5.5));
      transform.resetM(gl);
      drawAxes(gl, vArray, { length: 1.5, names: ['x', 'y', 'z'], labels, transform });
      vArray.setColor(VOLUME_COLOR.x, VOLUME_COLOR.y, VOLUME_COLOR.z);
      drawWireBox(gl, vArray, new Vec3(-1, -1, -1), new Vec3(1, 1, 1));
      transform.setM(gl, figureM());
      zeichneDreieck(gl);

      // Right: the picture with M = V = P = I.
      beginView(gl, right, [0, 0, 0], { clip: false });
      transform.setP(gl, I);
      transform.setV(gl, I);
      transform.resetM(gl);
      vArray.setColor(0.7, 0.7, 0.7);
      vArray.drawAxis(gl, 5, 5, 5);
      transform.setM(gl, figureM());   // the figure's own placement (in the default: only z and tilt)
      zeichneDreieck(gl);
    },
  });
}
