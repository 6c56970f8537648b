// Matrices of any size (2 x 2, m x n) as live tables and as editable grids of number fields
// (the control behind demo.matrixEditor), for the figures whose matrices Demo.matrix (Mat3 /
// Mat4) does not cover, and a slot in the figure's controls / readouts area to put them.
import './matrix-panel.css';
import { type Control, refused } from './controls';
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

export interface MatrixEditorOptions {
  /** The matrix's name, e.g. 'A': its label and the control's name. */
  label: string;
  /** The initial entries, as rows. */
  value: Matrix;
  /** Typed entries are clamped to [-limit, limit]; default 1000. */
  limit?: number;
  /** After every change of the entries (typed, set, reset). */
  onChange?(value: number[][]): void;
}

/**
 * An editable matrix: a grid of number fields, created by `demo.matrixEditor`. Typed numbers
 * are clamped to ±limit; bad text is marked and the old value kept.
 */
export class MatrixEditor implements Control<number[][]> {
  readonly element: HTMLElement;
  readonly name: string;
  private values: number[][];
  private readonly initial: number[][];
  private readonly limit: number;
  private readonly grid: HTMLElement;
  private inputs: HTMLInputElement[][] = [];

  /** @param changed - called after every change (the Demo redraws) */
  constructor(private readonly options: MatrixEditorOptions, private readonly changed: () => void) {
    this.name = options.label;
    this.limit = options.limit ?? 1000;
    this.initial = this.checked(options.value);
    this.values = this.initial.map((r) => [...r]);
    this.element = el('div', 'demo-control ch-editor');
    this.element.dataset.editor = this.name;
    this.grid = el('div', 'ch-editor-grid');
    this.grid.setAttribute('role', 'group');
    this.element.append(el('span', 'demo-label ch-editor-name', `${this.name} =`), this.grid);
    this.build();
  }

  get value(): number[][] {
    return this.values.map((r) => [...r]);
  }

  /** Replaces all entries (the size may change: the fields follow). */
  set value(m: Matrix) {
    this.set(this.checked(m));
  }

  reset(): void {
    this.set(this.initial);
  }

  /** Rows of numbers of the size shown now, each clamped to ±limit; anything else is refused. */
  setValue(value: unknown): void {
    const rows = this.values.length, cols = this.values[0]?.length ?? 0;
    const ok = Array.isArray(value) && value.length === rows
      && value.every((r) => Array.isArray(r) && r.length === cols && r.every((x) => typeof x === 'number' && Number.isFinite(x)));
    if (!ok) throw refused(this.name, value, `a ${rows} × ${cols} matrix of numbers`);
    this.set((value as number[][]).map((r) => r.map((x) => this.clamp(x))));
  }

  /** The input of row i, column j (0-based), for hover effects. */
  input(i: number, j: number): HTMLInputElement | undefined {
    return this.inputs[i]?.[j];
  }

  private set(m: Matrix): void {
    const same = m.length === this.values.length && m.every((r, i) => r.length === this.values[i]!.length && r.every((x, j) => x === this.values[i]![j]));
    if (same) return;
    this.values = m.map((r) => [...r]);
    this.build();
    this.notify();
  }

  private notify(): void {
    this.options.onChange?.(this.value);
    this.changed();
  }

  /** A copy of `m`, which must be rectangular with finite entries. */
  private checked(m: Matrix): number[][] {
    const cols = m[0]?.length ?? 0;
    if (m.length === 0 || cols === 0 || m.some((r) => r.length !== cols || r.some((x) => !Number.isFinite(x)))) {
      throw new RangeError(`MatrixEditor '${this.options.label}': the rows must be equally long and hold finite numbers`);
    }
    return m.map((r) => [...r]);
  }

  private clamp(x: number): number {
    return Math.min(this.limit, Math.max(-this.limit, x));
  }

  private build(): void {
    const rows = this.values.length;
    const cols = this.values[0]?.length ?? 0;
    this.grid.style.gridTemplateColumns = `repeat(${cols}, auto)`;
    this.inputs = this.values.map((r, i) => r.map((x, j) => {
      const input = el('input', 'demo-number ch-cell');
      Object.assign(input, { type: 'text', inputMode: 'decimal', autocomplete: 'off', spellcheck: false, size: 4 });
      input.value = formatNumber(x, decimalsFor(x));
      input.setAttribute('aria-label', `${this.name} Zeile ${i + 1}, Spalte ${j + 1}`);
      const commit = () => {
        const typed = parseNumber(input.value);
        const old = this.values[i]![j]!;
        if (typed === null) {
          // Not a number: keep the old value and show it again.
          input.setAttribute('aria-invalid', 'true');
          input.title = 'Keine Zahl – der bisherige Wert bleibt.';
          input.value = formatNumber(old, decimalsFor(old));
          return;
        }
        input.removeAttribute('aria-invalid');
        input.title = '';
        const v = this.clamp(typed);
        input.value = formatNumber(v, decimalsFor(v));
        if (v === old) return;
        this.values[i]![j] = v;
        this.notify();
      };
      input.addEventListener('change', commit);
      input.addEventListener('keydown', (e) => e.key === 'Enter' && commit());
      return input;
    }));
    this.grid.replaceChildren(...this.inputs.flat());
    this.grid.setAttribute('aria-label', `Matrix ${this.name}, ${rows} Zeilen, ${cols} Spalten`);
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
