// The shared WebGL2 context of a page. Browsers keep only a few live contexts per page
// (Chromium: 16) and a chapter has more demos than that, so every demo of a page draws with
// ONE context, on an OffscreenCanvas where the browser offers WebGL2 there, else on a <canvas>
// that is never put into the document (WebKitGTK, Safari before 17). Resizing it costs
// 10-30 ms in SwiftShader, so while demos of different sizes take turns it is as large as the
// largest of them: each draws into the lower left width x height pixels, which are cut out of
// the finished buffer and handed to the demo's own <canvas>.
//
// How a frame reaches that canvas is chosen once per page, by asking the browser (see
// choosePath): as an ImageBitmap on a 'bitmaprenderer' context, or by drawImage into a '2d'
// context. The bitmap way needs an OffscreenCanvas (transferToImageBitmap) and a browser that
// shows a cropped ImageBitmap cropped (Firefox 153 shows its whole source). Cutting costs a
// copy, and per frame of an animation that copy halves the frame rate; so a demo that draws
// frame after frame (playing, or dragged) gets the buffer at exactly its size, and on the
// bitmap way its frames leave uncopied.
//
// The host renders a demo only while it is visible (IntersectionObserver) and only when it is
// dirty (a control changed) or playing (an animation). An idle page does no GL work.
// Before each demo's frame the host resets the GL state (see resetState), so demos cannot
// leak state into each other. GL objects a demo creates are recorded as its own and deleted
// when the demo is disposed; after a context loss they are re-created by calling init again.
// Programs are the page's (one per shader pair, shaders.ts), linked ahead in idle time from the
// pairs the demo modules name (linkAhead): the uniform values each demo sets are recorded and
// put back before its frame (restoreUniforms). A still frame is drawn
// multisampled, a frame in motion (playing, dragged) without (multisample.ts, inMotion).
import { whenIdle } from './idle';
import { Multisample } from './multisample';
import { beforeSnapshotEvent } from './print';
import { clearShaderCache, initShaders, isShared, type ShaderPair, startLinking } from './shaders';
import { forcedGlPath, testMode } from './testmode';
import { gpuQuiet } from './warmup';

/** What `display` gets each frame. */
export interface Frame {
  /** Animation clock in seconds: advances only while playing (frozen in test mode). */
  readonly time: number;
  /** Seconds since the previous frame while playing; 0 when paused or for a redraw. */
  readonly dt: number;
  /** Size of the drawing buffer in device pixels. */
  readonly width: number;
  readonly height: number;
}

/** The notes' GLEventListener (1.8): what a demo implements. */
export interface GLEventListener {
  /** Create programs, VertexArrays, Transform. Called before the first frame and again after a context loss. */
  init(gl: WebGL2RenderingContext): void;
  /** The drawing buffer got a new size (also once after every init). The host already set the viewport. */
  reshape?(gl: WebGL2RenderingContext, width: number, height: number): void;
  /** Draw one frame. */
  display(gl: WebGL2RenderingContext, frame: Frame): void;
}

/** One demo as the host sees it: what a Demo (demo.ts) hands over, nothing of the host's bookkeeping. */
export interface Client {
  readonly canvas: HTMLCanvasElement;
  readonly listener: GLEventListener;
  /** Width / height; the pixel height is the pixel width divided by it, rounded. */
  readonly aspect: number;
  readonly playing: boolean;
  /** After each drawn frame (update readouts, data-frames); `frames` drawn so far. */
  afterFrame(frames: number): void;
  /** init/reshape/display threw. */
  fail(error: unknown): void;
  /** The browser has no WebGL2: the host has let go of this demo, which shows why instead. */
  unavailable(): void;
}

/** The host's bookkeeping of one demo, private to this module. */
class Slot {
  /** Drawing buffer size in device pixels (0 until laid out). */
  width = 0;
  height = 0;
  visible = false;
  near = false;            // within a screen height of the viewport: init ahead of time
  seen = false;            // the IntersectionObserver has reported at least once
  dirty = true;
  failed = false;
  initialized = false;
  needsReshape = true;
  time = 0;
  lastTick: number | null = null;  // performance.now() of the previous animation frame
  pendingSteps = 0;        // test mode: frames to advance on the next pass
  frames = 0;
  visibleSince: number | null = null;
  firstFrameMs: number | null = null;
  /** The last frame was drawn in motion, without multisampling: a still one follows at rest. */
  rough = false;
  lastDrawn = -Infinity;   // pass time of the last frame
  /** GL objects created while this demo's init/reshape/display ran. */
  readonly owned = new Set<object>();
  /** The uniform values this demo set, per program and uniform: put back when another demo changed them. */
  readonly uniforms = new Map<WebGLProgram, Map<unknown, () => void>>();
  constructor(readonly client: Client) {}
}

type Kind = 'buffers' | 'textures' | 'programs' | 'vertexArrays' | 'framebuffers' | 'renderbuffers' | 'shaders' | 'samplers' | 'queries';
const KINDS: [string, Kind][] = [
  ['Buffer', 'buffers'], ['Texture', 'textures'], ['Program', 'programs'], ['VertexArray', 'vertexArrays'],
  ['Framebuffer', 'framebuffers'], ['Renderbuffer', 'renderbuffers'], ['Shader', 'shaders'],
  ['Sampler', 'samplers'], ['Query', 'queries'],
];
const UNIFORM_SETTERS = [1, 2, 3, 4].flatMap((n) => ['f', 'i', 'ui', 'fv', 'iv', 'uiv'].map((t) => `uniform${n}${t}`))
  .concat(['2fv', '3fv', '4fv', '2x3fv', '3x2fv', '2x4fv', '4x2fv', '3x4fv', '4x3fv'].map((t) => `uniformMatrix${t}`));
/**
 * A demo drawn again within this many ms is in motion (dragged, a slider pulled); its still frame
 * follows after as long a rest. SwiftShader takes 30-60 ms a frame on a slow machine.
 */
const REST_MS = 150;
const DRAWS = ['drawArrays', 'drawElements', 'drawArraysInstanced', 'drawElementsInstanced', 'drawRangeElements'];

/**
 * Where the shared context lives and how frames reach the figures:
 * - 'offscreen+bitmap': OffscreenCanvas, frames as ImageBitmaps on 'bitmaprenderer' canvases;
 * - 'offscreen+2d': OffscreenCanvas, frames drawn into '2d' canvases;
 * - 'element+2d': an off-document <canvas>, frames drawn into '2d' canvases.
 */
export type GlPath = 'offscreen+bitmap' | 'offscreen+2d' | 'element+2d';

class Host {
  private canvas: OffscreenCanvas | HTMLCanvasElement | null = null;
  private gl: WebGL2RenderingContext | null = null;
  private unavailable = false;
  /** The browser's answer to webgl2Enabled, asked once; undefined until then. */
  private webgl2: boolean | undefined;
  /** The GPU process answers quickly (warmup.ts): demos not on the screen may set up now. */
  private quiet = false;
  /** Chosen with the context; null until the browser has answered whether bitmap crops show. */
  path: GlPath | null = null;
  private pathChosen: Promise<void> | null = null;
  private readonly targets = new WeakMap<Slot, ImageBitmapRenderingContext | CanvasRenderingContext2D>();
  lost = false;
  private readonly slots = new Map<Client, Slot>();
  private owner: Slot | null = null;
  private readonly objects = new Map<object, { kind: Kind; owner: Slot | null }>();
  private readonly deleters = new Map<Kind, (o: object) => void>();
  readonly counts: Record<Kind, number> = {
    buffers: 0, textures: 0, programs: 0, vertexArrays: 0, framebuffers: 0, renderbuffers: 0, shaders: 0, samplers: 0, queries: 0,
  };
  drawCalls = 0;
  /** linkProgram calls: one per shader pair of the page (programs are shared, shaders.ts). */
  links = 0;
  framesDrawn = 0;
  /** How often the context was lost and came back (a WEBGL_lose_context call or a GPU-process crash). */
  losses = 0;
  restores = 0;
  contextsCreated = 0;
  /** CPU milliseconds of the last 240 frames: whole frame, of it init (0 when none), of it display. */
  readonly frameMs: { total: number; init: number; display: number }[] = [];
  pendingMounts = 0;
  private raf = 0;
  /** The demo drawn alone in the previous pass: drawn alone again, it gets the buffer at its size. */
  private drawnAlone: Slot | null = null;
  private started = false;
  /** prepareBuffers is at work (in idle tasks), and the largest size it has prepared. */
  private preparingBuffers = false;
  private preparedFor = { width: 0, height: 0 };
  private passWaiters: (() => void)[] = [];
  private io: IntersectionObserver | null = null;
  private nearIo: IntersectionObserver | null = null;
  private ro: ResizeObserver | null = null;
  private readonly byCanvas = new Map<Element, Slot>();
  /** Where still frames are drawn; undefined until the first, null when the context cannot multisample. */
  private multisample: Multisample | null | undefined = undefined;
  /** Test mode: draw playing and dragged demos as in motion, as outside test mode (__gl.motion). */
  motion = false;
  private inUse: WebGLProgram | null = null;
  /** Which demo set a shared program's uniforms last. */
  private readonly uniformsBy = new WeakMap<WebGLProgram, Slot>();
  private readonly uniformNames = new WeakMap<WebGLUniformLocation, string>();
  /** Every shader pair the page's demos link (DemoModule.shaders), by its sources; of them, those to link ahead. */
  private readonly pairs = new Map<string, ShaderPair>();
  private readonly toLink = new Set<string>();
  private readonly linkStarted = new Set<string>();
  private linkScheduled = false;
  /** Programs linked ahead, and those demos have drawn with: test mode asks whether the two agree. */
  private readonly linkedAhead = new Set<WebGLProgram>();
  private readonly usedByDemos = new Set<WebGLProgram>();

  /**
   * Size in device pixels of the demo being drawn right now (the shared drawing buffer is
   * larger); null outside init/reshape/display.
   */
  currentSize(): { width: number; height: number } | null {
    return this.owner ? { width: this.owner.width, height: this.owner.height } : null;
  }

  /** The shared context, created on first use; null when the browser has no WebGL2. */
  context(): WebGL2RenderingContext | null {
    if (this.gl || this.unavailable) return this.gl;
    const found = (this.webgl2 ??= webgl2Enabled()) ? createSharedContext(forcedGlPath === 'element+2d') : null;
    if (!found) {
      this.unavailable = true;
      for (const client of [...this.slots.keys()]) {
        this.remove(client);
        client.unavailable();
      }
      return null;
    }
    const { canvas, gl } = found;
    this.canvas = canvas;
    this.gl = gl;
    this.contextsCreated++;
    this.instrument(gl);
    canvas.addEventListener('webglcontextlost', (e) => {
      e.preventDefault();     // tells the browser we want the context back
      this.onLost();
    });
    canvas.addEventListener('webglcontextrestored', () => this.onRestored());
    // Asked when the first demo was added: known by now, the first frame follows in this pass.
    this.path ??= pathKnownFor(canvas);
    this.pathChosen = choosePath(canvas).then((path) => {
      this.path ??= path;     // unless printing came first (drawForPrint)
      this.request();
    });
    this.prepareBuffers();
    return gl;
  }

  add(client: Client): void {
    if (this.unavailable) {
      client.unavailable();
      return;
    }
    if (!this.started) this.start();
    const slot = new Slot(client);
    this.slots.set(client, slot);
    this.byCanvas.set(client.canvas, slot);
    this.io ??= new IntersectionObserver((entries) => this.onIntersect(entries));
    this.nearIo ??= new IntersectionObserver((entries) => this.onNear(entries), { rootMargin: '100% 0px' });
    this.ro ??= new ResizeObserver((entries) => this.onResize(entries));
    this.io.observe(client.canvas);
    this.nearIo.observe(client.canvas);
    this.ro.observe(client.canvas);
  }

  /** With the page's first demo: printing hooked, and the browser asked what the first frames need. */
  private start(): void {
    this.started = true;
    addEventListener(beforeSnapshotEvent, () => this.drawForPrint());
    void askCropsShow();
    void gpuQuiet().then(() => {
      this.quiet = true;
      this.request();
      this.linkWhenIdle();
    });
  }

  /**
   * The page's demos link these pairs (their modules say so, DemoModule.shaders; told when a
   * module has loaded, also for a figure not mounted yet). They are linked ahead of time, in idle
   * time once the GPU process is quiet: right after the reader scrolls, every GL call that waits
   * for the GPU process waits behind it showing the page, and a figure that linked in its first
   * frame asked for the link status then (SwiftShader: 40-270 ms; at rest a few ms).
   */
  linkAhead(pairs: readonly ShaderPair[]): void {
    if (this.unavailable) return;
    if (!this.started) this.start();
    for (const pair of pairs) {
      const key = pair.join('\0');
      if (this.pairs.has(key)) continue;
      this.pairs.set(key, pair);
      this.toLink.add(key);
    }
    this.linkWhenIdle();
  }

  private linkWhenIdle(): void {
    if (!this.quiet || this.linkScheduled || this.toLink.size === 0 || this.unavailable) return;
    this.linkScheduled = true;
    whenIdle(() => this.linkStep(), 1000, 16);
  }

  /**
   * One idle task of linking ahead: asks whether the page may have WebGL2 (where no demo has
   * created the context yet), or starts every pair not started yet (the GPU process links them
   * while the page goes on), or else asks how the first one went. The probe and the context each
   * wait for the GPU process: in one task they took 20-36 ms (Lighthouse's phone, which counts a
   * task at four times its length). A pair that fails is left to the demo's own init, which shows
   * the driver's message.
   */
  private linkStep(): void {
    this.linkScheduled = false;
    if (!this.gl && this.webgl2 === undefined) {
      this.webgl2 = webgl2Enabled();
      this.linkWhenIdle();
      return;
    }
    const gl = this.context();
    if (!gl || this.lost) return;      // after a restore the pairs are linked again (onRestored)
    const unstarted = [...this.toLink].filter((key) => !this.linkStarted.has(key));
    if (unstarted.length > 0) {
      for (const key of unstarted) {
        startLinking(gl, this.pairs.get(key)!);
        this.linkStarted.add(key);
      }
      gl.flush();
    } else {
      const [key] = this.toLink;
      this.toLink.delete(key!);
      try {
        this.linkedAhead.add(initShaders(gl, ...this.pairs.get(key!)!));
      } catch { /* shown by the demo */ }
    }
    this.linkWhenIdle();
  }

  /**
   * Test mode: pairs not linked ahead yet; programs linked ahead that no demo has drawn with; and
   * programs demos have drawn with that no module named.
   */
  linkAheadState(): { pending: number; unused: number; unnamed: number } {
    return {
      pending: this.toLink.size,
      unused: [...this.linkedAhead].filter((p) => !this.usedByDemos.has(p)).length,
      unnamed: [...this.usedByDemos].filter((p) => !this.linkedAhead.has(p)).length,
    };
  }

  remove(client: Client): void {
    const slot = this.slots.get(client);
    if (!slot) return;
    this.slots.delete(client);
    if (this.drawnAlone === slot) this.drawnAlone = null;
    this.byCanvas.delete(client.canvas);
    this.io?.unobserve(client.canvas);
    this.nearIo?.unobserve(client.canvas);
    this.ro?.unobserve(client.canvas);
    this.release(slot);
    this.checkReady();
  }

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

  /** Per demo: frames drawn and ms from becoming visible to the first frame (test mode, bench). */
  stats(): { canvas: HTMLCanvasElement; frames: number; firstFrameMs: number | null; moving: boolean }[] {
    return [...this.slots.values()].map((s) => ({ canvas: s.client.canvas, frames: s.frames, firstFrameMs: s.firstFrameMs, moving: s.rough }));
  }

  /** Deletes every GL object the demo created. */
  private release(slot: Slot): void {
    if (this.gl && !this.lost) {
      for (const o of [...slot.owned]) {
        if (isShared(o)) continue;     // the page's programs outlive the demo that linked them first
        const kind = this.objects.get(o)?.kind;
        if (kind) this.deleters.get(kind)?.(o);    // an object the host never recorded is not guessed at
      }
    }
    slot.owned.clear();
    slot.uniforms.clear();
  }

  /** Puts back the uniform values of `c` in each shared program another demo set since. */
  private restoreUniforms(gl: WebGL2RenderingContext, c: Slot): void {
    for (const [program, values] of c.uniforms) {
      if (this.uniformsBy.get(program) === c) continue;
      gl.useProgram(program);
      for (const set of values.values()) set();
      this.uniformsBy.set(program, c);
    }
    gl.useProgram(null);
  }

  /** Schedules a render pass on the next animation frame. */
  request(): void {
    if (!this.raf) this.raf = requestAnimationFrame((now) => this.pass(now));
  }

  /** Resolves after the next render pass. */
  nextPass(): Promise<void> {
    this.request();
    return new Promise((resolve) => this.passWaiters.push(resolve));
  }

  /** Test mode: advance every playing animation by n frames of 1/60 s on the next pass. */
  step(n: number): Promise<void> {
    for (const c of this.slots.values()) if (c.client.playing) c.pendingSteps += n;
    return this.nextPass();
  }

  private pass(now: number): void {
    this.raf = 0;
    const gl = this.gl ?? this.contextWhenWanted();
    const landed: Promise<void>[] = [];
    if (gl && !this.path) {
      // The browser has not answered yet how frames may reach the figures: ask again after it did.
      void this.pathChosen?.then(() => this.request());
    } else if (gl && !this.lost) {
      const wanted = (c: Slot) => c.dirty || c.pendingSteps > 0 || (c.client.playing && !testMode);
      const atRest = (c: Slot) => c.rough && !wanted(c) && now - c.lastDrawn >= REST_MS;
      const todo = [...this.slots.values()].filter((c) => c.visible && !c.failed && c.width > 0 && c.height > 0
        && (wanted(c) || atRest(c)));
      const streak = todo.length === 1 && todo[0] === this.drawnAlone;
      if (todo.length > 0) this.drawnAlone = todo.length === 1 ? todo[0]! : null;
      for (const c of todo) {
        const frame = this.render(gl, c, now, streak, !(wanted(c) && this.inMotion(c, now)));
        if (frame) landed.push(frame);
      }
      if ([...this.slots.values()].some((c) => c.visible && !c.failed && ((c.client.playing && !testMode) || c.rough))) this.request();
      // Linking shaders is the slow part of a first frame (SwiftShader: 5-100 ms): demos about
      // to scroll into view run init ahead of time, one per animation frame, once the GPU
      // process answers quickly (while it shows the loading page, a link status waits behind
      // that: 110 ms and more).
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
      this.checkReady();
    });
  }

  /**
   * The shared context, created in the first pass with a demo on the screen, or within a screen
   * of it once the GPU process answers quickly: while the page loads, creating it waited behind
   * the GPU process for 90-250 ms (Lighthouse's phone, kapitel/3; warmup.ts). A demo's mount only
   * adds its controls.
   */
  private contextWhenWanted(): WebGL2RenderingContext | null {
    return [...this.slots.values()].some((c) => this.maySetUp(c)) ? this.context() : null;
  }

  /** Laid out, and on the screen, or within a screen of it once the GPU process answers quickly. */
  private maySetUp(c: Slot): boolean {
    return c.width > 0 && (c.visible || (c.near && this.quiet));
  }

  /** Playing, or drawn a moment ago (dragged): then its frames may be drawn without multisampling. */
  private inMotion(c: Slot, now: number): boolean {
    return (!testMode || this.motion) && (c.client.playing || now - c.lastDrawn < REST_MS);
  }

  /**
   * Draws one frame of `c`; resolves when the frame is on the demo's canvas. A `still` frame is
   * multisampled (see multisample.ts).
   */
  private render(gl: WebGL2RenderingContext, c: Slot, now: number, exactSize: boolean, still: boolean): Promise<void> | null {
    const t0 = performance.now();
    const canvas = this.canvas!;
    this.sizeBufferFor(c, exactSize);
    let dt = 0;
    if (testMode) {
      dt = c.pendingSteps / 60;
    } else if (c.client.playing) {
      dt = c.lastTick === null ? 0 : Math.min((now - c.lastTick) / 1000, 0.1);
      c.lastTick = now;
    }
    c.pendingSteps = 0;
    c.dirty = false;
    this.owner = c;
    let tInit = 0;
    let tDisplay = 0;
    try {
      const samples = still ? this.stillBuffer(gl) : null;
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
      this.restoreUniforms(gl, c);
      samples?.bind(gl);
      // Whatever the previous demo left in the shared drawing buffer is gone.
      gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT | gl.STENCIL_BUFFER_BIT);
      const td = performance.now();
      c.client.listener.display(gl, { time: c.time, dt, width: c.width, height: c.height });
      tDisplay = performance.now() - td;
      samples?.resolve(gl, c.width, c.height);
      c.rough = !still;
      c.lastDrawn = now;
    } catch (error) {
      this.owner = null;
      c.failed = true;
      this.release(c);
      c.client.fail(error);
      return null;
    }
    this.owner = null;
    // Lost during the frame (a GPU-process crash shows in isContextLost before the event
    // arrives): nothing to show, the restore redraws.
    if (this.lost || gl.isContextLost()) return null;
    const { width, height } = c;
    this.frameMs.push({ total: performance.now() - t0, init: tInit, display: tDisplay });
    if (this.frameMs.length > 240) this.frameMs.shift();
    // Image rows count from the top, GL's from the bottom: the demo's part starts at this row.
    const top = canvas.height - height;
    const target = this.target(c);
    if (target instanceof CanvasRenderingContext2D) {
      // An OffscreenCanvas leaves as a bitmap (after a GPU-process crash Chromium reads an
      // OffscreenCanvas itself as empty); a <canvas> is read as it is.
      const source = canvas instanceof HTMLCanvasElement ? canvas : canvas.transferToImageBitmap();
      fitCanvas(c.client.canvas, width, height);
      target.drawImage(source, 0, top, width, height, 0, 0, width, height);
      if (source instanceof ImageBitmap) source.close();
      this.shown(c);
      return Promise.resolve();
    }
    // The whole drawing buffer leaves as a bitmap (without a copy); a larger one has the demo's
    // part cut out. Cutting straight from the OffscreenCanvas would do too, but after a real
    // GPU-process crash Chromium hands out empty bitmaps there.
    const whole = (canvas as OffscreenCanvas).transferToImageBitmap();
    if (whole.width === width && whole.height === height) {
      this.present(c, target, whole, width, height);   // on its canvas now
      return Promise.resolve();
    }
    return createImageBitmap(whole, 0, top, width, height)
      .finally(() => whole.close())
      .then((bitmap) => this.present(c, target, bitmap, width, height), () => this.present(c, target, null, width, height));
  }

  /** The context of the demo's canvas that receives its frames (its kind follows the path). */
  private target(c: Slot): ImageBitmapRenderingContext | CanvasRenderingContext2D {
    let target = this.targets.get(c);
    if (!target) {
      target = this.path === 'offscreen+bitmap' ? c.client.canvas.getContext('bitmaprenderer')! : c.client.canvas.getContext('2d')!;
      this.targets.set(c, target);
    }
    return target;
  }

  /**
   * Hands a finished frame of width x height pixels to the demo's canvas; null when the browser
   * refused to cut it out (the demo stays dirty and draws again on the next pass).
   */
  private present(c: Slot, target: ImageBitmapRenderingContext, bitmap: ImageBitmap | null, width: number, height: number): void {
    if (!bitmap || this.slots.get(c.client) !== c || c.width !== width || c.height !== height) {
      bitmap?.close();       // disposed or resized meanwhile: a newer frame follows
      if (!bitmap && this.slots.get(c.client) === c) {
        c.dirty = true;
        this.request();
      }
      return;
    }
    fitCanvas(c.client.canvas, width, height);
    target.transferFromImageBitmap(bitmap);
    this.shown(c);
  }

  /** Bookkeeping once a frame is on the demo's canvas. */
  private shown(c: Slot): void {
    c.frames++;
    this.framesDrawn++;
    if (c.firstFrameMs === null && c.visibleSince !== null) c.firstFrameMs = performance.now() - c.visibleSince;
    c.client.afterFrame(c.frames);
  }

  /**
   * Before printing, every demo shows its current picture, also those never scrolled into
   * view: each is drawn at exactly its size, so its frame is on its canvas before this returns.
   * Runs on the snapshot event (print.ts), and from mount.ts for the figures it mounts on that
   * event: the host's own listener, added while the event is dispatched, is not called then.
   */
  drawForPrint(): void {
    const gl = this.context();     // none yet when every figure mounted for print (mount.ts)
    if (!gl || this.lost) return;
    // Printed before the path was chosen: the '2d' way works everywhere, and stays.
    this.path ??= this.canvas instanceof HTMLCanvasElement ? 'element+2d' : 'offscreen+2d';
    for (const c of this.slots.values()) {
      if (c.width === 0) this.measure(c);   // mounted for print just now (mount.ts): not reported yet
      if (!c.failed && c.width > 0 && c.height > 0 && (c.frames === 0 || c.dirty || c.rough)) void this.render(gl, c, performance.now(), true, true);
    }
  }

  /**
   * Makes the shared drawing buffer exactly as large as `c`, or at least as large. It has no
   * multisampling (that is the host's own buffer, stillBuffer, which only grows), so resizing it
   * does not reallocate multisampled storage.
   */
  private sizeBufferFor(c: Slot, exactly: boolean): void {
    const canvas = this.canvas!;
    if (exactly) fitCanvas(canvas, c.width, c.height);
    else fitCanvas(canvas, Math.max(canvas.width, c.width), Math.max(canvas.height, c.height));
  }

  /**
   * The multisampled buffer of still frames, as large as the largest demo of the page: growing
   * it costs SwiftShader 100-300 ms, so it grows once, to every size laid out so far.
   */
  private stillBuffer(gl: WebGL2RenderingContext): Multisample | null {
    const owner = this.owner;
    this.owner = null;           // the page's, not the demo's
    this.multisample ??= Multisample.create(gl);
    const slots = [...this.slots.values()];
    this.multisample?.grow(gl, Math.max(...slots.map((s) => s.width)), Math.max(...slots.map((s) => s.height)));
    this.owner = owner;
    return this.multisample;
  }

  /**
   * Once the page's figures are laid out, and before the first is drawn if the page gives the
   * time: grows the shared drawing buffer and the multisampled one to the largest figure, each
   * in an idle task of its own, and again when a larger figure is laid out later (mounted in
   * idle time). Growing them costs SwiftShader 40-300 ms each, which otherwise falls into the
   * first frame of a figure.
   */
  private prepareBuffers(): void {
    if (this.preparingBuffers) return;
    const idle = (task: () => void): void => whenIdle(task, 1000);
    const largest = () => {
      const sized = [...this.slots.values()].filter((s) => s.width > 0 && s.height > 0);
      return { width: Math.max(0, ...sized.map((s) => s.width)), height: Math.max(0, ...sized.map((s) => s.height)) };
    };
    const wanted = largest();
    if (wanted.width <= this.preparedFor.width && wanted.height <= this.preparedFor.height) return;
    this.preparingBuffers = true;
    idle(() => {
      if (!this.gl || !this.canvas || this.lost) {
        this.preparingBuffers = false;
        return;
      }
      const { width, height } = largest();
      fitCanvas(this.canvas, Math.max(this.canvas.width, width), Math.max(this.canvas.height, height));
      idle(() => {
        const gl = this.gl;
        this.preparingBuffers = false;
        if (!gl || this.lost) return;
        this.multisample ??= Multisample.create(gl);
        const size = largest();
        this.multisample?.prepare(gl, size.width, size.height);
        this.preparedFor = size;
        // A figure laid out meanwhile (mounted later, in idle time) may be larger still.
        this.prepareBuffers();
      });
    });
  }

  private initAhead(gl: WebGL2RenderingContext, c: Slot): void {
    this.sizeBufferFor(c, false);
    this.owner = c;
    try {
      resetState(gl, c.width, c.height);
      c.client.listener.init(gl);
      c.initialized = true;
      c.needsReshape = true;
      c.dirty = true;
    } catch (error) {
      c.failed = true;
      this.owner = null;
      this.release(c);
      c.client.fail(error);
    }
    this.owner = null;
  }

  private onNear(entries: IntersectionObserverEntry[]): void {
    for (const e of entries) {
      const c = this.byCanvas.get(e.target);
      if (c) c.near = e.isIntersecting;
    }
    this.request();
  }

  private onIntersect(entries: IntersectionObserverEntry[]): void {
    for (const e of entries) {
      const c = this.byCanvas.get(e.target);
      if (!c) continue;
      c.seen = true;
      c.visible = e.isIntersecting;
      if (c.visible) {
        c.visibleSince ??= performance.now();
        if (c.frames === 0 || c.client.playing) c.dirty = true;
      } else {
        c.lastTick = null;   // an animation off-screen stands still, without a jump on return
      }
    }
    this.request();
  }

  private onResize(entries: ResizeObserverEntry[]): void {
    for (const e of entries) {
      const c = this.byCanvas.get(e.target);
      if (!c) continue;
      const box = e.devicePixelContentBoxSize?.[0];
      this.setSize(c, box ? box.inlineSize : Math.round(e.contentRect.width * devicePixelRatio));
    }
    if (this.gl) this.prepareBuffers();
    this.request();
  }

  /** The drawing buffer size of `c` for a canvas `w` device pixels wide. */
  private setSize(c: Slot, w: number): void {
    // From the width and the demo's aspect, not from the layout, whose fractional heights
    // snap to different pixel counts at different places on the page.
    const h = Math.max(1, Math.round(w / c.client.aspect));
    if (w === c.width && h === c.height) return;
    // The canvas keeps its picture (stretched) until the frame at the new size replaces it:
    // setting its size now would blank it until then (fitCanvas).
    c.width = w;
    c.height = h;
    c.needsReshape = true;
    c.dirty = true;
  }

  /** The size of `c` from its layout now, before the ResizeObserver reports it. */
  private measure(c: Slot): void {
    const w = Math.round(c.client.canvas.getBoundingClientRect().width * devicePixelRatio);
    if (w > 0) this.setSize(c, w);
  }

  private onLost(): void {
    this.lost = true;
    this.losses++;
    if (this.raf) cancelAnimationFrame(this.raf);
    this.raf = 0;
    this.objects.clear();
    for (const k of Object.keys(this.counts) as Kind[]) this.counts[k] = 0;
    clearShaderCache(this.gl!);
    this.linkStarted.clear();
    this.linkedAhead.clear();
    this.usedByDemos.clear();
    this.multisample = undefined;
    this.preparedFor = { width: 0, height: 0 };
    for (const c of this.slots.values()) {
      c.owned.clear();
      c.uniforms.clear();
      c.initialized = false;
    }
  }

  private onRestored(): void {
    this.lost = false;
    this.restores++;
    for (const c of this.slots.values()) {
      c.dirty = true;
      c.lastTick = null;
    }
    this.request();
    for (const key of this.pairs.keys()) this.toLink.add(key);
    this.linkWhenIdle();
  }

  /** Sets <html data-ready="true"> in test mode once every visible demo has drawn (or failed). */
  checkReady(): void {
    if (!testMode || this.pendingMounts > 0) return;
    const settled = [...this.slots.values()].every((c) => c.failed || (c.seen && (!c.visible || c.frames > 0)));
    if (settled) document.documentElement.dataset.ready = 'true';
  }

  /** Wraps the context's create/delete/draw functions to count objects and draw calls. */
  private instrument(gl: WebGL2RenderingContext): void {
    const g = gl as unknown as Record<string, (...args: unknown[]) => unknown>;
    for (const [name, kind] of KINDS) {
      const create = g[`create${name}`]!.bind(gl);
      const remove = g[`delete${name}`]!.bind(gl);
      g[`create${name}`] = (...args: unknown[]) => {
        const o = create(...args);
        if (o && typeof o === 'object') {
          // Shaders belong to the page-wide cache of initShaders, not to the demo that compiled them first.
          const owner = kind === 'shaders' ? null : this.owner;
          this.objects.set(o, { kind, owner });
          owner?.owned.add(o);
          this.counts[kind]++;
        }
        return o;
      };
      g[`delete${name}`] = (o: unknown) => {
        const entry = o && typeof o === 'object' ? this.objects.get(o) : undefined;
        if (entry) {
          this.objects.delete(o as object);
          entry.owner?.owned.delete(o as object);
          this.counts[kind]--;
        }
        return remove(o);
      };
      this.deleters.set(kind, g[`delete${name}`] as (o: object) => void);
    }
    const useProgram = g.useProgram!.bind(gl);
    g.useProgram = (p: unknown) => {
      this.inUse = p as WebGLProgram | null;
      if (this.owner && p) this.usedByDemos.add(p as WebGLProgram);
      return useProgram(p);
    };
    const getLocation = g.getUniformLocation!.bind(gl);
    g.getUniformLocation = (p: unknown, name: unknown) => {
      const loc = getLocation(p, name);
      if (loc && typeof loc === 'object') this.uniformNames.set(loc, String(name));
      return loc;
    };
    const linkProgram = g.linkProgram!.bind(gl);
    g.linkProgram = (p: unknown) => {
      this.links++;
      return linkProgram(p);
    };
    for (const name of UNIFORM_SETTERS) {
      const set = g[name]?.bind(gl);
      if (!set) continue;
      g[name] = (loc: unknown, ...args: unknown[]) => {
        const owner = this.owner, program = this.inUse;
        if (owner && program && loc && typeof loc === 'object') {
          let values = owner.uniforms.get(program);
          if (!values) owner.uniforms.set(program, (values = new Map()));
          const copy = args.map((a) => (ArrayBuffer.isView(a) || Array.isArray(a) ? (a as Float32Array).slice() : a));
          values.set(this.uniformNames.get(loc) ?? loc, () => set(loc, ...copy));
          this.uniformsBy.set(program, owner);
        }
        return set(loc, ...args);
      };
    }
    for (const name of DRAWS) {
      const draw = g[name]!.bind(gl);
      g[name] = (...args: unknown[]) => {
        this.drawCalls++;
        return draw(...args);
      };
    }
  }
}

/**
 * Gives a canvas (a demo's, or the shared drawing buffer) this size, setting only what changes:
 * each assignment to width or height clears it and reallocates its buffer, also with the value
 * it has (SwiftShader: 10-270 ms for the shared one).
 */
function fitCanvas(canvas: OffscreenCanvas | HTMLCanvasElement, width: number, height: number): void {
  if (canvas.width !== width) canvas.width = width;
  if (canvas.height !== height) canvas.height = height;
}

/**
 * Whether the browser allows WebGL2 on a page canvas. Chromium with --disable-webgl (or a
 * blocklisted GPU) refuses it there but may still hand out an OffscreenCanvas context, so ask
 * a throw-away canvas and give its context back at once.
 */
function webgl2Enabled(): boolean {
  // 1 x 1 pixels and no buffers beyond colour: the default (300 x 150, antialiased, with depth)
  // took 17-68 ms of the page load in SwiftShader (Lighthouse's phone, kapitel/3).
  const canvas = document.createElement('canvas');
  canvas.width = canvas.height = 1;
  const probe = canvas.getContext('webgl2', { alpha: false, antialias: false, depth: false, stencil: false });
  probe?.getExtension('WEBGL_lose_context')?.loseContext();
  return probe !== null;
}

/**
 * The shared context: on an OffscreenCanvas where the browser has WebGL2 there, else (WebKitGTK,
 * Safari before 17, or `onElement`) on a <canvas> that never enters the document.
 */
function createSharedContext(onElement: boolean): { canvas: OffscreenCanvas | HTMLCanvasElement; gl: WebGL2RenderingContext } | null {
  // No antialiasing: still frames are multisampled by the host itself (multisample.ts).
  const attributes: WebGLContextAttributes = { alpha: false, antialias: false, preserveDrawingBuffer: false };
  if (!onElement && typeof OffscreenCanvas === 'function') {
    const canvas = new OffscreenCanvas(1, 1);
    let gl: WebGL2RenderingContext | null = null;
    try {
      gl = canvas.getContext('webgl2', attributes) as WebGL2RenderingContext | null;
    } catch {
      gl = null;      // an engine without WebGL on OffscreenCanvas may throw instead of answering null
    }
    if (gl) return { canvas, gl };
  }
  const canvas = document.createElement('canvas');
  canvas.width = canvas.height = 1;
  const gl = canvas.getContext('webgl2', attributes);
  return gl ? { canvas, gl } : null;
}

/** Chooses how frames reach the figures (see GlPath); test mode may force a path (`?glpath=`). */
async function choosePath(canvas: OffscreenCanvas | HTMLCanvasElement): Promise<GlPath> {
  await askCropsShow();
  return pathKnownFor(canvas)!;
}

let cropsShowAsked: Promise<boolean> | null = null;
let cropsShow: boolean | undefined;

/** The browser's answer to bitmapCropsShow, asked once per page. */
function askCropsShow(): Promise<boolean> {
  return (cropsShowAsked ??= bitmapCropsShow().then((answer) => (cropsShow = answer)));
}

/** choosePath's answer where it needs nothing more from the browser, else null. */
function pathKnownFor(canvas: OffscreenCanvas | HTMLCanvasElement): GlPath | null {
  if (canvas instanceof HTMLCanvasElement) return 'element+2d';
  if (forcedGlPath === 'offscreen+2d') return 'offscreen+2d';
  return cropsShow === undefined ? null : cropsShow ? 'offscreen+bitmap' : 'offscreen+2d';
}

/**
 * Whether a cropped ImageBitmap shows cropped on a 'bitmaprenderer' canvas: the lower row of a
 * red-over-blue 2 x 2 picture must come out blue. (Firefox 153 shows the uncropped source.)
 */
async function bitmapCropsShow(): Promise<boolean> {
  try {
    const red = [255, 0, 0, 255], blue = [0, 0, 255, 255];
    const pixels = new ImageData(new Uint8ClampedArray([...red, ...red, ...blue, ...blue]), 2, 2);
    const whole = await createImageBitmap(pixels);
    const lowerRow = await createImageBitmap(whole, 0, 1, 2, 1);
    whole.close();
    const shown = document.createElement('canvas');
    shown.width = 2;
    shown.height = 1;
    const renderer = shown.getContext('bitmaprenderer');
    if (!renderer) return false;
    renderer.transferFromImageBitmap(lowerRow);
    const reader = document.createElement('canvas');
    reader.width = 2;
    reader.height = 1;
    const read = reader.getContext('2d', { willReadFrequently: true });
    if (!read) return false;
    read.drawImage(shown, 0, 0);
    const [r, , b] = read.getImageData(0, 0, 1, 1).data;
    return b! > 128 && r! < 128;
  } catch {
    return false;     // whatever failed, the '2d' way works everywhere
  }
}

/**
 * The state every demo frame starts from: WebGL's defaults, viewport = the demo's part of the
 * shared buffer, nothing bound on any texture unit. A demo sets what it needs in display (clear
 * colour, depth test, blending, culling, line width, ...) every frame; nothing survives from one
 * frame to the next.
 */
export function resetState(gl: WebGL2RenderingContext, width: number, height: number): void {
  // The viewport is the demo's part (lower left) of the larger shared drawing buffer.
  gl.bindFramebuffer(gl.FRAMEBUFFER, null);
  gl.bindRenderbuffer(gl.RENDERBUFFER, null);
  gl.viewport(0, 0, width, height);
  gl.disable(gl.SCISSOR_TEST);
  gl.scissor(0, 0, width, height);
  gl.clearColor(0, 0, 0, 1);
  gl.clearDepth(1);
  gl.clearStencil(0);
  gl.colorMask(true, true, true, true);
  gl.depthMask(true);
  gl.disable(gl.DEPTH_TEST);
  gl.depthFunc(gl.LESS);
  gl.depthRange(0, 1);
  gl.disable(gl.BLEND);
  gl.blendFunc(gl.ONE, gl.ZERO);
  gl.blendEquation(gl.FUNC_ADD);
  gl.blendColor(0, 0, 0, 0);
  gl.disable(gl.CULL_FACE);
  gl.cullFace(gl.BACK);
  gl.frontFace(gl.CCW);
  gl.disable(gl.POLYGON_OFFSET_FILL);
  gl.polygonOffset(0, 0);
  gl.disable(gl.STENCIL_TEST);
  gl.stencilFunc(gl.ALWAYS, 0, 0xffffffff);
  gl.stencilOp(gl.KEEP, gl.KEEP, gl.KEEP);
  gl.stencilMask(0xffffffff);
  gl.disable(gl.SAMPLE_ALPHA_TO_COVERAGE);
  gl.disable(gl.SAMPLE_COVERAGE);
  gl.disable(gl.RASTERIZER_DISCARD);
  gl.enable(gl.DITHER);
  gl.lineWidth(1);
  gl.useProgram(null);
  gl.bindVertexArray(null);
  gl.bindBuffer(gl.ARRAY_BUFFER, null);
  gl.bindBuffer(gl.UNIFORM_BUFFER, null);
  gl.bindBuffer(gl.PIXEL_UNPACK_BUFFER, null);
  // The texture units a demo may have used: the first eight, far more than any demo binds.
  for (let unit = TEXTURE_UNITS_RESET - 1; unit >= 0; unit--) {
    gl.activeTexture(gl.TEXTURE0 + unit);
    gl.bindTexture(gl.TEXTURE_2D, null);
    gl.bindTexture(gl.TEXTURE_CUBE_MAP, null);
    gl.bindTexture(gl.TEXTURE_3D, null);
    gl.bindTexture(gl.TEXTURE_2D_ARRAY, null);
    gl.bindSampler(unit, null);
  }
  gl.pixelStorei(gl.UNPACK_FLIP_Y_WEBGL, false);
  gl.pixelStorei(gl.UNPACK_PREMULTIPLY_ALPHA_WEBGL, false);
  gl.pixelStorei(gl.UNPACK_ALIGNMENT, 4);
  gl.pixelStorei(gl.PACK_ALIGNMENT, 4);
}

/** Texture units resetState unbinds (WebGL2 guarantees at least 16 for fragment shaders). */
const TEXTURE_UNITS_RESET = 8;

/** The one host of this page. */
export const host = new Host();
