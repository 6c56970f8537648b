// Boxes against the viewing volume of the central projection (6.1), and the stereo parallax (6.4).
import { describe, expect, it } from 'vitest';
import { Mat4, Vec3 } from '../../../../src/math';
import { classifyBox, SCENE } from '../../../../src/chapters/ch6/frustum';
import { parallax, screenImageX } from '../../../../src/chapters/ch6/stereo';

const v = (x: number, y: number, z: number) => new Vec3(x, y, z);

describe('classifyBox', () => {
  const P = Mat4.perspective(-1, 1, -0.75, 0.75, 2, 10);

  it('inside, cut by the near plane, beyond the far plane, beside the right face', () => {
    expect(classifyBox(P, v(-0.5, -0.5, -6.5), v(0.5, 0.5, -5.5))).toBe('innen');
    expect(classifyBox(P, v(-0.2, -0.2, -2.5), v(0.2, 0.2, -1.5))).toBe('geschnitten');
    expect(classifyBox(P, v(-0.2, -0.2, -12), v(0.2, 0.2, -11))).toBe('aussen');
    // At z = -4 the right face lies at x = r·4/n = 2.
    expect(classifyBox(P, v(2.2, -0.2, -4.2), v(2.6, 0.2, -3.8))).toBe('aussen');
    expect(classifyBox(P, v(1.8, -0.2, -4.2), v(2.6, 0.2, -3.8))).toBe('geschnitten');
  });

  it('a box behind the camera is outside (w < 0 for all corners)', () => {
    expect(classifyBox(P, v(-0.5, -0.5, 1), v(0.5, 0.5, 2))).toBe('aussen');
  });

  it('the demo scene has bodies inside, cut and outside with the default volume, and a wider near changes that', () => {
    const lagen = SCENE.map((b) => classifyBox(P, b.min, b.max));
    expect(lagen).toContain('innen');
    expect(lagen).toContain('geschnitten');
    expect(lagen).toContain('aussen');
    const closer = Mat4.perspective(-1, 1, -0.75, 0.75, 1, 10);   // near = 1: the orange cube is no longer cut
    expect(classifyBox(closer, SCENE[1]!.min, SCENE[1]!.max)).not.toBe(classifyBox(P, SCENE[1]!.min, SCENE[1]!.max));
  });
});

describe('parallax (6.4)', () => {
  const [e, d] = [0.4, 4];

  it('image on the screen by the intercept theorem', () => {
    expect(screenImageX(v(1, 0, -8), 0, 4)).toBeCloseTo(0.5, 12);
    expect(screenImageX(v(1, 0, -8), 0.4, 4)).toBeCloseTo(0.4 + 0.6 / 2, 12);
    expect(() => screenImageX(v(0, 0, 1), 0, 4)).toThrow(RangeError);
  });

  it('Δx = 2e(1 - d/D) for a point at depth D: behind, on and in front of the screen', () => {
    expect(parallax(v(0.6, 0, -8), e, d)).toMatchObject({ dx: expect.closeTo(2 * e * (1 - d / 8), 12), verdict: 'hinter' });
    expect(parallax(v(0.6, 0, -4), e, d).verdict).toBe('auf');
    expect(parallax(v(0.6, 0, -2), e, d)).toMatchObject({ dx: expect.closeTo(2 * e * (1 - d / 2), 12), verdict: 'vor' });
  });
});
