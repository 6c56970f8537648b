// Quaternion: properties, cross-checks against gl-matrix, degenerate cases, immutability.
import fc from 'fast-check';
import { mat3, quat } from 'gl-matrix';
import { describe, expect, it } from 'vitest';
import { Mat3, Mat4, Quaternion, Vec3 } from '../../../src/math';
import { angleDeg, nonZeroVec3, unitQuaternion, vec3 } from './arbitraries';

const coord = fc.double({ min: -10, max: 10, noNaN: true });
const anyQuaternion = fc.tuple(coord, coord, coord, coord).map(([a, b, c, d]) => new Quaternion(a, b, c, d));
/** gl-matrix stores [x, y, z, w], scalar last. */
const toGl = (q: Quaternion) => [q.q1, q.q2, q.q3, q.q0] as [number, number, number, number];
const fromGl = (g: ArrayLike<number>) => new Quaternion(g[3]!, g[0]!, g[1]!, g[2]!);
const unitT = fc.double({ min: 0, max: 1, noNaN: true });

describe('Quaternion', () => {
  it('product (7.2) is associative, agrees with gl-matrix, and |q1 q2| = |q1| |q2| (7.6)', () => {
    fc.assert(
      fc.property(anyQuaternion, anyQuaternion, anyQuaternion, (a, b, c) => {
        expect(a.multiply(b).multiply(c)).toBeCloseToVec(a.multiply(b.multiply(c)), 1e-9);
        expect(a.multiply(b)).toBeCloseToVec(fromGl(quat.multiply([0, 0, 0, 1], toGl(a), toGl(b))), 1e-12);
        expect(a.multiply(b).norm()).toBeCloseTo(a.norm() * b.norm(), 9);
      }),
    );
  });

  it('inverse: q q^-1 = q^-1 q = 1 for q != 0 (7.8)', () => {
    fc.assert(
      fc.property(anyQuaternion.filter((q) => q.norm() > 0.1), (q) => {
        expect(q.multiply(q.inverse())).toBeCloseToVec([1, 0, 0, 0], 1e-12);
        expect(q.inverse().multiply(q)).toBeCloseToVec([1, 0, 0, 0], 1e-12);
      }),
    );
  });

  it('fromAxisAngle agrees with gl-matrix setAxisAngle; the rotation matrix (7.16) equals the Rodrigues matrix (4.11)', () => {
    fc.assert(
      fc.property(angleDeg, nonZeroVec3, (angle, axis) => {
        const q = Quaternion.fromAxisAngle(angle, axis);
        const n = axis.normalize();
        const g = quat.setAxisAngle([0, 0, 0, 1], [n.x, n.y, n.z], (angle * Math.PI) / 180);
        expect(q).toBeCloseToVec(fromGl(g), 1e-12);
        expect(q.toMat3()).toBeCloseToMat(Mat3.rotate(angle, axis), 1e-12);
        expect(q.toMat4()).toBeCloseToMat(Mat4.rotate(angle, axis), 1e-12);
        expect(q.toMat3()).toBeCloseToMat(Mat3.fromColumnMajor(mat3.fromQuat(new Array<number>(9), toGl(q))), 1e-12);
      }),
    );
  });

  it('rotate(v) = q v conj(q) (7.12) equals the matrix image, and the matrix is a rotation', () => {
    fc.assert(
      fc.property(unitQuaternion, vec3, (q, v) => {
        expect(q.rotate(v)).toBeCloseToVec(q.toMat3().transform(v), 1e-9);
        const r = q.toMat3();
        expect(r.transpose().postMultiply(r)).toBeCloseToMat(Mat3.identity(), 1e-12);
        expect(r.determinant()).toBeCloseTo(1, 12);
      }),
    );
  });

  it('q and -q give the same rotation', () => {
    fc.assert(
      fc.property(unitQuaternion, vec3, (q, v) => {
        expect(q.negate().toMat3()).toBeCloseToMat(q.toMat3(), 1e-12);
        expect(q.negate().rotate(v)).toBeCloseToVec(q.rotate(v), 1e-9);
      }),
    );
  });

  it('the quaternion of R2 R1 is q2 q1', () => {
    fc.assert(
      fc.property(unitQuaternion, unitQuaternion, (q1, q2) => {
        expect(q2.multiply(q1).toMat3()).toBeCloseToMat(q2.toMat3().postMultiply(q1.toMat3()), 1e-12);
      }),
    );
  });

  it('toAxisAngle undoes fromAxisAngle for angles in (0, 360) (7.11)', () => {
    const angle = fc.double({ min: 0.01, max: 359.99, noNaN: true });
    fc.assert(
      fc.property(angle, nonZeroVec3, (phi, axis) => {
        const back = Quaternion.fromAxisAngle(phi, axis).toAxisAngle();
        expect(back.angle).toBeCloseTo(phi, 6);
        expect(back.axis).toBeCloseToVec(axis.normalize(), 1e-6);
      }),
    );
  });

  it('toAxisAngle keeps small angles: 1e-6 and 1e-4 degrees come back to 1e-9 (2 arccos(q0) gives 0 and 1e-4 off)', () => {
    // q0 = cos(phi/2) rounds to 1 for phi = 1e-6 degrees, so 2 arccos(q0) is 0; atan2(|q|, q0) is not.
    for (const phi of [1e-6, 1e-4, 0.01]) {
      const { angle, axis } = Quaternion.fromAxisAngle(phi, new Vec3(0, 3, 4)).toAxisAngle();
      expect(Math.abs(angle - phi) / phi).toBeLessThan(1e-9);
      expect(axis).toBeCloseToVec([0, 0.6, 0.8], 1e-9);
    }
    // Near 360 degrees (q0 near -1) as well:
    const near360 = Quaternion.fromAxisAngle(360 - 1e-6, Vec3.E3).toAxisAngle();
    expect(360 - near360.angle).toBeCloseTo(1e-6, 12);
  });

  describe('rounded unit quaternions (the notes print 3-4 digits)', () => {
    // 7.4, example 3: |(-0.911, 0.2, 0.2, 0.3)| = 0.99996.
    const printed = new Quaternion(-0.911, 0.2, 0.2, 0.3);

    it('|q| = 0.99996 is accepted and normalised by every operation that reads q as a rotation', () => {
      expect(printed.norm()).toBeCloseTo(0.99996, 5);
      const unit = printed.normalize();
      expect(printed.toAxisAngle().angle).toBeCloseTo(unit.toAxisAngle().angle, 12);
      expect(printed.toAxisAngle().axis).toBeCloseToVec(unit.toAxisAngle().axis, 1e-12);
      expect(printed.toMat3()).toBeCloseToMat(unit.toMat3(), 1e-12);
      expect(printed.toMat4()).toBeCloseToMat(unit.toMat4(), 1e-12);
      expect(printed.rotate(new Vec3(1, 2, 3))).toBeCloseToVec(unit.rotate(new Vec3(1, 2, 3)), 1e-12);
      expect(Quaternion.slerp(printed, Quaternion.identity(), 0.3)).toBeCloseToVec(Quaternion.slerp(unit, Quaternion.identity(), 0.3), 1e-12);
      expect(printed.toMat3().determinant()).toBeCloseTo(1, 12); // a rotation, not a rotation times 0.99992
    });

    it('norms within 1e-3 of 1 are accepted, clearly non-unit quaternions (0.998, 1.002, 2) are refused', () => {
      expect(() => new Quaternion(0.9991, 0, 0, 0).toMat3()).not.toThrow();
      expect(() => new Quaternion(1.0009, 0, 0, 0).rotate(Vec3.E1)).not.toThrow();
      expect(() => new Quaternion(0.998, 0, 0, 0).toAxisAngle()).toThrow(/needs a unit quaternion, \|q\| = 0\.998; call normalize\(\) first/);
      expect(() => new Quaternion(1.002, 0, 0, 0).toMat3()).toThrow(/^Quaternion\.toMat3: needs a unit quaternion/);
      expect(() => new Quaternion(0, 2, 0, 0).rotate(Vec3.E1)).toThrow(/^Quaternion\.rotate: /);
      expect(() => Quaternion.slerp(Quaternion.identity(), new Quaternion(0, 0, 0.5, 0), 0.5)).toThrow(/^Quaternion\.slerp: /);
    });
  });

  it('tiny quaternions: normalize and inverse do not underflow to a false zero quaternion', () => {
    const tiny = new Quaternion(0, 3e-200, 0, 4e-200);
    expect(tiny.norm()).toBeCloseTo(5e-200, 210);
    expect(tiny.normalize()).toBeCloseToVec([0, 0.6, 0, 0.8], 1e-15);
    expect(new Quaternion(1e-200, 0, 0, 0).inverse().q0).toBeCloseTo(1e200, -185);
  });

  describe('slerp (7.17)', () => {
    it('stays on the unit sphere and hits both ends', () => {
      fc.assert(
        fc.property(unitQuaternion, unitQuaternion, unitT, (a, b, t) => {
          fc.pre(Math.abs(a.dot(b)) < 1 - 1e-6);
          expect(Quaternion.slerp(a, b, t).norm()).toBeCloseTo(1, 12);
          expect(Quaternion.slerp(a, b, 0)).toBeCloseToVec(a, 1e-12);
          expect(Quaternion.slerp(a, b, 1)).toBeCloseToVec(b, 1e-9);
        }),
      );
    });

    it('runs at constant angular speed: the angle to a is t times the angle to b', () => {
      fc.assert(
        fc.property(unitQuaternion, unitQuaternion, unitT, (a, b, t) => {
          fc.pre(Math.abs(a.dot(b)) < 1 - 1e-6);
          const phi = Math.acos(a.dot(b));
          const qt = Quaternion.slerp(a, b, t);
          expect(Math.acos(Math.min(1, a.dot(qt)))).toBeCloseTo(t * phi, 6);
        }),
      );
    });

    it('agrees with gl-matrix slerp; gl-matrix takes the short way, which is slerp towards -b when a.b < 0', () => {
      fc.assert(
        fc.property(unitQuaternion, unitQuaternion, unitT, (a, b, t) => {
          fc.pre(Math.abs(a.dot(b)) < 1 - 1e-6);
          const g = fromGl(quat.slerp([0, 0, 0, 1], toGl(a), toGl(b), t));
          const shortB = a.dot(b) < 0 ? b.negate() : b;
          expect(Quaternion.slerp(a, shortB, t)).toBeCloseToVec(g, 1e-9);
        }),
      );
    });

    it('nearly equal quaternions: no division by ~0, the result is a unit quaternion between them', () => {
      const a = Quaternion.fromAxisAngle(40, new Vec3(1, 2, 3));
      const b = Quaternion.fromAxisAngle(40 + 1e-8, new Vec3(1, 2, 3));
      const mid = Quaternion.slerp(a, b, 0.5);
      expect(mid.norm()).toBeCloseTo(1, 14);
      expect(mid).toBeCloseToVec(Quaternion.fromAxisAngle(40 + 5e-9, new Vec3(1, 2, 3)), 1e-12);
      expect(Quaternion.slerp(a, a, 0.3)).toBeCloseToVec(a, 1e-15);
    });

    it('q and -q (the same rotation, sin(phi) = 0): the result is q for every t, as the notes set R(t) = R0', () => {
      const a = Quaternion.fromAxisAngle(70, new Vec3(0, 1, 0));
      for (const t of [0, 0.5, 1]) expect(Quaternion.slerp(a, a.negate(), t)).toBeCloseToVec(a);
    });
  });

  describe('degenerate input', () => {
    it('zero quaternion: inverse and normalize throw', () => {
      const zero = new Quaternion(0, 0, 0, 0);
      expect(() => zero.inverse()).toThrow(/zero quaternion/);
      expect(() => zero.normalize()).toThrow(/zero quaternion/);
    });

    it('zero axis, NaN components', () => {
      expect(() => Quaternion.fromAxisAngle(30, Vec3.ZERO)).toThrow(/zero vector/);
      expect(() => new Quaternion(Number.NaN, 0, 0, 0)).toThrow(/finite/);
      expect(() => Quaternion.fromAxisAngle(Infinity, Vec3.E1)).toThrow(/finite/);
    });

    it('operations that read q as a rotation refuse non-unit quaternions', () => {
      const q = new Quaternion(1, 1, 0, 0);
      expect(() => q.rotate(Vec3.E1)).toThrow(/unit quaternion/);
      expect(() => q.toMat3()).toThrow(/unit quaternion/);
      expect(() => q.toAxisAngle()).toThrow(/normalize\(\) first/);
      expect(() => Quaternion.slerp(q, Quaternion.identity(), 0.5)).toThrow(/unit quaternion/);
      expect(q.normalize().toMat3()).toBeCloseToMat(Mat3.rotateX(90));
    });
  });

  it('operations leave their inputs unchanged and toArray returns a copy (scalar first)', () => {
    const a = Quaternion.fromAxisAngle(30, new Vec3(1, 1, 1));
    const b = new Quaternion(3, 1, 4, 5);
    const before = [a.toString(), Array.from(b.toArray())];
    a.multiply(b);
    b.inverse();
    b.normalize();
    a.conjugate();
    a.rotate(Vec3.E1);
    Quaternion.slerp(a, Quaternion.identity(), 0.5);
    expect([a.toString(), Array.from(b.toArray())]).toEqual(before);
    expect(Array.from(b.toArray())).toEqual([3, 1, 4, 5]);
    const out = b.toArray();
    out[0] = 0;
    expect(b.q0).toBe(3);
  });
});
