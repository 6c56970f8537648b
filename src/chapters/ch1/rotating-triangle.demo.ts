// MyFirst2Da (1.8.5): the triangle of MyFirst2D turning about its centre, an animation of
// 60 frames per second. Each frame: reset the Objekt-System, draw the axes, turn the
// Objekt-System by phi about the z-axis, draw the triangle; phi grows by dphi per frame.
import { Demo, type Dispose, figureHeader, formatNumber, initShaders, PHONG_SHADERS, Transform, VertexArray } from '../../gl';

export const header = figureHeader({ aspect: 1, shaders: { phong: PHONG_SHADERS } });

export function mount(figure: HTMLElement): Dispose {
  const demo = new Demo(figure, header, { animated: true });
  const phi = demo.slider({ label: 'Drehwinkel φ', min: 0, max: 360, step: 1, value: 0, unit: '°', decimals: 0 });
  const dphi = demo.slider({ label: 'Zunahme Δφ', min: -5, max: 5, step: 0.05, value: 1, unit: '° pro Frame', keys: ['ArrowDown', 'ArrowUp'] });
  const s = 1.2;                          // side of the triangle
  const h = 0.5 * s * Math.sqrt(3);       // its height

  let vArray: VertexArray;
  let transform: Transform;
  demo.matrix({ label: 'M', value: () => transform.getM() });
  demo.matrix({ label: 'V', value: () => transform.getV() });
  demo.matrix({ label: 'P', value: () => transform.getP() });
  demo.describe(() => `Dreieck um ${formatNumber(phi.value, 0)}° gedreht, Zunahme ${formatNumber(dphi.value, 2)}° pro Frame`);

  function zeichneDreieck(gl: WebGL2RenderingContext, x1: number, y1: number, x2: number, y2: number, x3: number, y3: number) {
    vArray.rewindBuffer(gl);
    vArray.setColor(1, 0, 0);   // red
    vArray.putVertex(x1, y1, 0);
    vArray.setColor(0, 1, 0);   // green
    vArray.putVertex(x2, y2, 0);
    vArray.setColor(0, 0, 1);   // blue
    vArray.putVertex(x3, y3, 0);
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
      // dphi is degrees per frame at the notes' 60 frames per second; frame.dt is in seconds.
      if (frame.dt > 0) phi.value = (phi.value + dphi.value * 60 * frame.dt + 360) % 360;
      gl.clearColor(0, 0, 0, 1);
      gl.clear(gl.COLOR_BUFFER_BIT);
      vArray.setColor(0.7, 0.7, 0.7);
      transform.resetM(gl);                    // Objekt-System back to its initial position
      vArray.drawAxis(gl, 5, 5, 5);            // coordinate axes
      transform.rotateM(gl, phi.value, 0, 0, 1);   // turn the Objekt-System about the z-axis
      const s2 = 0.5 * s;
      zeichneDreieck(gl, -s2, -h / 3, s2, -h / 3, 0, (2 * h) / 3);
    },
  });
}
