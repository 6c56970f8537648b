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
  /** Length of the cone head; default 0.18 * |AB|, at most |AB|. */
  headLength?: number;
  /** Radius of the cone head; default 0.4 * headLength. */
  headRadius?: number;
  /** Radius of the shaft; default 0.3 * headRadius. 0: the shaft is a line (see drawArrow). */
  shaftRadius?: number;
  /** Segments around the axis; default 16. */
  segments?: number;
}

/** Arrow from A to B: a cylinder shaft and a cone head whose tip is B. A zero arrow has no vertices. */
export function arrowMesh(A: Vec3, B: Vec3, options: ArrowOptions = {}): Mesh {
  const len = B.distance(A);
  if (len === 0) return { positions: [], normals: [] };
  const head = Math.min(options.headLength ?? 0.18 * len, len);
  const headRadius = options.headRadius ?? 0.4 * head;
  const shaftRadius = options.shaftRadius ?? 0.3 * headRadius;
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

/** The segment AB as a line (the notes' zeichneStrecke). */
export function drawSegment(gl: WebGL2RenderingContext, vArray: VertexArray, A: Vec3, B: Vec3): void {
  drawLines(gl, vArray, [A, B], gl.LINES, 'drawSegment');
}

/** An arrow from A to B (shaft + cone head, see arrowMesh); `shaftRadius: 0` draws the shaft as a line. */
export function drawArrow(gl: WebGL2RenderingContext, vArray: VertexArray, A: Vec3, B: Vec3, options: ArrowOptions = {}): void {
  if (options.shaftRadius === 0 && B.distance(A) > 0) {
    const len = B.distance(A);
    const head = Math.min(options.headLength ?? 0.18 * len, len);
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

/** A solid box with face normals (see boxMesh). */
export function drawBox(gl: WebGL2RenderingContext, vArray: VertexArray, min: Vec3, max: Vec3): void {
  drawMesh(gl, vArray, boxMesh(min, max), 'drawBox');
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
