// A demo in its figure: canvas, controls, readouts, messages, and its registration with the
// page's shared GL host. See README.md for the contract and a complete example.
import './controls.css';
import { Choice, type ChoiceOptions, type Control, keySymbol, Slider, type SliderOptions, Toggle, type ToggleOptions } from './controls';
import { PointFields } from './point-fields';
import { MatrixReadout, type MatrixOptions, type ReadoutOptions, TextReadout } from './readouts';
import { MatrixEditor, type MatrixEditorOptions } from './matrix-panel';
import { type Client, type GLEventListener, host } from './host';
import { FigureLink, type StateOptions } from './figure-link';
import { button, FigureView } from './figure-view';
import type { Dispose, FigureHeader } from './figure';
import type { LinkValue } from './link';
import { dragOrbit, type DragOrbitOptions } from './orbit-drag';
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
  private readonly view: FigureView;
  private readonly controlList: Control[] = [];
  private readonly figureLink: FigureLink;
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
    this.figureLink = new FigureLink(figure, (line) => this.view.placeLine(line));
    this.options = options;
    const aspect = header.aspect;
    if (!(aspect > 0) || !Number.isFinite(aspect)) throw new RangeError(`Demo: the header's aspect must be a positive number, got ${aspect}`);

    this.aspect = aspect;
    this.view = new FigureView(figure, aspect, options.label);
    this.canvas = this.view.canvas;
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
    return this.view.stage;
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
    return new PointFields(summary, this.view.body, (part) => this.figureLink.add(part));
  }

  /**
   * State of the demo's own that a figure link carries, beyond its controls and point fields
   * (those are carried without this): e.g. the steps of a rotation sequence. `save()` is asked
   * now for the initial state; call before `start`.
   */
  state<T extends LinkValue>(options: StateOptions<T>): void {
    this.figureLink.addState(options);
  }

  /** A button; the demo redraws after onClick. */
  button(options: ButtonOptions): HTMLButtonElement {
    const b = button(options.label, () => {
      options.onClick();
      this.redraw();
    });
    this.view.controls.append(b);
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
    this.view.hint.textContent = `Tasten (Bild anklicken): ${this.keyHints.join(', ')}`;
    this.view.hint.hidden = this.keyHints.length === 0;
  }

  /**
   * Dragging on the canvas orbits the camera: horizontally the azimuth, vertically the elevation
   * (orbit-drag.ts says how for mouse, pen and touch).
   */
  dragOrbit(options: DragOrbitOptions): void {
    dragOrbit(this.canvas, options);
  }

  /** A live matrix readout (4x4 or 3x3), updated after every frame. */
  matrix(options: MatrixOptions): MatrixReadout {
    const m = new MatrixReadout(options);
    this.view.readouts.append(m.element);
    this.updaters.push(m);
    return m;
  }

  /** A live text readout "label: value", updated after every frame. */
  readout(options: ReadoutOptions): TextReadout {
    const r = new TextReadout(options);
    this.view.readouts.append(r.element);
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
      this.view.controls.prepend(this.playButton);
      this.showPlaying();
      if (this.options.autoplay !== false && !testMode && !prefersReducedMotion()) this.playing = true;
    }
    if (this.options.animated) {
      this.figureLink.addAnimation({
        // a link does not override the reader's wish for reduced motion
        play: (on) => (this.playing = on && !prefersReducedMotion()),
        playing: () => this.isPlaying,
        time: () => host.time(this),
        setTime: (t) => host.setTime(this, t),
      });
    }
    this.figureLink.restore();
    this.addLinkButton();
    host.add(this);
    host.request();
    return () => {
      host.remove(this);
      this.view.remove();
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
      if (this.view.status.textContent !== text) this.view.status.textContent = text;
    }
  }

  /** Host: the browser has no WebGL2. */
  unavailable(): void {
    this.view.showMessage(NO_WEBGL_MESSAGE, 'demo-nowebgl');
    // Nothing to control: only the message stays, as tall as its text.
    this.view.body.classList.add('demo-unavailable');
  }

  /** Host: init, reshape or display threw. */
  fail(error: unknown): void {
    console.error(error);
    const title = error instanceof ShaderError ? 'Shader-Fehler' : 'Fehler in dieser Abbildung';
    const text = error instanceof Error ? error.message : String(error);
    this.view.showMessage(`${title}:`, 'demo-error', text);
    this.figure.dataset.error = text.split('\n')[0] ?? '';
  }

  private addControl(element: HTMLElement, control: Control): void {
    if (this.controlList.some((c) => c.name === control.name)) throw new Error(`Demo: two controls are named '${control.name}'`);
    this.view.controls.append(element);
    this.controlList.push(control);
    this.ensureResetButton();
    this.figureLink.addControl(control);
  }

  /** "Link kopieren": the page address with this figure's state and anchor, to the clipboard. */
  private addLinkButton(): void {
    if (!this.figure.id) return;
    const copy = button('Link kopieren', () => this.figureLink.copy());
    copy.classList.add('demo-copy-link');
    this.view.actions().append(copy);
  }

  /** Every part of the figure's link with its current text (figureState). */
  linkState(): ReadonlyMap<string, string> {
    return this.figureLink.state();
  }

  /** The address of this figure in its current state (other parameters of the page kept, other figures' states not). */
  link(): string {
    return this.figureLink.address();
  }

  private ensureResetButton(): void {
    if (this.resetButton) return;
    this.resetButton = button('Zurücksetzen', () => {
      for (const c of this.controlList) c.reset();
      for (const h of this.resetHooks) h();
      this.redraw();
    });
    this.resetButton.classList.add('demo-reset');
    this.view.actions().prepend(this.resetButton);
  }
}

/** The demo of each figure element. */
const demoOf = new WeakMap<HTMLElement, Demo>();

/**
 * The state of the figure's demo as its link carries it, every part (also those at their initial
 * value): link key -> link text. null until the figure has mounted its demo.
 * Exercises read a figure's answer from it (exercise-view.ts).
 */
export function figureState(figure: HTMLElement): ReadonlyMap<string, string> | null {
  return demoOf.get(figure)?.linkState() ?? null;
}
