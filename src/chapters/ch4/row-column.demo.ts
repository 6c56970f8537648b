// Left instead of right multiplication (4.6): the same map written as y = A x with column
// vectors and as yᵀ = xᵀ Aᵀ with row vectors (by (3.4)), and how A sits in the column-major
// Float32Array that gl-matrix and WebGL use.
import './float32.css';
import { Mat3, Mat4, MatrixMN, Vec3, Vec4 } from '../../math';
import {
  Demo, type Dispose, drawArrow, drawVertices, figureHeader, formatNumber, initShaders, MAP_COLORS, mappedGridLines, MatrixView, note, PHONG_SHADERS, planeView, slot, thinArrow, Transform, VertexArray,
} from '../../gl';
const { multiply, transpose } = MatrixMN;   // m x n matrices as rows (src/math/matrix-mn.ts)

export const header = figureHeader({ aspect: 16 / 9, shaders: { phong: PHONG_SHADERS } });

export function mount(figure: HTMLElement): Dispose {
  const demo = new Demo(figure, header);
  const phi = demo.slider({ label: 'Drehwinkel φ (z-Achse)', min: -180, max: 180, value: 30, unit: '°' });
  const k = demo.slider({ label: 'Streckung in x', min: 0.2, max: 2, step: 0.1, value: 1.5 });
  const x1 = demo.slider({ label: 'x₁', min: -2, max: 2, step: 0.1, value: 1 });
  const x2 = demo.slider({ label: 'x₂', min: -2, max: 2, step: 0.1, value: 0.5 });
  // First the rotation, then the scaling: A = S · R3 (4.7).
  const A = () => Mat4.scale(k.value, 1, 1).postMultiply(Mat4.rotate(phi.value, 0, 0, 1));
  const x = () => new Vec4(x1.value, x2.value, 0, 1);
  const rows = (m: Mat4) => [0, 1, 2, 3].map((i) => [0, 1, 2, 3].map((j) => m.get(i, j)));
  const views = {
    A: new MatrixView('A'), x: new MatrixView('x'), y: new MatrixView('y = A·x'),
    xt: new MatrixView('xᵀ'), At: new MatrixView('Aᵀ'), yt: new MatrixView('yᵀ = xᵀ·Aᵀ'),
  };
  const line = (...vs: MatrixView[]) => {
    const d = document.createElement('div');
    d.className = 'ch-row';
    d.append(...vs.map((v) => v.element));
    return d;
  };
  // The Float32Array: index k holds row k % 4, column floor(k / 4).
  const array = document.createElement('table');
  array.className = 'ch-float32';
  array.setAttribute('aria-label', 'A.toArray(): die 16 Zahlen in Speicherreihenfolge');
  const head = array.insertRow();
  const body = array.insertRow();
  for (let i = 0; i < 16; i++) {
    const th = document.createElement('th');
    th.textContent = `[${i}]`;
    head.append(th);
    const td = body.insertCell();
    td.dataset.index = String(i);
  }
  const caption = document.createElement('p');
  caption.className = 'ch-note';
  caption.textContent = 'A.toArray() – so liegt A im Speicher (spaltenweise):';
  const where = document.createElement('p');
  where.className = 'ch-note';
  slot(figure, 'readouts').append(line(views.A, views.x, views.y), line(views.xt, views.At, views.yt), caption, array, where);
  let hot = 1;   // the array index under the pointer
  demo.onReset(() => (hot = 1));
  demo.state({
    name: 'Markiertes Element',
    save: () => hot,
    load: (k) => {
      if (!Number.isInteger(k) || k < 0 || k > 15) return false;
      hot = k;
      return true;
    },
  });
  array.addEventListener('pointerover', (e) => {
    const td = (e.target as HTMLElement).closest('td');
    if (td) {
      hot = Number(td.dataset.index);
      showArray(A());   // at once: the array may be in view while the canvas is not
      demo.redraw();
    }
  });
  demo.describe(() => `y = A x = (${formatNumber(A().transform(x()).x, 2)}; ${formatNumber(A().transform(x()).y, 2)}), mit Zeilenvektoren dasselbe Ergebnis`);

  /** The Float32Array of M and where the element under the pointer sits in A and Aᵀ. */
  function showArray(M: Mat4) {
    const data = M.toArray();
    body.querySelectorAll('td').forEach((td, i) => {
      td.textContent = formatNumber(data[i]!, 2);
      td.classList.toggle('ch-hot', i === hot);
    });
    const r = hot % 4, c = Math.floor(hot / 4);
    where.textContent = `Element [${hot}] ist a${r + 1}${c + 1}: Zeile ${r + 1}, Spalte ${c + 1} von A – `
      + `also Zeile ${c + 1}, Spalte ${r + 1} von Aᵀ. Zeilenweise gelesen zeigt der Array Aᵀ.`;
    for (const [view, i, j] of [[views.A, r, c], [views.At, c, r]] as const) {
      view.element.querySelectorAll('td').forEach((td, n) => td.classList.toggle('ch-hot', n === i * 4 + j));
    }
  }

  demo.addReadout({
    update() {
      const M = A();
      const y = M.transform(x());                                   // column vectors: y = A x
      const yRow = multiply([[x().x, x().y, x().z, x().w]], transpose(rows(M)));   // row vectors: yᵀ = xᵀ Aᵀ
      views.A.set(rows(M));
      views.x.set([[x().x], [x().y], [x().z], [x().w]]);
      views.y.set([[y.x], [y.y], [y.z], [y.w]]);
      views.xt.set([[x().x, x().y, x().z, x().w]]);
      views.At.set(transpose(rows(M)));
      views.yt.set(yRow);
      showArray(M);
    },
  });

  let vArray: VertexArray;
  let transform: Transform;
  const O = new Vec3(0, 0, 0);

  return demo.start({
    init(gl) {
      const program = initShaders(gl, ...header.shaders.phong);
      vArray = new VertexArray(gl, program, 512);
      transform = new Transform(gl, program);
    },
    display(gl, frame) {
      const M = A();
      const y = M.transform(x());                                   // column vectors: y = A x
      const v = planeView(frame.width, frame.height, 2.5);
      transform.ortho(gl, v.left, v.right, v.bottom, v.top, -1, 1);
      gl.clearColor(0, 0, 0, 1);
      gl.clear(gl.COLOR_BUFFER_BIT);
      drawVertices(gl, vArray, gl.LINES, mappedGridLines(Mat3.identity(), 4), MAP_COLORS.grid);
      drawArrow(gl, vArray, O, new Vec3(x().x, x().y, 0), thinArrow(MAP_COLORS.point, 0.15));
      drawArrow(gl, vArray, O, new Vec3(y.x, y.y, 0), thinArrow(MAP_COLORS.violet, 0.15));
    },
  });
}
