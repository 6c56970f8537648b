// The laws of the matrix product (3.3), checked on the reader's own 2 x 2 matrices: AB next to
// BA (no commutative law), (AB)ᵀ = Bᵀ Aᵀ (3.4), and powers A^n. The picture shows what AB
// and BA do to the letter F.
import { MatrixMN } from '../../math';
import {
  Demo, type Dispose, drawVertices, embed2, figureHeader, initShaders, LETTER_F, LETTER_F_TRIANGLES, MAP_COLORS, mappedGridLines, MatrixView, note, PHONG_SHADERS, planeView, slot, Transform, VertexArray,
} from '../../gl';
const { equal, multiply, power, transpose } = MatrixMN;   // m x n matrices as rows (src/math/matrix-mn.ts)

export const header = figureHeader({ aspect: 4 / 3, shaders: { phong: PHONG_SHADERS } });

export function mount(figure: HTMLElement): Dispose {
  const demo = new Demo(figure, header);
  // The readouts are updated at once, not only with the next frame: they may be in view while the canvas is not.
  const changed = () => {
    showLaws();
    demo.redraw();
  };
  const editA = demo.matrixEditor({ label: 'A', value: [[1, 1], [0, 1]], onChange: changed });   // a shear
  const editB = demo.matrixEditor({ label: 'B', value: [[0, -1], [1, 0]], onChange: changed });  // a quarter turn
  const n = demo.slider({ label: 'Exponent n', min: 0, max: 6, value: 2, onChange: () => showLaws() });
  const editors = document.createElement('div');
  editors.className = 'ch-row';
  editors.append(editA.element, editB.element);
  slot(figure, 'controls').prepend(editors);

  const AB = () => multiply(editA.value, editB.value);
  const BA = () => multiply(editB.value, editA.value);
  const views = {
    AB: new MatrixView('A·B'), BA: new MatrixView('B·A'),
    ABt: new MatrixView('(A·B)ᵀ'), BtAt: new MatrixView('Bᵀ·Aᵀ'), An: new MatrixView('Aⁿ'),
  };
  const rows = [[views.AB, views.BA], [views.ABt, views.BtAt], [views.An]].map((vs) => {
    const row = document.createElement('div');
    row.className = 'ch-row';
    row.append(...vs.map((v) => v.element));
    return row;
  });
  const verdict = note();
  slot(figure, 'readouts').append(...rows, verdict);
  demo.describe(() => `A·B und B·A sind ${equal(AB(), BA()) ? 'gleich' : 'verschieden'}; (A·B)ᵀ gleich Bᵀ·Aᵀ; Potenz n = ${n.value}`);

  function showLaws() {
    views.AB.set(AB());
    views.BA.set(BA());
    views.ABt.set(transpose(AB()));
    views.BtAt.set(multiply(transpose(editB.value), transpose(editA.value)));   // (3.4)
    views.An.set(power(editA.value, n.value));
    const commute = equal(AB(), BA());
    const law = equal(transpose(AB()), multiply(transpose(editB.value), transpose(editA.value)));
    verdict.textContent = `A·B ${commute ? '=' : '≠'} B·A${commute ? ' (ein Ausnahmefall)' : ''}.  `
      + `(A·B)ᵀ ${law ? '=' : '≠'} Bᵀ·Aᵀ: ${law ? 'stimmt' : 'stimmt nicht'}.  Aⁿ mit n = ${n.value}.`;
  }

  demo.addReadout({ update: showLaws });

  let vArray: VertexArray;
  let transform: Transform;

  return demo.start({
    init(gl) {
      const program = initShaders(gl, ...header.shaders.phong);
      vArray = new VertexArray(gl, program, 512);
      transform = new Transform(gl, program);
    },
    display(gl, frame) {
      const v = planeView(frame.width, frame.height, 2.2);
      transform.ortho(gl, v.left, v.right, v.bottom, v.top, -1, 1);
      gl.clearColor(0, 0, 0, 1);
      gl.clear(gl.COLOR_BUFFER_BIT);
      gl.enable(gl.BLEND);
      gl.blendFunc(gl.SRC_ALPHA, gl.ONE_MINUS_SRC_ALPHA);
      drawVertices(gl, vArray, gl.LINES, mappedGridLines(embed2([[1, 0], [0, 1]]), 4), MAP_COLORS.gridImage);
      drawVertices(gl, vArray, gl.LINE_LOOP, LETTER_F, MAP_COLORS.original);
      for (const [M, color] of [[AB(), MAP_COLORS.image], [BA(), MAP_COLORS.accent]] as const) {
        const T = embed2(M);
        drawVertices(gl, vArray, gl.TRIANGLES, LETTER_F_TRIANGLES.map((p) => T.transform(p)), color, 0.55);
        drawVertices(gl, vArray, gl.LINE_LOOP, LETTER_F.map((p) => T.transform(p)), color);
      }
    },
  });
}
