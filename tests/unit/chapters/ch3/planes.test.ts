import { describe, expect, it } from 'vitest';
import { Mat3, Vec3 } from '../../../../src/math';
import { planeInCube, planeLineInCube, solve } from '../../../../src/chapters/ch3/planes';

describe('ch3 planes of a 3x3 system', () => {
  it('the plane z = 0 cuts the cube in a square of side 2h', () => {
    const poly = planeInCube(new Vec3(0, 0, 1), 0, 2);
    expect(poly).toHaveLength(4);
    for (const p of poly) expect([Math.abs(p.x), Math.abs(p.y), p.z]).toBeCloseToVec([2, 2, 0], 1e-15);
  });

  it('the plane x + y + z = 0 cuts the cube in a regular hexagon, corners in order', () => {
    const poly = planeInCube(new Vec3(1, 1, 1), 0, 1);
    expect(poly).toHaveLength(6);
    const sides = poly.map((p, i) => p.distance(poly[(i + 1) % 6]!));
    for (const s of sides) expect(s).toBeCloseTo(Math.SQRT2, 14);
    for (const p of poly) expect(p.x + p.y + p.z).toBeCloseTo(0, 14); // corners like (1, -1, 0) lie in the plane
  });

  it('a plane outside the cube gives no polygon', () => {
    expect(planeInCube(new Vec3(1, 0, 0), 5, 1)).toEqual([]);
  });

  it('solves A x = b with the matrix of 3.3 (hand check: x = (1, 2, -1))', () => {
    const A = Mat3.fromRows(3, 2, 1, 2, 4, 1, 7, 2, 4);
    const s = solve(A, new Vec3(6, 9, 7));
    expect(s.kind).toBe('unique');
    if (s.kind === 'unique') expect(s.x).toBeCloseToVec([1, 2, -1], 1e-14);
  });

  it('singular matrix: third row = first + second', () => {
    const A = Mat3.fromRows(1, 0, 1, 0, 1, 1, 1, 1, 2);
    expect(solve(A, new Vec3(1, 1, 3)).kind).toBe('singular');
  });

  it('singular by the math\'s tolerance policy, as Mat3.inverse: scale does not matter, rounding residue counts as 0', () => {
    // Rows 0.1, 0.2, 0.3 apart: third = 2·second - first, det is rounding residue, not exactly 0.
    const residue = Mat3.fromRows(0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9);
    expect(residue.determinant()).not.toBe(0);
    expect(solve(residue, new Vec3(1, 2, 3)).kind).toBe('singular');
    // A small entry is no singularity: diag(1, 1, 1e-10) is inverted (|det| against the column lengths is 1).
    const flat = solve(Mat3.fromRows(1, 0, 0, 0, 1, 0, 0, 0, 1e-10), new Vec3(1, 2, 3e-10));
    expect(flat.kind).toBe('unique');
    if (flat.kind === 'unique') expect(flat.x).toBeCloseToVec([1, 2, 3], 1e-12);
    // Tiny and huge but regular matrices are solved, not called singular.
    for (const k of [1e-5, 1e5]) {
      const s = solve(Mat3.fromRows(3, 2, 1, 2, 4, 1, 7, 2, 4).multiplyScalar(k), new Vec3(6, 9, 7).scale(k));
      expect(s.kind).toBe('unique');
      if (s.kind === 'unique') expect(s.x).toBeCloseToVec([1, 2, -1], 1e-9);
    }
  });
});

describe('ch3 line of two planes', () => {
  it('x = 1 and y = 2 meet in the line (1, 2, t), cut to |t| <= 3', () => {
    const seg = planeLineInCube(new Vec3(1, 0, 0), 1, new Vec3(0, 1, 0), 2, 3)!;
    expect(seg).not.toBeNull();
    for (const p of seg) expect([p.x, p.y, Math.abs(p.z)]).toBeCloseToVec([1, 2, 3], 1e-15);
    expect(seg[0].z).toBe(-seg[1].z); // the two ends of the segment on opposite faces
  });

  it('parallel planes have no line', () => {
    expect(planeLineInCube(new Vec3(1, 1, 0), 1, new Vec3(2, 2, 0), 5, 3)).toBeNull();
  });

  it('each line of the three planes of a regular system passes through the solution', () => {
    const rows = [new Vec3(3, 2, 1), new Vec3(2, 4, 1), new Vec3(7, 2, 4)];
    const b = [6, 9, 7];
    const x = new Vec3(1, 2, -1);
    for (const [i, j] of [[0, 1], [1, 2], [0, 2]] as const) {
      const [p, q] = planeLineInCube(rows[i]!, b[i]!, rows[j]!, b[j]!, 3)!;
      const dist = q.subtract(p).cross(x.subtract(p)).length() / q.subtract(p).length();
      expect(dist).toBeCloseTo(0, 9);
    }
  });
});
