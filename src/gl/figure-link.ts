// A figure's link: the page address with the figure's whole state (every control, dragged point
// and the demo's own state) as `<figure id>.<name>=<value>` query parameters (link.ts), the
// "Link kopieren" button, and the one quiet line that says what became of a link.
import { applyLink, decode, encode, type LinkPart, linkParams, type LinkValue, queryString, slug } from './link';

/**
 * What a demo keeps of its own beyond its controls (a step list, a marked point), for figure
 * links: a value of a kind links write (link.ts `encode`): text, a number, on/off, a list of
 * numbers, rows of numbers.
 */
export interface StateOptions<T extends LinkValue> {
  /** German, like a control's label; slugged in the link. */
  name: string;
  /** The state now. */
  save(): T;
  /** Takes a state read from a link, of the kind and shape `save` gave at the start; false when it cannot be used. */
  load(value: T): boolean;
}

/** A value the link carries by its current value, set from outside when a link is opened (a control). */
export interface Linked {
  readonly name: string;
  readonly value: unknown;
  setValue(value: never): void;
}

export class FigureLink {
  private readonly parts: LinkPart[] = [];
  private line: HTMLElement | null = null;

  /**
   * @param figure - the figure element; its id names the figure in the link
   * @param placeLine - puts the status line into the figure (once, when first needed)
   */
  constructor(private readonly figure: HTMLElement, private readonly placeLine: (line: HTMLElement) => void) {}

  /** A part of the link, by its key (unique within the figure). */
  add(part: LinkPart): void {
    if (this.parts.some((p) => p.key === part.key)) throw new Error(`Demo: two parts of the figure link are named '${part.key}'`);
    this.parts.push(part);
  }

  /** A control, carried by its value; a clamped value counts as not taken. */
  addControl(control: Linked): void {
    const initial = encode(control.value as LinkValue);
    if (initial === undefined) return;       // a kind links do not carry
    this.add({
      key: slug(control.name),
      initial,
      save: () => encode(control.value as LinkValue) ?? initial,
      load: (text) => {
        const value = decode(text, control.value as LinkValue);
        if (value === undefined) return false;
        control.setValue(value as never);
        return encode(control.value as LinkValue) === encode(value);   // false when it was clamped
      },
    });
  }

  /** A state of the demo's own (see StateOptions); `save()` is asked now for the initial state. */
  addState<T extends LinkValue>(options: StateOptions<T>): void {
    const start = options.save();
    const initial = encode(start);
    if (initial === undefined) throw new Error(`Demo: the state '${options.name}' is of no kind a link can carry`);
    this.add({
      key: slug(options.name),
      initial,
      save: () => encode(options.save()) ?? initial,
      load: (text) => {
        const value = decode(text, start);
        return value !== undefined && options.load(value as T);
      },
    });
  }

  /** Playing or not and the animation clock, in the link of an animated figure. */
  addAnimation(clock: { playing(): boolean; play(on: boolean): void; time(): number; setTime(seconds: number): void }): void {
    this.add({
      key: 'laeuft', initial: encode(clock.playing())!, save: () => encode(clock.playing())!,
      load: (text) => {
        const on = decode(text, true);
        if (typeof on !== 'boolean') return false;
        clock.play(on);
        return true;
      },
    });
    let pendingTime: number | null = null;      // set once the host knows the demo
    this.add({
      key: 'zeit', initial: '0', save: () => encode(+(pendingTime ?? clock.time()).toFixed(2))!,
      load: (text) => {
        const t = decode(text, 0);
        if (typeof t !== 'number' || t < 0 || t > 1e6) return false;
        pendingTime = t;
        queueMicrotask(() => {
          clock.setTime(t);
          pendingTime = null;
        });
        return true;
      },
    });
  }

  /** Takes this figure's state from the page address, before its first frame. */
  restore(): void {
    const id = this.figure.id;
    if (!id || !location.search.includes(`${id}.`)) return;
    const { refused } = applyLink(id, location.search, this.parts);
    if (refused > 0) this.say('Teile des Links wurden nicht übernommen.');
  }

  /** Every part of the link with its current text. */
  state(): ReadonlyMap<string, string> {
    return new Map(this.parts.map((p) => [p.key, p.save()]));
  }

  /** The address of this figure in its current state (other parameters of the page kept, other figures' states not). */
  address(): string {
    const id = this.figure.id;
    const kept: [string, string][] = [...new URLSearchParams(location.search)].filter(([name]) => !name.includes('.'));
    return `${location.origin}${location.pathname}${queryString([...kept, ...linkParams(id, this.parts)])}#${id}`;
  }

  /** Copies the address to the clipboard, or shows it in a field to copy by hand where the page may not. */
  copy(): void {
    const link = this.address();
    const clipboard = navigator.clipboard as Clipboard | undefined;
    const shown = () => this.say('Link zum Kopieren:', link);
    if (!clipboard?.writeText) {
      shown();
      return;
    }
    clipboard.writeText(link).then(() => this.say('Link kopiert.'), shown);
  }

  /** One quiet line about the figure's link; with `link`, a field holding it, selected. */
  private say(text: string, link?: string): void {
    if (!this.line) {
      this.line = document.createElement('div');
      this.line.className = 'demo-link-line';
      this.line.setAttribute('role', 'status');
      this.placeLine(this.line);
    }
    const line = this.line;
    line.replaceChildren(text);
    if (link !== undefined) {
      const field = document.createElement('input');
      Object.assign(field, { type: 'text', readOnly: true, value: link, className: 'demo-link-field' });
      field.setAttribute('aria-label', 'Link zu dieser Abbildung');
      line.append(' ', field);
      field.focus();
      field.select();
    }
  }
}
