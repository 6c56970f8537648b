// Vec4: homogeneous coordinates, degenerate cases and immutability.
import { describe, expect, it } from 'vitest';
import { Vec3, Vec4 } from '../../../src/math';

describe('Vec4', () => {
  it('point and direction get w = 1 and w = 0 (4.8)', () => {
    expect(Vec4.point(new Vec3(1, 2, 3))).toBeCloseToVec([1, 2, 3, 1]);
    expect(Vec4.direction(new Vec3(1, 2, 3))).toBeCloseToVec([1, 2, 3, 0]);
  });

  it('algebra and norm in R^4', () => {
    const a = new Vec4(1, 2, 3, 4);
    const b = new Vec4(-1, 0, 2, 1);
    expect(a.add(b)).toBeCloseToVec([0, 2, 5, 5]);
    expect(a.subtract(b)).toBeCloseToVec([2, 2, 1, 3]);
    expect(a.scale(2)).toBeCloseToVec([2, 4, 6, 8]);
    expect(a.dot(b)).toBe(9);
    expect(a.length()).toBeCloseTo(Math.sqrt(30), 14);
    expect(a.normalize().length()).toBeCloseTo(1, 14);
    expect(a.distance(b)).toBeCloseTo(Math.sqrt(18), 14);
    expect(a.xyz()).toBeCloseToVec([1, 2, 3]);
    expect(a.toString()).toBe('(1, 2, 3, 4)');
  });

  it('degenerate input: zero vector and non-finite components throw', () => {
    expect(() => new Vec4(0, 0, 0, 0).normalize()).toThrow(/zero vector/);
    expect(() => new Vec4(0, 0, 0, Number.NaN)).toThrow(RangeError);
    expect(() => Vec4.fromArray([1, 2, 3])).toThrow(/4 numbers/);
  });

  it('inputs unchanged, toArray a copy', () => {
    const a = new Vec4(1, 2, 3, 4);
    a.add(a).scale(2).normalize();
    const arr = a.toArray();
    arr[3] = 0;
    expect([a.x, a.y, a.z, a.w]).toEqual([1, 2, 3, 4]);
  });
});
