// geometry.ts: properties and degenerate cases (worked examples are in examples/).
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  Mat3,
  Mat4,
  Vec3,
  azimuthElevation,
  crossProductMatrix,
  eulerYZY,
  midpoint,
  orthogonalDecomposition,
  pointOnLine,
  projectionMatrix,
  rotationAboutPoint,
  tracePoint,
  triangleNormal,
} from '../../../src/math';
import { angleDeg, nonZeroVec3, vec3 } from './arbitraries';

describe('geometry helpers', () => {
  it('midpoint and pointOnLine: t = 0 gives A, t = 1 gives B, t = 0.5 the midpoint', () => {
    fc.assert(
      fc.property(vec3, vec3, (a, b) => {
        expect(pointOnLine(a, b, 0)).toBeCloseToVec(a);
        expect(pointOnLine(a, b, 1)).toBeCloseToVec(b, 1e-12);
        expect(midpoint(a, b)).toBeCloseToVec(pointOnLine(a, b, 0.5), 1e-12);
      }),
    );
  });

  it('tracePoint lies in the requested plane and on the line, for all three planes (by hand)', () => {
    const a = new Vec3(2, 5, 10);
    const d = new Vec3(4, -4, -6);
    // x1 = 2 + 4t = 0 at t = -1/2; x2 = 5 - 4t = 0 at t = 5/4; x3 = 10 - 6t = 0 at t = 5/3.
    expect(tracePoint(a, d, 'x2x3')).toEqual({ point: expect.anything(), t: -0.5 });
    expect(tracePoint(a, d, 'x2x3').point).toBeCloseToVec([0, 7, 13], 1e-15);
    expect(tracePoint(a, d, 'x1x3').t).toBe(1.25);
    expect(tracePoint(a, d, 'x1x3').point).toBeCloseToVec([7, 0, 2.5], 1e-15);
    const s = tracePoint(a, d, 'x1x2');
    expect(s.t).toBeCloseTo(5 / 3, 15);
    expect(s.point).toBeCloseToVec([26 / 3, -5 / 3, 0], 1e-15);
    // On the line: S - A is parallel to d, for random lines too.
    fc.assert(
      fc.property(vec3, nonZeroVec3, (p, dir) => {
        fc.pre(Math.abs(dir.z) > 0.1);
        const hit = tracePoint(p, dir, 'x1x2');
        expect(hit.point).toBeCloseToVec(p.add(dir.scale(hit.t)), 1e-9);
        expect(Math.abs(p.z + hit.t * dir.z)).toBeLessThan(1e-9 * Math.max(1, Math.abs(p.z)));
      }),
    );
  });

  it('orthogonalDecomposition: parallel + perpendicular = a, perpendicular is orthogonal to b (2.11)', () => {
    fc.assert(
      fc.property(vec3, nonZeroVec3, (a, b) => {
        const { parallel, perpendicular } = orthogonalDecomposition(a, b);
        expect(parallel.add(perpendicular)).toBeCloseToVec(a, 1e-12);
        expect(Math.abs(perpendicular.dot(b)) / Math.max(1, a.length() * b.length())).toBeLessThan(1e-12);
        expect(parallel.cross(b).length() / Math.max(1, parallel.length() * b.length())).toBeLessThan(1e-12);
      }),
    );
  });

  it('crossProductMatrix: A x = a x x for all x (4.6), A antisymmetric', () => {
    fc.assert(
      fc.property(vec3, vec3, (a, x) => {
        expect(crossProductMatrix(a).transform(x)).toBeCloseToVec(a.cross(x), 1e-12);
        expect(crossProductMatrix(a).transpose()).toBeCloseToMat(crossProductMatrix(a.negate()));
      }),
    );
  });

  it('projectionMatrix: B x = projection of x onto b, B^2 = B = B^T, for any length of b', () => {
    fc.assert(
      fc.property(nonZeroVec3, vec3, (b, x) => {
        const m = projectionMatrix(b);
        expect(m.transform(x)).toBeCloseToVec(x.projectOnto(b), 1e-9);
        expect(m.postMultiply(m)).toBeCloseToMat(m, 1e-12);
        expect(m.transpose()).toBeCloseToMat(m);
        expect(m.trace()).toBeCloseTo(1, 12);
      }),
    );
  });

  it('eulerYZY is a rotation (R^T R = I, det 1) and reduces to R2(alpha + gamma) when beta = 0', () => {
    fc.assert(
      fc.property(angleDeg, angleDeg, angleDeg, (a, b, g) => {
        const r = eulerYZY(a, b, g);
        expect(r.transpose().postMultiply(r)).toBeCloseToMat(Mat3.identity(), 1e-12);
        expect(r.determinant()).toBeCloseTo(1, 12);
        expect(eulerYZY(a, 0, g)).toBeCloseToMat(Mat3.rotateY(a + g), 1e-12);
      }),
    );
  });

  it('rotationAboutPoint keeps every point of the axis fixed and has the rotation as its linear part', () => {
    // An affine map is fixed by its linear part and one fixed point, so these two properties say
    // it is the rotation about the axis through p (4.8, example), without rebuilding T R T^-1.
    fc.assert(
      fc.property(angleDeg, nonZeroVec3, vec3, fc.double({ min: -5, max: 5, noNaN: true }), (angle, axis, p, s) => {
        const m = rotationAboutPoint(angle, axis, p);
        expect(m.transform(p.add(axis.scale(s)))).toBeCloseToVec(p.add(axis.scale(s)), 1e-9);
        expect(m.toMat3()).toBeCloseToMat(Mat3.rotate(angle, axis), 1e-12);
        expect([m.get(3, 0), m.get(3, 1), m.get(3, 2), m.get(3, 3)]).toEqual([0, 0, 0, 1]);
      }),
    );
    // By hand: 180 degrees about the x-axis moved to y = 2 mirrors the origin to (0, 4, 0).
    expect(rotationAboutPoint(180, Vec3.E1, new Vec3(0, 2, 0)).transform(Vec3.ZERO)).toBeCloseToVec([0, 4, 0], 1e-15);
    expect(rotationAboutPoint(90, Vec3.E3, new Vec3(1, 1, 0)).transform(new Vec3(3, 1, 7))).toBeCloseToVec([1, 3, 7], 1e-15);
  });

  it('azimuthElevation: straight ahead, to the right, straight up; inverse of the lookAt2 direction', () => {
    expect(azimuthElevation(new Vec3(0, 0, 5))).toEqual({ azimuth: 0, elevation: 0 });
    expect(azimuthElevation(new Vec3(3, 0, 0)).azimuth).toBeCloseTo(90, 12);
    expect(azimuthElevation(new Vec3(0, 0, -1)).azimuth).toBeCloseTo(180, 12);
    expect(azimuthElevation(new Vec3(0, 2, 0))).toEqual({ azimuth: 0, elevation: 90 });
    const az = fc.double({ min: -179, max: 179, noNaN: true });
    const el = fc.double({ min: -89, max: 89, noNaN: true });
    fc.assert(
      fc.property(az, el, (phi, theta) => {
        // The camera of lookAt2 sits at M * origin with M = V^-1 (5.4.1).
        const eye = Mat4.lookAt2(3, phi, theta).inverse().transform(Vec3.ZERO);
        const back = azimuthElevation(eye);
        expect(back.azimuth).toBeCloseTo(phi, 8);
        expect(back.elevation).toBeCloseTo(theta, 8);
      }),
    );
  });

  describe('degenerate input', () => {
    it('line parallel to the plane, zero b, collinear triangle, zero direction', () => {
      expect(() => tracePoint(new Vec3(1, 1, 1), new Vec3(1, 2, 0), 'x1x2')).toThrow(/parallel to the x1x2 plane/);
      expect(() => orthogonalDecomposition(Vec3.E1, Vec3.ZERO)).toThrow(/zero vector/);
      expect(() => triangleNormal(Vec3.ZERO, Vec3.E1, Vec3.E1.scale(2))).toThrow(/one line/);
      expect(() => projectionMatrix(Vec3.ZERO)).toThrow(/zero vector/);
      expect(() => azimuthElevation(Vec3.ZERO)).toThrow(/zero vector/);
      expect(() => rotationAboutPoint(30, Vec3.ZERO, Vec3.E1)).toThrow(/zero vector/);
      expect(() => rotationAboutPoint(Number.NaN, Vec3.E1, Vec3.E1)).toThrow(/^rotationAboutPoint: /);
      expect(() => eulerYZY(0, Number.NaN, 0)).toThrow(/^eulerYZY: /);
    });

    it('nearly parallel line and nearly collinear points count as degenerate (relative to the sizes, DEGENERATE)', () => {
      // d3 is 1e-13 of |d|: parallel to the x1x2 plane up to rounding.
      expect(() => tracePoint(Vec3.E3, new Vec3(1, 2, 1e-13), 'x1x2')).toThrow(/parallel to the x1x2 plane/);
      expect(tracePoint(Vec3.E3, new Vec3(1, 2, -1e-6), 'x1x2').t).toBeCloseTo(1e6, 3);
      // C lies on AB but for rounding: 0.1 + 0.2 is not 0.3 in binary.
      expect(() => triangleNormal(Vec3.ZERO, new Vec3(0.1, 0.2, 0.3), new Vec3(0.1 + 0.2, 0.2 + 0.4, 0.3 + 0.6))).toThrow(/one line/);
    });

    it('tiny but regular triangles and decompositions do not underflow', () => {
      const n = triangleNormal(Vec3.ZERO, new Vec3(1e-120, 0, 0), new Vec3(0, 1e-120, 0));
      expect(n.normalize()).toBeCloseToVec([0, 0, 1], 1e-15);
      const { parallel, perpendicular, t } = orthogonalDecomposition(new Vec3(1, 2, 3), new Vec3(0, 1e-200, 0));
      expect(parallel).toBeCloseToVec([0, 2, 0], 1e-15);
      expect(perpendicular).toBeCloseToVec([1, 0, 3], 1e-15);
      expect(t).toBeCloseTo(2e200, -185);
    });
  });
});
