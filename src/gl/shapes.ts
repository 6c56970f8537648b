// Drawing helpers every chapter needs: segments, arrows, axis tripods, grids, wire boxes,
// viewing volumes, spheres, boxes, point markers and angle arcs.
//
// Two layers:
//  - pure builders (`sphereMesh`, `arrowMesh`, `boxEdges`, ...) return positions (and normals)
//    as Vec3 lists; they know nothing about WebGL and are unit-tested in Node;
//  - `draw...` functions put those vertices into a VertexArray and draw them at once, like the
//    notes' zeichneDreieck: rewindBuffer, putVertex..., copyBuffer, drawArrays.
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
import type { Transform } from './transform';
import type { VertexArray } from './vertex-array';

/** A colour as red, green, blue in 0..1. */
export type RGB = readonly [number, number, number];

/** Vertices with outward normals, three per triangle (for gl.TRIANGLES). */
export interface Mesh {
  readonly positions: readonly Vec3[];
  readonly normals: readonly Vec3[];
}

/** A coordinate plane through the origin of the current Objekt-System. */
export type Plane = 'xy' | 'xz' | 'yz';

// ------------------------------------------------------------------ pure builders

/** Two unit vectors u, w with (u, w, d/|d|) orthonormal: a basis of the plane perpendicular to d. */
export function perpendicularBasis(d: Vec3): [Vec3, Vec3] {
  const n = d.normalize();
  const helper = Math.abs(n.x) < 0.9 ? Vec3.E1 : Vec3.E2;
  const u = n.cross(helper).normalize();
  return [u, n.cross(u)];
}

/** Side of the cylinder from a to b (open ends), `segments` quads of two triangles. */
export function cylinderMesh(a: Vec3, b: Vec3, radius: number, segments = 16): Mesh {
  requirePositive('cylinderMesh: radius', radius);
  const [u, w] = perpendicularBasis(b.subtract(a));
  const positions: Vec3[] = [];
  const normals: Vec3[] = [];
  const ring = (i: number) => {
    const t = (2 * Math.PI * i) / segments;
    return u.scale(Math.cos(t)).add(w.scale(Math.sin(t)));
  };
  for (let i = 0; i < segments; i++) {
    const n0 = ring(i), n1 = ring(i + 1);
    const quad: [Vec3, Vec3][] = [
      [a.add(n0.scale(radius)), n0], [a.add(n1.scale(radius)), n1], [b.add(n1.scale(radius)), n1],
      [a.add(n0.scale(radius)), n0], [b.add(n1.scale(radius)), n1], [b.add(n0.scale(radius)), n0],
    ];
    for (const [p, n] of quad) {
      positions.push(p);
      normals.push(n);
    }
  }
  return { positions, normals };
}

/** Cone with its base disc (centre `base`, radius) and its tip; side normals point outwards. */
export function coneMesh(base: Vec3, tip: Vec3, radius: number, segments = 16): Mesh {
  requirePositive('coneMesh: radius', radius);
  const axis = tip.subtract(base);
  const h = axis.length();
  const d = axis.normalize();
  const [u, w] = perpendicularBasis(axis);
  const positions: Vec3[] = [];
  const normals: Vec3[] = [];
  const dir = (i: number) => {
    const t = (2 * Math.PI * i) / segments;
    return u.scale(Math.cos(t)).add(w.scale(Math.sin(t)));
  };
  // The side's normal leans towards the tip: radial * h + axis * r, normalised.
  const sideNormal = (r: Vec3) => r.scale(h).add(d.scale(radius)).normalize();
  for (let i = 0; i < segments; i++) {
    const r0 = dir(i), r1 = dir(i + 1), rm = dir(i + 0.5);
    positions.push(base.add(r0.scale(radius)), base.add(r1.scale(radius)), tip);
    normals.push(sideNormal(r0), sideNormal(r1), sideNormal(rm));
    positions.push(base, base.add(r1.scale(radius)), base.add(r0.scale(radius)));
    const down = d.negate();
    normals.push(down, down, down);
  }
  return { positions, normals };
}

export interface ArrowOptions {
  /** Length of the cone head; default 0.18 * |AB|, at most maxHead * |AB|. */
  headLength?: number;
  /** The largest part of the arrow the head may take (a short arrow gets a shorter head); default 1. */
  maxHead?: number;
  /** Radius of the cone head; default headWidth * head length. */
  headRadius?: number;
  /** Head radius per head length, used when headRadius is not given; default 0.4. */
  headWidth?: number;
  /** Radius of the shaft; default shaftWidth * head length, or 0.3 * headRadius. 0: the shaft is a line (see drawArrow). */
  shaftRadius?: number;
  /** Shaft radius per head length, used when shaftRadius is not given. */
  shaftWidth?: number;
  /** Segments around the axis; default 16. */
  segments?: number;
  /** drawArrow only: the colour (default the VertexArray's current colour). */
  color?: RGB;
  /** drawArrow only: an arrow shorter than this draws nothing; default 0 (only a zero arrow). */
  minLength?: number;
}

/** Head length, head radius and shaft radius of an arrow of length len > 0 (see ArrowOptions). */
function arrowSizes(len: number, options: ArrowOptions): { head: number; headRadius: number; shaftRadius: number } {
  const head = Math.min(options.headLength ?? 0.18 * len, (options.maxHead ?? 1) * len);
  const headRadius = options.headRadius ?? (options.headWidth ?? 0.4) * head;
  const shaftRadius = options.shaftRadius ?? (options.shaftWidth !== undefined ? options.shaftWidth * head : 0.3 * headRadius);
  return { head, headRadius, shaftRadius };
}

/** Arrow from A to B: a cylinder shaft and a cone head whose tip is B. A zero arrow has no vertices. */
export function arrowMesh(A: Vec3, B: Vec3, options: ArrowOptions = {}): Mesh {
  const len = B.distance(A);
  if (len === 0) return { positions: [], normals: [] };
  const { head, headRadius, shaftRadius } = arrowSizes(len, options);
  const segments = options.segments ?? 16;
  const d = B.subtract(A).scale(1 / len);
  const neck = B.subtract(d.scale(head));
  const cone = coneMesh(neck, B, headRadius, segments);
  if (shaftRadius <= 0 || head >= len) return cone;
  const shaft = cylinderMesh(A, neck, shaftRadius, segments);
  return { positions: [...shaft.positions, ...cone.positions], normals: [...shaft.normals, ...cone.normals] };
}

/** UV sphere around `center`; normals point radially outwards. 6 * slices * stacks vertices. */
export function sphereMesh(center: Vec3, radius: number, slices = 24, stacks = 16): Mesh {
  requirePositive('sphereMesh: radius', radius);
  if (!(Number.isInteger(slices) && slices >= 3 && Number.isInteger(stacks) && stacks >= 2)) {
    throw new RangeError(`sphereMesh: need integer slices >= 3 and stacks >= 2, got ${slices} x ${stacks}`);
  }
  const dir = (i: number, j: number) => {
    const theta = (Math.PI * j) / stacks;          // from the north pole (+y) down
    const phi = (2 * Math.PI * i) / slices;
    return new Vec3(Math.sin(theta) * Math.sin(phi), Math.cos(theta), Math.sin(theta) * Math.cos(phi));
  };
  const positions: Vec3[] = [];
  const normals: Vec3[] = [];
  const put = (n: Vec3) => {
    positions.push(center.add(n.scale(radius)));
    normals.push(n);
  };
  for (let j = 0; j < stacks; j++) {
    for (let i = 0; i < slices; i++) {
      const a = dir(i, j), b = dir(i, j + 1), c = dir(i + 1, j + 1), d = dir(i + 1, j);
      put(a); put(b); put(c);   // counter-clockwise seen from outside
      put(a); put(c); put(d);
    }
  }
  return { positions, normals };
}

/** The box min..max (edges parallel to the axes), 6 faces of 2 triangles with face normals. */
export function boxMesh(min: Vec3, max: Vec3): Mesh {
  requireBox('boxMesh', min, max);
  const positions: Vec3[] = [];
  const normals: Vec3[] = [];
  const corner = (x: number, y: number, z: number) => new Vec3(x ? max.x : min.x, y ? max.y : min.y, z ? max.z : min.z);
  // Each face: outward normal and its corners counter-clockwise seen from outside.
  const faces: [Vec3, [number, number, number][]][] = [
    [Vec3.E1, [[1, 0, 1], [1, 0, 0], [1, 1, 0], [1, 1, 1]]],
    [Vec3.E1.negate(), [[0, 0, 0], [0, 0, 1], [0, 1, 1], [0, 1, 0]]],
    [Vec3.E2, [[0, 1, 1], [1, 1, 1], [1, 1, 0], [0, 1, 0]]],
    [Vec3.E2.negate(), [[0, 0, 0], [1, 0, 0], [1, 0, 1], [0, 0, 1]]],
    [Vec3.E3, [[0, 0, 1], [1, 0, 1], [1, 1, 1], [0, 1, 1]]],
    [Vec3.E3.negate(), [[1, 0, 0], [0, 0, 0], [0, 1, 0], [1, 1, 0]]],
  ];
  for (const [n, quad] of faces) {
    const [p0, p1, p2, p3] = quad.map(([x, y, z]) => corner(x, y, z)) as [Vec3, Vec3, Vec3, Vec3];
    positions.push(p0, p1, p2, p0, p2, p3);
    for (let k = 0; k < 6; k++) normals.push(n);
  }
  return { positions, normals };
}

/** The 12 edges of the box min..max as 24 points, two per edge (for gl.LINES). */
export function boxEdges(min: Vec3, max: Vec3): Vec3[] {
  requireBox('boxEdges', min, max);
  return hexahedronEdges((x, y, z) => new Vec3(x ? max.x : min.x, y ? max.y : min.y, z ? max.z : min.z));
}

/**
 * The 12 edges of the viewing volume of the projection matrix P, in the Kamera-System: the
 * corners of the standard cube [-1, 1]^3 mapped back with P^-1 (a box for ortho, a frustum for
 * perspective). To show a camera's volume in a world view, draw it with M = V_camera^-1.
 */
export function viewingVolumeEdges(P: Mat4): Vec3[] {
  const inv = P.inverse();
  return hexahedronEdges((x, y, z) => inv.transform(new Vec3(x ? 1 : -1, y ? 1 : -1, z ? 1 : -1)));
}

/** Grid lines in a coordinate plane: from -half to +half every `step`, as pairs of points. */
export function gridLines(plane: Plane, half: number, step: number): Vec3[] {
  requirePositive('gridLines: half', half);
  requirePositive('gridLines: step', step);
  const n = Math.floor(half / step + 1e-9);
  if (n > 500) throw new RangeError(`gridLines: ${2 * n + 1} lines per direction are too many (half / step <= 500)`);
  const at = (a: number, b: number) => (plane === 'xy' ? new Vec3(a, b, 0) : plane === 'xz' ? new Vec3(a, 0, b) : new Vec3(0, a, b));
  const points: Vec3[] = [];
  for (let i = -n; i <= n; i++) {
    const c = i * step;
    points.push(at(c, -half), at(c, half), at(-half, c), at(half, c));
  }
  return points;
}

/**
 * The arc of radius r around `center` from direction u to direction v (the shorter way, in the
 * plane spanned by u and v), as a polyline of segments + 1 points (for gl.LINE_STRIP). It shows
 * the angle between u and v (2.2, 1.4 azimuth/elevation).
 */
export function arcPoints(center: Vec3, u: Vec3, v: Vec3, radius: number, segments = 32): Vec3[] {
  requirePositive('arcPoints: radius', radius);
  const a = u.normalize();
  const angle = (a.angle(v) * Math.PI) / 180;
  // The unit vector in the plane of u and v perpendicular to u, towards v.
  const rest = v.subtract(a.scale(a.dot(v)));
  const b = rest.length() > 1e-12 * v.length() ? rest.normalize() : perpendicularBasis(a)[0];
  const points: Vec3[] = [];
  for (let i = 0; i <= segments; i++) {
    const t = (angle * i) / segments;
    points.push(center.add(a.scale(radius * Math.cos(t))).add(b.scale(radius * Math.sin(t))));
  }
  return points;
}

/** The circle of radius r around `center` in the plane perpendicular to `normal`, as `segments` points (for gl.LINE_LOOP). */
export function circlePoints(center: Vec3, normal: Vec3, radius: number, segments = 64): Vec3[] {
  requirePositive('circlePoints: radius', radius);
  const [u, w] = perpendicularBasis(normal);
  const points: Vec3[] = [];
  for (let i = 0; i < segments; i++) {
    const t = (2 * Math.PI * i) / segments;
    points.push(center.add(u.scale(radius * Math.cos(t))).add(w.scale(radius * Math.sin(t))));
  }
  return points;
}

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

function hexahedronEdges(corner: (x: number, y: number, z: number) => Vec3): Vec3[] {
  const points: Vec3[] = [];
  for (const [a, b] of [
    [[0, 0, 0], [1, 0, 0]], [[0, 1, 0], [1, 1, 0]], [[0, 0, 1], [1, 0, 1]], [[0, 1, 1], [1, 1, 1]],
    [[0, 0, 0], [0, 1, 0]], [[1, 0, 0], [1, 1, 0]], [[0, 0, 1], [0, 1, 1]], [[1, 0, 1], [1, 1, 1]],
    [[0, 0, 0], [0, 0, 1]], [[1, 0, 0], [1, 0, 1]], [[0, 1, 0], [0, 1, 1]], [[1, 1, 0], [1, 1, 1]],
  ] as const) {
    points.push(corner(a[0], a[1], a[2]), corner(b[0], b[1], b[2]));
  }
  return points;
}

function requirePositive(what: string, v: number): void {
  if (!(v > 0) || !Number.isFinite(v)) throw new RangeError(`${what} must be a positive number, got ${v}`);
}

function requireBox(what: string, min: Vec3, max: Vec3): void {
  if (!(min.x < max.x && min.y < max.y && min.z < max.z)) {
    throw new RangeError(`${what}: need min < max in every coordinate, got min ${min.toString()}, max ${max.toString()}`);
  }
}

function requireRoom(vArray: VertexArray, n: number, what: string): void {
  if (n > vArray.maxVerts) throw new RangeError(`${what}: needs ${n} vertices, the VertexArray holds ${vArray.maxVerts}`);
}
