// A demo in its figure: canvas, controls, readouts, messages, and its registration with the
// page's shared GL host. See README.md for the contract and a complete example.
import './controls.css';
import {
  Choice, type ChoiceOptions, type Control, keySymbol, MatrixReadout, type MatrixOptions, PointFields, Slider,
  type SliderOptions, TextReadout, type ReadoutOptions, Toggle, type ToggleOptions, uid,
} from './controls';
import { MatrixEditor, type MatrixEditorOptions } from './matrix-panel';
import { type Client, type GLEventListener, host } from './host';
import { applyLink, decode, encode, type LinkPart, linkParams, type LinkValue, queryString, slug } from './link';
import { wrapDegrees } from './pointer';
import type { Dispose, FigureHeader } from './figure';
import { ShaderError } from './shaders';
import { prefersReducedMotion, testMode } from './testmode';

export type { DemoModule, Dispose } from './figure';

export interface DemoOptions {
  /** The demo is an animation: it gets a play/pause button and `frame.dt` advances while playing. */
  animated?: boolean;
  /** Start playing on load (default true). Never in test mode or with prefers-reduced-motion. */
  autoplay?: boolean;
  /** Accessible name of the canvas; default: the text of the figure's <figcaption>. */
  label?: string;
}

export interface ButtonOptions {
  label: string;
  onClick(): void;
}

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

export interface DragOrbitOptions {
  /** Slider whose value the horizontal drag changes (degrees). */
  azimuth: Slider;
  /** Slider whose value the vertical drag changes (degrees). */
  elevation: Slider;
  /** Degrees per CSS pixel dragged; default 0.5. */
  degreesPerPixel?: number;
}

/** German message shown in every figure when the browser has no WebGL2. */
export const NO_WEBGL_MESSAGE =
  'WebGL2 ist in diesem Browser nicht verfügbar oder abgeschaltet, darum bleibt diese Abbildung leer. '
  + 'Der Text der Seite ist vollständig lesbar; in einem aktuellen Browser mit WebGL2 wird die Abbildung interaktiv.';

/**
 * The demo helper. Create it in `mount`, add controls and readouts, then `start` it with the
 * GLEventListener (init / reshape / display) and return what `start` returns.
 */
export class Demo implements Client {
  readonly canvas: HTMLCanvasElement;
  /** Width / height of the canvas: the header's. */
  readonly aspect: number;
  /** The notes' GLEventListener given to `start` (the host calls it). */
  listener: GLEventListener = { init() {}, display() {} };

  private readonly figure: HTMLElement;
  private readonly body: HTMLElement;
  private readonly stage: HTMLElement;
  private readonly message: HTMLElement;
  private readonly controlArea: HTMLElement;
  private readonly readouts: HTMLElement;
  private readonly status: HTMLElement;
  private readonly hint: HTMLElement;
  private readonly controlList: Control[] = [];
  private readonly linkParts: LinkPart[] = [];
  private linkLine: HTMLElement | null = null;
  private readonly resetHooks: (() => void)[] = [];
  private readonly keyBindings = new Map<string, () => void>();
  private readonly keyHints: string[] = [];
  private readonly updaters: { update(): void }[] = [];
  private description: (() => string) | null = null;
  private playButton: HTMLButtonElement | null = null;
  private resetButton: HTMLButtonElement | null = null;
  private isPlaying = false;
  private readoutsShownAt = -Infinity;
  private started = false;
  private readonly options: DemoOptions;

  /**
   * @param header - the module's header (figure.ts): the canvas is as wide as the figure and
   *   `header.aspect` times as wide as high, as the page kept its place
   */
  constructor(figure: HTMLElement, header: FigureHeader, options: DemoOptions = {}) {
    this.figure = figure;
    this.options = options;
    const aspect = header.aspect;
    if (!(aspect > 0) || !Number.isFinite(aspect)) throw new RangeError(`Demo: the header's aspect must be a positive number, got ${aspect}`);

    this.body = div('demo-body');
    this.stage = div('demo-stage');
    this.aspect = aspect;
    this.canvas = document.createElement('canvas');
    this.canvas.className = 'demo-canvas';
    this.canvas.style.aspectRatio = String(aspect);
    this.canvas.setAttribute('role', 'img');
    const label = options.label ?? captionText(figure) ?? figure.dataset.demo ?? 'Abbildung';
    this.canvas.setAttribute('aria-label', label);
    this.message = div('demo-message');
    this.message.hidden = true;
    this.stage.append(this.canvas, this.message);
    this.controlArea = div('demo-controls');
    this.readouts = div('demo-readouts');
    this.hint = div('demo-hint');
    this.hint.hidden = true;
    this.status = div('demo-status');
    this.status.id = uid('demo-status');
    this.status.setAttribute('aria-live', 'polite');
    this.canvas.setAttribute('aria-describedby', this.status.id);
    this.body.append(this.stage, this.controlArea, this.hint, this.readouts, this.status);
    figure.insertBefore(this.body, figure.querySelector('figcaption'));
    removePlaceholder(figure);
    figure.dataset.frames = '0';
    demoOf.set(figure, this);

    this.canvas.addEventListener('keydown', (e) => {
      const action = this.keyBindings.get(e.key);
      if (!action || e.altKey || e.ctrlKey || e.metaKey) return;
      e.preventDefault();      // arrow keys must not scroll the page
      action();
      this.redraw();
    });
  }

  /**
   * The positioned box around the canvas (CSS position: relative, same size as the canvas):
   * the place for HTML overlays such as the 3D text labels of labels.ts.
   */
  get overlay(): HTMLElement {
    return this.stage;
  }

  // ---------------------------------------------------------------- controls

  /** A labelled slider with a number field; read `.value` in display. */
  slider(options: SliderOptions): Slider {
    const s = new Slider(options, () => this.redraw());
    this.addControl(s.element, s);
    if (options.keys) {
      const [down, up] = options.keys;
      this.keys({ [down]: () => s.nudge(-1), [up]: () => s.nudge(1) }, `${keySymbol(down)}/${keySymbol(up)}: ${options.label}`);
    }
    return s;
  }

  /** A checkbox; read `.value` in display. */
  toggle(options: ToggleOptions): Toggle {
    const t = new Toggle(options, () => this.redraw());
    this.addControl(t.element, t);
    return t;
  }

  /** A drop-down list; read `.value` in display. */
  select<T extends string>(options: ChoiceOptions<T>): Choice<T> {
    const c = new Choice(options, 'select', () => this.redraw());
    this.addControl(c.element, c);
    return c;
  }

  /** A radio group; read `.value` in display. */
  radio<T extends string>(options: ChoiceOptions<T>): Choice<T> {
    const c = new Choice(options, 'radio', () => this.redraw());
    this.addControl(c.element, c);
    return c;
  }

  /**
   * An editable matrix (a grid of number fields, German decimals, clamped to ±limit); read
   * `.value` (rows) in display. It is placed in the controls area; move its `element` where the
   * figure wants it (e.g. into a Falk scheme).
   */
  matrixEditor(options: MatrixEditorOptions): MatrixEditor {
    const m = new MatrixEditor(options, () => this.redraw());
    this.addControl(m.element, m);
    return m;
  }

  /**
   * Every control (slider, toggle, select, radio, matrix editor) in the order it was made: each
   * with its unique `name`, its `value` and `setValue` for values from outside (a link).
   */
  controls(): readonly Control[] {
    return [...this.controlList];
  }

  /**
   * Fields to type points in, in a disclosure below the demo (`summary` is its title), e.g. for
   * the handles of pointer.ts: `demo.pointFields('Punkte als Zahlen eingeben').add({ name: 'A', dims: 2, get, set, limit: 5, decimals: 1 })`.
   * Call `show()` after the points moved by other means.
   */
  pointFields(summary: string): PointFields {
    return new PointFields(summary, this.body, (part) => this.addLinkPart(part));
  }

  /**
   * State of the demo's own that a figure link carries, beyond its controls and point fields
   * (those are carried without this): e.g. the steps of a rotation sequence. `save()` is asked
   * now for the initial state; call before `start`.
   */
  state<T extends LinkValue>(options: StateOptions<T>): void {
    const start = options.save();
    const initial = encode(start);
    if (initial === undefined) throw new Error(`Demo: the state '${options.name}' is of no kind a link can carry`);
    this.addLinkPart({
      key: slug(options.name),
      initial,
      save: () => encode(options.save()) ?? initial,
      load: (text) => {
        const value = decode(text, start);
        return value !== undefined && options.load(value as T);
      },
    });
  }

  /** A button; the demo redraws after onClick. */
  button(options: ButtonOptions): HTMLButtonElement {
    const b = button(options.label, () => {
      options.onClick();
      this.redraw();
    });
    this.controlArea.append(b);
    return b;
  }

  /**
   * Keyboard bindings (KeyboardEvent.key -> action), active while the canvas has focus
   * (click it or tab to it). The demo redraws after each action.
   * @param hint - shown below the controls, e.g. '↑/↓: Geschwindigkeit'
   */
  keys(bindings: Record<string, () => void>, hint?: string): void {
    for (const [key, action] of Object.entries(bindings)) this.keyBindings.set(key, action);
    this.canvas.tabIndex = 0;
    // Announced by screen readers; the names are KeyboardEvent.key values, as ARIA asks.
    this.canvas.setAttribute('aria-keyshortcuts', [...this.keyBindings.keys()].join(' '));
    if (hint) this.keyHints.push(hint);
    this.hint.textContent = `Tasten (Bild anklicken): ${this.keyHints.join(', ')}`;
    this.hint.hidden = this.keyHints.length === 0;
  }

  /**
   * Dragging on the canvas orbits the camera. Mouse and pen: horizontal -> azimuth, vertical ->
   * elevation. Touch: one finger sideways -> azimuth (a vertical swipe scrolls the page, the
   * canvas has touch-action: pan-y), two fingers up or down -> elevation. Past the end of a
   * full-circle azimuth range (-180..180) the drag wraps around. A press whose default an earlier
   * listener prevented (a PointerHandles handle grabbed it) does not orbit.
   */
  dragOrbit(options: DragOrbitOptions): void {
    const k = options.degreesPerPixel ?? 0.5;
    const canvas = this.canvas;
    const { azimuth, elevation } = options;
    const turn = (dx: number) => (azimuth.value = wrapDegrees(azimuth.value - dx * k, azimuth.min, azimuth.max));
    let last: { x: number; y: number; id: number; touch: boolean } | null = null;
    const fingers = new Set<number>();   // touch pointers down on the canvas
    canvas.classList.add('demo-draggable');
    canvas.addEventListener('pointerdown', (e) => {
      if (e.pointerType === 'touch') fingers.add(e.pointerId);
      if (e.defaultPrevented) return;
      if (fingers.size > 1) {            // a second finger: the pinch below takes over
        last = null;
        return;
      }
      last = { x: e.clientX, y: e.clientY, id: e.pointerId, touch: e.pointerType === 'touch' };
      canvas.setPointerCapture(e.pointerId);
      canvas.focus({ preventScroll: true });
      e.preventDefault();                // no text selection while dragging
    });
    canvas.addEventListener('pointermove', (e) => {
      if (!last || e.pointerId !== last.id) return;
      // Grab the scene: dragging right turns it to the right, dragging down shows it from higher up.
      turn(e.clientX - last.x);
      if (!last.touch) elevation.value += (e.clientY - last.y) * k;
      last = { ...last, x: e.clientX, y: e.clientY };
    });
    const end = (e: PointerEvent) => {
      fingers.delete(e.pointerId);
      if (last?.id === e.pointerId) last = null;
    };
    canvas.addEventListener('pointerup', end);
    canvas.addEventListener('pointercancel', end);
    // Two fingers: the mean height of the touches drives the elevation. Touch events, not pointer
    // events, because only a cancelable touchmove keeps the page from scrolling under them.
    let pinchY: number | null = null;
    const meanY = (t: TouchList) => (t[0]!.clientY + t[1]!.clientY) / 2;
    const pinch = (e: TouchEvent) => {
      if (e.touches.length < 2) {
        pinchY = null;
        return;
      }
      e.preventDefault();
      const y = meanY(e.touches);
      if (pinchY !== null) elevation.value += (y - pinchY) * k;
      pinchY = y;
    };
    canvas.addEventListener('touchstart', pinch, { passive: false });
    canvas.addEventListener('touchmove', pinch, { passive: false });
    canvas.addEventListener('touchend', pinch);
    canvas.addEventListener('touchcancel', () => (pinchY = null));
  }

  /** A live matrix readout (4x4 or 3x3), updated after every frame. */
  matrix(options: MatrixOptions): MatrixReadout {
    const m = new MatrixReadout(options);
    this.readouts.append(m.element);
    this.updaters.push(m);
    return m;
  }

  /** A live text readout "label: value", updated after every frame. */
  readout(options: ReadoutOptions): TextReadout {
    const r = new TextReadout(options);
    this.readouts.append(r.element);
    this.updaters.push(r);
    return r;
  }

  /**
   * A readout of your own making (e.g. a MatrixView with a value function, placed where you
   * like): its update() runs after every frame with the built-in readouts, so `display` only
   * draws. update() should touch the DOM only when a value changed.
   */
  addReadout(readout: { update(): void }): void {
    this.updaters.push(readout);
  }

  /** The live description for screen readers, e.g. () => `Azimut ${az}°, Elevation ${el}°`. */
  describe(text: () => string): void {
    this.description = text;
  }

  /** Called by the reset button after every control is back at its initial value. */
  onReset(hook: () => void): void {
    this.resetHooks.push(hook);
    this.ensureResetButton();
  }

  // ---------------------------------------------------------------- lifecycle

  /** Redraw on the next animation frame (controls do this themselves). */
  redraw(): void {
    host.redraw(this);
  }

  /** Playing state of an animated demo. */
  get playing(): boolean {
    return this.isPlaying;
  }

  set playing(on: boolean) {
    if (!this.options.animated || on === this.isPlaying) return;
    this.isPlaying = on;
    host.playingChanged(this);
    this.showPlaying();
    this.redraw();
  }

  private showPlaying(): void {
    if (!this.playButton) return;
    this.playButton.textContent = this.isPlaying ? '‖ Anhalten' : '▶ Abspielen';
    this.playButton.setAttribute('aria-pressed', String(this.isPlaying));
  }

  /** Registers the demo with the page's GL host; returns the demo's Dispose. */
  start(listener: GLEventListener): Dispose {
    if (this.started) throw new Error('Demo.start called twice');
    this.started = true;
    this.listener = listener;
    if (this.options.animated) {
      this.playButton = button('', () => (this.playing = !this.playing));
      this.playButton.classList.add('demo-play');
      this.controlArea.prepend(this.playButton);
      this.showPlaying();
      if (this.options.autoplay !== false && !testMode && !prefersReducedMotion()) this.playing = true;
    }
    if (this.options.animated) this.addAnimationLinkParts();
    this.restoreFromLink();
    this.addLinkButton();
    host.add(this);
    host.request();
    return () => {
      host.remove(this);
      this.body.remove();
      delete this.figure.dataset.frames;
    };
  }

  /** Host: after each drawn frame. */
  afterFrame(frames: number): void {
    this.figure.dataset.frames = String(frames);
    // While an animation plays, the readouts follow ten times a second: nobody reads faster,
    // and each change of the page's text costs the browser a relayout and a repaint.
    const now = performance.now();
    if (!this.isPlaying || testMode || now - this.readoutsShownAt >= 100) {
      this.readoutsShownAt = now;
      for (const u of this.updaters) u.update();
    }
    // A playing animation would flood screen readers: describe it when it stands still.
    if (this.description && !this.isPlaying) {
      const text = this.description();
      if (this.status.textContent !== text) this.status.textContent = text;
    }
  }

  /** Host: the browser has no WebGL2. */
  unavailable(): void {
    this.showMessage(NO_WEBGL_MESSAGE, 'demo-nowebgl');
    // Nothing to control: only the message stays, as tall as its text.
    this.body.classList.add('demo-unavailable');
  }

  /** Host: init, reshape or display threw. */
  fail(error: unknown): void {
    console.error(error);
    const title = error instanceof ShaderError ? 'Shader-Fehler' : 'Fehler in dieser Abbildung';
    const text = error instanceof Error ? error.message : String(error);
    this.showMessage(`${title}:`, 'demo-error', text);
    this.figure.dataset.error = text.split('\n')[0] ?? '';
  }

  private showMessage(text: string, className: string, detail?: string): void {
    this.message.replaceChildren(paragraph(text));
    if (detail) {
      const pre = document.createElement('pre');
      pre.textContent = detail;
      this.message.append(pre);
    }
    this.message.className = `demo-message ${className}`;
    this.message.hidden = false;
    this.canvas.hidden = true;
  }

  private addControl(element: HTMLElement, control: Control): void {
    if (this.controlList.some((c) => c.name === control.name)) throw new Error(`Demo: two controls are named '${control.name}'`);
    this.controlArea.append(element);
    this.controlList.push(control);
    this.ensureResetButton();
    const initial = encode(control.value);
    if (initial === undefined) return;       // a kind links do not carry
    this.addLinkPart({
      key: slug(control.name),
      initial,
      save: () => encode(control.value) ?? initial,
      load: (text) => {
        const value = decode(text, control.value);
        if (value === undefined) return false;
        control.setValue(value);
        return encode(control.value) === encode(value);   // false when it was clamped
      },
    });
  }

  private addLinkPart(part: LinkPart): void {
    if (this.linkParts.some((p) => p.key === part.key)) throw new Error(`Demo: two parts of the figure link are named '${part.key}'`);
    this.linkParts.push(part);
  }

  /** Playing or not and the animation clock, in the link of an animated figure. */
  private addAnimationLinkParts(): void {
    const playing = encode(this.isPlaying)!;
    this.addLinkPart({
      key: 'laeuft', initial: playing, save: () => encode(this.isPlaying)!,
      load: (text) => {
        const on = decode(text, true);
        if (typeof on !== 'boolean') return false;
        this.playing = on && !prefersReducedMotion();     // a link does not override the reader's wish
        return true;
      },
    });
    let pendingTime: number | null = null;      // set once the host knows the demo
    this.addLinkPart({
      key: 'zeit', initial: '0', save: () => encode(+(pendingTime ?? host.time(this)).toFixed(2))!,
      load: (text) => {
        const t = decode(text, 0);
        if (typeof t !== 'number' || t < 0 || t > 1e6) return false;
        pendingTime = t;
        queueMicrotask(() => {
          host.setTime(this, t);
          pendingTime = null;
        });
        return true;
      },
    });
  }

  /** Takes this figure's state from the page address (figure links, link.ts), before its first frame. */
  private restoreFromLink(): void {
    const id = this.figure.id;
    if (!id || !location.search.includes(`${id}.`)) return;
    const { refused } = applyLink(id, location.search, this.linkParts);
    if (refused > 0) this.showLinkLine('Teile des Links wurden nicht übernommen.');
  }

  /** "Link kopieren": the page address with this figure's state and anchor, to the clipboard. */
  private addLinkButton(): void {
    const id = this.figure.id;
    if (!id) return;
    const copy = button('Link kopieren', () => {
      const link = this.link();
      const clipboard = navigator.clipboard as Clipboard | undefined;
      const shown = () => this.showLinkLine('Link zum Kopieren:', link);
      if (!clipboard?.writeText) {
        shown();
        return;
      }
      clipboard.writeText(link).then(() => this.showLinkLine('Link kopiert.'), shown);
    });
    copy.classList.add('demo-copy-link');
    this.actions().append(copy);
  }

  /** Every part of the figure's link with its current text (figureState). */
  linkState(): ReadonlyMap<string, string> {
    return new Map(this.linkParts.map((p) => [p.key, p.save()]));
  }

  /** The address of this figure in its current state (other parameters of the page kept, other figures' states not). */
  link(): string {
    const id = this.figure.id;
    const kept: [string, string][] = [...new URLSearchParams(location.search)].filter(([name]) => !name.includes('.'));
    return `${location.origin}${location.pathname}${queryString([...kept, ...linkParams(id, this.linkParts)])}#${id}`;
  }

  /** One quiet line about the figure's link; with `link`, a field holding it, selected. */
  private showLinkLine(text: string, link?: string): void {
    if (!this.linkLine) {
      this.linkLine = div('demo-link-line');
      this.linkLine.setAttribute('role', 'status');
      this.body.insertBefore(this.linkLine, this.hint);
    }
    const line = this.linkLine;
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

  private ensureResetButton(): void {
    if (this.resetButton) return;
    this.resetButton = button('Zurücksetzen', () => {
      for (const c of this.controlList) c.reset();
      for (const h of this.resetHooks) h();
      this.redraw();
    });
    this.resetButton.classList.add('demo-reset');
    this.actions().prepend(this.resetButton);
  }

  /** The row of "Zurücksetzen" and "Link kopieren". */
  private actions(): HTMLElement {
    let row = this.body.querySelector<HTMLElement>(':scope > .demo-actions');
    if (!row) {
      row = div('demo-actions');
      this.body.insertBefore(row, this.hint);
    }
    return row;
  }
}

/** Shows an error in a figure that has no demo (unknown name, module failed to load). */
const demoOf = new WeakMap<HTMLElement, Demo>();

/**
 * The state of the figure's demo as its link carries it, every part (also those at their initial
 * value): link key -> link text. null until the figure has mounted its demo.
 * Exercises read a figure's answer from it (exercise-view.ts).
 */
export function figureState(figure: HTMLElement): ReadonlyMap<string, string> | null {
  return demoOf.get(figure)?.linkState() ?? null;
}

export function showFigureError(figure: HTMLElement, text: string): void {
  const box = div('demo-body');
  const message = div('demo-message demo-error');
  message.append(paragraph(text));
  box.append(message);
  figure.insertBefore(box, figure.querySelector('figcaption'));
  removePlaceholder(figure);
  figure.dataset.error = text;
}

/** The place the page kept for the picture until the demo mounted (src/site/build/chapter.ts). */
function removePlaceholder(figure: HTMLElement): void {
  figure.querySelector(':scope > .demo-placeholder')?.remove();
}

/** The caption as a reader sees it: formulas (MathML) by their glyphs. */
function captionText(figure: HTMLElement): string | undefined {
  const caption = figure.querySelector('figcaption');
  return caption?.textContent?.trim().replace(/\s+/g, ' ') || undefined;
}

function div(className: string): HTMLDivElement {
  const d = document.createElement('div');
  d.className = className;
  return d;
}

function paragraph(text: string): HTMLParagraphElement {
  const p = document.createElement('p');
  p.textContent = text;
  return p;
}

function button(label: string, onClick: () => void): HTMLButtonElement {
  const b = document.createElement('button');
  b.type = 'button';
  b.className = 'demo-button';
  b.textContent = label;
  b.addEventListener('click', onClick);
  return b;
}
