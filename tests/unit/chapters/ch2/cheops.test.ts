import { describe, expect, it } from 'vitest';
import { apexAngle, CHEOPS, pyramid } from '../../../../src/chapters/ch2/cheops';

describe('Cheops pyramid (2.2.2)', () => {
  it('has the apex angle 63.5 degrees of the notes', () => {
    // By hand: SA = (115, -146, 115), SB = (115, -146, -115), SA.SB = 146^2 = 21316,
    // |SA|^2 = 2 * 115^2 + 146^2 = 47766, phi = arccos(21316 / 47766) = 63.4961 degrees (python math.acos).
    expect(apexAngle(CHEOPS.h, CHEOPS.a)).toBeCloseTo(63.4961, 3);
    expect(Math.round(apexAngle(CHEOPS.h, CHEOPS.a) * 10) / 10).toBe(63.5);
  });

  it('puts A and B at neighbouring corners of the base and S above its middle', () => {
    const { S, A, B } = pyramid(146, 230);
    expect(A.distance(B)).toBeCloseTo(230, 12);
    expect(S.y).toBe(146);
    expect(A.y).toBe(0);
  });

  it('rejects a pyramid without height', () => {
    expect(() => pyramid(0, 230)).toThrow(RangeError);
  });
});
