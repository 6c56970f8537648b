// The geometry of a 3x3 system A x = b (3.4): row i is the plane a_i · x = b_i. For the
// picture each plane is cut to a cube around the origin; the solution is x = A^-1 b (3.8).
import { DEGENERATE, isNegligible, Mat3, Vec3 } from '../../math';

/** The plane n · x = d as a polygon inside the cube [-h, h]^3 (corners in order), or [] if it misses the cube. */
export function planeInCube(n: Vec3, d: number, h: number): Vec3[] {
  if (n.length() === 0) return [];
  const corners: Vec3[] = [];
  for (let k = 0; k < 8; k++) corners.push(new Vec3(k & 1 ? h : -h, k & 2 ? h : -h, k & 4 ? h : -h));
  const points: Vec3[] = [];
  // The 12 edges join corners that differ in one bit.
  for (let a = 0; a < 8; a++) {
    for (const bit of [1, 2, 4]) {
      const b = a | bit;
      if (b === a) continue;
      const p = corners[a]!;
      const q = corners[b]!;
      const fp = n.dot(p) - d;
      const fq = n.dot(q) - d;
      // A corner on the plane up to rounding (against the size of the terms of n · p - d).
      if (isNegligible(fp, n.length() * h * Math.sqrt(3) + Math.abs(d))) points.push(p);
      else if (fp * fq < 0) points.push(p.add(q.subtract(p).scale(fp / (fp - fq))));
    }
  }
  if (points.length < 3) return [];
  // Order the points around their centre, in the plane's own coordinates.
  const c = points.reduce((s, p) => s.add(p), new Vec3(0, 0, 0)).scale(1 / points.length);
  const u = (Math.abs(n.x) < 0.9 ? new Vec3(1, 0, 0) : new Vec3(0, 1, 0)).cross(n).normalize();
  const v = n.normalize().cross(u);
  const angle = (p: Vec3) => Math.atan2(p.subtract(c).dot(v), p.subtract(c).dot(u));
  const sorted = points.sort((p, q) => angle(p) - angle(q));
  // Drop duplicates (a plane through a corner meets three edges there).
  return sorted.filter((p, i) => !p.equals(sorted[(i + sorted.length - 1) % sorted.length]!));
}

export type Solution =
  | { kind: 'unique'; x: Vec3; inverse: Mat3 }
  | { kind: 'singular'; determinant: number };

/** Solves A x = b by x = A^-1 b (3.8); a singular A (the math's DEGENERATE test, as Mat3.inverse) is reported, not inverted. */
export function solve(A: Mat3, b: Vec3): Solution {
  if (!A.isInvertible()) return { kind: 'singular', determinant: A.determinant() };
  const inverse = A.inverse();
  return { kind: 'unique', x: inverse.transform(b), inverse };
}

/** The line where the planes n1 · x = d1 and n2 · x = d2 meet, cut to the cube [-h, h]^3; null if they are parallel or it misses the cube. */
export function planeLineInCube(n1: Vec3, d1: number, n2: Vec3, d2: number, h: number): [Vec3, Vec3] | null {
  const dir = n1.cross(n2);
  const dd = dir.dot(dir);
  if (isNegligible(dd, n1.dot(n1) * n2.dot(n2))) return null;   // sin² of the angle between the normals
  // The point of the line closest to the origin, a combination of n1 and n2.
  const n12 = n1.dot(n2);
  const p = n1.scale((d1 * n2.dot(n2) - d2 * n12) / dd).add(n2.scale((d2 * n1.dot(n1) - d1 * n12) / dd));
  let t0 = -Infinity;
  let t1 = Infinity;
  for (const [pc, dc] of [[p.x, dir.x], [p.y, dir.y], [p.z, dir.z]] as const) {
    if (isNegligible(dc, Math.sqrt(dd), DEGENERATE)) {          // the line runs parallel to this pair of faces
      if (Math.abs(pc) > h) return null;
      continue;
    }
    const a = (-h - pc) / dc;
    const b = (h - pc) / dc;
    t0 = Math.max(t0, Math.min(a, b));
    t1 = Math.min(t1, Math.max(a, b));
  }
  if (!(t0 < t1)) return null;
  return [p.add(dir.scale(t0)), p.add(dir.scale(t1))];
}
