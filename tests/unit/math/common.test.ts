// common.ts: the one degree/radian helper and the relative tolerance.
import { describe, expect, it } from 'vitest';
import { DEGENERATE, EPSILON, UNIT_TOLERANCE, approxEqual, isNegligible, toDegrees, toRadians } from '../../../src/math';

describe('common helpers', () => {
  it('toRadians and toDegrees are inverse; 180 degrees is pi', () => {
    expect(toRadians(180)).toBe(Math.PI);
    expect(toDegrees(Math.PI / 2)).toBe(90);
    expect(toDegrees(toRadians(33.3))).toBeCloseTo(33.3, 12);
  });

  it('approxEqual is relative for large numbers and absolute near zero', () => {
    expect(approxEqual(1e9, 1e9 + 0.5, 1e-9)).toBe(true);
    expect(approxEqual(1e9, 1e9 + 5, 1e-9)).toBe(false);
    expect(approxEqual(0, 1e-10, 1e-9)).toBe(true);
    expect(approxEqual(0, 1e-8, 1e-9)).toBe(false);
  });

  it('the tolerance policy: three named relative tolerances, EPSILON > DEGENERATE, UNIT_TOLERANCE for rounded unit values', () => {
    expect([EPSILON, DEGENERATE, UNIT_TOLERANCE]).toEqual([1e-9, 1e-12, 1e-3]);
    expect(approxEqual(1, 1 + 0.5 * EPSILON)).toBe(true); // the default eps is EPSILON
    expect(approxEqual(1, 1 + 2 * EPSILON)).toBe(false);
  });

  it('isNegligible is relative to the scale it is given and defaults to DEGENERATE', () => {
    expect(isNegligible(1e-13, 1)).toBe(true);
    expect(isNegligible(1e-11, 1)).toBe(false);
    expect(isNegligible(1e-190, 1e-200)).toBe(false); // small, but not against a scale of 1e-200
    expect(isNegligible(1e-213, 1e-200)).toBe(true);
    expect(isNegligible(-5e-10, 1, EPSILON)).toBe(true);
    expect(isNegligible(0, 0)).toBe(true);
  });
});
