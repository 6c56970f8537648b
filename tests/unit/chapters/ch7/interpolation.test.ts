import { describe, expect, it } from 'vitest';
import { quat } from 'gl-matrix';
import { Mat3, Quaternion, Vec3 } from '../../../../src/math';
import {
  angleBetween, eulerMatrix, eulerQuaternion, interpolatedMatrix, keys, lerp, lerpMatrix, nlerp, planeCoordinates, rotationAngleBetween,
} from '../../../../src/chapters/ch7/interpolation';

const A = { x: 20, y: -35, z: 10 };
const B = { x: 80, y: 40, z: 150 };

describe('key orientations', () => {
  it('the quaternion qz·qy·qx has the matrix Rz·Ry·Rx (composition rule 7.4)', () => {
    expect(eulerQuaternion(A).toMat3()).toBeCloseToMat(eulerMatrix(A), 1e-12);
    expect(eulerQuaternion(B).toMat3()).toBeCloseToMat(eulerMatrix(B), 1e-12);
  });

  it('agrees with gl-matrix quat.fromEuler (order z·y·x)', () => {
    const g = quat.fromEuler(quat.create(), A.x, A.y, A.z, 'zyx');   // [x, y, z, w]
    const q = eulerQuaternion(A);
    expect([q.q1, q.q2, q.q3, q.q0]).toBeCloseToVec(Array.from(g), 1e-6);
  });

  it('shortest replaces q1 by -q1 only when q0·q1 < 0', () => {
    const far = { x: 0, y: 0, z: 300 };   // (cos 150°, ...) has q0 < 0
    expect(keys({ x: 0, y: 0, z: 0 }, far, false).q1.q0).toBeLessThan(0);
    expect(keys({ x: 0, y: 0, z: 0 }, far, true).q1.q0).toBeGreaterThan(0);
  });
});

describe('SLERP against the naive ways', () => {
  const { q0, q1 } = keys(A, B, false);

  it('every method hits the keys at t = 0 and t = 1', () => {
    for (const m of ['slerp', 'nlerp', 'matrix', 'euler'] as const) {
      expect(interpolatedMatrix(m, A, B, 0, false)).toBeCloseToMat(eulerMatrix(A), 1e-9);
      expect(interpolatedMatrix(m, A, B, 1, false)).toBeCloseToMat(eulerMatrix(B), 1e-9);
    }
  });

  it('SLERP stays on the unit sphere and turns at constant speed (7.17)', () => {
    const phi = angleBetween(q0, q1);
    for (const t of [0.1, 0.3, 0.5, 0.8]) {
      const q = Quaternion.slerp(q0, q1, t);
      expect(q.norm()).toBeCloseTo(1, 12);
      expect(angleBetween(q0, q)).toBeCloseTo(t * phi, 9);
    }
  });

  it('the linear interpolation leaves the sphere, NLERP returns to it but is uneven', () => {
    expect(lerp(q0, q1, 0.5).norm()).toBeLessThan(0.99);
    const phi = angleBetween(q0, q1);
    expect(nlerp(q0, q1, 0.5).norm()).toBeCloseTo(1, 12);
    expect(angleBetween(q0, nlerp(q0, q1, 0.5))).toBeCloseTo(phi / 2, 9);   // symmetric: the middle is right
    expect(Math.abs(angleBetween(q0, nlerp(q0, q1, 0.25)) - phi / 4)).toBeGreaterThan(1);   // but not at a quarter
  });

  it('the matrix entries interpolated give no rotation: det < 1 in between', () => {
    const M = lerpMatrix(eulerMatrix(A), eulerMatrix(B), 0.5);
    expect(M.determinant()).toBeLessThan(0.9);
    const MtM = M.transpose().postMultiply(M);
    expect(MtM.equals(Mat3.identity(), 1e-3)).toBe(false);
  });

  it('agrees with gl-matrix quat.slerp when q0·q1 >= 0', () => {
    const k = keys(A, B, true);
    const g = quat.slerp(quat.create(), [k.q0.q1, k.q0.q2, k.q0.q3, k.q0.q0], [k.q1.q1, k.q1.q2, k.q1.q3, k.q1.q0], 0.3);
    const q = Quaternion.slerp(k.q0, k.q1, 0.3);
    expect([q.q1, q.q2, q.q3, q.q0]).toBeCloseToVec(Array.from(g), 1e-6);
  });
});

describe('the plane of q0 and q1', () => {
  const { q0, q1 } = keys(A, B, false);
  it('q0 is (1, 0), q1 is (cos phi, sin phi), SLERP points on the unit circle at angle t phi', () => {
    const phi = (angleBetween(q0, q1) * Math.PI) / 180;
    expect(planeCoordinates(q0, q1, q0)).toEqual({ x: expect.closeTo(1, 12), y: expect.closeTo(0, 12) });
    const p1 = planeCoordinates(q0, q1, q1)!;
    expect([p1.x, p1.y]).toBeCloseToVec([Math.cos(phi), Math.sin(phi)], 1e-12);
    const p = planeCoordinates(q0, q1, Quaternion.slerp(q0, q1, 0.4))!;
    expect([p.x, p.y]).toBeCloseToVec([Math.cos(0.4 * phi), Math.sin(0.4 * phi)], 1e-9);
  });

  it('collinear keys (q1 = q0 or q1 = -q0) have no plane: null, and SLERP stays at q0', () => {
    expect(planeCoordinates(q0, q0, q0)).toBeNull();
    expect(planeCoordinates(q0, q0.negate(), q0)).toBeNull();
    expect(Quaternion.slerp(q0, q0.negate(), 0.5)).toBeCloseToVec(q0);
    expect(interpolatedMatrix('slerp', A, A, 0.5, false)).toBeCloseToMat(eulerMatrix(A), 1e-12);
    expect(() => nlerp(q0, q0.negate(), 0.5)).toThrow(RangeError);
  });

  it('rotationAngleBetween: q and -q are the same orientation', () => {
    expect(rotationAngleBetween(q0, q0.negate())).toBeCloseTo(0, 4);   // arccos near 1 loses half the digits
    expect(rotationAngleBetween(Quaternion.identity(), Quaternion.fromAxisAngle(70, new Vec3(1, 2, 3)))).toBeCloseTo(70, 9);
  });
});


describe('tolerances of the interpolation (the math policy: relative, DEGENERATE)', () => {
  it('nlerp refuses a = -b at t = 1/2 however large the quaternions, and takes a nearly opposite pair', () => {
    const q = Quaternion.fromAxisAngle(40, new Vec3(0, 0, 1));
    for (const k of [1, 1e-8, 1e8]) {
      const a = q.scale(k);
      expect(() => nlerp(a, a.scale(-1), 0.5)).toThrow(/a = -b/);
    }
    const near = Quaternion.fromAxisAngle(40.001, new Vec3(0, 0, 1)).scale(-1);
    expect(nlerp(q, near, 0.5).norm()).toBeCloseTo(1, 12);
  });

  it('planeCoordinates: collinear up to rounding gives null, a small but real angle does not', () => {
    const q = Quaternion.fromAxisAngle(30, new Vec3(1, 2, 2).normalize());
    expect(planeCoordinates(q, q, q)).toBeNull();
    expect(planeCoordinates(q, q.scale(-1), q)).toBeNull();
    const apart = Quaternion.fromAxisAngle(30.01, new Vec3(1, 2, 2).normalize());
    expect(planeCoordinates(q, apart, q)).toEqual({ x: expect.closeTo(1, 12), y: expect.closeTo(0, 12) });
  });
});
