// Views: rectangles of the canvas (viewport + scissor, 6.3), two views side by side, a title in
// a view, and projections fitted to a view's proportions so that circles stay round.
//
// Sizes are device pixels, as `frame.width` / `frame.height` and `gl.viewport`; a Rect's
// (x, y) is its lower-left corner. "aspect" is width / height everywhere, as in DemoOptions.
import { Mat4, Vec3 } from '../math';
import type { Labels } from './labels';
import type { RGB } from './meshes';
import type { Transform } from './transform';

/** A rectangle of the canvas in device pixels, lower-left corner (x, y) as in gl.viewport. */
export interface Rect {
  readonly x: number;
  readonly y: number;
  readonly width: number;
  readonly height: number;
}

/** The size of a view: a Rect, a Frame or `{ width, height }`. */
export interface Size {
  readonly width: number;
  readonly height: number;
}

export interface ViewOptions {
  /** Clear the depth buffer too; default true. */
  depth?: boolean;
  /** Leave the scissor test on, so that drawing stays inside the view; default true. */
  clip?: boolean;
}

/**
 * Makes `r` the viewport and clears it in `background` (the scissor test keeps the clear inside
 * r). The scissor test stays on unless `clip: false`.
 */
export function beginView(gl: WebGL2RenderingContext, r: Rect, background: RGB, options: ViewOptions = {}): void {
  gl.viewport(r.x, r.y, r.width, r.height);
  gl.enable(gl.SCISSOR_TEST);
  gl.scissor(r.x, r.y, r.width, r.height);
  gl.clearColor(background[0], background[1], background[2], 1);
  gl.clear(options.depth === false ? gl.COLOR_BUFFER_BIT : gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
  if (options.clip === false) gl.disable(gl.SCISSOR_TEST);
}

/**
 * Two views side by side in a canvas of width x height, `gap` pixels apart: equally wide (the
 * right one takes the odd pixel), or the left one `leftWidth` wide and the right one the rest.
 */
export function sideBySide(width: number, height: number, gap = 4, leftWidth = Math.floor((width - gap) / 2)): [Rect, Rect] {
  return [{ x: 0, y: 0, width: leftWidth, height }, { x: leftWidth + gap, y: 0, width: width - leftWidth - gap, height }];
}

/** The largest rectangle of the given aspect (width / height) centred in `r` (letterbox). */
export function letterbox(r: Rect, aspect: number): Rect {
  const width = Math.min(r.width, Math.round(r.height * aspect));
  const height = Math.round(width / aspect);
  return { x: r.x + Math.floor((r.width - width) / 2), y: r.y + Math.floor((r.height - height) / 2), width, height };
}

/** A title in the upper left corner of the current viewport (placed in NDC with M = V = P = I, which it restores). */
export function viewTitle(gl: WebGL2RenderingContext, labels: Labels, transform: Transform, text: string): void {
  const [M, V, P] = [transform.getM(), transform.getV(), transform.getP()];
  const I = Mat4.identity();
  transform.setM(gl, I);
  transform.setV(gl, I);
  transform.setP(gl, I);
  // About 6 px from the left and 20 px from the top edge of the viewport.
  const [, , w, h] = gl.getParameter(gl.VIEWPORT) as Int32Array;
  const px = devicePixelRatio;
  labels.put(gl, transform, text, new Vec3(-1 + (12 * px) / w!, 1 - (40 * px) / h!, 0), { color: new Vec3(0.85, 0.85, 0.85) });
  transform.setM(gl, M);
  transform.setV(gl, V);
  transform.setP(gl, P);
}

/** The window [left, right] x [bottom, top] of a projection. */
export interface Bounds {
  readonly left: number;
  readonly right: number;
  readonly bottom: number;
  readonly top: number;
}

/**
 * What `half` of a fitted window measures: 'width': x runs from -half to half and y follows the
 * view's proportions; 'height': y from -half to half; 'shorter': the shorter side of the view
 * spans -half..half, the longer one more.
 */
export type Fit = 'width' | 'height' | 'shorter';

/** A window centred at (cx, cy) in the proportions of `view` (no distortion: circles stay round). */
export function fitWindow(view: Size, half: number, fit: Fit = 'width', cx = 0, cy = 0): Bounds {
  const portrait = view.height >= view.width;
  if (fit === 'width' || (fit === 'shorter' && portrait)) {
    const y = half * (view.height / view.width);
    return { left: cx - half, right: cx + half, bottom: cy - y, top: cy + y };
  }
  const x = (half * view.width) / view.height;
  return { left: cx - x, right: cx + x, bottom: cy - half, top: cy + half };
}

/** Mat4.ortho of the window fitWindow(view, half, fit) and the slab near..far. */
export function fitOrtho(view: Size, half: number, near: number, far: number, fit: Fit = 'width'): Mat4 {
  const b = fitWindow(view, half, fit);
  return Mat4.ortho(b.left, b.right, b.bottom, b.top, near, far);
}

/** Mat4.perspective of the window fitWindow(view, half, fit) at the near plane (a symmetric frustum). */
export function fitPerspective(view: Size, half: number, near: number, far: number, fit: Fit = 'width'): Mat4 {
  const b = fitWindow(view, half, fit);
  return Mat4.perspective(b.left, b.right, b.bottom, b.top, near, far);
}

/**
 * The 2D view of a plane figure: plane coordinates [-r, r] across the shorter side of a
 * width x height view, centred at (cx, cy). Returns the window and the inverse map pixel -> plane.
 */
export function planeView(width: number, height: number, r: number, cx = 0, cy = 0) {
  const bounds = fitWindow({ width, height }, r, 'shorter', cx, cy);
  return {
    ...bounds,
    /** Plane point under the CSS pixel (px, py) of a canvas whose CSS box is w x h. */
    toPlane(px: number, py: number, w: number, h: number): Vec3 {
      return new Vec3(bounds.left + (px / w) * (bounds.right - bounds.left), bounds.top - (py / h) * (bounds.top - bounds.bottom), 0);
    },
  };
}
