// Vec3: properties, degenerate cases and immutability (worked examples are in examples/kapitel2).
import fc from 'fast-check';
import { vec3 as glVec3 } from 'gl-matrix';
import { describe, expect, it } from 'vitest';
import { Vec3 } from '../../../src/math';
import { nonZeroVec3, vec3 } from './arbitraries';

describe('Vec3', () => {
  it('cross product is perpendicular to both factors and anticommutative', () => {
    fc.assert(
      fc.property(vec3, vec3, (a, b) => {
        const c = a.cross(b);
        const scale = Math.max(1, a.length() * b.length() * Math.max(1, a.length(), b.length()));
        expect(Math.abs(c.dot(a)) / scale).toBeLessThan(1e-12);
        expect(Math.abs(c.dot(b)) / scale).toBeLessThan(1e-12);
        expect(b.cross(a)).toBeCloseToVec(c.negate());
      }),
    );
  });

  it('agrees with gl-matrix on cross, dot, length and normalize', () => {
    fc.assert(
      fc.property(nonZeroVec3, nonZeroVec3, (a, b) => {
        const ga = [a.x, a.y, a.z] as [number, number, number];
        const gb = [b.x, b.y, b.z] as [number, number, number];
        expect(a.cross(b)).toBeCloseToVec(glVec3.cross([0, 0, 0], ga, gb), 1e-12);
        expect(a.dot(b)).toBeCloseTo(glVec3.dot(ga, gb), 10);
        expect(a.length()).toBeCloseTo(glVec3.length(ga), 12);
        expect(a.normalize()).toBeCloseToVec(glVec3.normalize([0, 0, 0], ga), 1e-12);
        // gl-matrix uses arccos, which is off by up to ~1e-6 degrees for (anti)parallel vectors.
        expect(Math.abs(a.angle(b) - (glVec3.angle(ga, gb) * 180) / Math.PI)).toBeLessThan(1e-5);
      }),
    );
  });

  it('angle lies in 0..180 and is symmetric; projectOnto leaves a perpendicular rest', () => {
    fc.assert(
      fc.property(nonZeroVec3, nonZeroVec3, (a, b) => {
        const phi = a.angle(b);
        expect(phi).toBeGreaterThanOrEqual(0);
        expect(phi).toBeLessThanOrEqual(180);
        expect(b.angle(a)).toBeCloseTo(phi, 9);
        const rest = a.subtract(a.projectOnto(b));
        expect(Math.abs(rest.dot(b)) / Math.max(1, a.length() * b.length())).toBeLessThan(1e-12);
      }),
    );
  });

  it('angle of parallel and antiparallel vectors is 0 and 180 to 1e-12 degrees (arccos alone is off by ~1e-6)', () => {
    const a = new Vec3(0.1, 0.2, 0.3);
    expect(a.angle(a.scale(3))).toBeLessThan(1e-12);
    expect(180 - a.angle(a.scale(-3))).toBeLessThan(1e-12);
  });

  it('toString shows 4 decimals at most', () => {
    expect(new Vec3(1, -0.5, 1 / 3).toString()).toBe('(1, -0.5, 0.3333)');
  });

  describe('degenerate input', () => {
    it('zero vector: normalize, angle and projectOnto throw a RangeError naming it', () => {
      expect(() => Vec3.ZERO.normalize()).toThrow(/zero vector/);
      expect(() => Vec3.ZERO.angle(Vec3.E1)).toThrow(RangeError);
      expect(() => Vec3.E1.angle(Vec3.ZERO)).toThrow(/zero vector/);
      expect(() => Vec3.E1.projectOnto(Vec3.ZERO)).toThrow(/zero vector/);
    });

    it('tiny and huge vectors: no underflow to a false zero vector, no overflow (scaled length)', () => {
      expect(new Vec3(1e-200, 0, 0).length()).toBe(1e-200);
      expect(new Vec3(1e-200, 0, 0).normalize()).toBeCloseToVec([1, 0, 0], 1e-15);
      expect(new Vec3(3e-200, 4e-200, 0).normalize()).toBeCloseToVec([0.6, 0.8, 0], 1e-15);
      expect(new Vec3(5e-324, 0, 0).normalize()).toBeCloseToVec([1, 0, 0]); // the smallest double
      expect(new Vec3(3e200, 0, 4e200).length()).toBeCloseTo(5e200, -188);
      expect(new Vec3(1e-200, 0, 0).angle(new Vec3(0, 1e-200, 0))).toBeCloseTo(90, 12);
      expect(new Vec3(1e-200, 1e-200, 0).angle(new Vec3(1e-200, 0, 0))).toBeCloseTo(45, 12);
      expect(new Vec3(1, 2, 3).projectOnto(new Vec3(0, 1e-200, 0))).toBeCloseToVec([0, 2, 0], 1e-15);
    });

    it('NaN or infinite components are refused', () => {
      expect(() => new Vec3(Number.NaN, 0, 0)).toThrow(RangeError);
      expect(() => new Vec3(0, Infinity, 0)).toThrow(/finite/);
      expect(() => new Vec3(1e308, 0, 0).scale(10)).toThrow(/finite/);
      expect(() => Vec3.fromArray([1, 2])).toThrow(/3 numbers/);
    });
  });

  it('operations leave their inputs unchanged and toArray returns a copy', () => {
    const a = new Vec3(1, 2, 3);
    const b = new Vec3(-4, 5, 0.5);
    a.add(b);
    a.subtract(b);
    a.scale(3);
    a.normalize();
    a.cross(b);
    a.projectOnto(b);
    a.negate();
    expect([a.x, a.y, a.z, b.x, b.y, b.z]).toEqual([1, 2, 3, -4, 5, 0.5]);
    const arr = a.toArray();
    expect(arr).toBeInstanceOf(Float32Array);
    arr[0] = 99;
    expect(a.x).toBe(1);
    expect(Vec3.E1).toBeCloseToVec([1, 0, 0]);
  });
});
