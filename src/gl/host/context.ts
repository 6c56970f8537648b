// The page's one WebGL2 context. Browsers keep only a few live contexts per page (Chromium: 16)
// and a chapter has more figures than that, so every demo draws with this one: on an
// OffscreenCanvas where the browser offers WebGL2 there, else on a <canvas> that never enters the
// document (WebKitGTK, Safari before 17). It is made on first use, after asking whether the
// page may have WebGL2 at all, and it tells when it is lost and when it is back.

export type ContextCanvas = OffscreenCanvas | HTMLCanvasElement;

export interface ContextEvents {
  /** The context was made (once). */
  created(gl: WebGL2RenderingContext, canvas: ContextCanvas): void;
  /** The browser has no WebGL2 for this page (once, instead of created). */
  unavailable(): void;
  lost(): void;
  restored(): void;
}

export class SharedContext {
  canvas: ContextCanvas | null = null;
  gl: WebGL2RenderingContext | null = null;
  /** The browser refused WebGL2: no context will be made. */
  unavailable = false;
  lost = false;
  /** How often the context was lost and came back (a WEBGL_lose_context call or a GPU-process crash). */
  losses = 0;
  restores = 0;
  contextsCreated = 0;
  /** The browser's answer to webgl2Enabled, asked once; undefined until then. */
  private webgl2: boolean | undefined;

  /** @param onElement - make it on a <canvas> even where an OffscreenCanvas could have it (a forced path) */
  constructor(private readonly events: ContextEvents, private readonly onElement: boolean) {}

  /** Whether the page may have WebGL2 has been asked (the probe waits for the GPU process: it may get a task of its own). */
  get probed(): boolean {
    return this.webgl2 !== undefined;
  }

  /** Asks whether the page may have WebGL2, once. */
  probe(): boolean {
    return (this.webgl2 ??= webgl2Enabled());
  }

  /** The context, made on first use; null when the browser has no WebGL2. */
  get(): WebGL2RenderingContext | null {
    if (this.gl || this.unavailable) return this.gl;
    const found = this.probe() ? createSharedContext(this.onElement) : null;
    if (!found) {
      this.unavailable = true;
      this.events.unavailable();
      return null;
    }
    const { canvas, gl } = found;
    this.canvas = canvas;
    this.gl = gl;
    this.contextsCreated++;
    canvas.addEventListener('webglcontextlost', (e) => {
      e.preventDefault();     // tells the browser we want the context back
      this.lost = true;
      this.losses++;
      this.events.lost();
    });
    canvas.addEventListener('webglcontextrestored', () => {
      this.lost = false;
      this.restores++;
      this.events.restored();
    });
    this.events.created(gl, canvas);
    return gl;
  }

  /** The context when it exists and is not lost, without making it. */
  usable(): WebGL2RenderingContext | null {
    return this.lost ? null : this.gl;
  }
}

/**
 * Whether the browser allows WebGL2 on a page canvas. Chromium with --disable-webgl (or a
 * blocklisted GPU) refuses it there but may still hand out an OffscreenCanvas context, so ask
 * a throw-away canvas and give its context back at once.
 */
function webgl2Enabled(): boolean {
  // 1 x 1 pixels and no buffers beyond colour: the default (300 x 150, antialiased, with depth)
  // costs SwiftShader far more while the page loads (bench/RESULTS.md, 2026-12-22).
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
function createSharedContext(onElement: boolean): { canvas: ContextCanvas; gl: WebGL2RenderingContext } | null {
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
