// Worked examples of chapter 7 (Quaternionen).
import { describe, expect, it } from 'vitest';
import { Mat3, Quaternion, Vec3 } from '../../../../src/math';

const q = (a: number, b: number, c: number, d: number) => new Quaternion(a, b, c, d);
const v = (x: number, y: number, z: number) => new Vec3(x, y, z);

describe('7.1/7.2 Definition und Multiplikation', () => {
  const one = q(1, 0, 0, 0);
  const i = q(0, 1, 0, 0);
  const j = q(0, 0, 1, 0);
  const k = q(0, 0, 0, 1);

  it('products of the basis vectors (7.1): i i = j j = k k = -1, i j = k, j k = i, k i = j, j i = -k', () => {
    for (const u of [i, j, k]) expect(u.multiply(u)).toBeCloseToVec(one.negate());
    expect(i.multiply(j)).toBeCloseToVec(k);
    expect(j.multiply(k)).toBeCloseToVec(i);
    expect(k.multiply(i)).toBeCloseToVec(j);
    expect(j.multiply(i)).toBeCloseToVec(k.negate());
    expect(k.multiply(j)).toBeCloseToVec(i.negate());
    expect(i.multiply(k)).toBeCloseToVec(j.negate());
  });

  it('example: (3, 1, 4, 5) (2, 3, 1, 2) = (-11, 14, 24, 5) (7.2)', () => {
    expect(q(3, 1, 4, 5).multiply(q(2, 3, 1, 2))).toBeCloseToVec([-11, 14, 24, 5]);
  });

  it('the same example in scalar/vector form (a0 b0 - a.b, a0 b + b0 a + a x b) (7.3), worked by hand', () => {
    // a0 b0 - a.b = 6 - (3 + 4 + 10) = -11;
    // a0 b + b0 a + a x b = (9, 3, 6) + (2, 8, 10) + (1, 4, 5) x (3, 1, 2) = (11, 11, 16) + (3, 13, -11).
    expect(v(1, 4, 5).cross(v(3, 1, 2))).toBeCloseToVec([3, 13, -11], 0);
    expect(q(3, 1, 4, 5).multiply(q(2, 3, 1, 2))).toBeCloseToVec([-11, 14, 24, 5], 0);
  });

  it('pure quaternions: a b = (-a.b, a x b); (1, -2, 3)(3, -2, 4) = (-19, -2, 5, 4) with a x b from 2.3', () => {
    const a = Quaternion.fromVector(v(1, -2, 3));
    const b = Quaternion.fromVector(v(3, -2, 4));
    expect(a.multiply(b)).toBeCloseToVec([-19, -2, 5, 4], 0);
    expect(b.multiply(a)).toBeCloseToVec([-19, 2, -5, -4], 0); // b x a = -(a x b)
  });

  it('not commutative, but a real factor commutes: 3 a = a 3', () => {
    const a = q(3, 1, 4, 5);
    const b = q(2, 3, 1, 2);
    expect(a.multiply(b).equals(b.multiply(a))).toBe(false);
    expect(q(3, 0, 0, 0).multiply(a)).toBeCloseToVec(a.scale(3));
    expect(a.multiply(q(3, 0, 0, 0))).toBeCloseToVec(a.scale(3));
  });
});

describe('7.3 Konjugation und Inversion', () => {
  const a = q(3, 1, 4, 5);
  const b = q(2, 3, 1, 2);

  it('q conj(q) = conj(q) q = |q|^2 (7.4) and conj(q1 q2) = conj(q2) conj(q1) (7.5)', () => {
    expect(a.multiply(a.conjugate())).toBeCloseToVec([51, 0, 0, 0]);
    expect(a.conjugate().multiply(a)).toBeCloseToVec([51, 0, 0, 0]);
    expect(a.multiply(b).conjugate()).toBeCloseToVec(b.conjugate().multiply(a.conjugate()));
  });

  it('|q1 q2| = |q1| |q2| (7.6) and a b = conj(b a) for pure quaternions (7.7)', () => {
    expect(a.multiply(b).norm()).toBeCloseTo(a.norm() * b.norm(), 12);
    const pa = Quaternion.fromVector(v(1, 2, 3));
    const pb = Quaternion.fromVector(v(-2, 0, 1));
    expect(pa.multiply(pb)).toBeCloseToVec(pb.multiply(pa).conjugate());
  });

  it('example: (3, 5, 2, 1)^-1 = (3, -5, -2, -1) / 39 (7.8)', () => {
    const x = q(3, 5, 2, 1);
    expect(x.inverse()).toBeCloseToVec([3 / 39, -5 / 39, -2 / 39, -1 / 39]);
    expect(x.multiply(x.inverse())).toBeCloseToVec([1, 0, 0, 0]);
  });

  it('for a unit quaternion the inverse is the conjugate (7.9)', () => {
    const u = q(3, 5, 2, 1).normalize();
    expect(u.inverse()).toBeCloseToVec(u.conjugate());
  });
});

describe('7.4 Quaternionen und Drehungen', () => {
  it('the quaternion of R(phi, n) is (cos(phi/2), sin(phi/2) n) (7.10), a unit quaternion (by hand)', () => {
    // 120 degrees about (1, 1, 1): cos 60 = 1/2 and sin 60 / sqrt(3) = 1/2.
    expect(Quaternion.fromAxisAngle(120, v(1, 1, 1))).toBeCloseToVec([0.5, 0.5, 0.5, 0.5], 1e-15);
    // 180 degrees about (0, 3, 4): (0, 0, 3/5, 4/5).
    expect(Quaternion.fromAxisAngle(180, v(0, 3, 4))).toBeCloseToVec([0, 0, 0.6, 0.8], 1e-15);
    // 90 degrees about -e2: (sqrt(2)/2, 0, -sqrt(2)/2, 0).
    expect(Quaternion.fromAxisAngle(90, v(0, -7, 0))).toBeCloseToVec([Math.SQRT1_2, 0, -Math.SQRT1_2, 0], 1e-15);
    expect(Quaternion.fromAxisAngle(100, v(1, 2, 2)).norm()).toBeCloseTo(1, 14);
  });

  it('R(phi, n) and R(-phi, -n) have the same quaternion', () => {
    expect(Quaternion.fromAxisAngle(70, v(1, 2, 3))).toBeCloseToVec(Quaternion.fromAxisAngle(-70, v(-1, -2, -3)));
  });

  it('example 1: 60 degrees about the x1-axis is (sqrt(3)/2, 1/2, 0, 0)', () => {
    expect(Quaternion.fromAxisAngle(60, Vec3.E1)).toBeCloseToVec([Math.sqrt(3) / 2, 0.5, 0, 0]);
  });

  it('example 2: angle 0 is the identity (1, 0, 0, 0), and (+-1, 0) read back as the identity', () => {
    expect(Quaternion.fromAxisAngle(0, v(3, 1, 2))).toBeCloseToVec([1, 0, 0, 0]);
    expect(Quaternion.identity().toAxisAngle().angle).toBe(0);
    expect(q(-1, 0, 0, 0).toAxisAngle().angle).toBeCloseTo(360, 12);
  });

  it('example 3: (-0.911, 0.2, 0.2, 0.3) is the rotation by 311.29 degrees about (0.4851, 0.4851, 0.7276) (7.11)', () => {
    // The printed quaternion is rounded (|q| = 0.99996); toAxisAngle accepts it and normalises it,
    // which moves the angle by 0.01 degrees (311.298 instead of 311.288), within the example's rounding.
    const { angle, axis } = q(-0.911, 0.2, 0.2, 0.3).toAxisAngle();
    expect(Math.abs(angle - 311.29)).toBeLessThan(0.01);
    expect(axis).toBeCloseToVec([0.4851, 0.4851, 0.7276], 1e-4);
  });

  it('Satz 7.4.1: q x conj(q) is the rotated vector (7.12), the same as Rodrigues (7.14)', () => {
    const x = v(2, -1, 0.5);
    const rq = Quaternion.fromAxisAngle(30, v(1, 1, 1)).rotate(x);
    expect(rq).toBeCloseToVec(Mat3.rotate(30, v(1, 1, 1)).transform(x));
    const qx = Quaternion.fromAxisAngle(30, v(1, 1, 1));
    expect(qx.multiply(Quaternion.fromVector(x)).multiply(qx.conjugate()).q0).toBeCloseTo(0, 14); // a pure quaternion
  });

  it('consequence 1: the matrix from the components (7.15, 7.16) is the Rodrigues matrix', () => {
    const x = Quaternion.fromAxisAngle(30, v(1, 1, 1));
    expect(x.toMat3()).toBeCloseToMat([
      [0.9107, -0.244, 0.3333],
      [0.3333, 0.9107, -0.244],
      [-0.244, 0.3333, 0.9107],
    ], 5e-5);
    // q = (1/2, 1/2, 1/2, 1/2), 120 degrees about (1, 1, 1), permutes the axes e1 -> e2 -> e3 -> e1;
    // (7.15) by hand: diagonal 1/4 + 1/4 - 1/4 - 1/4 = 0, entry (1, 3) 2 (1/4 + 1/4) = 1, ...
    expect(q(0.5, 0.5, 0.5, 0.5).toMat3()).toBeCloseToMat([[0, 0, 1], [1, 0, 0], [0, 1, 0]], 0);
  });

  it('consequence 2: 60 degrees about x, then 45 about z is q2 q1 = (0.8001, 0.4619, 0.1913, 0.3314), 73.72 degrees about (0.7701, 0.3190, 0.5525)', () => {
    const q1 = Quaternion.fromAxisAngle(60, Vec3.E1);
    const q2 = Quaternion.fromAxisAngle(45, Vec3.E3);
    const composed = q2.multiply(q1);
    expect(composed).toBeCloseToVec([0.8001, 0.4619, 0.1913, 0.3314], 1e-4);
    const { angle, axis } = composed.toAxisAngle();
    expect(angle).toBeCloseTo(73.72, 2);
    expect(axis).toBeCloseToVec([0.7701, 0.319, 0.5525], 1e-4);
    // The quaternion of R2 R1 is q2 q1.
    expect(composed.toMat3()).toBeCloseToMat(Mat3.rotateZ(45).postMultiply(Mat3.rotateX(60)));
  });
});

describe('7.5 Interpolation von Drehungen (SLERP)', () => {
  const axis = v(1, -2, 2);
  const a = Quaternion.identity();
  const b = Quaternion.fromAxisAngle(120, axis);

  it('q(0) = q0, q(1) = q1, and q(t) stays a unit quaternion (7.17)', () => {
    expect(Quaternion.slerp(a, b, 0)).toBeCloseToVec(a);
    expect(Quaternion.slerp(a, b, 1)).toBeCloseToVec(b);
    for (const t of [0.1, 0.25, 0.5, 0.9]) expect(Quaternion.slerp(a, b, t).norm()).toBeCloseTo(1, 14);
  });

  it('from the identity to R(phi, n), q(t) is R(t phi, n): the angle grows linearly', () => {
    for (const t of [0.25, 0.5, 0.75]) {
      expect(Quaternion.slerp(a, b, t)).toBeCloseToVec(Quaternion.fromAxisAngle(120 * t, axis));
    }
  });

  it('what (7.17) means geometrically: q(t) runs on the great circle through q0 and q1 at constant speed', () => {
    // For quaternions of different axes: q(t) is a unit vector in the plane of q0 and q1 with
    // angle t phi to q0 and (1 - t) phi to q1, phi = arccos(q0.q1); these determine q(t).
    const q0 = Quaternion.fromAxisAngle(20, v(0, 1, 0));
    const q1 = Quaternion.fromAxisAngle(80, v(1, 1, 0));
    const phi = Math.acos(q0.dot(q1));
    for (const t of [0.1, 0.3, 0.5, 0.8]) {
      const qt = Quaternion.slerp(q0, q1, t);
      expect(qt.norm()).toBeCloseTo(1, 14);
      expect(qt.dot(q0)).toBeCloseTo(Math.cos(t * phi), 14);
      expect(qt.dot(q1)).toBeCloseTo(Math.cos((1 - t) * phi), 14);
      // In the plane of q0 and q1: the Gram determinant of (q0, q1, qt) vanishes.
      const g = [[1, q0.dot(q1), q0.dot(qt)], [q1.dot(q0), 1, q1.dot(qt)], [qt.dot(q0), qt.dot(q1), qt.dot(qt)]];
      const gram = g[0]![0]! * (g[1]![1]! * g[2]![2]! - g[1]![2]! * g[2]![1]!) - g[0]![1]! * (g[1]![0]! * g[2]![2]! - g[1]![2]! * g[2]![0]!) + g[0]![2]! * (g[1]![0]! * g[2]![1]! - g[1]![1]! * g[2]![0]!);
      expect(Math.abs(gram)).toBeLessThan(1e-14);
    }
  });
});
