// Small drawing helpers shared by the demos of chapters 5 and 6, on top of src/gl/shapes: coloured
// solids and lines, circles, and the split of one canvas into several views (viewport + scissor,
// 6.3) with a title in each.
import { Mat4, Vec3 } from '../../math';
import { drawAxes, drawBox, drawGrid, drawLines, drawViewingVolume, type Labels, type Transform, type VertexArray } from '../../gl';

export type RGB = readonly [number, number, number];

/** A solid axis-parallel box min..max in the colour c (lit when shading is on). */
export function box(gl: WebGL2RenderingContext, va: VertexArray, min: Vec3, max: Vec3, c: RGB): void {
  va.setColor(c[0], c[1], c[2]);
  drawBox(gl, va, min, max);
}

/** A cube of edge 2h around the centre p. */
export function cube(gl: WebGL2RenderingContext, va: VertexArray, p: Vec3, h: number, c: RGB): void {
  box(gl, va, p.subtract(new Vec3(h, h, h)), p.add(new Vec3(h, h, h)), c);
}

/** Line segments between consecutive pairs of points, in the colour c. */
export function segments(gl: WebGL2RenderingContext, va: VertexArray, points: readonly Vec3[], c: RGB): void {
  va.setColor(c[0], c[1], c[2]);
  drawLines(gl, va, points, gl.LINES);
}

/** A closed polyline through the points, in the colour c. */
export function loop(gl: WebGL2RenderingContext, va: VertexArray, points: readonly Vec3[], c: RGB): void {
  va.setColor(c[0], c[1], c[2]);
  drawLines(gl, va, points, gl.LINE_LOOP);
}

/** A circle of radius r about the centre c in the plane spanned by the unit vectors u and v. */
export function circle(gl: WebGL2RenderingContext, va: VertexArray, c: Vec3, u: Vec3, v: Vec3, r: number, color: RGB, n = 96): void {
  const pts: Vec3[] = [];
  for (let k = 0; k < n; k++) {
    const a = (2 * Math.PI * k) / n;
    pts.push(c.add(u.scale(r * Math.cos(a))).add(v.scale(r * Math.sin(a))));
  }
  loop(gl, va, pts, color);
}

/** A rectangle of the canvas in device pixels, lower-left corner (x, y) as in gl.viewport. */
export interface Rect {
  readonly x: number;
  readonly y: number;
  readonly width: number;
  readonly height: number;
}

/** Makes `r` the viewport, clears it in `background` and restricts drawing to it (scissor). */
export function beginView(gl: WebGL2RenderingContext, r: Rect, background: RGB): void {
  gl.viewport(r.x, r.y, r.width, r.height);
  gl.enable(gl.SCISSOR_TEST);
  gl.scissor(r.x, r.y, r.width, r.height);
  gl.clearColor(background[0], background[1], background[2], 1);
  gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
}

/** The largest rectangle of proportions `aspect` (width : height) centred in `r` (letterbox). */
export function fit(r: Rect, aspect: number): Rect {
  const width = Math.min(r.width, Math.round(r.height * aspect));
  const height = Math.round(width / aspect);
  return { x: r.x + Math.floor((r.width - width) / 2), y: r.y + Math.floor((r.height - height) / 2), width, height };
}

/** A title in the upper left corner of the current viewport (placed in NDC with M = V = P = I). */
export function title(gl: WebGL2RenderingContext, labels: Labels, transform: Transform, text: string): void {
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

/** Two views side by side: left (outside) and right (camera), gap pixels apart. */
export function splitTwo(width: number, height: number, gap = 4): [Rect, Rect] {
  const w = Math.floor((width - gap) / 2);
  return [{ x: 0, y: 0, width: w, height }, { x: w + gap, y: 0, width: width - w - gap, height }];
}

/** A symmetric perspective projection for a view of the given rectangle (no distortion). */
export function perspectiveFor(r: Rect, near = 0.5, far = 60, halfWidth = 0.3): Mat4 {
  const a = r.height / r.width;
  return Mat4.perspective(-halfWidth, halfWidth, -halfWidth * a, halfWidth * a, near, far);
}

/** The little town of the camera demos: a floor grid, the world axes and a few coloured houses. */
export function drawTown(gl: WebGL2RenderingContext, va: VertexArray, transform: Transform, labels?: Labels): void {
  transform.setShadingLevel(gl, 0);
  va.setColor(0.25, 0.27, 0.32);
  drawGrid(gl, va, 'xz', 6, 1);
  transform.setShadingLevel(gl, 1);
  drawAxes(gl, va, { length: 2.5, ...(labels ? { names: ['x', 'y', 'z'] as const, labels, transform } : {}) });
  const houses: [number, number, number, number, RGB][] = [
    [-3, -3, 1.2, 1.6, [0.9, 0.45, 0.3]], [2.5, -2, 1, 2.4, [0.35, 0.6, 0.95]],
    [-2.5, 2, 1.4, 1, [0.4, 0.8, 0.45]], [3, 3, 0.8, 1.2, [0.85, 0.8, 0.35]], [0, -5, 2, 0.8, [0.7, 0.5, 0.85]],
  ];
  for (const [x, z, s, h, c] of houses) box(gl, va, new Vec3(x - s / 2, 0, z - s / 2), new Vec3(x + s / 2, h, z + s / 2), c);
  transform.setShadingLevel(gl, 0);
}

/**
 * A camera seen from outside: its axes x', y', z' and a short piece of its viewing volume,
 * drawn in the Kamera-System given by its Lage-Matrix `camera` (= V⁻¹).
 */
export function drawCameraGlyph(gl: WebGL2RenderingContext, va: VertexArray, transform: Transform, camera: Mat4, labels?: Labels): void {
  transform.pushM();
  transform.multM(gl, camera);
  transform.setShadingLevel(gl, 1);
  drawAxes(gl, va, { length: 1.2, ...(labels ? { names: ['x′', 'y′', 'z′'] as const, labels, transform } : {}) });
  transform.setShadingLevel(gl, 0);
  va.setColor(1, 0.85, 0.2);
  drawViewingVolume(gl, va, Mat4.perspective(-0.3, 0.3, -0.225, 0.225, 0.5, 2.5));
  transform.popM(gl);
}
