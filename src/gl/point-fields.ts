// Points typed in as numbers: the keyboard's and the exact way to move a figure's draggable
// points (pointer.ts), each point also a part of the figure's link.
import { Vec3 } from '../math';
import { el } from './controls';
import { formatNumber, parseNumber } from './format';
import { decode, encode, type LinkPart, slug } from './link';

export interface PointFieldOptions {
  /** The point's name, e.g. 'A': the row's label; the fields are named 'A: x₁', 'A: x₂', ... */
  name: string;
  /** 2: fields for x₁, x₂; 3: also x₃. */
  dims: 2 | 3;
  /** The point now. */
  get(): Vec3;
  /** A coordinate was typed: the point with it (already clamped). */
  set(p: Vec3): void;
  /** Typed coordinates are clamped to [-limit, limit]. */
  limit: number;
  /** Decimals shown. */
  decimals: number;
}

/**
 * Points typed in as numbers (the keyboard's and the exact way to move draggable points): a
 * disclosure with one row of fields per point, shown below the demo once the first point is
 * added. Text that is no number is refused and the old value stays; a number is clamped.
 */
export class PointFields {
  readonly element: HTMLDetailsElement;
  private readonly rows: { show(): void }[] = [];

  /** @param linkPart - receives each point as a part of the figure's link (demo.ts) */
  constructor(summary: string, private readonly parent: HTMLElement, private readonly linkPart: (part: LinkPart) => void = () => {}) {
    this.element = el('details', 'demo-points');
    this.element.append(el('summary', undefined, summary));
  }

  /** A row of fields for one point; its `show()` shows that point's value again. */
  add(options: PointFieldOptions): { show(): void } {
    if (!this.element.isConnected) this.parent.append(this.element);
    const row = el('div', 'demo-control');
    row.append(el('span', 'demo-label', `${options.name}:`));
    const inputs: HTMLInputElement[] = [];
    for (let k = 0; k < options.dims; k++) {
      const input = el('input', 'demo-number');
      Object.assign(input, { type: 'text', inputMode: 'decimal', autocomplete: 'off', size: 5 });
      input.setAttribute('aria-label', `${options.name}: x${'₁₂₃'[k]}`);
      const commit = () => {
        const typed = parseNumber(input.value);
        if (typed === null) {
          input.setAttribute('aria-invalid', 'true');
          input.title = 'Keine Zahl – der bisherige Wert bleibt.';
          return;
        }
        input.removeAttribute('aria-invalid');
        input.title = '';
        const p = options.get();
        const c = [p.x, p.y, p.z];
        c[k] = Math.min(options.limit, Math.max(-options.limit, typed));
        options.set(new Vec3(c[0]!, c[1]!, c[2]!));
        shown.show();
      };
      input.addEventListener('input', () => input.removeAttribute('aria-invalid'));
      input.addEventListener('change', commit);
      input.addEventListener('keydown', (e) => e.key === 'Enter' && commit());
      inputs.push(input);
      row.append(input);
    }
    const shown = {
      show: () => {
        const p = options.get();
        const c = [p.x, p.y, p.z];
        inputs.forEach((input, k) => {
          if (input.getAttribute('aria-invalid') !== 'true') input.value = formatNumber(c[k]!, options.decimals);
        });
      },
    };
    this.rows.push(shown);
    this.element.append(row);
    shown.show();
    // In a link the point is written to two decimals more than its fields show.
    const coordinates = () => {
      const p = options.get();
      return [p.x, p.y, p.z].slice(0, options.dims).map((c) => +c.toFixed(options.decimals + 2));
    };
    const initial = encode(coordinates())!;
    this.linkPart({
      key: `punkt-${slug(options.name)}`,
      initial,
      save: () => encode(coordinates()) ?? initial,
      load: (text) => {
        const c = decode(text, coordinates()) as number[] | undefined;
        if (!c) return false;
        const clamped = c.map((x) => Math.min(options.limit, Math.max(-options.limit, x)));
        options.set(new Vec3(clamped[0]!, clamped[1]!, clamped[2] ?? options.get().z));
        shown.show();
        return clamped.every((x, i) => x === c[i]);
      },
    });
    return shown;
  }

  /** Shows every point's value again (after a reset); a field holding refused text keeps it. */
  show(): void {
    for (const row of this.rows) row.show();
  }
}
