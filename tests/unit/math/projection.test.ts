// projection.ts: properties and degenerate cases (worked examples are in examples/kapitel6).
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { Mat4, Vec3, Vec4, centralProjection, perspectiveDivide, stereoFrustumBounds, viewportTransform } from '../../../src/math';

describe('projection helpers', () => {
  it('the central projection (6.1) is the x, y of the frustum matrix before the window transform', () => {
    const [l, r, b, t, n, f] = [-1, 1, -1, 1, 1, 50];
    const p = Mat4.perspective(l, r, b, t, n, f);
    const z = fc.double({ min: -40, max: -1.5, noNaN: true });
    const xy = fc.double({ min: -10, max: 10, noNaN: true });
    fc.assert(
      fc.property(xy, xy, z, (x, y, zz) => {
        const image = centralProjection(new Vec3(x, y, zz), n);
        const ndc = perspectiveDivide(p.transform(new Vec4(x, y, zz, 1)));
        // For l = -r and b = -t: x_n = x' / r, y_n = y' / t.
        expect(ndc.x).toBeCloseTo(image.x / r, 9);
        expect(ndc.y).toBeCloseTo(image.y / t, 9);
      }),
    );
  });

  it('viewport maps the NDC square linearly onto the pixel rectangle', () => {
    const vp = { x0: 0, y0: 0, width: 300, height: 150 };
    expect(viewportTransform(new Vec3(-0.5, 0.5, 0), vp)).toEqual({ x: 75, y: 112.5 });
  });

  it('stereo bounds of the two cameras are mirror images; e = 0 gives the symmetric mono frustum', () => {
    const left = stereoFrustumBounds('left', 0.05, 3, 2, 0.5);
    const right = stereoFrustumBounds('right', 0.05, 3, 2, 0.5);
    expect(left.left).toBeCloseTo(-right.right, 14);
    expect(left.right).toBeCloseTo(-right.left, 14);
    expect(stereoFrustumBounds('right', 0, 3, 2, 0.5)).toEqual({ left: -0.5 / 3, right: 0.5 / 3 });
  });

  it('degenerate input throws a RangeError naming the problem', () => {
    expect(() => centralProjection(new Vec3(1, 1, 0), 1)).toThrow(/z = 0/);
    expect(() => centralProjection(new Vec3(1, 1, -1), 0)).toThrow(/must be positive/);
    expect(() => perspectiveDivide(new Vec4(1, 2, 3, 0))).toThrow(/w = 0/);
    expect(() => viewportTransform(Vec3.ZERO, { x0: 0, y0: 0, width: 0, height: 10 })).toThrow(/positive/);
    expect(() => stereoFrustumBounds('left', 0.05, 0, 2, 0.5)).toThrow(/screen distance/);
    expect(() => stereoFrustumBounds('left', 0.05, 3, 2, -1)).toThrow(/near/);
    expect(() => stereoFrustumBounds('left', 0.05, 3, Number.NaN, 0.5)).toThrow(/width/);
    expect(() => stereoFrustumBounds('left', Number.NaN, 3, 2, 0.5)).toThrow(/finite/);
    expect(() => viewportTransform(Vec3.ZERO, { x0: Number.NaN, y0: 0, width: 10, height: 10 })).toThrow(/finite/);
  });
});
