// From a pointer on a demo's canvas to coordinates in its picture, and points the reader drags.
//
// The way back through the pipeline, written once:
//   client position (PointerEvent, Touch) -> CSS pixel on the canvas (from the top left)
//   -> device pixel (from the bottom left, as gl.viewport counts) -> NDC of the view's viewport
//   -> coordinates of the view through the inverse of its matrix (P·V, or P·V·M).
// A view is what a demo set for one picture: the matrix that takes its coordinates to clip
// coordinates and the viewport rectangle (default the whole canvas). Demos whose picture is
// split into several viewports describe the one that holds the handles.
//
// `PointerHandles` turns points of a view into handles: a press within a few pixels grabs the
// nearest one, and dragging moves it in the plane through it parallel to the screen (for an
// orthographic top view or a 2D figure: its plane). On a touch screen a touch that lands on a
// handle keeps the page from scrolling, every other touch is left to the page and to dragOrbit.
import { Mat4, Vec3, Vec4 } from '../math';

/** A position in client coordinates: a PointerEvent, a MouseEvent or a Touch. */
export interface ClientPoint {
  readonly clientX: number;
  readonly clientY: number;
}

/** A rectangle in device pixels, x and y from the bottom left (the arguments of gl.viewport). */
export interface ViewportRect {
  readonly x: number;
  readonly y: number;
  readonly width: number;
  readonly height: number;
}

/** What a picture is seen through: its matrix (coordinates -> clip) and its viewport. */
export interface View {
  /** P·V (or P·V·M): the coordinates the handles live in, to clip coordinates. */
  readonly matrix: Mat4;
  /** The viewport in device pixels; default the whole canvas. */
  readonly viewport?: ViewportRect;
}

/** The CSS pixel of the canvas under a client position, from its top left corner. */
export function canvasPoint(canvas: HTMLCanvasElement, p: ClientPoint): { x: number; y: number } {
  const r = canvas.getBoundingClientRect();
  return { x: p.clientX - r.left, y: p.clientY - r.top };
}

/**
 * Normalised device coordinates (-1..1 inside the viewport) of a client position. The canvas
 * shows its `width x height` device pixels stretched over its CSS box, so CSS pixels are scaled
 * to device pixels first and the y-axis is turned to point up, as in gl.viewport.
 */
export function ndcAt(canvas: HTMLCanvasElement, p: ClientPoint, viewport?: ViewportRect): { x: number; y: number } {
  const r = canvas.getBoundingClientRect();
  const w = canvas.width || r.width, h = canvas.height || r.height;
  const sx = ((p.clientX - r.left) / (r.width || 1)) * w;          // device pixel, from the left
  const sy = (1 - (p.clientY - r.top) / (r.height || 1)) * h;      // device pixel, from the bottom
  const v = viewport ?? { x: 0, y: 0, width: w, height: h };
  return { x: (2 * (sx - v.x)) / v.width - 1, y: (2 * (sy - v.y)) / v.height - 1 };
}

/** The NDC point inside the viewport (the picture), borders included. */
export function insideNdc(ndc: { x: number; y: number }): boolean {
  return Math.abs(ndc.x) <= 1 && Math.abs(ndc.y) <= 1;
}

/** The point of the view whose NDC are (x, y, z): matrix⁻¹ · (x, y, z, 1), divided by w. */
export function unproject(matrix: Mat4, x: number, y: number, z = 0, inverse = matrix.inverse()): Vec3 {
  const q = inverse.transform(new Vec4(x, y, z, 1));
  return new Vec3(q.x / q.w, q.y / q.w, q.z / q.w);
}

/** NDC (x, y, z) of a point of the view: matrix · (p, 1), divided by w. */
export function projectToNdc(matrix: Mat4, p: Vec3): Vec3 {
  const q = matrix.transform(new Vec4(p.x, p.y, p.z, 1));
  return new Vec3(q.x / q.w, q.y / q.w, q.z / q.w);
}

/**
 * The point of the view under a client position, at NDC depth z (default 0, the middle of the
 * viewing volume; for an orthographic 2D view every depth gives the same x and y).
 */
export function viewPointAt(canvas: HTMLCanvasElement, p: ClientPoint, view: View, z = 0): Vec3 {
  const ndc = ndcAt(canvas, p, view.viewport);
  return unproject(view.matrix, ndc.x, ndc.y, z);
}

/** The CSS pixel of the canvas where a point of the view is drawn. */
export function canvasPointOf(canvas: HTMLCanvasElement, view: View, p: Vec3): { x: number; y: number } {
  const ndc = projectToNdc(view.matrix, p);
  const w = canvas.width || canvas.clientWidth, h = canvas.height || canvas.clientHeight;
  const v = view.viewport ?? { x: 0, y: 0, width: w, height: h };
  const sx = v.x + ((ndc.x + 1) / 2) * v.width, sy = v.y + ((ndc.y + 1) / 2) * v.height;
  return { x: (sx / (w || 1)) * canvas.clientWidth, y: (1 - sy / (h || 1)) * canvas.clientHeight };
}

// ------------------------------------------------------------------ handles

/** One draggable point: where it is, and what happens when the reader moves it. */
export interface HandleOptions {
  /** Its position now, in the coordinates of the view. */
  get(): Vec3;
  /** Its new position while dragged (snap or constrain it here). */
  set(p: Vec3): void;
  /**
   * A mouse or pen press anywhere inside the view (not on another handle) grabs this handle and
   * puts it under the pointer; it follows while the pointer stays inside the view. Touches must
   * still hit it, so that a swipe elsewhere scrolls the page.
   */
  anywhere?: boolean;
}

export interface PointerHandlesOptions {
  /** The view the handles are seen in, read at every pointer event: update it in display. */
  view(): View;
  /**
   * How close a press must be: `{ px }` CSS pixels (default 18) or `{ units }` in the
   * coordinates of the view (for a plane figure whose handles are "within 0.5 of the tip").
   */
  radius?: { px: number } | { units: number };
  /**
   * 'relative' (default): the handle keeps its offset to the pointer and moves by as much as the
   * pointer does; 'absolute': the handle jumps under the pointer.
   */
  drag?: 'relative' | 'absolute';
  /** The pointer moves over the canvas without dragging (null: it left the canvas). */
  onHover?(p: ClientPoint | null): void;
}

/**
 * Draggable points of one demo. `handles.add({ get, set })` for each point; `handles.hit(e)`
 * says which handle lies under a pointer. A press that grabs a handle calls preventDefault, so
 * `demo.dragOrbit` leaves it alone: on a 3D figure a press beside the points orbits.
 */
export class PointerHandles {
  private readonly list: HandleOptions[] = [];
  private grabbed: { handle: HandleOptions; start: Vec3; from: ClientPoint; depth: number; pointerId: number } | null = null;

  /** @param demo - the demo (anything with the canvas the handles are on) */
  constructor(private readonly demo: { readonly canvas: HTMLCanvasElement }, private readonly options: PointerHandlesOptions) {
    const canvas = demo.canvas;
    // Capture phase: at the canvas this runs before dragOrbit's listener, whatever the order of set-up.
    canvas.addEventListener('pointerdown', (e) => this.press(e), { capture: true });
    canvas.addEventListener('pointermove', (e) => this.move(e));
    const end = (e: PointerEvent) => {
      if (this.grabbed?.pointerId === e.pointerId) this.grabbed = null;
    };
    canvas.addEventListener('pointerup', end);
    canvas.addEventListener('pointercancel', end);
    canvas.addEventListener('pointerleave', () => this.options.onHover?.(null));
    // A finger on a handle drags it; without this the page would scroll (touch-action: pan-y).
    canvas.addEventListener('touchstart', (e) => {
      const t = e.touches.length === 1 ? e.touches[0] : undefined;
      if (t && this.hit(t, 'touch')) e.preventDefault();
    }, { passive: false });
  }

  /** A draggable point; the canvas shows the grab cursor. */
  add(handle: HandleOptions): HandleOptions {
    this.list.push(handle);
    this.demo.canvas.classList.add('demo-draggable');
    return handle;
  }

  /** A handle is being dragged. */
  get dragging(): boolean {
    return this.grabbed !== null;
  }

  /**
   * The handle under a client position: the nearest within the radius, the first of equally
   * near ones; else, for a mouse or pen, a handle marked `anywhere` when the position is inside the view.
   */
  hit(p: ClientPoint, pointerType = 'mouse'): HandleOptions | null {
    const canvas = this.demo.canvas;
    const view = this.options.view();
    const radius = this.options.radius ?? { px: 18 };
    const finger = pointerType === 'touch' ? 1.5 : 1;    // a fingertip covers more than a mouse pointer
    const limit = finger * ('px' in radius ? radius.px : radius.units);
    const at = 'px' in radius ? canvasPoint(canvas, p) : null;
    const here = 'px' in radius ? null : viewPointAt(canvas, p, view);
    let best: HandleOptions | null = null;
    let bestDist = Infinity;
    for (const h of this.list) {
      const d = at ? pixelDistance(canvasPointOf(canvas, view, h.get()), at) : h.get().distance(here!);
      if (d <= limit && d < bestDist) {
        best = h;
        bestDist = d;
      }
    }
    if (best || pointerType === 'touch') return best;
    return this.inside(p, view) ? this.list.find((h) => h.anywhere) ?? null : null;
  }

  private inside(p: ClientPoint, view: View): boolean {
    return insideNdc(ndcAt(this.demo.canvas, p, view.viewport));
  }

  private press(e: PointerEvent): void {
    if (this.grabbed && e.pointerType === 'touch' && e.pointerId !== this.grabbed.pointerId) return;   // a second finger
    this.grabbed = null;
    const handle = this.hit(e, e.pointerType);
    if (!handle) return;
    const view = this.options.view();
    const start = handle.get();
    this.grabbed = { handle, start, from: { clientX: e.clientX, clientY: e.clientY }, depth: projectToNdc(view.matrix, start).z, pointerId: e.pointerId };
    this.demo.canvas.setPointerCapture?.(e.pointerId);
    this.demo.canvas.focus({ preventScroll: true });
    e.preventDefault();
    if (handle.anywhere) this.follow(e);
  }

  private move(e: PointerEvent): void {
    if (!this.grabbed) {
      if (e.buttons !== 0) return;             // an orbit drag, or a finger: no hovering
      this.demo.canvas.style.cursor = this.hit(e) ? 'move' : '';
      this.options.onHover?.(e);
      return;
    }
    if (e.pointerId === this.grabbed.pointerId) this.follow(e);
  }

  /** Moves the grabbed handle for the pointer at `p`, in the screen-parallel plane through its start. */
  private follow(p: ClientPoint): void {
    const g = this.grabbed!;
    const view = this.options.view();
    if (g.handle.anywhere && !this.inside(p, view)) return;   // it stays where the pointer left the view
    const inverse = view.matrix.inverse();
    const at = (q: ClientPoint) => {
      const ndc = ndcAt(this.demo.canvas, q, view.viewport);
      return unproject(view.matrix, ndc.x, ndc.y, g.depth, inverse);
    };
    const absolute = g.handle.anywhere || this.options.drag === 'absolute';
    g.handle.set(absolute ? at(p) : g.start.add(at(p).subtract(at(g.from))));
  }
}

function pixelDistance(a: { x: number; y: number }, b: { x: number; y: number }): number {
  return Math.hypot(a.x - b.x, a.y - b.y);
}
