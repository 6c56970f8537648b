// The Falk scheme (3.3): A at the lower left, B at the upper right, and each element of
// C = A · B where its row of A and its column of B cross, computed by (3.2). The picture shows
// the three matrices as blocks of coloured cells (red positive, blue negative).
import './tables.css';
import { approxEqual, MatrixMN, Vec3 } from '../../math';
import {
  Demo, type Dispose, drawOutline, drawPolygon, figureHeader, formatNumber, initShaders, note, PHONG_SHADERS, type RGB, slot, Transform, VertexArray,
} from '../../gl';
const { canMultiply, describe, multiply, productTerms, resize } = MatrixMN;   // m x n matrices as rows (src/math/matrix-mn.ts)
type Matrix = MatrixMN.Matrix;

// The example of 3.3: (2 x 2) · (2 x 3) -> 2 x 3.
const A0 = [[-2, 3], [3, -2]];
const B0 = [[4, -2, 2], [5, 2, -1]];

export const header = figureHeader({ aspect: 16 / 9, shaders: { phong: PHONG_SHADERS } });

export function mount(figure: HTMLElement): Dispose {
  const demo = new Demo(figure, header);
  const sizeSlider = (label: string, value: number) => demo.slider({ label, min: 1, max: 4, value, onChange: () => resizeEditors() });
  const m = sizeSlider('Zeilen von A', 2);
  const n = sizeSlider('Spalten von A', 2);
  const p = sizeSlider('Zeilen von B', 2);
  const r = sizeSlider('Spalten von B', 3);
  // C = A · B is computed once whenever A or B changes; the tables follow at once, not with
  // the next frame (they may be in view while the canvas is not), and display only draws.
  const changed = () => {
    C = canMultiply(editA.value, editB.value) ? multiply(editA.value, editB.value) : null;
    showResult();
    demo.redraw();
  };
  const editA = demo.matrixEditor({ label: 'A', value: A0, onChange: changed });
  const editB = demo.matrixEditor({ label: 'B', value: B0, onChange: changed });
  let C: number[][] | null = null;                              // the product, null when it is not defined
  let hot: { i: number; j: number } | null = { i: 1, j: 1 };   // the result cell under the pointer
  demo.onReset(() => {
    hot = { i: 1, j: 1 };
    changed();
  });
  demo.state({
    name: 'Markiert (Zeile, Spalte)',          // of C; 0_0 when no cell is
    save: () => (hot ? [hot.i + 1, hot.j + 1] : [0, 0]),
    load: ([i = 0, j = 0]) => {
      if (i === 0 && j === 0) hot = null;
      else if (C && Number.isInteger(i) && Number.isInteger(j) && i >= 1 && i <= C.length && j >= 1 && j <= C[0]!.length) hot = { i: i - 1, j: j - 1 };
      else return false;
      showResult();
      return true;
    },
  });
  function resizeEditors() {
    hot = null;
    editA.value = resize(editA.value, m.value, n.value);   // each calls changed
    editB.value = resize(editB.value, p.value, r.value);
  }

  // The scheme as a table: B top right, A bottom left, the product bottom right.
  const scheme = document.createElement('table');
  scheme.className = 'ch-falk';
  const top = scheme.insertRow();
  top.insertCell().className = 'ch-corner';
  top.insertCell().append(editB.element);
  const bottom = scheme.insertRow();
  bottom.insertCell().append(editA.element);
  const resultCell = bottom.insertCell();
  const result = document.createElement('table');
  result.className = 'ch-falk';
  result.setAttribute('aria-label', 'Produkt C = A · B');
  result.dataset.matrix = 'C';
  resultCell.append(result);
  const sum = note();
  sum.setAttribute('aria-live', 'polite');
  slot(figure, 'controls').after(scheme, sum);
  result.addEventListener('pointerover', (e) => {
    const td = (e.target as HTMLElement).closest('td');
    if (!td) return;
    const i = Number(td.dataset.i), j = Number(td.dataset.j);
    if (hot?.i === i && hot.j === j) return;
    hot = { i, j };
    showHot();
    demo.redraw();
  });

  demo.readout({ label: 'Grössen', value: () => `${describe(editA.value)} · ${describe(editB.value)} → ${C ? describe(C) : 'nicht definiert'}` });
  demo.describe(() => (C
    ? `Falk-Schema, A ${describe(editA.value)} mal B ${describe(editB.value)} ergibt C ${describe(C)}`
    : `Falk-Schema: das Produkt ist nicht definiert, A hat ${n.value} Spalten, B hat ${p.value} Zeilen`));

  /** Rebuilds the product table (after A or B changed) and marks the hot cell. */
  function showResult() {
    top.cells[0]!.textContent = C ? 'A · B' : '';
    if (!C) {
      result.replaceChildren();
      sum.className = 'ch-note ch-error';
      sum.textContent = `Das Produkt A · B ist nicht definiert: A hat ${n.value} Spalten, B aber ${p.value} Zeilen. `
        + 'Die Zeilen von A müssen so lang sein wie die Spalten von B.';
      return;
    }
    if (hot && (hot.i >= C.length || hot.j >= C[0]!.length)) hot = null;
    result.replaceChildren(...C.map((row, i) => {
      const tr = document.createElement('tr');
      tr.append(...row.map((c, j) => {
        const td = document.createElement('td');
        td.className = 'ch-result';
        td.textContent = formatNumber(c, decimals(c));
        td.dataset.i = String(i);
        td.dataset.j = String(j);
        return td;
      }));
      return tr;
    }));
    showHot();
  }

  /** Marks the hot cell, its row of A and its column of B, and writes out its sum (3.2). */
  function showHot() {
    if (!C) return;
    for (const td of result.querySelectorAll('td')) td.classList.toggle('ch-hot', hot?.i === Number(td.dataset.i) && hot.j === Number(td.dataset.j));
    for (let i = 0; i < m.value; i++) for (let k = 0; k < n.value; k++) editA.input(i, k)?.classList.toggle('ch-hot', hot?.i === i);
    for (let k = 0; k < p.value; k++) for (let j = 0; j < r.value; j++) editB.input(k, j)?.classList.toggle('ch-hot', hot?.j === j);
    sum.className = 'ch-note';
    if (!hot) {
      sum.textContent = 'Fahren Sie über ein Element des Produkts.';
      return;
    }
    const terms = productTerms(editA.value, editB.value, hot.i, hot.j);   // (3.2)
    const f = (x: number) => (x < 0 ? `(${formatNumber(x, decimals(x))})` : formatNumber(x, decimals(x)));
    sum.textContent = `c${hot.i + 1}${hot.j + 1} = Zeile ${hot.i + 1} von A · Spalte ${hot.j + 1} von B = `
      + `${terms.map(([a, b]) => `${f(a)}·${f(b)}`).join(' + ')} = ${formatNumber(C[hot.i]![hot.j]!, decimals(C[hot.i]![hot.j]!))}`;
  }

  changed();

  let vArray: VertexArray;
  let transform: Transform;
  const gap = 0.6;

  /** Draws matrix `M` as cells with its upper left corner at (x, y); marks row `row` or column `col`. */
  function drawBlock(gl: WebGL2RenderingContext, M: Matrix, x: number, y: number, scale: number, mark: { row?: number; col?: number }) {
    M.forEach((rowValues, i) => rowValues.forEach((v, j) => {
      const q = [new Vec3(x + j + 0.05, y - i - 0.95, 0), new Vec3(x + j + 0.95, y - i - 0.95, 0), new Vec3(x + j + 0.95, y - i - 0.05, 0), new Vec3(x + j + 0.05, y - i - 0.05, 0)];
      drawPolygon(gl, vArray, q, valueColor(v / scale));
      if (mark.row === i || mark.col === j) drawOutline(gl, vArray, q, [1, 0.85, 0.2]);
    }));
  }

  return demo.start({
    init(gl) {
      const program = initShaders(gl, ...header.shaders.phong);
      vArray = new VertexArray(gl, program, 1024);
      transform = new Transform(gl, program);
    },
    display(gl, frame) {
      const A = editA.value;
      const B = editB.value;
      // Layout in cell units: A in the lower left, B above the product, like the table.
      const w = n.value + gap + r.value;
      const h = m.value + gap + p.value;
      const unit = Math.max(w / frame.width, h / frame.height) * 1.15;
      const cx = w / 2, cy = h / 2;
      transform.ortho(gl, cx - (unit * frame.width) / 2, cx + (unit * frame.width) / 2, cy - (unit * frame.height) / 2, cy + (unit * frame.height) / 2, -1, 1);
      gl.clearColor(0, 0, 0, 1);
      gl.clear(gl.COLOR_BUFFER_BIT);
      const all = [...A.flat(), ...B.flat(), ...(C ? C.flat() : [])].map(Math.abs);
      const scale = Math.max(...all) || 1;   // all zero: grey cells
      const xRight = n.value + gap;
      drawBlock(gl, A, 0, m.value, scale, { row: C ? hot?.i : undefined });
      drawBlock(gl, B, xRight, h, scale, { col: C ? hot?.j : undefined });
      if (C) {
        drawBlock(gl, C, xRight, m.value, scale, {});
        if (hot) {
          const { i, j } = hot;
          drawOutline(gl, vArray, [new Vec3(xRight + j, m.value - i - 1, 0), new Vec3(xRight + j + 1, m.value - i - 1, 0), new Vec3(xRight + j + 1, m.value - i, 0), new Vec3(xRight + j, m.value - i, 0)], [1, 1, 1]);
        }
      } else {
        // No product: a red cross where it would stand.
        const x0 = xRight, y0 = 0, x1 = xRight + r.value, y1 = m.value;
        drawOutline(gl, vArray, [new Vec3(x0, y0, 0), new Vec3(x1, y1, 0), new Vec3(x1, y0, 0), new Vec3(x0, y1, 0)], [0.9, 0.15, 0.15]);
      }
    },
  });
}

/** Grey for 0, towards red for positive and blue for negative values (t in [-1, 1]). */
function valueColor(t: number): RGB {
  const a = Math.abs(t);
  const target: RGB = t >= 0 ? [1, 0.25, 0.2] : [0.2, 0.35, 1];
  return [0, 1, 2].map((k) => 0.22 * (1 - a) + target[k]! * a) as unknown as RGB;
}

function decimals(x: number): number {
  return approxEqual(x, Math.round(x)) ? 0 : 2;
}
