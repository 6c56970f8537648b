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

  it('agrees with gl-matrix fromRotation for random axes, angles and points', () => {
    const n = fc.double({ min: -3, max: 3, noNaN: true });
    fc.assert(fc.property(n, n, n, n, n, n, fc.double({ min: -360, max: 360, noNaN: true }), (ax, ay, az, x, y, z, phi) => {
      fc.pre(Math.hypot(ax, ay, az) > 1e-3);
      const a = new Vec3(ax, ay, az).normalize();
      const ours = rodrigues(new Vec3(x, y, z), a, phi);
      const m = mat4.fromRotation(mat4.create(), (phi * Math.PI) / 180, [a.x, a.y, a.z])!;
      const theirs = vec3.transformMat4(vec3.create(), [x, y, z], m);
      expect(ours.x).toBeCloseTo(theirs[0]!, 4);
      expect(ours.y).toBeCloseTo(theirs[1]!, 4);
      expect(ours.z).toBeCloseTo(theirs[2]!, 4);
    }));
  });

  it('decompose: x0 along a, u perpendicular, |v| = |u|', () => {
    const a = new Vec3(0, 0, 1);
    const { x0, u, v } = decompose(new Vec3(1, 2, 3), a);
    expect(x0.z).toBe(3);
    expect(u.dot(a)).toBeCloseTo(0);
    expect(v.length()).toBeCloseTo(u.length());
  });

  it('the trace gives the angle back (4.12)', () => {
    for (const phi of [0, 30, 90, 135, 180]) expect(angleFromTrace(Mat3.rotate(phi, new Vec3(1, 2, -1)))).toBeCloseTo(phi, 4);   // acos is ill-conditioned near 180°
  });

  it('refuses an axis that is not a unit vector', () => {
    expect(() => rodrigues(new Vec3(1, 0, 0), new Vec3(0, 0, 2), 10)).toThrow(RangeError);
  });
});
