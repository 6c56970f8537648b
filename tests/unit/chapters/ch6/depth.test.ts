// z_n over z (6.1): -1 at near, +1 at far, monotonic, half the range used up at 2fn/(f+n).
import { describe, expect, it } from 'vitest';
import { Mat4, Vec3 } from '../../../../src/math';
import { distanceForDepth, ndcDepth } from '../../../../src/chapters/ch6/depth';

describe('depth in NDC', () => {
  const [n, f] = [1, 50];

  it('agrees with the frustum matrix (6.2) followed by the division', () => {
    const P = Mat4.perspective(-1, 1, -1, 1, n, f);
    for (const z of [-1, -2, -7.5, -50]) expect(ndcDepth(z, n, f)).toBeCloseTo(P.transform(new Vec3(0, 0, z)).z, 12);
  });

  it('runs from -1 at near to +1 at far and grows with the distance', () => {
    expect(ndcDepth(-n, n, f)).toBeCloseTo(-1, 12);
    expect(ndcDepth(-f, n, f)).toBeCloseTo(1, 12);
    expect(ndcDepth(-3, n, f)).toBeLessThan(ndcDepth(-4, n, f));
  });

  it('half of the z_n range is used up before the distance 2fn/(f+n), just behind near', () => {
    expect(distanceForDepth(0, n, f)).toBeCloseTo((2 * f * n) / (f + n), 12);
    expect(distanceForDepth(0, n, f)).toBeLessThan(2 * n);
    expect(distanceForDepth(ndcDepth(-9, n, f), n, f)).toBeCloseTo(9, 10);
  });

  it('refuses near <= 0 and points behind the camera', () => {
    expect(() => ndcDepth(-1, 0, f)).toThrow(RangeError);
    expect(() => ndcDepth(1, n, f)).toThrow(RangeError);
  });
});
