// Drawing helpers shared by the figures of chapters 3 and 4: straight lines, arrows (vectors),
// filled polygons and the coordinate grid, all put through one VertexArray, plus the mapping
// from a pointer position to plane coordinates for the 2D figures that can be dragged.
import { Mat3 as Mat3Class, type Mat3, Vec3 } from '../../math';
import { drawArrow as drawArrowMesh, type VertexArray } from '../../gl';

export type RGB = readonly [number, number, number];

/** The colours of the chapter: images of e1, e2, e3 red, green, blue as in the axes of chapter 1. */
export const COLORS = {
  e1: [1, 0.3, 0.3], e2: [0.3, 0.9, 0.3], e3: [0.4, 0.6, 1],
  grid: [0.16, 0.16, 0.16], gridImage: [0.42, 0.42, 0.42], image: [0.45, 0.7, 1], original: [0.6, 0.6, 0.6],
  point: [1, 1, 1], accent: [1, 0.7, 0.2], violet: [0.85, 0.5, 1], axis: [0.7, 0.7, 0.7],
} as const satisfies Record<string, RGB>;

/** `color` darkened (k < 1) or brightened (k > 1). */
export function shade(color: RGB, k: number): RGB {
  return [Math.min(1, color[0] * k), Math.min(1, color[1] * k), Math.min(1, color[2] * k)];
}

/** Puts `points` into the array and draws them as `mode` in one colour (alpha < 1: blend). */
export function drawPoints(gl: WebGL2RenderingContext, va: VertexArray, mode: GLenum, points: readonly Vec3[], color: RGB, alpha = 1): void {
  if (points.length === 0) return;
  va.rewindBuffer(gl);
  va.setColor(color[0], color[1], color[2], alpha);
  for (const p of points) va.putVertex(p.x, p.y, p.z);
  va.copyBuffer(gl);
  va.drawArrays(gl, mode);
}

/** The segment from a to b. */
export function drawLine(gl: WebGL2RenderingContext, va: VertexArray, a: Vec3, b: Vec3, color: RGB): void {
  drawPoints(gl, va, gl.LINES, [a, b], color);
}

/** A dashed segment from a to b (for helper lines, e.g. the parts of a decomposition). */
export function drawDashed(gl: WebGL2RenderingContext, va: VertexArray, a: Vec3, b: Vec3, color: RGB, dash = 0.1): void {
  const n = Math.max(1, Math.round(a.distance(b) / dash));
  const pts: Vec3[] = [];
  for (let k = 0; k < n; k += 2) pts.push(lerp(a, b, k / n), lerp(a, b, Math.min(1, (k + 1) / n)));
  drawPoints(gl, va, gl.LINES, pts, color);
}

/** The vector from `from` to `to` as an arrow: a line as shaft and the runtime's cone as head. */
export function drawArrow(gl: WebGL2RenderingContext, va: VertexArray, from: Vec3, to: Vec3, color: RGB, head = 0.18): void {
  const len = to.distance(from);
  if (len < 1e-9) return;
  const h = Math.min(head, 0.4 * len);
  va.setColor(color[0], color[1], color[2]);
  drawArrowMesh(gl, va, from, to, { headLength: h, headRadius: 0.35 * h, shaftRadius: 0, segments: 12 });
}

/** A point as a small filled square (2D) / octahedron (3D), visible from every side. */
export function drawDot(gl: WebGL2RenderingContext, va: VertexArray, p: Vec3, color: RGB, r = 0.06): void {
  const ax = [new Vec3(r, 0, 0), new Vec3(0, r, 0), new Vec3(0, 0, r)];
  const tri: Vec3[] = [];
  for (const sx of [1, -1]) for (const sy of [1, -1]) for (const sz of [1, -1]) {
    tri.push(p.add(ax[0]!.scale(sx)), p.add(ax[1]!.scale(sy)), p.add(ax[2]!.scale(sz)));
  }
  drawPoints(gl, va, gl.TRIANGLES, tri, color);
}

/** A filled convex polygon (triangle fan), translucent with alpha < 1. */
export function drawPolygon(gl: WebGL2RenderingContext, va: VertexArray, corners: readonly Vec3[], color: RGB, alpha = 1): void {
  if (corners.length < 3) return;
  const tri: Vec3[] = [];
  for (let k = 1; k + 1 < corners.length; k++) tri.push(corners[0]!, corners[k]!, corners[k + 1]!);
  drawPoints(gl, va, gl.TRIANGLES, tri, color, alpha);
}

/** The closed outline of a polygon. */
export function drawOutline(gl: WebGL2RenderingContext, va: VertexArray, corners: readonly Vec3[], color: RGB): void {
  drawPoints(gl, va, gl.LINE_LOOP, corners, color);
}

/** The circle with centre c in the plane spanned by the orthogonal vectors u, v of equal length (radius |u|). */
export function circlePoints(c: Vec3, u: Vec3, v: Vec3, fromDeg = 0, toDeg = 360, n = 72): Vec3[] {
  const pts: Vec3[] = [];
  for (let k = 0; k <= n; k++) {
    const t = ((fromDeg + ((toDeg - fromDeg) * k) / n) * Math.PI) / 180;
    pts.push(c.add(u.scale(Math.cos(t))).add(v.scale(Math.sin(t))));
  }
  return pts;
}

/** The lines x = k and y = k (k = -r..r) of the plane, mapped by the 2x2 part of A (an image of the grid). */
export function gridLines(A: Mat3, r: number): Vec3[] {
  const pts: Vec3[] = [];
  for (let k = -r; k <= r; k++) {
    pts.push(A.transform(new Vec3(k, -r, 0)), A.transform(new Vec3(k, r, 0)));
    pts.push(A.transform(new Vec3(-r, k, 0)), A.transform(new Vec3(r, k, 0)));
  }
  return pts;
}

/** The letter F as a closed outline in the unit square: not symmetric, so every reflection and turn shows. */
export const LETTER_F: readonly Vec3[] = [
  [0, 0], [0.25, 0], [0.25, 0.4], [0.65, 0.4], [0.65, 0.6], [0.25, 0.6], [0.25, 0.8], [0.8, 0.8], [0.8, 1], [0, 1],
].map(([x, y]) => new Vec3(x!, y!, 0));

/** The letter F as triangles (for a filled F), in the same coordinates as LETTER_F. */
export const LETTER_F_TRIANGLES: readonly Vec3[] = [
  [0, 0, 0.25, 0, 0.25, 1], [0, 0, 0.25, 1, 0, 1],             // stem
  [0.25, 0.8, 0.8, 0.8, 0.8, 1], [0.25, 0.8, 0.8, 1, 0.25, 1], // top bar
  [0.25, 0.4, 0.65, 0.4, 0.65, 0.6], [0.25, 0.4, 0.65, 0.6, 0.25, 0.6], // middle bar
].flatMap(([a, b, c, d, e, f]) => [new Vec3(a!, b!, 0), new Vec3(c!, d!, 0), new Vec3(e!, f!, 0)]);

/** Linear interpolation (1 - t) a + t b: the division point of 4.1. */
export function lerp(a: Vec3, b: Vec3, t: number): Vec3 {
  return a.scale(1 - t).add(b.scale(t));
}

/**
 * The 2D view of a figure: the plane coordinates [-r, r] in the shorter direction of the
 * canvas, centred at (cx, cy). Returns the ortho bounds and the inverse mapping pixel -> plane.
 */
export function planeView(width: number, height: number, r: number, cx = 0, cy = 0) {
  const ax = width >= height ? width / height : 1;
  const ay = width >= height ? 1 : height / width;
  const bounds = { left: cx - r * ax, right: cx + r * ax, bottom: cy - r * ay, top: cy + r * ay };
  return {
    ...bounds,
    /** Plane point under the CSS pixel (px, py) of a canvas whose CSS box is w x h. */
    toPlane(px: number, py: number, w: number, h: number): Vec3 {
      return new Vec3(bounds.left + (px / w) * (bounds.right - bounds.left), bounds.top - (py / h) * (bounds.top - bounds.bottom), 0);
    },
  };
}

/** A 2 x 2 matrix (rows) as the Mat3 that maps the plane z = 0 the same way and leaves z alone. */
export function embed2(m: readonly (readonly number[])[]): Mat3 {
  const [[a, b], [c, d]] = m as [[number, number], [number, number]];
  return Mat3Class.fromRows(a, b, 0, c, d, 0, 0, 0, 1);
}

/** The upper left 2 x 2 block of a Mat3, as rows. */
export function block2(m: Mat3): number[][] {
  return [[m.get(0, 0), m.get(0, 1)], [m.get(1, 0), m.get(1, 1)]];
}
