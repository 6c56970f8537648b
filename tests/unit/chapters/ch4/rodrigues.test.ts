import { mat4, vec3 } from 'gl-matrix';
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { Mat3, Vec3 } from '../../../../src/math';
import { angleFromTrace, decompose, rodrigues } from '../../../../src/chapters/ch4/rodrigues';

describe('ch4 Rodrigues', () => {
  it('the example of 4.5: a = (1,1,1)/√3, phi = 30° maps e1 to the first column (0.9107, 0.3333, -0.2440)', () => {
    const a = new Vec3(1, 1, 1).normalize();
    const x = rodrigues(new Vec3(1, 0, 0), a, 30);
    expect(x.x).toBeCloseTo(0.9107, 4);
    expect(x.y).toBeCloseTo(0.3333, 4);
    expect(x.z).toBeCloseTo(-0.244, 4);
  });

  it('agrees with gl-matrix fromRotation (in double precision) for random axes, angles and points', () => {
    const n = fc.double({ min: -3, max: 3, noNaN: true });
    fc.assert(fc.property(n, n, n, n, n, n, fc.double({ min: -360, max: 360, noNaN: true }), (ax, ay, az, x, y, z, phi) => {
      fc.pre(Math.hypot(ax, ay, az) > 1e-3);
      const a = new Vec3(ax, ay, az).normalize();
      const ours = rodrigues(new Vec3(x, y, z), a, phi);
      // Plain arrays, not mat4.create(): gl-matrix's default Float32Array would cost 7 digits.
      const m = mat4.fromRotation(new Array<number>(16).fill(0) as unknown as mat4, (phi * Math.PI) / 180, [a.x, a.y, a.z])!;
      const theirs = vec3.transformMat4([0, 0, 0], [x, y, z], m);
      expect(ours).toBeCloseToVec(theirs, 1e-12);
    }));
  });

  it('decompose: x0 along a, u perpendicular, |v| = |u|', () => {
    const a = new Vec3(0, 0, 1);
    const { x0, u, v } = decompose(new Vec3(1, 2, 3), a);
    // By hand: x0 = (0, 0, 3), u = (1, 2, 0), v = e3 x (1, 2, 3) = (-2, 1, 0); exact in binary.
    expect([x0.x, x0.y, x0.z]).toEqual([0, 0, 3]);
    expect([u.x, u.y, u.z]).toEqual([1, 2, 0]);
    expect([v.x, v.y, v.z]).toEqual([-2, 1, 0]);
    const b = new Vec3(1, 1, 1).normalize();
    const d = decompose(new Vec3(2, -1, 0.5), b);
    expect(d.u.dot(b)).toBeCloseTo(0, 15);
    expect(d.v.length()).toBeCloseTo(d.u.length(), 15);
  });

  it('the trace gives the angle back (4.12)', () => {
    for (const phi of [0, 30, 90, 135, 180]) expect(angleFromTrace(Mat3.rotate(phi, new Vec3(1, 2, -1)))).toBeCloseTo(phi, 4);   // acos is ill-conditioned near 180°
  });

  it('takes the notes\' rounded axis (|a| within UNIT_TOLERANCE of 1) and normalises it', () => {
    const printed = new Vec3(0.577, 0.577, 0.577);          // (1,1,1)/√3 to three digits: |a| = 0.99939
    expect(Math.abs(printed.length() - 1)).toBeGreaterThan(1e-9);
    expect(rodrigues(new Vec3(1, 0, 0), printed, 30)).toBeCloseToVec(rodrigues(new Vec3(1, 0, 0), new Vec3(1, 1, 1).normalize(), 30), 1e-15);
    expect(rodrigues(new Vec3(2, -1, 3), new Vec3(0, 0, 1.0009), 90)).toBeCloseToVec([1, 2, 3], 1e-15);
  });

  it('refuses an axis that is clearly not a unit vector, with a message naming |a|', () => {
    for (const axis of [new Vec3(0, 0, 2), new Vec3(0, 0.9, 0), new Vec3(0, 0, 1.0011), Vec3.ZERO]) {
      expect(() => rodrigues(new Vec3(1, 0, 0), axis, 10)).toThrow(/rodrigues: the axis must be a unit vector \(\|a\| = 1 within 0\.001\), but \|a\| = /);
    }
  });
});
