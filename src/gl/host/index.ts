// The page's GL host: it schedules the frames of every demo of the page, all drawn with one
// shared context (context.ts). It renders a demo only while it is visible and only when it is
// dirty (a control changed) or playing (an animation): an idle page does no GL work. Before each
// frame it resets the GL state (reset-state.ts), so demos cannot leak state into each other, and
// runs the demo as the owner of what it creates and sets (ledger.ts). A still frame is drawn
// multisampled, a frame in motion (playing, dragged) without (buffers.ts); the finished frame
// goes to the demo's own canvas (presenter.ts). A figure within a screen of the screen sets up
// (init) ahead of time once the GPU process is quiet, and the page's shader pairs are linked
// ahead before that (link-ahead.ts). See docs/architecture.md for how a frame flows.
import { idleTasksPending } from '../idle';
import { visible, withinAScreen } from '../on-screen';
import { gpuQuiet, pendingPhases } from '../phases';
import { beforeSnapshotEvent } from '../print';
import { clearShaderCache, type ShaderPair } from '../shaders';
import { forcedGlPath, testMode } from '../testmode';
import { Buffers } from './buffers';
import { type ContextCanvas, SharedContext } from './context';
import type { Client, Size } from './contract';
import { CanvasWidths, measuredWidth } from './layout';
import { Ledger } from './ledger';
import { LinkAhead } from './link-ahead';
import { type GlPath, Presenter } from './presenter';
import { Readiness } from './readiness';
import { resetState } from './reset-state';
import { Slot } from './slot';

export type { Client, Frame, GLEventListener, Size } from './contract';
export type { GlPath } from './presenter';
export { resetState } from './reset-state';

class Host {
  private readonly slots = new Map<Client, Slot>();
  private readonly ledger = new Ledger<Slot>();
  private readonly shared = new SharedContext({
    created: (gl, canvas) => this.created(gl, canvas),
    unavailable: () => this.letGoOfAll(),
    lost: () => this.onLost(),
    restored: () => this.onRestored(),
  }, forcedGlPath === 'element+2d');
  private readonly presenter = new Presenter(forcedGlPath === 'offscreen+2d' ? 'offscreen+2d' : null);
  private readonly buffers = new Buffers(this.shared, () => [...this.slots.values()], (work) => this.ledger.as(null, work));
  private readonly linking = new LinkAhead(this.shared, gpuQuiet);
  private readonly readiness = new Readiness(() => this.allShown());
  private readonly widths = new CanvasWidths(() => {
    if (this.shared.gl) this.buffers.prepare();
    this.request();
  });
  private started = false;
  private raf = 0;
  private passWaiters: (() => void)[] = [];
  /** Frames drawn and not on their canvas yet (a cut-out on its way). */
  private inFlight = 0;
  /** The demo drawn alone in the previous pass: drawn alone again, it gets the buffer at its size. */
  private drawnAlone: Slot | null = null;
  framesDrawn = 0;
  /** CPU milliseconds of the last 240 frames: whole frame, of it init (0 when none), of it display. */
  readonly frameMs: { total: number; init: number; display: number }[] = [];
  /** Test mode: draw playing and dragged demos as in motion, as outside test mode (__gl.motion). */
  motion = false;

  get path(): GlPath | null { return this.presenter.path; }
  get lost(): boolean { return this.shared.lost; }
  get losses(): number { return this.shared.losses; }
  get restores(): number { return this.shared.restores; }
  get contextsCreated(): number { return this.shared.contextsCreated; }
  get counts(): Readonly<Record<string, number>> { return this.ledger.counts; }
  get drawCalls(): number { return this.ledger.drawCalls; }
  get links(): number { return this.ledger.links; }

  /** The shared context, made on first use; null when the browser has no WebGL2. */
  context(): WebGL2RenderingContext | null {
    return this.shared.get();
  }

  /** Size in device pixels of the demo being drawn right now (the shared buffer is larger); null outside its init/reshape/display. */
  currentSize(): Size | null {
    const drawing = this.ledger.current();
    return drawing ? { width: drawing.width, height: drawing.height } : null;
  }

  add(client: Client): void {
    if (this.shared.unavailable) {
      client.unavailable();
      return;
    }
    if (!this.started) this.start();
    const slot = new Slot(client);
    this.slots.set(client, slot);
    const redraw = () => this.request();
    visible.watch(client.canvas, (inside) => slot.onScreen(inside), redraw);
    withinAScreen.watch(client.canvas, (inside) => (slot.near = inside), redraw);
    this.widths.watch(client.canvas, (width) => slot.resized(width));
  }

  remove(client: Client): void {
    const slot = this.slots.get(client);
    if (!slot) return;
    this.slots.delete(client);
    if (this.drawnAlone === slot) this.drawnAlone = null;
    visible.unwatch(client.canvas);
    withinAScreen.unwatch(client.canvas);
    this.widths.unwatch(client.canvas);
    this.ledger.release(this.shared.usable(), slot);
    this.readiness.check();
  }

  /** The page's demos link these pairs (their modules' headers): linked ahead once the GPU process is quiet. */
  linkAhead(pairs: readonly ShaderPair[]): void {
    if (this.shared.unavailable) return;
    if (!this.started) this.start();
    this.linking.add(pairs);
  }

  /** Test mode: pairs not linked ahead yet; programs linked ahead no demo drew with; programs demos drew with no module named. */
  linkAheadState(): { pending: number; unused: number; unnamed: number } {
    const used = this.ledger.programsDrawnWith(), ahead = this.linking.linked;
    return {
      pending: this.linking.pending,
      unused: [...ahead].filter((p) => !used.has(p)).length,
      unnamed: [...used].filter((p) => !ahead.has(p)).length,
    };
  }

  /** Holds test mode's ready flag back (a figure to mount, an image on its way) until the release is called. */
  hold(): () => void {
    return this.readiness.hold();
  }

  /** Test mode: what is scheduled now (an animation frame, idle tasks, holds, phases waited for); empty when nothing. */
  scheduled(): string[] {
    const pending: string[] = [];
    if (this.raf) pending.push('an animation frame');
    if (this.shared.gl && !this.presenter.path) pending.push('the browser\'s answer how frames reach the figures');
    const undrawn = [...this.slots.values()].filter((c) => c.visible && !c.failed && c.width > 0 && c.frames === 0).length;
    if (undrawn > 0) pending.push(`${undrawn} figures on the screen not drawn yet`);
    if (this.inFlight > 0) pending.push(`${this.inFlight} frames on their way`);
    if (idleTasksPending() > 0) pending.push(`${idleTasksPending()} idle tasks`);
    if (this.readiness.held > 0) pending.push(`${this.readiness.held} holds (figures to mount, images to load)`);
    for (const phase of pendingPhases()) pending.push(`the phase '${phase}'`);
    return pending;
  }

  // ---------------------------------------------------------------- the clock

  /** The demo changed (a control, its own state): it draws on the next pass. */
  redraw(client: Client): void {
    const slot = this.slots.get(client);
    if (!slot) return;
    slot.dirty = true;
    this.request();
  }

  /** The demo's animation clock in seconds (0 before it is registered). */
  time(client: Client): number {
    return this.slots.get(client)?.time ?? 0;
  }

  /** Sets the demo's animation clock (from a figure link); it draws again. */
  setTime(client: Client, seconds: number): void {
    const slot = this.slots.get(client);
    if (!slot) return;
    slot.time = seconds;
    slot.lastTick = null;
    this.redraw(client);
  }

  /** The demo started or stopped playing: its clock goes on from where it stood, without a jump. */
  playingChanged(client: Client): void {
    const slot = this.slots.get(client);
    if (slot) slot.lastTick = null;
  }

  /** Test mode: advance every playing animation by n frames of 1/60 s on the next pass. */
  step(n: number): Promise<void> {
    for (const c of this.slots.values()) if (c.client.playing) c.pendingSteps += n;
    return this.nextPass();
  }

  /** Per demo: frames drawn and ms from becoming visible to the first frame (test mode, bench). */
  stats(): { canvas: HTMLCanvasElement; frames: number; firstFrameMs: number | null; moving: boolean }[] {
    return [...this.slots.values()].map((s) => ({ canvas: s.client.canvas, frames: s.frames, firstFrameMs: s.firstFrameMs, moving: s.rough }));
  }

  // ---------------------------------------------------------------- the frame pass

  /** Schedules a render pass on the next animation frame. */
  request(): void {
    if (!this.raf) this.raf = requestAnimationFrame((now) => this.pass(now));
  }

  /** Resolves after the next render pass. */
  nextPass(): Promise<void> {
    this.request();
    return new Promise((resolve) => this.passWaiters.push(resolve));
  }

  private pass(now: number): void {
    this.raf = 0;
    const gl = this.shared.gl ?? this.contextWhenWanted();
    const landed: Promise<void>[] = [];
    if (gl && !this.presenter.path) {
      // The browser has not answered yet how frames may reach the figures: ask again after it did.
      void this.presenter.whenChosen().then(() => this.request());
    } else if (gl && !this.shared.lost) {
      const todo = [...this.slots.values()].filter((c) => c.visible && !c.failed && c.width > 0 && c.height > 0
        && (c.wanted || c.atRest(now)));
      const streak = todo.length === 1 && todo[0] === this.drawnAlone;
      if (todo.length > 0) this.drawnAlone = todo.length === 1 ? todo[0]! : null;
      for (const c of todo) {
        const inMotion = (!testMode || this.motion) && c.wanted && c.inMotion(now);
        const frame = this.render(gl, c, now, streak, !inMotion);
        if (frame) landed.push(this.tracked(frame));
      }
      if ([...this.slots.values()].some((c) => c.visible && !c.failed && (c.running || c.rough))) this.request();
      // Linking shaders is the slow part of a first frame: demos about to scroll into view run
      // init ahead of time, one per animation frame, once the GPU process answers quickly.
      const ahead = [...this.slots.values()].find((c) => !c.visible && this.maySetUp(c) && !c.initialized && !c.failed);
      if (ahead) {
        this.initAhead(gl, ahead);
        this.request();
      }
    }
    const waiters = this.passWaiters;
    this.passWaiters = [];
    void Promise.all(landed).then(() => {
      for (const w of waiters) w();
      this.readiness.check();
    });
  }

  /**
   * The shared context, made in the first pass with a demo on the screen, or within a screen of
   * it once the GPU process answers quickly (phases.ts): while the page loads, making it waits
   * behind the GPU process. A demo's mount only adds its controls.
   */
  private contextWhenWanted(): WebGL2RenderingContext | null {
    return [...this.slots.values()].some((c) => this.maySetUp(c)) ? this.shared.get() : null;
  }

  /** Laid out, and on the screen, or within a screen of it once the GPU process answers quickly. */
  private maySetUp(c: Slot): boolean {
    return c.width > 0 && (c.visible || (c.near && gpuQuiet.reached));
  }

  /** Draws one frame of `c`; resolves when the frame is on the demo's canvas. A `still` frame is multisampled. */
  private render(gl: WebGL2RenderingContext, c: Slot, now: number, exactSize: boolean, still: boolean): Promise<void> | null {
    const t0 = performance.now();
    this.buffers.fit(c, exactSize);
    const dt = c.tick(now);
    c.dirty = false;
    let tInit = 0;
    let tDisplay = 0;
    try {
      this.ledger.as(c, () => {
        const samples = still ? this.buffers.still(gl) : null;
        resetState(gl, c.width, c.height);
        if (!c.initialized) {
          const ti = performance.now();
          c.client.listener.init(gl);
          tInit = performance.now() - ti;
          c.initialized = true;
          c.needsReshape = true;
          resetState(gl, c.width, c.height);
        }
        if (c.needsReshape) {
          c.needsReshape = false;
          c.client.listener.reshape?.(gl, c.width, c.height);
          resetState(gl, c.width, c.height);
        }
        c.time += dt;
        this.ledger.restoreUniforms(gl, c);
        samples?.bind(gl);
        // Whatever the previous demo left in the shared drawing buffer is gone.
        gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT | gl.STENCIL_BUFFER_BIT);
        const td = performance.now();
        c.client.listener.display(gl, { time: c.time, dt, width: c.width, height: c.height });
        tDisplay = performance.now() - td;
        samples?.resolve(gl, c.width, c.height);
      });
      c.rough = !still;
      c.lastDrawn = now;
    } catch (error) {
      this.fail(c, error);
      return null;
    }
    // Lost during the frame (a GPU-process crash shows in isContextLost before the event
    // arrives): nothing to show, the restore redraws.
    if (this.shared.lost || gl.isContextLost()) return null;
    this.frameMs.push({ total: performance.now() - t0, init: tInit, display: tDisplay });
    if (this.frameMs.length > 240) this.frameMs.shift();
    const { width, height } = c;
    return this.presenter.present(c.client.canvas, width, height, {
      current: () => this.slots.get(c.client) === c && c.width === width && c.height === height,
      shown: () => {
        this.framesDrawn++;
        c.frameShown();
      },
      refused: () => {
        if (this.slots.get(c.client) !== c) return;
        c.dirty = true;      // drawn again on the next pass
        this.request();
      },
    });
  }

  private initAhead(gl: WebGL2RenderingContext, c: Slot): void {
    this.buffers.fit(c, false);
    try {
      this.ledger.as(c, () => {
        resetState(gl, c.width, c.height);
        c.client.listener.init(gl);
      });
      c.initialized = true;
      c.needsReshape = true;
      c.dirty = true;
    } catch (error) {
      this.fail(c, error);
    }
  }

  private fail(c: Slot, error: unknown): void {
    c.failed = true;
    this.ledger.release(this.shared.usable(), c);
    c.client.fail(error);
  }

  private tracked(frame: Promise<void>): Promise<void> {
    this.inFlight++;
    return frame.finally(() => this.inFlight--);
  }

  /**
   * Before printing, every demo shows its current picture, also those never scrolled into
   * view: each is drawn at exactly its size, so its frame is on its canvas before this returns.
   * Runs on the snapshot event (print.ts), and from mount.ts for the figures it mounts on that
   * event: the host's own listener, added while the event is dispatched, is not called then.
   */
  drawForPrint(): void {
    const gl = this.shared.get();     // none yet when every figure mounted for print (mount.ts)
    if (!gl || this.shared.lost) return;
    this.presenter.chooseNow();
    for (const c of this.slots.values()) {
      if (c.width === 0 && measuredWidth(c.client.canvas) > 0) c.resized(measuredWidth(c.client.canvas));   // mounted for print just now
      if (!c.failed && c.width > 0 && c.height > 0 && (c.frames === 0 || c.dirty || c.rough)) void this.render(gl, c, performance.now(), true, true);
    }
  }

  // ---------------------------------------------------------------- what the page tells

  /** With the page's first demo: printing hooked, and the browser asked what the first frames need. */
  private start(): void {
    this.started = true;
    addEventListener(beforeSnapshotEvent, () => this.drawForPrint());
    this.presenter.ask();
    void gpuQuiet.whenReached().then(() => this.request());
  }

  private created(gl: WebGL2RenderingContext, canvas: ContextCanvas): void {
    this.ledger.instrument(gl);
    // Asked when the first demo was added: known by now, the first frame follows in this pass.
    this.presenter.attach(canvas, () => this.request());
    this.buffers.prepare();
  }

  /** The browser has no WebGL2: every demo is let go of and shows why. */
  private letGoOfAll(): void {
    for (const client of [...this.slots.keys()]) {
      this.remove(client);
      client.unavailable();
    }
  }

  private onLost(): void {
    if (this.raf) cancelAnimationFrame(this.raf);
    this.raf = 0;
    this.ledger.forget();
    clearShaderCache(this.shared.gl!);
    this.linking.forget();
    this.buffers.forget();
    for (const c of this.slots.values()) c.initialized = false;
  }

  private onRestored(): void {
    for (const c of this.slots.values()) {
      c.dirty = true;
      c.lastTick = null;
    }
    this.request();
    this.linking.again();
  }

  /** Every figure has drawn (or failed) if it is on the screen, and every one has been located. */
  private allShown(): boolean {
    return [...this.slots.values()].every((c) => c.failed || (c.seen && (!c.visible || c.frames > 0)));
  }
}

/** The one host of this page. */
export const host = new Host();
