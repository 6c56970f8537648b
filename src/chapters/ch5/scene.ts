// Drawing pieces shared by the demos of chapters 5 and 6: boxes, line sets, a floor grid and
// the split of one canvas into several views (viewport + scissor, 6.3).
import { type Mat4, Vec3 } from '../../math';
import type { VertexArray } from '../../gl';

export type RGBA = readonly [number, number, number, number?];

/** A solid axis-parallel box from corner `min` to corner `max`, with outward normals for lighting. */
export function drawBox(gl: WebGL2RenderingContext, va: VertexArray, min: Vec3, max: Vec3, color: RGBA): void {
  const [x0, y0, z0, x1, y1, z1] = [min.x, min.y, min.z, max.x, max.y, max.z];
  const faces: [number[], number[][]][] = [
    [[1, 0, 0], [[x1, y0, z0], [x1, y1, z0], [x1, y1, z1], [x1, y0, z1]]],
    [[-1, 0, 0], [[x0, y0, z1], [x0, y1, z1], [x0, y1, z0], [x0, y0, z0]]],
    [[0, 1, 0], [[x0, y1, z1], [x1, y1, z1], [x1, y1, z0], [x0, y1, z0]]],
    [[0, -1, 0], [[x0, y0, z0], [x1, y0, z0], [x1, y0, z1], [x0, y0, z1]]],
    [[0, 0, 1], [[x0, y0, z1], [x1, y0, z1], [x1, y1, z1], [x0, y1, z1]]],
    [[0, 0, -1], [[x1, y0, z0], [x0, y0, z0], [x0, y1, z0], [x1, y1, z0]]],
  ];
  va.rewindBuffer(gl);
  va.setColor(color[0], color[1], color[2], color[3] ?? 1);
  for (const [n, q] of faces) {
    va.setNormal(n[0]!, n[1]!, n[2]!);
    for (const i of [0, 1, 2, 0, 2, 3]) va.putVertex(q[i]![0]!, q[i]![1]!, q[i]![2]!);
  }
  va.copyBuffer(gl);
  va.drawArrays(gl, gl.TRIANGLES);
}

/** Line segments between consecutive pairs of points (gl.LINES), one colour. */
export function drawSegments(gl: WebGL2RenderingContext, va: VertexArray, points: readonly Vec3[], color: RGBA): void {
  va.rewindBuffer(gl);
  va.setColor(color[0], color[1], color[2], color[3] ?? 1);
  for (const p of points) va.putVertex(p.x, p.y, p.z);
  va.copyBuffer(gl);
  va.drawArrays(gl, gl.LINES);
}

/** A polyline through the points (gl.LINE_STRIP), or closed (gl.LINE_LOOP). */
export function drawPolyline(gl: WebGL2RenderingContext, va: VertexArray, points: readonly Vec3[], color: RGBA, closed = false): void {
  va.rewindBuffer(gl);
  va.setColor(color[0], color[1], color[2], color[3] ?? 1);
  for (const p of points) va.putVertex(p.x, p.y, p.z);
  va.copyBuffer(gl);
  va.drawArrays(gl, closed ? gl.LINE_LOOP : gl.LINE_STRIP);
}

/** The three axes of the current Objekt-System as lines of length `len`: x red, y green, z blue. */
export function drawTripod(gl: WebGL2RenderingContext, va: VertexArray, len: number, alpha = 1): void {
  va.rewindBuffer(gl);
  const axes: [number, number, number][] = [[1, 0, 0], [0, 1, 0], [0, 0, 1]];
  const colors: [number, number, number][] = [[0.95, 0.25, 0.2], [0.2, 0.85, 0.3], [0.3, 0.55, 1]];
  axes.forEach((a, i) => {
    const c = colors[i]!;
    va.setColor(c[0], c[1], c[2], alpha);
    va.putVertex(0, 0, 0);
    va.putVertex(a[0] * len, a[1] * len, a[2] * len);
  });
  va.copyBuffer(gl);
  va.drawArrays(gl, gl.LINES);
}

/** A square grid in the xz-plane (the floor), from -size to size with spacing `step`. */
export function drawGrid(gl: WebGL2RenderingContext, va: VertexArray, size: number, step: number, color: RGBA): void {
  va.rewindBuffer(gl);
  va.setColor(color[0], color[1], color[2], color[3] ?? 1);
  const n = Math.round(size / step);
  for (let i = -n; i <= n; i++) {
    const c = i * step;
    va.putVertex(c, 0, -size); va.putVertex(c, 0, size);
    va.putVertex(-size, 0, c); va.putVertex(size, 0, c);
  }
  va.copyBuffer(gl);
  va.drawArrays(gl, gl.LINES);
}

/** The twelve edges of the solid that the matrix `toWorld` makes of the cube [-1, 1]³ (a frustum from P·V inverted). */
export function cubeEdges(toWorld: Mat4): Vec3[] {
  const c = (x: number, y: number, z: number) => toWorld.transform(new Vec3(x, y, z));
  const corners = [c(-1, -1, -1), c(1, -1, -1), c(1, 1, -1), c(-1, 1, -1), c(-1, -1, 1), c(1, -1, 1), c(1, 1, 1), c(-1, 1, 1)];
  const edges = [[0, 1], [1, 2], [2, 3], [3, 0], [4, 5], [5, 6], [6, 7], [7, 4], [0, 4], [1, 5], [2, 6], [3, 7]];
  return edges.flatMap(([a, b]) => [corners[a!]!, corners[b!]!]);
}

/** A rectangle of the canvas in pixels, lower-left corner (x, y) as in gl.viewport. */
export interface Rect {
  readonly x: number;
  readonly y: number;
  readonly width: number;
  readonly height: number;
}

/** Splits the canvas into `n` views side by side, left to right, with a gap of `gap` pixels. */
export function sideBySide(width: number, height: number, n: number, gap = 4): Rect[] {
  const w = Math.floor((width - gap * (n - 1)) / n);
  return Array.from({ length: n }, (_, i) => ({ x: i * (w + gap), y: 0, width: w, height }));
}

/** Makes `r` the viewport, clears it in `background` and restricts drawing to it. */
export function beginView(gl: WebGL2RenderingContext, r: Rect, background: RGBA): void {
  gl.viewport(r.x, r.y, r.width, r.height);
  gl.enable(gl.SCISSOR_TEST);
  gl.scissor(r.x, r.y, r.width, r.height);
  gl.clearColor(background[0], background[1], background[2], 1);
  gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
}

/** A sphere of radius r about the origin (stacks x slices quads) with normals for lighting. */
export function drawSphere(gl: WebGL2RenderingContext, va: VertexArray, r: number, color: RGBA, slices = 32, stacks = 16): void {
  va.rewindBuffer(gl);
  va.setColor(color[0], color[1], color[2], color[3] ?? 1);
  const p = (i: number, j: number): [number, number, number] => {
    const theta = (Math.PI * i) / stacks;        // from the north pole (y-axis) down
    const phi = (2 * Math.PI * j) / slices;
    return [Math.sin(theta) * Math.sin(phi), Math.cos(theta), Math.sin(theta) * Math.cos(phi)];
  };
  for (let i = 0; i < stacks; i++) {
    for (let j = 0; j < slices; j++) {
      for (const [a, b] of [[i, j], [i + 1, j], [i + 1, j + 1], [i, j], [i + 1, j + 1], [i, j + 1]] as const) {
        const n = p(a, b);
        va.setNormal(n[0], n[1], n[2]);
        va.putVertex(r * n[0], r * n[1], r * n[2]);
      }
    }
  }
  va.copyBuffer(gl);
  va.drawArrays(gl, gl.TRIANGLES);
}

/** A circle of radius r in the plane spanned by u and v about the centre c (gl.LINE_LOOP). */
export function drawCircle(gl: WebGL2RenderingContext, va: VertexArray, c: Vec3, u: Vec3, v: Vec3, r: number, color: RGBA, segments = 64): void {
  const pts: Vec3[] = [];
  for (let k = 0; k < segments; k++) {
    const a = (2 * Math.PI * k) / segments;
    pts.push(c.add(u.scale(r * Math.cos(a))).add(v.scale(r * Math.sin(a))));
  }
  drawPolyline(gl, va, pts, color, true);
}
