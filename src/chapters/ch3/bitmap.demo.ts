// A bitmap as a matrix (3.1): an 8 x 10 grayscale picture drawn pixel by pixel from its matrix
// A = (a_ij), and the same matrix as numbers. Hovering a pixel or a number picks a_ij.
import './tables.css';
import { Mat4, Vec3 } from '../../math';
import { Demo, type Dispose, drawOutline, drawPolygon, figureHeader, initShaders, PHONG_SHADERS, slot, Transform, VertexArray, viewPointAt } from '../../gl';
import { COLS, IMAGES, type ImageName, ROWS } from './images';

export const header = figureHeader({ aspect: COLS / ROWS, shaders: { phong: PHONG_SHADERS } });

export function mount(figure: HTMLElement): Dispose {
  const demo = new Demo(figure, header);
  const bild = demo.radio<ImageName>({ label: 'Bild', options: { buchstabe: 'Buchstabe A', verlauf: 'Verlauf', kreis: 'Kreis' }, value: 'buchstabe' });
  let picked = { i: 1, j: 3 };   // 0-based row and column of the marked pixel
  demo.onReset(() => (picked = { i: 1, j: 3 }));
  demo.state({
    name: 'Markiert (Zeile, Spalte)',
    save: () => [picked.i + 1, picked.j + 1],
    load: ([i = 0, j = 0]) => {
      if (![i, j].every(Number.isInteger) || i < 1 || i > ROWS || j < 1 || j > COLS) return false;
      picked = { i: i - 1, j: j - 1 };
      return true;
    },
  });
  const A = () => IMAGES[bild.value];
  demo.readout({ label: 'Grösse', value: () => `${ROWS} × ${COLS} (m Zeilen, n Spalten)` });
  demo.readout({ label: 'Markiert', value: () => `a${sub(picked.i + 1)}${sub(picked.j + 1)} = ${A()[picked.i]![picked.j]} (Zeile ${picked.i + 1}, Spalte ${picked.j + 1})` });
  demo.describe(() => `Graustufenbild „${bild.value}“ mit ${ROWS} mal ${COLS} Pixeln; markiert ist a ${picked.i + 1},${picked.j + 1} mit Helligkeit ${A()[picked.i]![picked.j]}`);

  // The matrix as numbers; the table is rebuilt when the picture changes.
  const table = document.createElement('table');
  table.className = 'ch-bitmap';
  table.setAttribute('aria-label', 'Matrix A der Helligkeiten');
  slot(figure, 'readouts').append(table);
  const pick = (i: number, j: number) => {
    if (i === picked.i && j === picked.j) return;
    picked = { i, j };
    demo.redraw();
  };
  table.addEventListener('pointerover', (e) => {
    const td = (e.target as HTMLElement).closest('td');
    if (td) pick(Number(td.dataset.i), Number(td.dataset.j));
  });
  const pixels = { matrix: Mat4.ortho(0, COLS, 0, ROWS, -1, 1) };   // the P of init: one unit per pixel
  demo.canvas.addEventListener('pointermove', (e) => {
    const p = viewPointAt(demo.canvas, e, pixels);
    const i = Math.floor(ROWS - p.y), j = Math.floor(p.x);         // row i counted from the top
    if (i >= 0 && i < ROWS && j >= 0 && j < COLS) pick(i, j);
  });
  let shownImage = '';
  function showTable() {
    if (shownImage !== bild.value) {
      shownImage = bild.value;
      table.replaceChildren(...A().map((row, i) => {
        const tr = document.createElement('tr');
        tr.append(...row.map((a, j) => {
          const td = document.createElement('td');
          td.textContent = String(a);
          td.dataset.i = String(i);
          td.dataset.j = String(j);
          return td;
        }));
        return tr;
      }));
    }
    for (const td of table.querySelectorAll('td')) td.classList.toggle('ch-hot', td.dataset.i === String(picked.i) && td.dataset.j === String(picked.j));
  }

  demo.addReadout({ update: showTable });   // after every frame, not in display

  let vArray: VertexArray;
  let transform: Transform;
  // Pixel (i, j) covers the square column j .. j+1, rows counted downwards from the top.
  const square = (i: number, j: number) => [new Vec3(j, ROWS - i - 1, 0), new Vec3(j + 1, ROWS - i - 1, 0), new Vec3(j + 1, ROWS - i, 0), new Vec3(j, ROWS - i, 0)];

  return demo.start({
    init(gl) {
      const program = initShaders(gl, ...header.shaders.phong);
      vArray = new VertexArray(gl, program, 256);
      transform = new Transform(gl, program);
      transform.ortho(gl, 0, COLS, 0, ROWS, -1, 1);   // one unit per pixel
    },
    display(gl) {
      gl.clearColor(0, 0, 0, 1);
      gl.clear(gl.COLOR_BUFFER_BIT);
      A().forEach((row, i) => row.forEach((a, j) => {
        const g = a / 255;                            // brightness 0..255 -> colour 0..1
        drawPolygon(gl, vArray, square(i, j), [g, g, g]);
      }));
      drawOutline(gl, vArray, square(picked.i, picked.j), [1, 0.6, 0]);
    },
  });
}

/** Subscript digits for a_ij. */
function sub(n: number): string {
  return String(n).replace(/\d/g, (d) => '₀₁₂₃₄₅₆₇₈₉'[Number(d)]!);
}
