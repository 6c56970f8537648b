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

  it('negate, equals, fromArray, ZERO, toArray as for Vec3', () => {
    const a = new Vec4(1, -2, 3, 0.5);
    expect(a.negate()).toBeCloseToVec([-1, 2, -3, -0.5]);
    expect(a.equals(new Vec4(1, -2, 3, 0.5 + 1e-12))).toBe(true);
    expect(a.equals(new Vec4(1, -2, 3, 0.501))).toBe(false);
    expect(Vec4.fromArray([1, -2, 3, 0.5, 9])).toBeCloseToVec(a);
    expect(Vec4.ZERO).toBeCloseToVec([0, 0, 0, 0]);
    expect(Array.from(a.toArray())).toEqual([1, -2, 3, 0.5]);
  });

  it('angle in R^4 (hand values) and projectOnto, as Vec3 has them (2.9, 2.2.3)', () => {
    const e1 = new Vec4(1, 0, 0, 0);
    expect(e1.angle(new Vec4(0, 0, 0, 5))).toBeCloseTo(90, 12);
    expect(e1.angle(new Vec4(1, 1, 1, 1))).toBeCloseTo(60, 12); // cos = 1/2
    expect(e1.angle(new Vec4(-2, 0, 0, 0))).toBe(180);
    expect(new Vec4(1, 2, 3, 4).angle(new Vec4(2, 4, 6, 8))).toBe(0);
    expect(new Vec4(1, 0, 1, 0).angle(new Vec4(0, 1, 1, 0))).toBeCloseTo(60, 12); // (1/2) / (√2 √2)... cos = 1/2
    // ((a.b) / (b.b)) b with a.b = 9, b.b = 6, worked by hand:
    expect(new Vec4(1, 2, 3, 4).projectOnto(new Vec4(-1, 0, 2, 1))).toBeCloseToVec([-1.5, 0, 3, 1.5]);
    // Same angles and projection as Vec3 for vectors with w = 0:
    const p = new Vec3(1, 2, 3);
    const q = new Vec3(-4, 5, 0.5);
    expect(Vec4.direction(p).angle(Vec4.direction(q))).toBeCloseTo(p.angle(q), 12);
    expect(Vec4.direction(p).projectOnto(Vec4.direction(q)).xyz()).toBeCloseToVec(p.projectOnto(q), 1e-12);
  });

  it('tiny vectors: no underflow to a false zero vector', () => {
    expect(new Vec4(0, 0, 0, 1e-200).normalize()).toBeCloseToVec([0, 0, 0, 1], 1e-15);
    expect(new Vec4(1e-200, 0, 0, 0).angle(new Vec4(0, 3e-200, 0, 0))).toBeCloseTo(90, 12);
    expect(new Vec4(1, 2, 3, 4).projectOnto(new Vec4(0, 1e-200, 0, 0))).toBeCloseToVec([0, 2, 0, 0], 1e-15);
  });

  it('degenerate input: zero vector and non-finite components throw', () => {
    expect(() => new Vec4(0, 0, 0, 0).normalize()).toThrow(/zero vector/);
    expect(() => new Vec4(0, 0, 0, Number.NaN)).toThrow(RangeError);
    expect(() => Vec4.fromArray([1, 2, 3])).toThrow(/4 numbers/);
    expect(() => Vec4.ZERO.angle(new Vec4(1, 0, 0, 0))).toThrow(/zero vector/);
    expect(() => new Vec4(1, 0, 0, 0).projectOnto(Vec4.ZERO)).toThrow(/zero vector/);
  });

  it('inputs unchanged, toArray a copy', () => {
    const a = new Vec4(1, 2, 3, 4);
    a.add(a).scale(2).normalize();
    const arr = a.toArray();
    arr[3] = 0;
    expect([a.x, a.y, a.z, a.w]).toEqual([1, 2, 3, 4]);
  });
});
