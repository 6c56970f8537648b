// The pure builders of src/gl/meshes.ts: geometry checked by properties a hand sketch gives
// (tips, radii, outward normals, counter-clockwise faces), and the viewing volume against the
// bounds the projection matrix was built from.
import { describe, expect, it } from 'vitest';
import { Mat4, Vec3 } from '../../../src/math';
import {
  arcPoints, arrowMesh, circlePoints, boxEdges, boxMesh, coneMesh, cylinderMesh, gridLines, type Mesh, perpendicularBasis, sphereMesh,
  viewingVolumeEdges,
} from '../../../src/gl/meshes';

/** Every triangle's winding normal (B-A)x(C-A) points the way of its vertex normals. */
function expectCounterClockwiseOutside(mesh: Mesh): void {
  for (let i = 0; i < mesh.positions.length; i += 3) {
    const [a, b, c] = mesh.positions.slice(i, i + 3) as [Vec3, Vec3, Vec3];
    const face = b.subtract(a).cross(c.subtract(a));
    if (face.length() < 1e-12) continue;   // degenerate triangles at the poles
    const n = mesh.normals[i]!.add(mesh.normals[i + 1]!).add(mesh.normals[i + 2]!);
    expect(face.dot(n)).toBeGreaterThan(0);
  }
}

describe('perpendicularBasis', () => {
  it('gives two unit vectors perpendicular to d and to each other, right-handed with d', () => {
    for (const d of [new Vec3(0, 0, 1), new Vec3(1, 0, 0), new Vec3(1, 2, -3)]) {
      const [u, w] = perpendicularBasis(d);
      expect(u.length()).toBeCloseTo(1, 12);
      expect(w.length()).toBeCloseTo(1, 12);
      expect(u.dot(d)).toBeCloseTo(0, 12);
      expect(w.dot(d)).toBeCloseTo(0, 12);
      expect(u.dot(w)).toBeCloseTo(0, 12);
      expect(u.cross(w)).toBeCloseToVec(d.normalize());
    }
  });
  it('throws for the zero vector (no direction)', () => {
    expect(() => perpendicularBasis(Vec3.ZERO)).toThrow(RangeError);
  });
});

describe('sphereMesh', () => {
  const c = new Vec3(1, -2, 0.5);
  const mesh = sphereMesh(c, 2, 12, 6);
  it('has 6 * slices * stacks vertices, all at distance r from the centre', () => {
    expect(mesh.positions).toHaveLength(6 * 12 * 6);
    for (const p of mesh.positions) expect(p.distance(c)).toBeCloseTo(2, 12);
  });
  it('has radial unit normals and faces counter-clockwise seen from outside', () => {
    mesh.positions.forEach((p, i) => expect(mesh.normals[i]).toBeCloseToVec(p.subtract(c).scale(1 / 2)));
    expectCounterClockwiseOutside(mesh);
  });
  it('rejects a radius <= 0 and too few slices', () => {
    expect(() => sphereMesh(c, 0)).toThrow(/radius/);
    expect(() => sphereMesh(c, 1, 2, 4)).toThrow(/slices/);
  });
});

describe('boxMesh and boxEdges', () => {
  const min = new Vec3(-1, -2, -3), max = new Vec3(1, 2, 3);
  it('box: 36 vertices on the surface, normals of the faces, counter-clockwise outside', () => {
    const mesh = boxMesh(min, max);
    expect(mesh.positions).toHaveLength(36);
    mesh.positions.forEach((p, i) => {
      const n = mesh.normals[i]!;
      // The vertex lies on the face the normal belongs to.
      expect(p.dot(n)).toBeCloseTo(max.dot(new Vec3(Math.abs(n.x), Math.abs(n.y), Math.abs(n.z))), 12);
    });
    expectCounterClockwiseOutside(mesh);
  });
  it('edges: 12 edges parallel to the axes, 4 of each length 2, 4, 6', () => {
    const e = boxEdges(min, max);
    expect(e).toHaveLength(24);
    const lengths = [];
    for (let i = 0; i < 24; i += 2) lengths.push(e[i]!.distance(e[i + 1]!));
    expect(lengths.sort()).toEqual([2, 2, 2, 2, 4, 4, 4, 4, 6, 6, 6, 6]);
  });
  it('rejects an empty box', () => {
    expect(() => boxMesh(max, min)).toThrow(/min < max/);
  });
});

describe('cylinderMesh, coneMesh, arrowMesh', () => {
  const A = new Vec3(1, 1, 1), B = new Vec3(1, 1, 4);
  it('cylinder: every vertex at distance r from the axis AB', () => {
    const mesh = cylinderMesh(A, B, 0.5, 8);
    expect(mesh.positions).toHaveLength(6 * 8);
    for (const p of mesh.positions) expect(Math.hypot(p.x - 1, p.y - 1)).toBeCloseTo(0.5, 12);
    expectCounterClockwiseOutside(mesh);
  });
  it('cone: the tip is a vertex, the base ring has radius r, faces outside', () => {
    const mesh = coneMesh(A, B, 0.5, 8);
    expect(mesh.positions.some((p) => p.equals(B))).toBe(true);
    for (const p of mesh.positions) if (!p.equals(B) && !p.equals(A)) expect(p.distance(A)).toBeCloseTo(0.5, 12);
    expectCounterClockwiseOutside(mesh);
  });
  it('arrow: its tip is B, nothing goes beyond B, the head is headLength long', () => {
    const mesh = arrowMesh(A, B, { headLength: 1, headRadius: 0.3, shaftRadius: 0.1 });
    const d = B.subtract(A).normalize();
    const along = mesh.positions.map((p) => p.subtract(A).dot(d));
    expect(Math.max(...along)).toBeCloseTo(3, 12);
    expect(Math.min(...along)).toBeCloseTo(0, 12);
    const widest = mesh.positions.filter((p) => Math.hypot(p.x - 1, p.y - 1) > 0.29);
    for (const p of widest) expect(p.subtract(A).dot(d)).toBeCloseTo(2, 12);   // the head's base
  });
  it('a zero arrow has no vertices; headLength is at most |AB|', () => {
    expect(arrowMesh(A, A).positions).toHaveLength(0);
    const mesh = arrowMesh(A, B, { headLength: 10 });
    expect(Math.min(...mesh.positions.map((p) => p.z))).toBeCloseTo(1, 12);
  });
});

describe('viewingVolumeEdges', () => {
  it('ortho: the box xleft..xright, ybottom..ytop, -znear..-zfar of the Kamera-System (1.3)', () => {
    const e = viewingVolumeEdges(Mat4.ortho(-3, 2, -1, 4, 1, 10));
    const xs = e.map((p) => p.x), ys = e.map((p) => p.y), zs = e.map((p) => p.z);
    expect([Math.min(...xs), Math.max(...xs)]).toBeCloseToVec([-3, 2]);
    expect([Math.min(...ys), Math.max(...ys)]).toBeCloseToVec([-1, 4]);
    expect([Math.min(...zs), Math.max(...zs)]).toBeCloseToVec([-10, -1]);
  });
  it('perspective: the near rectangle l..r, b..t at z = -n, scaled by f/n at z = -f (6.2)', () => {
    const e = viewingVolumeEdges(Mat4.perspective(-1, 1, -0.5, 0.5, 2, 8));
    const near = e.filter((p) => Math.abs(p.z + 2) < 1e-9);
    const far = e.filter((p) => Math.abs(p.z + 8) < 1e-9);
    expect([near.length, far.length]).toEqual([12, 12]);   // every edge ends at corners of the two caps
    for (const p of near) expect([Math.abs(p.x), Math.abs(p.y)]).toBeCloseToVec([1, 0.5], 1e-9);
    for (const p of far) expect([Math.abs(p.x), Math.abs(p.y)]).toBeCloseToVec([4, 2], 1e-9);
  });
});

describe('gridLines and arcPoints', () => {
  it('grid in the xz-plane: 2 * (2n + 1) lines, all with y = 0 and |x|, |z| <= half', () => {
    const g = gridLines('xz', 2, 0.5);
    expect(g).toHaveLength(4 * 9);
    for (const p of g) {
      expect(p.y).toBe(0);
      expect(Math.max(Math.abs(p.x), Math.abs(p.z))).toBeLessThanOrEqual(2);
    }
    expect(() => gridLines('xy', 1, 0)).toThrow(RangeError);
  });
  it('arc from e1 to (1, 1, 0): radius r, ends on both directions, 45° apart', () => {
    const pts = arcPoints(Vec3.ZERO, Vec3.E1, new Vec3(1, 1, 0), 2, 8);
    expect(pts).toHaveLength(9);
    for (const p of pts) expect(p.length()).toBeCloseTo(2, 12);
    expect(pts[0]).toBeCloseToVec([2, 0, 0]);
    expect(pts[8]).toBeCloseToVec([Math.SQRT2, Math.SQRT2, 0]);
    expect(pts[4]!.angle(Vec3.E1)).toBeCloseTo(22.5, 9);
  });
});

describe('circlePoints', () => {
  it('lies in the plane perpendicular to the normal, at distance r from the centre', () => {
    const c = new Vec3(1, 2, 3), n = new Vec3(0, 1, 1);
    const pts = circlePoints(c, n, 1.5, 12);
    expect(pts).toHaveLength(12);
    for (const p of pts) {
      expect(p.distance(c)).toBeCloseTo(1.5, 12);
      expect(p.subtract(c).dot(n)).toBeCloseTo(0, 12);
    }
  });
});
