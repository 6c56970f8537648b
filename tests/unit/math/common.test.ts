// common.ts: the one degree/radian helper and the relative tolerance.
import { describe, expect, it } from 'vitest';
import { approxEqual, toDegrees, toRadians } from '../../../src/math';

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
});
