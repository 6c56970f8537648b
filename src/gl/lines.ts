// Lines a reader can see: WebGL draws gl.LINES one device pixel wide, whatever the canvas size,
// so a line that must stand out is drawn as a band of two triangles per segment that faces the
// camera, with its width given in CSS pixels. The same for flat arrows, dots and rings.
//
// All of them need to know where the screen is: `ScreenFacing` holds the camera's right, up and
// backward directions in the current Objekt-System and the length of one CSS pixel there (an
// orthographic view has one length everywhere; `screenFacing(V·M, pixel)` builds it). Like the
// shapes of shapes.ts each call rewinds the VertexArray, puts the vertices, copies and draws at
// once, in the array's current colour (`vArray.setColor` first); the triangles carry no normals
// of their own, so draw them with shading level 0.
import { type Mat4, Vec3 } from '../math';
import { drawLines } from './shapes';
import type { VertexArray } from './vertex-array';

/** The camera as seen from the Objekt-System the lines are drawn in. */
export interface ScreenFacing {
  /** Unit vector pointing right on the screen. */
  readonly right: Vec3;
  /** Unit vector pointing up on the screen. */
  readonly up: Vec3;
  /** Unit vector pointing from the screen towards the viewer. */
  readonly back: Vec3;
  /** Length of one CSS pixel of the canvas, in the units of the Objekt-System. */
  readonly pixel: number;
}

/**
 * The facing of an orthographic view: the first three rows of V (or V·M, a rotation and a
 * translation) are the camera's axes in that system, and one CSS pixel is (right − left) of
 * the projection divided by the canvas' CSS width.
 */
export function screenFacing(V: Mat4, pixel: number): ScreenFacing {
  const row = (r: number) => new Vec3(V.get(r, 0), V.get(r, 1), V.get(r, 2));
  return { right: row(0), up: row(1), back: row(2), pixel };
}

// ------------------------------------------------------------------ pure builders

/** The triangles (three corners each) of a polyline as a band `widthPx` wide facing the camera. */
export function bandTriangles(points: readonly Vec3[], facing: ScreenFacing, widthPx = 3): Vec3[] {
  const w = (widthPx / 2) * facing.pixel;
  const corners: Vec3[] = [];
  for (let i = 0; i + 1 < points.length; i++) {
    const p = points[i]!, q = points[i + 1]!;
    let side = q.subtract(p).cross(facing.back);
    if (side.length() < 1e-9) side = facing.right;     // a segment seen end-on: any side will do
    const s = side.normalize().scale(w);
    corners.push(p.add(s), p.subtract(s), q.add(s), q.add(s), p.subtract(s), q.subtract(s));
  }
  return corners;
}

/** The dashes of AB as pairs of end points (for gl.LINES): `dashPx` long, gaps as long, the first at A. */
export function dashSegments(A: Vec3, B: Vec3, facing: ScreenFacing, dashPx = 8): Vec3[] {
  const d = B.subtract(A);
  const n = Math.max(1, Math.round(d.length() / (dashPx * facing.pixel)));
  const points: Vec3[] = [];
  for (let i = 0; i < n; i += 2) points.push(A.add(d.scale(i / n)), A.add(d.scale(Math.min(1, (i + 1) / n))));
  return points;
}

/** The point at angle t (radians) on the circle of radius r about p in the screen plane. */
function onScreenCircle(p: Vec3, facing: ScreenFacing, r: number, t: number): Vec3 {
  return p.add(facing.right.scale(r * Math.cos(t))).add(facing.up.scale(r * Math.sin(t)));
}

/** A disc of `radiusPx` about p facing the camera: a fan of 20 triangles. */
export function discTriangles(p: Vec3, facing: ScreenFacing, radiusPx = 5): Vec3[] {
  const r = radiusPx * facing.pixel;
  const corners: Vec3[] = [];
  const n = 20;
  for (let i = 0; i < n; i++) {
    corners.push(p, onScreenCircle(p, facing, r, (2 * Math.PI * i) / n), onScreenCircle(p, facing, r, (2 * Math.PI * (i + 1)) / n));
  }
  return corners;
}

/**
 * A flat arrow from A to B: the shaft (from A to the head's base) and the head triangle (tip B,
 * at most 14 CSS pixels long, 45 % of the arrow, 0.84 times as wide as long), facing the camera.
 * Null for a zero arrow.
 */
export function flatArrowParts(A: Vec3, B: Vec3, facing: ScreenFacing): { shaft: [Vec3, Vec3]; head: [Vec3, Vec3, Vec3] } | null {
  const d = B.subtract(A);
  const len = d.length();
  if (len < 1e-9) return null;
  const headLen = Math.min(len * 0.45, 14 * facing.pixel);
  const dir = d.scale(1 / len);
  let side = dir.cross(facing.back);
  if (side.length() < 1e-6) side = facing.right;
  side = side.normalize();
  const base = B.subtract(dir.scale(headLen));
  const hw = headLen * 0.42;
  return { shaft: [A, base], head: [B, base.add(side.scale(hw)), base.subtract(side.scale(hw))] };
}

// ------------------------------------------------------------------ drawing

/** A polyline as a band `widthPx` CSS pixels wide, facing the camera (corners not mitred). */
export function drawThickLine(gl: WebGL2RenderingContext, vArray: VertexArray, points: readonly Vec3[], facing: ScreenFacing, widthPx = 3): void {
  drawLines(gl, vArray, bandTriangles(points, facing, widthPx), gl.TRIANGLES, 'drawThickLine');
}

/** The segment AB dashed: one-pixel lines `dashPx` CSS pixels long with gaps as long. */
export function drawDashedLine(gl: WebGL2RenderingContext, vArray: VertexArray, A: Vec3, B: Vec3, facing: ScreenFacing, dashPx = 8): void {
  drawLines(gl, vArray, dashSegments(A, B, facing, dashPx), gl.LINES, 'drawDashedLine');
}

/** A flat arrow from A to B, `widthPx` wide with a triangular head (see flatArrowParts); a zero arrow is a dot. */
export function drawFlatArrow(gl: WebGL2RenderingContext, vArray: VertexArray, A: Vec3, B: Vec3, facing: ScreenFacing, widthPx = 3): void {
  const parts = flatArrowParts(A, B, facing);
  if (!parts) {
    drawDisc(gl, vArray, A, facing, widthPx);
    return;
  }
  drawThickLine(gl, vArray, parts.shaft, facing, widthPx);
  drawLines(gl, vArray, parts.head, gl.TRIANGLES, 'drawFlatArrow');
}

/** A round dot of `radiusPx` CSS pixels at p, facing the camera. */
export function drawDisc(gl: WebGL2RenderingContext, vArray: VertexArray, p: Vec3, facing: ScreenFacing, radiusPx = 5): void {
  drawLines(gl, vArray, discTriangles(p, facing, radiusPx), gl.TRIANGLES, 'drawDisc');
}

/** A ring of `radiusPx` CSS pixels around p, `widthPx` wide, facing the camera: the mark of a draggable point. */
export function drawRing(gl: WebGL2RenderingContext, vArray: VertexArray, p: Vec3, facing: ScreenFacing, radiusPx = 8, widthPx = 1.5): void {
  const r = radiusPx * facing.pixel;
  const points: Vec3[] = [];
  for (let i = 0; i <= 32; i++) points.push(onScreenCircle(p, facing, r, (2 * Math.PI * i) / 32));
  drawThickLine(gl, vArray, points, facing, widthPx);
}
