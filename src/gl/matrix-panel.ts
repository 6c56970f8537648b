// Matrices of any size (2 x 2, m x n) as live tables and as editable grids of number fields,
// for the figures whose matrices Demo.matrix (Mat3 / Mat4) does not cover, and a slot in the
// figure's controls / readouts area to put them.
import './matrix-panel.css';
import { formatNumber, parseNumber } from './format';

/** A matrix as its rows, written as on paper: m[i][j] is the element in row i, column j (0-based). */
export type Matrix = readonly (readonly number[])[];

/** The figure's controls or readouts area, created by `new Demo(figure)`. */
export function slot(figure: HTMLElement, where: 'controls' | 'readouts'): HTMLElement {
  const area = figure.querySelector<HTMLElement>(`.demo-${where}`);
  if (!area) throw new Error(`slot: create the Demo before asking for its ${where}`);
  return area;
}

function el<K extends keyof HTMLElementTagNameMap>(tag: K, className?: string, text?: string): HTMLElementTagNameMap[K] {
  const e = document.createElement(tag);
  if (className) e.className = className;
  if (text !== undefined) e.textContent = text;
  return e;
}

/** A matrix of any size shown as a table "label = (...)"; `data-matrix` = label, as the runtime's readouts. */
export class MatrixView {
  readonly element: HTMLElement;
  private readonly table: HTMLTableElement;
  private shown = '';

  /** @param value - what update() shows; give it and register the view with demo.addReadout */
  constructor(label: string, private readonly decimals = 2, private readonly value?: () => Matrix) {
    this.element = el('div', 'demo-readout demo-matrix ch-matrix');
    this.element.dataset.matrix = label;
    this.table = el('table');
    this.table.setAttribute('aria-label', `Matrix ${label}`);
    this.element.append(el('span', 'demo-matrix-name', label), el('span', 'demo-matrix-eq', '='), this.table);
  }

  /** Shows a text instead of numbers (e.g. 'existiert nicht'). */
  clear(text: string): void {
    if (this.shown === text) return;
    this.shown = text;
    const body = el('tbody');
    const tr = el('tr');
    tr.append(el('td', 'ch-none', text));
    body.append(tr);
    this.table.replaceChildren(body);
  }

  /** Shows value() (see the constructor); called by the Demo after every frame. */
  update(): void {
    if (this.value) this.set(this.value());
  }

  /** Shows `m`; rebuilds the table only when a number or the size changed. */
  set(m: Matrix): void {
    const text = m.map((r) => r.map((x) => formatNumber(x, this.decimals)));
    const key = text.map((r) => r.join(' ')).join('|');
    if (key === this.shown) return;
    this.shown = key;
    const body = el('tbody');
    for (const r of text) {
      const tr = el('tr');
      for (const x of r) tr.append(el('td', undefined, x));
      body.append(tr);
    }
    this.table.replaceChildren(body);
  }
}

/** An editable matrix: a grid of number fields. Bad text is marked and the old value kept. */
export class MatrixEditor {
  readonly element: HTMLElement;
  private values: number[][];
  private readonly initial: number[][];
  private readonly grid: HTMLElement;
  private inputs: HTMLInputElement[][] = [];

  /** @param onChange - called after every accepted edit */
  constructor(private readonly label: string, values: Matrix, private readonly onChange: () => void) {
    this.values = values.map((r) => [...r]);
    this.initial = values.map((r) => [...r]);
    this.element = el('div', 'demo-control ch-editor');
    this.element.dataset.editor = label;
    this.grid = el('div', 'ch-editor-grid');
    this.grid.setAttribute('role', 'group');
    this.element.append(el('span', 'demo-label ch-editor-name', `${label} =`), this.grid);
    this.build();
  }

  get value(): number[][] {
    return this.values.map((r) => [...r]);
  }

  /** Replaces all entries (size may change); the fields follow. */
  set value(m: Matrix) {
    this.values = m.map((r) => [...r]);
    this.build();
  }

  reset(): void {
    this.value = this.initial;
  }

  /** The input of row i, column j (0-based), for hover effects. */
  input(i: number, j: number): HTMLInputElement | undefined {
    return this.inputs[i]?.[j];
  }

  private build(): void {
    const rows = this.values.length;
    const cols = this.values[0]?.length ?? 0;
    this.grid.style.gridTemplateColumns = `repeat(${cols}, auto)`;
    this.inputs = this.values.map((r, i) => r.map((x, j) => {
      const input = el('input', 'demo-number ch-cell');
      Object.assign(input, { type: 'text', inputMode: 'decimal', autocomplete: 'off', spellcheck: false, size: 4 });
      input.value = formatNumber(x, decimalsFor(x));
      input.setAttribute('aria-label', `${this.label} Zeile ${i + 1}, Spalte ${j + 1}`);
      const commit = () => {
        const v = parseNumber(input.value);
        if (v === null) {
          // Not a number: keep the old value and show it again.
          input.setAttribute('aria-invalid', 'true');
          input.title = 'Keine Zahl – der bisherige Wert bleibt.';
          input.value = formatNumber(this.values[i]![j]!, decimalsFor(this.values[i]![j]!));
          return;
        }
        input.removeAttribute('aria-invalid');
        input.title = '';
        if (v === this.values[i]![j]) return;
        this.values[i]![j] = v;
        this.onChange();
      };
      input.addEventListener('change', commit);
      input.addEventListener('keydown', (e) => e.key === 'Enter' && commit());
      return input;
    }));
    this.grid.replaceChildren(...this.inputs.flat());
    this.grid.setAttribute('aria-label', `Matrix ${this.label}, ${rows} Zeilen, ${cols} Spalten`);
  }
}

/** Decimals that show a typed number as typed (up to 3). */
function decimalsFor(x: number): number {
  for (let d = 0; d < 3; d++) if (Math.abs(x * 10 ** d - Math.round(x * 10 ** d)) < 1e-9) return d;
  return 3;
}

/** A paragraph for longer live text (a sum written out, a refusal); role=status for screen readers. */
export function note(className = ''): HTMLParagraphElement {
  const p = el('p', `ch-note ${className}`.trim());
  return p;
}
