// The live readouts of a demo: a matrix as a table and a line of text, both updated after every
// frame (demo.ts), each writing the DOM only where its text changed.
import { el } from './controls';
import { formatNumber } from './format';

/** Anything with 0-based `get(row, col)`: Mat3, Mat4. */
export interface MatrixLike {
  get(row: number, col: number): number;
}

export interface MatrixOptions {
  /** Name shown beside the matrix, e.g. 'M' or 'V'. */
  label: string;
  /** Read after every frame. */
  value(): MatrixLike;
  /** 4 (default) or 3. */
  size?: 3 | 4;
  /** Decimals; default 2. */
  decimals?: number;
}

/** A live matrix shown as a table; cells are written only when their text changes. */
export class MatrixReadout {
  readonly element: HTMLElement;
  private readonly cells: HTMLTableCellElement[] = [];
  private readonly size: number;

  constructor(private readonly options: MatrixOptions) {
    this.size = options.size ?? 4;
    this.element = el('div', 'demo-readout demo-matrix');
    const name = el('span', 'demo-matrix-name', options.label);
    const table = el('table');
    table.setAttribute('aria-label', `Matrix ${options.label}`);
    const body = el('tbody');
    for (let r = 0; r < this.size; r++) {
      const row = el('tr');
      for (let c = 0; c < this.size; c++) {
        const cell = el('td');
        row.append(cell);
        this.cells.push(cell);
      }
      body.append(row);
    }
    table.append(body);
    this.element.append(name, el('span', 'demo-matrix-eq', '='), table);
    this.element.dataset.matrix = options.label;
  }

  update(): void {
    const m = this.options.value();
    const d = this.options.decimals ?? 2;
    for (let r = 0; r < this.size; r++) {
      for (let c = 0; c < this.size; c++) {
        const cell = this.cells[r * this.size + c]!;
        const text = formatNumber(m.get(r, c), d);
        if (cell.textContent !== text) cell.textContent = text;
      }
    }
  }
}

export interface ReadoutOptions {
  label: string;
  /** Read after every frame. */
  value(): string;
}

/** A live line of text: "label: value". */
export class TextReadout {
  readonly element: HTMLElement;
  private readonly out: HTMLOutputElement;

  constructor(private readonly options: ReadoutOptions) {
    this.element = el('div', 'demo-readout demo-text');
    this.out = el('output');
    this.element.append(el('span', 'demo-label', `${options.label}: `), this.out);
  }

  update(): void {
    const text = this.options.value();
    if (this.out.value !== text) this.out.value = text;
  }
}
