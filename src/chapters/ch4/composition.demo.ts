// Composition of linear maps (4.3): "first A, then B" is z = B (A x) = (B A) x (4.7), the first
// map on the right. Left: first A, then B (B·A); right: first B, then A (A·B).
import { Mat3, MatrixMN, Vec3 } from '../../math';
import {
  Demo, type Dispose, drawVertices, embed2, figureHeader, initShaders, LETTER_F, LETTER_F_TRIANGLES, MAP_COLORS, mappedGridLines, MatrixView, note, PHONG_SHADERS, planeView, type Rect, type RGB, sideBySide, slot, Transform, VertexArray,
} from '../../gl';
import { type MapName, NAMED_MAPS } from './maps2d';
const { equal, multiply } = MatrixMN;   // m x n matrices as rows (src/math/matrix-mn.ts)

const OPTIONS = Object.fromEntries(Object.entries(NAMED_MAPS).map(([k, v]) => [k, v.label])) as Record<MapName, string>;

export const header = figureHeader({ aspect: 2, shaders: { phong: PHONG_SHADERS } });

export function mount(figure: HTMLElement): Dispose {
  const demo = new Demo(figure, header);
  const pickA = demo.select<MapName>({ label: 'Abbildung A', options: OPTIONS, value: 'drehung' });
  const pickB = demo.select<MapName>({ label: 'Abbildung B', options: OPTIONS, value: 'streckung' });
  const A = () => NAMED_MAPS[pickA.value].matrix;
  const B = () => NAMED_MAPS[pickB.value].matrix;
  const views = { A: new MatrixView('A'), B: new MatrixView('B'), BA: new MatrixView('B·A'), AB: new MatrixView('A·B') };
  const row = document.createElement('div');
  row.className = 'ch-row';
  row.append(...Object.values(views).map((v) => v.element));
  const verdict = note();
  slot(figure, 'readouts').append(row, verdict);
  demo.describe(() => `Links erst ${NAMED_MAPS[pickA.value].label}, dann ${NAMED_MAPS[pickB.value].label}; rechts umgekehrt; die Ergebnisse sind ${equal(multiply(B(), A()), multiply(A(), B())) ? 'gleich' : 'verschieden'}`);

  demo.addReadout({
    update() {
      const BA = multiply(B(), A()), AB = multiply(A(), B());
      views.A.set(A());
      views.B.set(B());
      views.BA.set(BA);
      views.AB.set(AB);
      verdict.textContent = `Links: erst A, dann B ergibt B·A. Rechts: erst B, dann A ergibt A·B. `
        + (equal(BA, AB) ? 'Hier sind beide gleich – ein Ausnahmefall.' : 'Die Reihenfolge zählt: B·A ≠ A·B.');
    },
  });

  let vArray: VertexArray;
  let transform: Transform;

  /** One half of the canvas: the letter F, its image after the first map, and after both. */
  function half(gl: WebGL2RenderingContext, view: Rect, first: Mat3, both: Mat3, color: RGB) {
    gl.viewport(view.x, view.y, view.width, view.height);
    const v = planeView(view.width, view.height, 2.2);
    transform.ortho(gl, v.left, v.right, v.bottom, v.top, -1, 1);
    drawVertices(gl, vArray, gl.LINES, mappedGridLines(Mat3.identity(), 3), MAP_COLORS.grid);
    drawVertices(gl, vArray, gl.LINE_LOOP, LETTER_F, MAP_COLORS.original);
    drawVertices(gl, vArray, gl.LINE_LOOP, LETTER_F.map((p) => first.transform(p)), MAP_COLORS.gridImage);   // after the first step
    drawVertices(gl, vArray, gl.TRIANGLES, LETTER_F_TRIANGLES.map((p) => both.transform(p)), color, 0.6);
    drawVertices(gl, vArray, gl.LINE_LOOP, LETTER_F.map((p) => both.transform(p)), color);
  }

  return demo.start({
    init(gl) {
      const program = initShaders(gl, ...header.shaders.phong);
      vArray = new VertexArray(gl, program, 512);
      transform = new Transform(gl, program);
    },
    display(gl, frame) {
      const BA = multiply(B(), A());   // first A, then B (4.7)
      const AB = multiply(A(), B());   // first B, then A
      gl.clearColor(0, 0, 0, 1);
      gl.clear(gl.COLOR_BUFFER_BIT);
      gl.enable(gl.BLEND);
      gl.blendFunc(gl.SRC_ALPHA, gl.ONE_MINUS_SRC_ALPHA);
      const [left, right] = sideBySide(frame.width, frame.height, 0);
      half(gl, left, embed2(A()), embed2(BA), MAP_COLORS.image);
      half(gl, right, embed2(B()), embed2(AB), MAP_COLORS.accent);
      gl.viewport(0, 0, frame.width, frame.height);
      transform.ortho(gl, -1, 1, -1, 1, -1, 1);
      drawVertices(gl, vArray, gl.LINES, [new Vec3(0, -1, 0), new Vec3(0, 1, 0)], MAP_COLORS.gridImage);   // the divider
    },
  });
}
