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
});
