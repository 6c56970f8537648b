// isInvertible: true exactly when inverse() succeeds (the DEGENERATE test of common.ts), for Mat3 and Mat4.
import { describe, expect, it } from 'vitest';
import { Mat3, Mat4 } from '../../../src/math';

const works = (f: () => unknown) => {
  try {
    f();
    return true;
  } catch (e) {
    if (e instanceof RangeError) return false;
    throw e;
  }
};

describe('isInvertible', () => {
  const cases3: [string, Mat3, boolean][] = [
    ['the identity', Mat3.identity(), true],
    ['rows 0.1 .. 0.9 (det is rounding residue)', Mat3.fromRows(0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9), false],
    ['diag(1, 1, 1e-10): small, not singular', Mat3.fromRows(1, 0, 0, 0, 1, 0, 0, 0, 1e-10), true],
    ['1e-160 I: tiny, not singular', Mat3.identity().multiplyScalar(1e-160), true],
    ['a zero column', Mat3.fromRows(1, 0, 2, 3, 0, 4, 5, 0, 6), false],
  ];
  for (const [name, m, expected] of cases3) {
    it(`Mat3, ${name}: ${expected}, as inverse() says`, () => {
      expect(m.isInvertible()).toBe(expected);
      expect(works(() => m.inverse())).toBe(expected);
    });
  }

  it('Mat4: a rotation-translation is invertible, a projection onto a plane is not', () => {
    const motion = Mat4.translate(1, 2, 3).postMultiply(Mat4.rotate(30, 1, 1, 0));
    expect(motion.isInvertible()).toBe(true);
    const flatten = Mat4.scale(1, 1, 0);
    expect(flatten.isInvertible()).toBe(false);
    expect(works(() => flatten.inverse())).toBe(false);
  });
});
