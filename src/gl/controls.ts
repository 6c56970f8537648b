// The controls of a demo: labelled slider with number field, toggle, select, radio group
// (typed point fields are in point-fields.ts, the matrix editor in matrix-panel.ts, the live
// readouts in readouts.ts). Each control owns its value (the point fields show points their demo owns);
// setting `value` updates the DOM and asks the demo to redraw. Demo (demo.ts) creates them;
// authors use `demo.slider(...)` etc., not these classes directly.
import { decimalsOf, formatNumber, parseNumber } from './format';

let nextId = 0;
/** A page-unique id for label/for pairs. */
export function uid(prefix: string): string {
  return `${prefix}-${++nextId}`;
}

export function el<K extends keyof HTMLElementTagNameMap>(tag: K, className?: string, text?: string): HTMLElementTagNameMap[K] {
  const e = document.createElement(tag);
  if (className) e.className = className;
  if (text !== undefined) e.textContent = text;
  return e;
}

/**
 * A control as its Demo lists it (`demo.controls()`): by name, with its value, for the reset
 * button and for whatever saves and restores a figure's state.
 */
export interface Control<T = unknown> {
  /** Unique within the demo: the control's label. */
  readonly name: string;
  readonly value: T;
  /**
   * Sets a value that comes from outside the program (a link, a test): a number is clamped into
   * the control's range; a value of the wrong kind throws a RangeError naming the control, and
   * the old value stays.
   */
  setValue(value: unknown): void;
  /** Back to the initial value. */
  reset(): void;
}

/** The RangeError of a refused `setValue`. */
export function refused(name: string, value: unknown, expected: string): RangeError {
  let shown: string;
  try {
    shown = JSON.stringify(value) ?? String(value);
  } catch {
    shown = String(value);
  }
  return new RangeError(`Control '${name}': ${shown.slice(0, 60)} is not ${expected}`);
}

/** Decimals a typed value may have beyond those of the slider's field. */
const TYPED_EXTRA_DECIMALS = 2;

export interface SliderOptions {
  label: string;
  min: number;
  max: number;
  /** Step of the slider and of the keys; default 1. */
  step?: number;
  value: number;
  /** Shown after the number, e.g. '°'. */
  unit?: string;
  /** Decimals shown in the number field; default: those of step. */
  decimals?: number;
  /** Keys (KeyboardEvent.key) that decrease / increase the value by one step while the demo has focus. */
  keys?: [string, string];
  onChange?(value: number): void;
}

/**
 * Slider with a number field beside it. Typed values are clamped to [min, max], not snapped to
 * the step (the range input shows the nearest position); text that is no number is rejected.
 */
export class Slider implements Control<number> {
  readonly element: HTMLElement;
  readonly name: string;
  readonly min: number;
  readonly max: number;
  readonly step: number;
  private current: number;
  private readonly initial: number;
  private readonly decimals: number;
  /** Decimals the field shows now: more than `decimals` only for a typed value. */
  private shownDecimals: number;
  private readonly range: HTMLInputElement;
  private readonly number: HTMLInputElement;

  constructor(private readonly options: SliderOptions, private readonly changed: () => void) {
    const { label, min, max, step = 1, value, unit } = options;
    if (!(min < max) || !(step > 0)) throw new RangeError(`Slider '${label}': need min < max and step > 0`);
    this.min = min;
    this.max = max;
    this.step = step;
    this.name = label;
    this.shownDecimals = this.decimals = options.decimals ?? decimalsOf(step);
    this.current = this.initial = this.clamp(value);
    const id = uid('slider');
    this.element = el('div', 'demo-control demo-slider');
    const lab = el('label', 'demo-label', label);
    lab.htmlFor = id;
    this.range = el('input');
    Object.assign(this.range, { type: 'range', id, min: String(min), max: String(max), step: String(step) });
    this.number = el('input', 'demo-number');
    Object.assign(this.number, { type: 'text', inputMode: 'decimal', autocomplete: 'off', spellcheck: false });
    this.number.setAttribute('aria-label', `${label} (Zahl)`);
    this.number.size = Math.max(formatNumber(min, this.decimals).length, formatNumber(max, this.decimals).length) + 1;
    this.element.append(lab, this.range, this.number);
    if (unit) this.element.append(el('span', 'demo-unit', unit));
    this.show();

    this.range.addEventListener('input', () => this.set(Number(this.range.value)));
    this.number.addEventListener('change', () => this.commitTyped());
    this.number.addEventListener('keydown', (e) => {
      if (e.key === 'Enter') this.commitTyped();
      if (e.key === 'Escape') this.show();
    });
    this.number.addEventListener('input', () => this.number.removeAttribute('aria-invalid'));
  }

  get value(): number {
    return this.current;
  }

  set value(v: number) {
    this.set(v);
  }

  /** To the next position of the step grid above (+1) or below (-1): one step from a position, less from a typed value. */
  nudge(direction: 1 | -1): void {
    const k = (this.current - this.min) / this.step;
    const onGrid = Math.abs(k - Math.round(k)) < 1e-9;
    const next = onGrid ? Math.round(k) + direction : direction > 0 ? Math.ceil(k) : Math.floor(k);
    this.set(this.gridValue(next));
  }

  reset(): void {
    this.set(this.initial);
  }

  /** A number, clamped (and rounded as a typed one); anything else is refused. */
  setValue(value: unknown): void {
    if (typeof value !== 'number' || !Number.isFinite(value)) throw refused(this.name, value, 'a number');
    this.setTyped(value);
  }

  private set(v: number, typed = false): void {
    if (!Number.isFinite(v)) return;
    const next = this.clamp(v);
    const changed = next !== this.current;
    this.current = next;
    const precision = this.decimals + TYPED_EXTRA_DECIMALS;
    this.shownDecimals = typed ? Math.min(precision, Math.max(this.decimals, decimalsOf(next))) : this.decimals;
    this.show();
    if (changed) {
      this.options.onChange?.(next);
      this.changed();
    }
  }

  private commitTyped(): void {
    const typed = parseNumber(this.number.value);
    if (typed === null) {
      // Not a number: keep the old value and show it again.
      this.number.setAttribute('aria-invalid', 'true');
      this.number.title = 'Keine Zahl – der bisherige Wert bleibt.';
      this.show(false);
      return;
    }
    this.number.removeAttribute('aria-invalid');
    this.number.title = '';
    this.setTyped(typed);
    this.show();
  }

  /** A typed value keeps its decimals up to the field's precision: clamped, never snapped to the step. */
  private setTyped(v: number): void {
    this.set(Number(v.toFixed(this.decimals + TYPED_EXTRA_DECIMALS)), true);
  }

  private show(clearInvalid = true): void {
    this.range.value = String(this.snap(this.current));
    this.number.value = formatNumber(this.current, this.shownDecimals);
    if (clearInvalid && this.number.getAttribute('aria-invalid') === 'true' && document.activeElement !== this.number) {
      this.number.removeAttribute('aria-invalid');
    }
  }

  /** The nearest position of the range input: the step grid min + k·step. */
  private snap(v: number): number {
    return this.clamp(this.gridValue(Math.round((v - this.min) / this.step)));
  }

  /** min + k·step, rounded to the step's decimals so 0.05 steps stay exact. */
  private gridValue(k: number): number {
    return Number((this.min + k * this.step).toFixed(decimalsOf(this.step)));
  }

  private clamp(v: number): number {
    return Math.min(this.max, Math.max(this.min, v));
  }
}

export interface ToggleOptions {
  label: string;
  value: boolean;
  onChange?(value: boolean): void;
}

/** A checkbox. */
export class Toggle implements Control<boolean> {
  readonly element: HTMLElement;
  readonly name: string;
  private readonly input: HTMLInputElement;
  private readonly initial: boolean;

  constructor(private readonly options: ToggleOptions, private readonly changed: () => void) {
    this.name = options.label;
    this.initial = options.value;
    this.element = el('label', 'demo-control demo-toggle');
    this.input = el('input');
    this.input.type = 'checkbox';
    this.input.checked = options.value;
    this.element.append(this.input, document.createTextNode(` ${options.label}`));
    this.input.addEventListener('change', () => this.notify());
  }

  get value(): boolean {
    return this.input.checked;
  }

  set value(v: boolean) {
    if (v === this.input.checked) return;
    this.input.checked = v;
    this.notify();
  }

  reset(): void {
    this.value = this.initial;
  }

  /** true or false; anything else is refused. */
  setValue(value: unknown): void {
    if (typeof value !== 'boolean') throw refused(this.name, value, 'true or false');
    this.value = value;
  }

  private notify(): void {
    this.options.onChange?.(this.input.checked);
    this.changed();
  }
}

export interface ChoiceOptions<T extends string> {
  label: string;
  /** Value -> German label, in display order. */
  options: Record<T, string>;
  value: NoInfer<T>;
  onChange?(value: T): void;
}

/** One of several values, as a <select> (style 'select') or a radio group (style 'radio'). */
export class Choice<T extends string> implements Control<T> {
  readonly element: HTMLElement;
  readonly name: string;
  private current: T;
  private readonly initial: T;
  private readonly inputs: (HTMLInputElement | HTMLOptionElement)[] = [];
  private readonly select: HTMLSelectElement | null = null;

  constructor(private readonly options: ChoiceOptions<T>, style: 'select' | 'radio', private readonly changed: () => void) {
    this.name = options.label;
    const values = Object.keys(options.options) as T[];
    if (!values.includes(options.value)) throw new RangeError(`Choice '${options.label}': value '${options.value}' is not an option`);
    this.current = this.initial = options.value;
    if (style === 'select') {
      const id = uid('select');
      this.element = el('div', 'demo-control demo-select');
      const lab = el('label', 'demo-label', options.label);
      lab.htmlFor = id;
      const select = (this.select = el('select'));
      select.id = id;
      for (const v of values) {
        const o = el('option', undefined, options.options[v]);
        o.value = v;
        select.append(o);
      }
      select.value = this.current;
      select.addEventListener('change', () => this.set(select.value as T));
      this.element.append(lab, select);
    } else {
      const name = uid('radio');
      const fieldset = el('fieldset', 'demo-control demo-radio');
      fieldset.append(el('legend', 'demo-label', options.label));
      for (const v of values) {
        const lab = el('label');
        const input = el('input');
        Object.assign(input, { type: 'radio', name, value: v, checked: v === this.current });
        input.addEventListener('change', () => input.checked && this.set(v));
        lab.append(input, document.createTextNode(` ${options.options[v]}`));
        fieldset.append(lab);
        this.inputs.push(input);
      }
      this.element = fieldset;
    }
  }

  get value(): T {
    return this.current;
  }

  set value(v: T) {
    this.set(v);
  }

  reset(): void {
    this.set(this.initial);
  }

  /** One of the options' values; anything else is refused. */
  setValue(value: unknown): void {
    if (typeof value !== 'string' || !Object.hasOwn(this.options.options, value)) {
      throw refused(this.name, value, `one of ${Object.keys(this.options.options).join(', ')}`);
    }
    this.set(value as T);
  }

  private set(v: T): void {
    if (!Object.hasOwn(this.options.options, v)) throw new RangeError(`Choice '${this.options.label}': '${v}' is not an option`);
    if (this.select) this.select.value = v;
    for (const i of this.inputs) (i as HTMLInputElement).checked = i.value === v;
    if (v === this.current) return;
    this.current = v;
    this.options.onChange?.(v);
    this.changed();
  }
}

const KEY_SYMBOLS: Record<string, string> = { ArrowLeft: '←', ArrowRight: '→', ArrowUp: '↑', ArrowDown: '↓', ' ': 'Leertaste' };

/** How a key is shown in the key hint. */
export function keySymbol(key: string): string {
  return KEY_SYMBOLS[key] ?? key;
}
