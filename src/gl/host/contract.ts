// What a demo and the page's GL host agree on: the notes' GLEventListener (1.8), the Frame it
// draws, and the Client, which is a demo as the host sees it.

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

/** A size in device pixels. */
export interface Size {
  readonly width: number;
  readonly height: number;
}
