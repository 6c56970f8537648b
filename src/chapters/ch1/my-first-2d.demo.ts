// MyFirst2D (1.8.3): the equilateral triangle with red, green and blue corners, drawn with the
// pass-through shaders in the default configuration (no transformation: the coordinates are
// clip coordinates, the window shows -1 <= x, y <= 1).
import { Mat4 } from '../../math';
import { Demo, type Dispose, figureHeader, formatNumber, initShaders, MyShaders, VertexArray } from '../../gl';

export const header = figureHeader({ aspect: 1, shaders: { passThrough: [MyShaders.vShader0, MyShaders.fShader0] } });

export function mount(figure: HTMLElement): Dispose {
  const demo = new Demo(figure, header);
  const s = demo.slider({ label: 'Seitenlänge s', min: 0.2, max: 2, step: 0.05, value: 1.2 });
  const corners = () => {
    const h = 0.5 * s.value * Math.sqrt(3);   // height of the equilateral triangle
    const s2 = 0.5 * s.value;
    return { A: [-s2, -h / 3], B: [s2, -h / 3], C: [0, (2 * h) / 3] } as const;
  };
  const point = (p: readonly number[]) => `(${p.map((c) => formatNumber(c, 3)).join('; ')})`;
  demo.readout({ label: 'A', value: () => point(corners().A) });
  demo.readout({ label: 'B', value: () => point(corners().B) });
  demo.readout({ label: 'C', value: () => point(corners().C) });
  // vShader0 does not transform: the same as M = V = P = I (the default configuration, 1.4).
  const I = Mat4.identity();
  demo.matrix({ label: 'M', value: () => I });
  demo.matrix({ label: 'V', value: () => I });
  demo.matrix({ label: 'P', value: () => I });
  demo.describe(() => `Gleichseitiges Dreieck mit Seitenlänge ${formatNumber(s.value, 2)}, Ecken rot, grün und blau`);

  let vArray: VertexArray;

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
      const program = initShaders(gl, ...header.shaders.passThrough);
      vArray = new VertexArray(gl, program, 2048);
    },
    display(gl) {
      gl.clearColor(0, 0, 0, 1);
      gl.clear(gl.COLOR_BUFFER_BIT);
      vArray.setColor(0.7, 0.7, 0.7);
      vArray.drawAxis(gl, 5, 5, 5);   // coordinate axes
      const { A, B, C } = corners();
      zeichneDreieck(gl, A[0], A[1], B[0], B[1], C[0], C[1]);
    },
  });
}
