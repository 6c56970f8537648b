// The order of transformations (1.8.4): both halves turn the Objekt-System by phi about the
// z-axis and move it by d along an x-axis, in opposite order. Each step acts in the CURRENT
// Objekt-System (M = M · R, M = M · T): left the translation goes along the turned x-axis,
// right the rotation turns about the moved origin A.
import { Mat4, Vec3 } from '../../math';
import {
  beginView, Demo, type Dispose, drawAxes, figureHeader, formatNumber, initShaders, Labels, PHONG_SHADERS, sideBySide, Transform, VertexArray,
} from '../../gl';

export const header = figureHeader({ aspect: 2, shaders: { phong: PHONG_SHADERS } });

export function mount(figure: HTMLElement): Dispose {
  const demo = new Demo(figure, header);
  const phi = demo.slider({ label: 'Drehwinkel φ', min: -180, max: 180, value: 40, unit: '°' });
  const d = demo.slider({ label: 'Verschiebung d', min: -2, max: 2, step: 0.1, value: 1.2 });
  const labels = new Labels(demo.overlay);
  const R = () => Mat4.rotate(phi.value, 0, 0, 1);
  const T = () => Mat4.translate(d.value, 0, 0);
  demo.matrix({ label: 'links: M = R · T', value: () => R().postMultiply(T()) });
  demo.matrix({ label: 'rechts: M = T · R', value: () => T().postMultiply(R()) });
  demo.describe(() => `Links erst Drehung um ${formatNumber(phi.value, 0)}°, dann Translation um ${formatNumber(d.value, 1)} entlang der gedrehten x-Achse; `
    + `rechts erst Translation nach A = (${formatNumber(d.value, 1)}; 0), dann Drehung um A`);

  let vArray: VertexArray;
  let transform: Transform;

  function zeichneDreieck(gl: WebGL2RenderingContext) {
    const s = 1, h = 0.5 * s * Math.sqrt(3);   // the triangle of MyFirst2D around the origin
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

  /** The Objekt-System after the first step: dim axes. */
  function ghost(gl: WebGL2RenderingContext) {
    drawAxes(gl, vArray, { length: 0.9, colors: new Vec3(0.4, 0.4, 0.45), shaftRadius: 0 });
  }

  return demo.start({
    init(gl) {
      const program = initShaders(gl, ...header.shaders.phong);
      vArray = new VertexArray(gl, program, 2048);
      transform = new Transform(gl, program);
    },
    display(gl, frame) {
      gl.clearColor(0.3, 0.3, 0.33, 1);                // shows as the gap between the halves
      gl.clear(gl.COLOR_BUFFER_BIT);
      labels.clear();
      const white = new Vec3(0.9, 0.9, 0.9);
      const views = sideBySide(frame.width, frame.height);
      for (const side of ['left', 'right'] as const) {
        const view = views[side === 'left' ? 0 : 1];
        beginView(gl, view, [0.05, 0.05, 0.08], { depth: false, clip: false });
        const heightToWidth = view.height / view.width;
        const bottom = -1.4, top = bottom + 4.8 * heightToWidth;
        transform.ortho(gl, -1.6, 3.2, bottom, top, -1, 1);
        transform.resetM(gl);
        vArray.setColor(0.45, 0.45, 0.45);
        vArray.drawAxis(gl, 5, 5, 5);
        vArray.rewindBuffer(gl);
        labels.put(gl, transform, side === 'left' ? '1. rotateM(φ)  2. translateM(d)' : '1. translateM(d)  2. rotateM(φ)', new Vec3(-1.5, top - 0.35, 0), { color: white });
        if (side === 'left') {
          transform.rotateM(gl, phi.value, 0, 0, 1);    // M = R
          ghost(gl);
          transform.translateM(gl, d.value, 0, 0);      // M = R · T: along the turned x-axis
        } else {
          transform.translateM(gl, d.value, 0, 0);      // M = T
          ghost(gl);
          labels.put(gl, transform, 'A', new Vec3(0.05, -0.3, 0), { color: white });
          transform.rotateM(gl, phi.value, 0, 0, 1);    // M = T · R: about A
        }
        zeichneDreieck(gl);
        drawAxes(gl, vArray, { length: 0.9, names: ['x', 'y', 'z'], labels, transform });
      }
    },
  });
}
