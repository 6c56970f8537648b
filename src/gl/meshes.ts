// The shapes every chapter draws, as pure geometry: positions (and outward normals) as Vec3
// lists, in the coordinates of the current Objekt-System. Nothing here knows WebGL; the draw
// functions of shapes.ts put these vertices into a VertexArray. Unit-tested in Node.
import { Mat4, Vec3 } from '../math';

/** A colour as red, green, blue in 0..1. */
export type RGB = readonly [number, number, number];

/** Vertices with outward normals, three per triangle (for gl.TRIANGLES). */
export interface Mesh {
  readonly positions: readonly Vec3[];
  readonly normals: readonly Vec3[];
}

/** A coordinate plane through the origin of the current Objekt-System. */
export type Plane = 'xy' | 'xz' | 'yz';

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
export function arrowSizes(len: number, options: ArrowOptions): { head: number; headRadius: number; shaftRadius: number } {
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

export function requirePositive(what: string, v: number): void {
  if (!(v > 0) || !Number.isFinite(v)) throw new RangeError(`${what} must be a positive number, got ${v}`);
}

function requireBox(what: string, min: Vec3, max: Vec3): void {
  if (!(min.x < max.x && min.y < max.y && min.z < max.z)) {
    throw new RangeError(`${what}: need min < max in every coordinate, got min ${min.toString()}, max ${max.toString()}`);
  }
}
