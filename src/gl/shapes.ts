// Drawing helpers every chapter needs: segments, arrows, axis tripods, grids, wire boxes,
// viewing volumes, spheres, boxes, point markers and angle arcs. Each `draw...` function puts the
// vertices of a shape (meshes.ts builds them) into a VertexArray and draws them at once, like the
// notes' zeichneDreieck: rewindBuffer, putVertex..., copyBuffer, drawArrays.
//
// Conventions: every coordinate is in the CURRENT Objekt-System (whatever M the Transform holds),
// so a shape moves with transform.rotateM / translateM like any other figure. The shapes draw
// in the VertexArray's current colour (`vArray.setColor` before the call); triangle shapes set
// the current normal per vertex (lit when the shading level is 1, flat colour when it is 0).
// `drawTripod` sets the colour of each axis itself. The VertexArray must hold the shape: the
// `...Mesh(...).positions.length` is the vertex count (sphere 24 x 16: 2304); too small an array
// throws a RangeError naming the shape.
import { Mat4, Vec3, Vec4 } from '../math';
import type { Labels } from './labels';
import {
  arcPoints, type ArrowOptions, arrowMesh, arrowSizes, boxEdges, boxMesh, circlePoints, gridLines, type Mesh, type Plane,
  type RGB, sphereMesh, viewingVolumeEdges,
} from './meshes';
import type { Transform } from './transform';
import type { VertexArray } from './vertex-array';

// ------------------------------------------------------------------ drawing

/** Draws a mesh as gl.TRIANGLES in the current colour, with its normals. */
export function drawMesh(gl: WebGL2RenderingContext, vArray: VertexArray, mesh: Mesh, what = 'drawMesh'): void {
  if (mesh.positions.length === 0) return;
  requireRoom(vArray, mesh.positions.length, what);
  vArray.rewindBuffer(gl);
  mesh.positions.forEach((p, i) => {
    const n = mesh.normals[i]!;
    vArray.setNormal(n.x, n.y, n.z);
    vArray.putVertex(p.x, p.y, p.z);
  });
  vArray.copyBuffer(gl);
  vArray.drawArrays(gl, gl.TRIANGLES);
}

/** Draws points as gl.LINES (pairs), gl.LINE_STRIP or gl.LINE_LOOP in the current colour. */
export function drawLines(gl: WebGL2RenderingContext, vArray: VertexArray, points: readonly Vec3[], mode: GLenum = gl.LINES, what = 'drawLines'): void {
  if (points.length === 0) return;
  requireRoom(vArray, points.length, what);
  vArray.rewindBuffer(gl);
  for (const p of points) vArray.putVertex(p.x, p.y, p.z);
  vArray.copyBuffer(gl);
  vArray.drawArrays(gl, mode);
}

/** The segment AB as a line (the notes' zeichneStrecke), in `color` if given. */
export function drawSegment(gl: WebGL2RenderingContext, vArray: VertexArray, A: Vec3, B: Vec3, color?: RGB): void {
  if (color) vArray.setColor(color[0], color[1], color[2]);
  drawLines(gl, vArray, [A, B], gl.LINES, 'drawSegment');
}

/**
 * Puts `points` and draws them as `mode` (gl.LINES pairs, gl.LINE_STRIP, gl.LINE_LOOP,
 * gl.TRIANGLES, ...) in one colour; alpha < 1 is translucent when the demo enables blending.
 */
export function drawVertices(gl: WebGL2RenderingContext, vArray: VertexArray, mode: GLenum, points: readonly Vec3[], color: RGB, alpha = 1): void {
  if (points.length === 0) return;
  requireRoom(vArray, points.length, 'drawVertices');
  vArray.rewindBuffer(gl);
  vArray.setColor(color[0], color[1], color[2], alpha);
  for (const p of points) vArray.putVertex(p.x, p.y, p.z);
  vArray.copyBuffer(gl);
  vArray.drawArrays(gl, mode);
}

/** A filled convex polygon (a triangle fan from the first corner) in one colour; alpha < 1 as in drawVertices. */
export function drawPolygon(gl: WebGL2RenderingContext, vArray: VertexArray, corners: readonly Vec3[], color: RGB, alpha = 1): void {
  if (corners.length < 3) return;
  const triangles: Vec3[] = [];
  for (let k = 1; k + 1 < corners.length; k++) triangles.push(corners[0]!, corners[k]!, corners[k + 1]!);
  drawVertices(gl, vArray, gl.TRIANGLES, triangles, color, alpha);
}

/** The closed outline of a polygon in one colour. */
export function drawOutline(gl: WebGL2RenderingContext, vArray: VertexArray, corners: readonly Vec3[], color: RGB): void {
  drawVertices(gl, vArray, gl.LINE_LOOP, corners, color);
}

/** A point as a small octahedron of radius r in one colour: a filled square in a plane figure, visible from every side. */
export function drawDot(gl: WebGL2RenderingContext, vArray: VertexArray, p: Vec3, color: RGB, r = 0.06): void {
  const ax = [new Vec3(r, 0, 0), new Vec3(0, r, 0), new Vec3(0, 0, r)];
  const triangles: Vec3[] = [];
  for (const sx of [1, -1]) for (const sy of [1, -1]) for (const sz of [1, -1]) {
    triangles.push(p.add(ax[0]!.scale(sx)), p.add(ax[1]!.scale(sy)), p.add(ax[2]!.scale(sz)));
  }
  drawVertices(gl, vArray, gl.TRIANGLES, triangles, color);
}

/** `color` darkened (k < 1) or brightened (k > 1), each channel at most 1. */
export function shade(color: RGB, k: number): RGB {
  return [Math.min(1, color[0] * k), Math.min(1, color[1] * k), Math.min(1, color[2] * k)];
}

/**
 * An arrow from A to B (shaft + cone head, see arrowMesh) in `options.color` or the current
 * colour; `shaftRadius: 0` draws the shaft as a line.
 */
export function drawArrow(gl: WebGL2RenderingContext, vArray: VertexArray, A: Vec3, B: Vec3, options: ArrowOptions = {}): void {
  const len = B.distance(A);
  if (len === 0 || len < (options.minLength ?? 0)) return;
  if (options.color) vArray.setColor(options.color[0], options.color[1], options.color[2]);
  if (options.shaftRadius === 0) {
    const { head } = arrowSizes(len, options);
    drawSegment(gl, vArray, A, B.subtract(B.subtract(A).scale(head / len)));
  }
  drawMesh(gl, vArray, arrowMesh(A, B, options), 'drawArrow');
}

/** Colours of the x-, y- and z-axis: red, green, blue. */
export const AXIS_COLORS: readonly [Vec3, Vec3, Vec3] = [new Vec3(0.9, 0.2, 0.2), new Vec3(0.2, 0.8, 0.2), new Vec3(0.3, 0.5, 1)];

export interface TripodOptions extends ArrowOptions {
  /** Length of each axis arrow; default 1. */
  length?: number;
  /** One colour for all three axes, or one per axis; default AXIS_COLORS. */
  colors?: Vec3 | readonly [Vec3, Vec3, Vec3];
  /** Names at the arrow tips, e.g. ['x', 'y', 'z'] or ["x'", "y'", "z'"]; needs `labels` and `transform`. */
  names?: readonly [string, string, string];
  labels?: Labels;
  transform?: Transform;
}

/**
 * The axes of a coordinate system with origin `origin` and basis `basis` (given in the current
 * Objekt-System), as three arrows of length `length`, optionally named at their tips.
 */
export function drawTripod(
  gl: WebGL2RenderingContext, vArray: VertexArray, origin: Vec3, basis: readonly [Vec3, Vec3, Vec3], options: TripodOptions = {},
): void {
  const length = options.length ?? 1;
  const colors = options.colors instanceof Vec3 ? [options.colors, options.colors, options.colors] : options.colors ?? AXIS_COLORS;
  if (options.names && !(options.labels && options.transform)) {
    throw new RangeError('drawTripod: names need the options labels and transform');
  }
  basis.forEach((e, i) => {
    const c = colors[i]!;
    const tip = origin.add(e.normalize().scale(length));
    vArray.setColor(c.x, c.y, c.z);
    drawArrow(gl, vArray, origin, tip, { headLength: 0.15 * length, ...options });
    const name = options.names?.[i];
    if (name) options.labels!.put(gl, options.transform!, name, origin.add(e.normalize().scale(length * 1.12)), { color: c });
  });
}

/** The three axes of the current Objekt-System (origin, e1, e2, e3), see drawTripod. */
export function drawAxes(gl: WebGL2RenderingContext, vArray: VertexArray, options: TripodOptions = {}): void {
  drawTripod(gl, vArray, Vec3.ZERO, [Vec3.E1, Vec3.E2, Vec3.E3], options);
}

/** A square grid in a coordinate plane from -half to +half, lines every `step`. */
export function drawGrid(gl: WebGL2RenderingContext, vArray: VertexArray, plane: Plane, half: number, step: number): void {
  drawLines(gl, vArray, gridLines(plane, half, step), gl.LINES, 'drawGrid');
}

/** The edges of the box min..max. */
export function drawWireBox(gl: WebGL2RenderingContext, vArray: VertexArray, min: Vec3, max: Vec3): void {
  drawLines(gl, vArray, boxEdges(min, max), gl.LINES, 'drawWireBox');
}

/** The edges of the viewing volume of P (box or frustum), see viewingVolumeEdges. */
export function drawViewingVolume(gl: WebGL2RenderingContext, vArray: VertexArray, P: Mat4): void {
  drawLines(gl, vArray, viewingVolumeEdges(P), gl.LINES, 'drawViewingVolume');
}

/** A sphere (see sphereMesh). */
export function drawSphere(gl: WebGL2RenderingContext, vArray: VertexArray, center: Vec3, radius: number, slices = 24, stacks = 16): void {
  drawMesh(gl, vArray, sphereMesh(center, radius, slices, stacks), 'drawSphere');
}

/** A solid box with face normals (see boxMesh), in `color` if given. */
export function drawBox(gl: WebGL2RenderingContext, vArray: VertexArray, min: Vec3, max: Vec3, color?: RGB): void {
  if (color) vArray.setColor(color[0], color[1], color[2]);
  drawMesh(gl, vArray, boxMesh(min, max), 'drawBox');
}

/** A solid cube of edge 2 * half around `center`, in `color` if given. */
export function drawCube(gl: WebGL2RenderingContext, vArray: VertexArray, center: Vec3, half: number, color?: RGB): void {
  const d = new Vec3(half, half, half);
  drawBox(gl, vArray, center.subtract(d), center.add(d), color);
}

/** A point marker: a small sphere of radius r around p (a round dot when not lit). */
export function drawPoint(gl: WebGL2RenderingContext, vArray: VertexArray, p: Vec3, r: number): void {
  drawMesh(gl, vArray, sphereMesh(p, r, 12, 8), 'drawPoint');
}

/** A circle around `center` perpendicular to `normal` (see circlePoints). */
export function drawCircle(gl: WebGL2RenderingContext, vArray: VertexArray, center: Vec3, normal: Vec3, radius: number): void {
  drawLines(gl, vArray, circlePoints(center, normal, radius), gl.LINE_LOOP, 'drawCircle');
}

/** The arc showing the angle between u and v at `center` (see arcPoints). */
export function drawArc(gl: WebGL2RenderingContext, vArray: VertexArray, center: Vec3, u: Vec3, v: Vec3, radius: number): void {
  drawLines(gl, vArray, arcPoints(center, u, v, radius), gl.LINE_STRIP, 'drawArc');
}

export interface CameraGlyphOptions {
  /** A box as the camera's body, lit, in this colour; default none. */
  body?: RGB;
  /** Colours of the axes x', y', z' (see drawTripod); default AXIS_COLORS. */
  axisColors?: Vec3 | readonly [Vec3, Vec3, Vec3];
  /** Light the axes (shading level 1); default true. */
  litAxes?: boolean;
  /** Length of the axes; default 1.2. */
  axisLength?: number;
  /** Names of the axes at their tips, drawn when `labels` is given; default x′, y′, z′. */
  names?: readonly [string, string, string];
  labels?: Labels;
  /** The projection whose viewing volume is drawn at the camera; default a short frustum 4 : 3; null: none. */
  volume?: Mat4 | null;
  /** Colour of the viewing volume's edges; default yellow (1, 0.85, 0.2). */
  volumeColor?: RGB;
}

/**
 * A camera seen from outside, drawn in its Kamera-System, whose Lage-Matrix (= V⁻¹) is `lage`:
 * its body, its axes x', y', z' and a piece of its viewing volume. M is as before afterwards,
 * shading level 0.
 */
export function drawCameraGlyph(gl: WebGL2RenderingContext, vArray: VertexArray, transform: Transform, lage: Mat4, options: CameraGlyphOptions = {}): void {
  transform.pushM();
  transform.multM(gl, lage);
  if (options.body) {
    transform.setShadingLevel(gl, 1);
    drawBox(gl, vArray, new Vec3(-0.3, -0.22, 0.05), new Vec3(0.3, 0.22, 0.6), options.body);
  }
  transform.setShadingLevel(gl, options.litAxes === false ? 0 : 1);
  const labels = options.labels;
  drawTripod(gl, vArray, Vec3.ZERO, [Vec3.E1, Vec3.E2, Vec3.E3], {
    length: options.axisLength ?? 1.2,
    ...(options.axisColors ? { colors: options.axisColors } : {}),
    ...(labels ? { names: options.names ?? ['x′', 'y′', 'z′'], labels, transform } : {}),
  });
  transform.setShadingLevel(gl, 0);
  const volume = options.volume === undefined ? Mat4.perspective(-0.3, 0.3, -0.225, 0.225, 0.5, 2.5) : options.volume;
  if (volume) {
    const c = options.volumeColor ?? [1, 0.85, 0.2];
    vArray.setColor(c[0], c[1], c[2]);
    drawViewingVolume(gl, vArray, volume);
  }
  transform.popM(gl);
}

/** The point p of the current Objekt-System in clip coordinates: P · V · M · (p, 1) (1.1, 1.2). */
export function toClip(transform: Transform, p: Vec3): Vec4 {
  return transform.getP().postMultiply(transform.getV()).postMultiply(transform.getM()).transform(Vec4.point(p));
}

// ------------------------------------------------------------------ helpers

function requireRoom(vArray: VertexArray, n: number, what: string): void {
  if (n > vArray.maxVerts) throw new RangeError(`${what}: needs ${n} vertices, the VertexArray holds ${vArray.maxVerts}`);
}
