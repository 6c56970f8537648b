// @vitest-environment happy-dom
// The shared GL host in a DOM without a browser, on the recording fake gl: resetState brings
// back every piece of state it claims to, a disposed demo's objects are deleted each by its own
// kind's delete, and a frame whose cut-out the browser refused neither leaves waiters hanging
// nor stays undrawn. The browser's parts (OffscreenCanvas, observers, createImageBitmap,
// animation frames) are stand-ins the test drives by hand.
import { afterEach, beforeEach, describe, expect, test, vi } from 'vitest';
import type { GLEventListener } from '../../../src/gl/host';
import { Browser, client, settle } from './browser';
import { FakeGL } from './fake-gl';

describe('resetState', () => {
  /** Sets every piece of state the fake models to something other than its default. */
  function disturb(f: FakeGL): void {
    const gl = f.gl;
    const obj = <T>(make: () => T) => make();
    gl.bindFramebuffer(gl.FRAMEBUFFER, obj(() => f.createFramebuffer()));
    gl.bindRenderbuffer(gl.RENDERBUFFER, obj(() => f.createRenderbuffer()));
    gl.viewport(5, 6, 7, 8);
    gl.scissor(1, 2, 3, 4);
    for (const cap of [gl.BLEND, gl.CULL_FACE, gl.DEPTH_TEST, gl.POLYGON_OFFSET_FILL, gl.RASTERIZER_DISCARD,
      gl.SAMPLE_ALPHA_TO_COVERAGE, gl.SAMPLE_COVERAGE, gl.SCISSOR_TEST, gl.STENCIL_TEST]) gl.enable(cap);
    gl.disable(gl.DITHER);
    gl.clearColor(0.1, 0.2, 0.3, 0.4);
    gl.clearDepth(0.5);
    gl.clearStencil(3);
    gl.colorMask(false, true, false, true);
    gl.depthMask(false);
    gl.depthFunc(gl.ALWAYS);
    gl.depthRange(0.2, 0.8);
    gl.blendFuncSeparate(gl.SRC_ALPHA, gl.ONE_MINUS_SRC_ALPHA, gl.ONE, gl.ONE);
    gl.blendEquationSeparate(gl.FUNC_SUBTRACT, gl.FUNC_ADD);
    gl.blendColor(0.5, 0.5, 0.5, 0.5);
    gl.cullFace(gl.FRONT);
    gl.frontFace(gl.CW);
    gl.polygonOffset(1, 2);
    gl.stencilFuncSeparate(gl.FRONT, gl.NEVER, 1, 0xff);
    gl.stencilFuncSeparate(gl.BACK, gl.LESS, 2, 0x0f);
    gl.stencilOpSeparate(gl.FRONT, gl.REPLACE, gl.INCR, gl.ZERO);
    gl.stencilOpSeparate(gl.BACK, gl.INCR, gl.REPLACE, gl.REPLACE);
    gl.stencilMaskSeparate(gl.FRONT, 0x0f);
    gl.stencilMaskSeparate(gl.BACK, 0xf0);
    gl.lineWidth(3);
    gl.useProgram(f.createProgram());
    gl.bindVertexArray(f.createVertexArray());
    for (const target of [gl.ARRAY_BUFFER, gl.UNIFORM_BUFFER, gl.PIXEL_UNPACK_BUFFER]) gl.bindBuffer(target, f.createBuffer());
    for (let unit = 0; unit < 8; unit++) {
      gl.activeTexture(gl.TEXTURE0 + unit);
      for (const target of [gl.TEXTURE_2D, gl.TEXTURE_CUBE_MAP, gl.TEXTURE_3D, gl.TEXTURE_2D_ARRAY]) gl.bindTexture(target, f.createTexture());
      gl.bindSampler(unit, f.createSampler());
    }
    gl.activeTexture(gl.TEXTURE0 + 5);
    gl.pixelStorei(gl.UNPACK_FLIP_Y_WEBGL, true);
    gl.pixelStorei(gl.UNPACK_PREMULTIPLY_ALPHA_WEBGL, true);
    gl.pixelStorei(gl.UNPACK_ALIGNMENT, 1);
    gl.pixelStorei(gl.PACK_ALIGNMENT, 2);
  }

  test('every piece of state it claims to reset is back at its default, the viewport is the demo\'s part', async () => {
    const { resetState } = await import('../../../src/gl/host');
    const f = new FakeGL();
    const defaults = FakeGL.defaultState();
    disturb(f);
    // Within the eight units resetState covers, every entry differs now (else the check below proves nothing).
    const covered = (key: string) => !/^(texture|sampler):(\d+)/.test(key) || Number(/:(\d+)/.exec(key)![1]) < 8;
    for (const [key, value] of defaults) if (covered(key)) expect(f.state.get(key), key).not.toEqual(value);
    resetState(f.gl, 640, 480);
    const expected = new Map(defaults);
    expected.set('viewport', [0, 0, 640, 480]);
    expected.set('scissor', [0, 0, 640, 480]);
    expected.set('clearColor', [0, 0, 0, 1]);       // opaque black: the demos' usual background
    expect(Object.fromEntries(f.state)).toEqual(Object.fromEntries(expected));
    expect(f.errors).toEqual([]);
  });
});

describe('the host', () => {
  let browser: Browser;
  let host: typeof import('../../../src/gl/host')['host'];

  beforeEach(async () => {
    vi.resetModules();
    browser = new Browser();
    browser.install();
    ({ host } = await import('../../../src/gl/host'));
    expect(host.context()).not.toBeNull();
    await settle();                        // the path is chosen (crops show: 'offscreen+bitmap')
    expect(host.path).toBe('offscreen+bitmap');
  });

  afterEach(() => {
    vi.unstubAllGlobals();
    vi.restoreAllMocks();
    document.body.replaceChildren();
  });

  test('release: a disposed demo\'s objects are deleted, each by the delete of its own kind, once', async () => {
    const gl = browser.fakes[0]!;
    const kinds = ['Buffer', 'Texture', 'Program', 'VertexArray', 'Framebuffer', 'Renderbuffer', 'Sampler', 'Query'] as const;
    let deletedByDemo: unknown = null;
    const demo = client({
      init(g) {
        const calls = g as unknown as Record<string, () => unknown>;
        for (const kind of kinds) calls[`create${kind}`]!();
        deletedByDemo = g.createBuffer();
        g.deleteBuffer(deletedByDemo as WebGLBuffer);   // the demo's own delete: not deleted again
        g.createShader(g.VERTEX_SHADER);                // shaders belong to the page's cache
      },
      display() {},
    });
    host.add(demo);
    browser.show(demo.canvas, 200);
    await browser.frames(2);
    expect(demo.frames).toBe(1);
    gl.clearLog();
    host.remove(demo);
    const deletes = gl.calls.filter((c) => c.name.startsWith('delete'));
    const made = gl.created.filter((o) => o.kind !== 'shader' && o !== deletedByDemo);
    expect(deletes.map((c) => c.name).sort()).toEqual(kinds.map((k) => `delete${k}`).sort());
    for (const c of deletes) expect(`delete${(c.args[0] as { kind: string }).kind}`.toLowerCase()).toBe(c.name.toLowerCase());
    expect(made.every((o) => o.deleted)).toBe(true);
    expect(gl.createdOf('shader')[0]!.deleted).toBe(false);
    expect(gl.errors).toEqual([]);
  });

  test('once the figures are laid out, the shared buffer grows to the largest in idle time, before any is drawn', async () => {
    const small = client({ init() {}, display() {} });
    const large = client({ init() {}, display() {} });
    host.add(small);
    host.add(large);
    browser.layout(small.canvas, 100);
    browser.layout(large.canvas, 300);
    const shared = browser.offscreens.find((o) => o.width <= 2)!;   // the context's canvas, not the path probe's
    expect([shared.width, shared.height]).toEqual([1, 1]);
    await settle();
    await settle();
    expect([shared.width, shared.height]).toEqual([300, 150]);      // aspect 2
    expect(small.frames + large.frames).toBe(0);
    expect(browser.fakes[0]!.errors).toEqual([]);
    // The first frame then finds it large enough: no resize falls into it.
    browser.show(small.canvas, 100);
    await browser.frames();
    expect(small.frames).toBe(1);
    expect([shared.width, shared.height]).toEqual([300, 150]);
  });

  test('a larger figure laid out later grows the buffer again in idle time, setting only what changes', async () => {
    const first = client({ init() {}, display() {} });
    host.add(first);
    browser.layout(first.canvas, 300);
    const shared = browser.offscreens.find((o) => o.width <= 2)!;
    await settle();
    await settle();
    expect([shared.width, shared.height]).toEqual([300, 150]);
    // Mounted afterwards (in idle time, far down the page): wider, so taller too.
    const later = client({ init() {}, display() {} });
    host.add(later);
    const widths: number[] = [];
    const heights: number[] = [];
    const proto = Object.getPrototypeOf(shared) as object;
    const size = (name: 'width' | 'height', log: number[]) => {
      const d = Object.getOwnPropertyDescriptor(proto, name) ?? Object.getOwnPropertyDescriptor(shared, name);
      let value = shared[name];
      Object.defineProperty(shared, name, {
        configurable: true,
        get: () => (d?.get ? d.get.call(shared) : value),
        set: (v: number) => { log.push(v); if (d?.set) d.set.call(shared, v); else value = v; },
      });
    };
    size('width', widths);
    size('height', heights);
    browser.layout(later.canvas, 400);
    await settle();
    await settle();
    expect([shared.width, shared.height]).toEqual([400, 200]);
    expect(widths).toEqual([400]);
    expect(heights).toEqual([200]);
    expect(first.frames + later.frames).toBe(0);
    browser.show(later.canvas, 400);
    await browser.frames();
    expect(later.frames).toBe(1);
    expect(widths).toEqual([400]);                 // its first frame resized nothing
    expect(browser.fakes[0]!.errors).toEqual([]);
  });

  test('a refused cut-out: the pass\'s waiters are released, and the demo draws again on the next pass', async () => {
    // Two demos of different widths share the buffer: the smaller one's frame is cut out of it.
    const wide = client({ init() {}, display() {} });
    const narrow = client({ init() {}, display() {} });
    for (const [c, w] of [[wide, 200], [narrow, 100]] as const) {
      host.add(c);
      browser.show(c.canvas, w);
    }
    browser.cropRefused = true;
    const waited = host.nextPass();
    let released = false;
    void waited.then(() => (released = true));
    await browser.frames();
    expect(released).toBe(true);
    expect(browser.crops).toBeGreaterThan(0);
    expect(wide.frames).toBe(1);
    expect(narrow.frames).toBe(0);                 // nothing shown, but not forgotten:
    expect(browser.frameCallbacks).toHaveLength(1);  // another pass is asked for
    browser.cropRefused = false;
    await browser.frames();
    expect(narrow.frames).toBe(1);
    expect(browser.shown.filter((s) => s.canvas === narrow.canvas).map((s) => s.width)).toEqual([100]);
    expect(narrow.failures).toEqual([]);
  });
});

describe('when the host sets up', () => {
  let browser: Browser;
  let host: typeof import('../../../src/gl/host')['host'];
  let quiet: () => void;

  beforeEach(async () => {
    vi.resetModules();
    browser = new Browser();
    browser.install();
    // The worker's verdict on the GPU process (warmup.ts), given by the test.
    const answered = new Promise<void>((resolve) => (quiet = resolve));
    vi.doMock('../../../src/gl/warmup', () => ({ gpuQuiet: () => answered, gpuWarmedUp: () => Promise.resolve() }));
    ({ host } = await import('../../../src/gl/host'));
  });

  afterEach(() => {
    vi.doUnmock('../../../src/gl/warmup');
    vi.unstubAllGlobals();
    vi.restoreAllMocks();
    document.body.replaceChildren();
  });

  test('a demo added creates no context; the first pass with a demo on the screen does, before the GPU process is quiet', async () => {
    const demo = client({ init() {}, display() {} });
    host.add(demo);
    browser.layout(demo.canvas, 200);
    await browser.frames(3);
    expect(browser.fakes).toHaveLength(0);
    browser.show(demo.canvas, 200);
    await browser.frames();
    expect(browser.fakes).toHaveLength(1);
    expect(demo.frames, 'the way frames reach the figure was asked when it was added: drawn in the same pass').toBe(1);
    expect(demo.told).toBe(0);
  });

  test('a demo near the screen sets up (context, init) only once the GPU process answers quickly, then before it is seen', async () => {
    let inits = 0;
    const demo = client({ init() { inits++; }, display() {} });
    host.add(demo);
    browser.near(demo.canvas, 200);
    await browser.frames(3);
    expect(browser.fakes).toHaveLength(0);
    expect(inits).toBe(0);
    quiet();
    await settle();
    await browser.frames(3);
    expect(browser.fakes).toHaveLength(1);
    expect(inits).toBe(1);
    expect(demo.frames).toBe(0);                  // set up ahead, not drawn: nobody sees it yet
    browser.show(demo.canvas, 200);
    await browser.frames();
    expect(demo.frames).toBe(1);
    expect(inits).toBe(1);
  });

  describe('linking the page\'s shader pairs ahead', () => {
    const VS = '#version 300 es\nvoid main() {}\n', FS = '#version 300 es\nprecision mediump float;\nout vec4 c;\nvoid main() { c = vec4(1); }\n';
    const OTHER_FS = FS.replace('vec4(1)', 'vec4(0)');
    let idle: (() => void)[];
    /** Runs the idle tasks due now; returns how many ran. */
    const runIdle = (): number => {
      const due = idle;
      idle = [];
      for (const task of due) task();
      return due.length;
    };
    beforeEach(() => {
      idle = [];
      vi.stubGlobal('requestIdleCallback', (task: (deadline: { timeRemaining(): number }) => void) => idle.push(() => task({ timeRemaining: () => 50 })));
    });

    test('once the GPU process is quiet, in idle tasks: the WebGL2 probe in one, the context and every pair started in the next, then each asked after in one of its own; the demo\'s first frame links nothing', async () => {
      const { initShaders } = await import('../../../src/gl/shaders');
      host.linkAhead([[VS, FS], [VS, OTHER_FS], [VS, FS]]);
      expect(runIdle(), 'nothing before the GPU process is quiet').toBe(0);
      expect(browser.fakes).toHaveLength(0);
      quiet();
      await settle();
      expect(runIdle()).toBe(1);
      expect(browser.fakes, 'the first task only asks whether the page may have WebGL2').toHaveLength(0);
      expect(runIdle()).toBe(1);
      const gl = browser.fakes.find((f) => f.callsOf('linkProgram').length > 0)!;
      expect(gl.callsOf('linkProgram'), 'two distinct pairs').toHaveLength(2);
      expect(gl.callsOf('flush')).toHaveLength(1);
      expect(gl.callsOf('getProgramParameter'), 'not asked in the task that started them: that would wait for the link').toHaveLength(0);
      expect(host.linkAheadState().pending).toBe(2);
      expect(runIdle()).toBe(1);
      expect(gl.callsOf('getProgramParameter')).toHaveLength(1);
      expect(runIdle()).toBe(1);
      expect(gl.callsOf('getProgramParameter')).toHaveLength(2);
      expect(runIdle(), 'done').toBe(0);
      expect(host.linkAheadState()).toEqual({ pending: 0, unused: 2, unnamed: 0 });

      gl.clearLog();
      const demo = client({
        init(g) { this.program = initShaders(g, VS, FS); },
        display(g) { g.useProgram(this.program!); },
      } as GLEventListener & { program?: WebGLProgram });
      host.add(demo);
      browser.show(demo.canvas, 200);
      await browser.frames();
      expect(demo.frames).toBe(1);
      expect(gl.callsOf('linkProgram')).toHaveLength(0);
      expect(gl.callsOf('getProgramParameter')).toHaveLength(0);
      expect(host.linkAheadState(), 'the other pair: no demo has drawn with it').toEqual({ pending: 0, unused: 1, unnamed: 0 });
    });

    test('a pair that does not compile is left to the demo, whose init shows the driver\'s message', async () => {
      const { initShaders, ShaderError } = await import('../../../src/gl/shaders');
      host.context();
      browser.fakes[0]!.failCompileOn = 'broken';
      browser.fakes[0]!.compileLog = "ERROR: 0:1: 'broken' : syntax error";
      quiet();
      host.linkAhead([[VS, 'broken']]);
      await settle();
      expect(runIdle()).toBe(1);                  // started
      expect(() => runIdle()).not.toThrow();      // asked: it failed
      expect(host.linkAheadState()).toEqual({ pending: 0, unused: 0, unnamed: 0 });
      const demo = client({ init(g) { initShaders(g, VS, 'broken'); }, display() {} });
      host.add(demo);
      browser.show(demo.canvas, 200);
      await browser.frames();
      expect(demo.failures).toHaveLength(1);
      expect(demo.failures[0]).toBeInstanceOf(ShaderError);
      expect(String(demo.failures[0])).toContain("'broken' : syntax error");
    });

    test('after a context loss the pairs are linked again once it is back', async () => {
      quiet();
      host.linkAhead([[VS, FS]]);
      await settle();
      while (runIdle() > 0) { /* start, ask */ }
      const gl = browser.fakes[0]!;
      const canvas = browser.offscreens.at(-1) as unknown as EventTarget;
      expect(gl.callsOf('linkProgram')).toHaveLength(1);
      canvas.dispatchEvent(new Event('webglcontextlost', { cancelable: true }));
      expect(runIdle()).toBe(0);
      canvas.dispatchEvent(new Event('webglcontextrestored'));
      while (runIdle() > 0) { /* start, ask */ }
      expect(gl.callsOf('linkProgram')).toHaveLength(2);
      expect(host.linkAheadState().pending).toBe(0);
    });
  });

  test('without WebGL2 every demo is told and let go, also one added afterwards; nothing is drawn', async () => {
    browser.webgl2 = false;
    const shown = client({ init() {}, display() {} });
    const far = client({ init() {}, display() {} });
    host.add(shown);
    host.add(far);
    browser.show(shown.canvas, 200);
    await browser.frames(2);
    expect([shown.told, far.told]).toEqual([1, 1]);
    expect(host.stats()).toEqual([]);
    const later = client({ init() {}, display() {} });
    host.add(later);
    expect(later.told).toBe(1);
    await browser.frames(2);
    expect(shown.frames + far.frames + later.frames).toBe(0);
    expect([shown.told, far.told]).toEqual([1, 1]);
  });
});
