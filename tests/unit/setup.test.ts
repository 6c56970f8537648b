// The custom matchers must be able to fail, or every test that uses them proves nothing.
import { describe, expect, it } from 'vitest';
import { Mat3, Vec3 } from '../../src/math';

describe('toBeCloseToVec / toBeCloseToMat', () => {
  it('accept values within the relative tolerance and reject others', () => {
    expect(new Vec3(1, 2, 3)).toBeCloseToVec([1, 2, 3 + 1e-12]);
    expect(new Vec3(1, 2, 3)).not.toBeCloseToVec([1, 2, 3.001]);
    expect(new Vec3(1e6, 0, 0)).toBeCloseToVec([1e6 + 1e-4, 0, 0]); // relative: 1e-10 of 1e6
    expect(new Vec3(1, 2, 3)).not.toBeCloseToVec([1, 2]);
    expect(Mat3.identity()).toBeCloseToMat([[1, 0, 0], [0, 1, 0], [0, 0, 1]]);
    expect(Mat3.identity()).not.toBeCloseToMat([[1, 0, 0], [0, 1, 0], [0, 0, 1.01]]);
    expect(Mat3.identity()).not.toBeCloseToMat([[1, 0], [0, 1]]);
    expect(() => expect(new Vec3(0, 0, 0)).toBeCloseToVec([0, 0, 1])).toThrow(/to be close to/);
  });

  it('refuse garbage with a TypeError, with and without .not (a .not on garbage must not pass)', () => {
    const garbage: unknown[] = ['abc', undefined, null, 42, {}, [], ['1', 2, 3], [1, Number.NaN, 3], [1, Infinity, 3]];
    for (const g of garbage) {
      expect(() => expect(g).toBeCloseToVec([1, 2, 3])).toThrow(TypeError);
      expect(() => expect(g).not.toBeCloseToVec([1, 2, 3])).toThrow(TypeError);
      expect(() => expect(new Vec3(1, 2, 3)).not.toBeCloseToVec(g as number[])).toThrow(/expected is not a vector/);
      expect(() => expect(g).not.toBeCloseToMat([[1]])).toThrow(/received is not a matrix/);
      expect(() => expect(Mat3.identity()).not.toBeCloseToMat(g as number[][])).toThrow(TypeError);
    }
    expect(() => expect([[1, 2], 'x']).not.toBeCloseToMat([[1, 2], [3, 4]])).toThrow(TypeError);
    expect(() => expect([1, 2]).not.toBeCloseToVec([1, 2], Number.NaN)).toThrow(/eps/);
    expect(() => expect([1, 2]).not.toBeCloseToVec([1, 2], -1)).toThrow(/eps/);
  });

  it('.not passes only for a real mismatch of valid input', () => {
    expect(new Vec3(1, 2, 3)).not.toBeCloseToVec([1, 2, 4]);
    expect(() => expect(new Vec3(1, 2, 3)).not.toBeCloseToVec([1, 2, 3])).toThrow(/not to be close to/);
    expect(() => expect(Mat3.identity()).not.toBeCloseToMat(Mat3.identity())).toThrow(/not to be close to/);
  });
});
