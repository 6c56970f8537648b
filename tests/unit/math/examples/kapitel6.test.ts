// Worked examples of chapter 6 (Die Projektionsmatrix). The notes have few numbers here, so the
// reference values are the notes' formulas evaluated by hand for chosen parameters (written as
// the numbers that came out, not as the formula again) and geometric properties.
import { describe, expect, it } from 'vitest';
import {
  Mat4,
  Vec3,
  Vec4,
  centralProjection,
  perspectiveDivide,
  stereoFrustumBounds,
  viewportTransform,
} from '../../../../src/math';
import { parallax } from '../../../../src/chapters/ch6/stereo';

const v = (x: number, y: number, z: number) => new Vec3(x, y, z);

describe('6.1 Zentralprojektion', () => {
  it('image point on the plane z = -n: x\' = -n x / z, y\' = -n y / z (6.1)', () => {
    expect(centralProjection(v(4, 2, -8), 2)).toBeCloseToVec([1, 0.5, -2]);
  });

  it('the matrix (n 0 0 0; 0 n 0 0; 0 0 n 0; 0 0 -1 0) followed by the perspective division gives (6.1)', () => {
    const n = 2;
    const p = Mat4.fromRows(
      n, 0, 0, 0,
      0, n, 0, 0,
      0, 0, n, 0,
      0, 0, -1, 0,
    );
    const clip = p.transform(new Vec4(4, 2, -8, 1));
    expect(clip).toBeCloseToVec([8, 4, -16, 8]); // w' = -z
    expect(perspectiveDivide(clip)).toBeCloseToVec(centralProjection(v(4, 2, -8), n));
    expect(p.transform(v(4, 2, -8))).toBeCloseToVec([1, 0.5, -2]); // Mat4.transform(Vec3) divides by w
  });

  const [l, r, b, t, n, f] = [-2, 1, -1, 1.5, 1, 10];
  const p = Mat4.perspective(l, r, b, t, n, f);

  it('the frustum matrix (6.2) entry by entry, for l, r, b, t, n, f = -2, 1, -1, 1.5, 1, 10 by hand', () => {
    // 2n/(r-l) = 2/3, (r+l)/(r-l) = -1/3, 2n/(t-b) = 2/2.5, (t+b)/(t-b) = 0.5/2.5,
    // -(f+n)/(f-n) = -11/9, -2fn/(f-n) = -20/9.
    expect(p).toBeCloseToMat([
      [2 / 3, 0, -1 / 3, 0],
      [0, 0.8, 0.2, 0],
      [0, 0, -11 / 9, -20 / 9],
      [0, 0, -1, 0],
    ], 1e-15);
  });

  it('the frustum maps onto the standard cube: near corners to z_n = -1, far corners to z_n = +1', () => {
    expect(p.transform(v(l, b, -n))).toBeCloseToVec([-1, -1, -1]);
    expect(p.transform(v(r, t, -n))).toBeCloseToVec([1, 1, -1]);
    const s = f / n; // the far rectangle is the near one scaled by f/n
    expect(p.transform(v(l * s, t * s, -f))).toBeCloseToVec([-1, 1, 1]);
    expect(p.transform(v(r * s, b * s, -f))).toBeCloseToVec([1, -1, 1]);
  });

  it('normalised device coordinates of (0.3, -0.7, -4) after the division, worked by hand', () => {
    // x_n = -2/3 (0.3 / -4) + 1/3 = 23/60, y_n = -0.8 (-0.7 / -4) - 0.2 = -0.34,
    // z_n = 11/9 + 20/9 (1 / -4) = 2/3.
    const ndc = perspectiveDivide(p.transform(new Vec4(0.3, -0.7, -4, 1)));
    expect(ndc).toBeCloseToVec([23 / 60, -0.34, 2 / 3], 1e-14);
  });

  it('a viewing ray is mapped to a line parallel to the z_n-axis, and z_n grows with the distance', () => {
    const near = p.transform(v(0.2, 0.3, -2));
    const far = p.transform(v(0.2 * 3, 0.3 * 3, -6)); // the same ray from the eye
    expect(far.x).toBeCloseTo(near.x, 12);
    expect(far.y).toBeCloseTo(near.y, 12);
    expect(far.z).toBeGreaterThan(near.z);
  });

  it('clip coordinates of a point in the eye plane have w = 0; the division is refused', () => {
    const clip = p.transform(new Vec4(1, 1, 0, 1));
    expect(clip.w).toBe(0);
    expect(() => perspectiveDivide(clip)).toThrow(RangeError);
    expect(() => p.transform(v(1, 1, 0))).toThrow(/w = 0/);
  });
});

describe('6.2 Die Normalprojektion', () => {
  it('the box l..r, b..t, -n..-f maps onto the standard cube, and n may be negative', () => {
    const o = Mat4.ortho(-4, 4, -3, 3, -2, 10);
    expect(o.transform(v(-4, -3, 2))).toBeCloseToVec([-1, -1, -1]);
    expect(o.transform(v(4, 3, -10))).toBeCloseToVec([1, 1, 1]);
    // z = 0 lies 2 of the 12 units from the near plane z = 2: z_n = -1 + 2/12 * 2 = -2/3.
    expect(o.transform(v(0, 0, 0))).toBeCloseToVec([0, 0, -2 / 3]);
  });

  it('parallel viewing rays stay parallel: x_n does not depend on z', () => {
    const o = Mat4.ortho(-4, 4, -3, 3, 1, 10);
    expect(o.transform(v(2, 1, -2)).x).toBeCloseTo(o.transform(v(2, 1, -9)).x, 12);
  });
});

describe('6.3 Die Viewport-Transformation', () => {
  const viewport = { x0: 10, y0: 20, width: 640, height: 480 };

  it('x_w = x0 + w/2 (x_n + 1), y_w = y0 + h/2 (y_n + 1): corners and centre', () => {
    expect(viewportTransform(v(-1, -1, 0), viewport)).toEqual({ x: 10, y: 20 });
    expect(viewportTransform(v(1, 1, 0), viewport)).toEqual({ x: 650, y: 500 });
    expect(viewportTransform(v(0, 0, 0.5), viewport)).toEqual({ x: 330, y: 260 });
  });

  it('the whole pipeline: object -> eye -> clip -> NDC -> window', () => {
    const view = Mat4.lookAt(v(0, 0, 5), Vec3.ZERO, Vec3.E2);
    const proj = Mat4.perspective(-1, 1, -1, 1, 1, 100);
    const ndc = perspectiveDivide(proj.postMultiply(view).transform(new Vec4(0, 0, 0, 1)));
    expect(viewportTransform(ndc, { x0: 0, y0: 0, width: 200, height: 100 })).toEqual({ x: 100, y: 50 });
  });
});

describe('6.4 3D Stereo-Darstellungen', () => {
  const [e, d, w, n] = [0.03, 2, 1.6, 0.5];

  it('right camera: left = n/d (-w/2 - e), right = n/d (w/2 - e); left camera with +e (by hand)', () => {
    // n/d = 0.25; right camera 0.25 (-0.8 - 0.03) = -0.2075 and 0.25 (0.8 - 0.03) = 0.1925.
    expect(stereoFrustumBounds('right', e, d, w, n)).toEqual({ left: expect.closeTo(-0.2075, 14), right: expect.closeTo(0.1925, 14) });
    expect(stereoFrustumBounds('left', e, d, w, n)).toEqual({ left: expect.closeTo(-0.1925, 14), right: expect.closeTo(0.2075, 14) });
  });

  it('both cameras see the same rectangle of the virtual screen (window model)', () => {
    for (const eye of ['left', 'right'] as const) {
      const { left, right } = stereoFrustumBounds(eye, e, d, w, n);
      const proj = Mat4.perspective(left, right, -0.5, 0.5, n, 100);
      const shift = eye === 'right' ? e : -e; // camera x in the central system
      // Screen corners A(-w/2, 0, -d) and B(w/2, 0, -d) in the camera's own system:
      expect(proj.transform(v(-w / 2 - shift, 0, -d)).x).toBeCloseTo(-1, 12);
      expect(proj.transform(v(w / 2 - shift, 0, -d)).x).toBeCloseTo(1, 12);
    }
  });

  it('parallax Δx = x_P\' - x_P\'\' (src/chapters/ch6/stereo.ts): > 0 behind the screen, 0 on it, < 0 in front of it', () => {
    // By the intercept theorem, worked by hand for P = (0.1, 0, z), e = 0.03, d = 2:
    // x_P' = e + (0.1 - e) d / |z|, x_P'' = -e + (0.1 + e) d / |z|, so Δx = 2e (1 - d / |z|).
    const behind = parallax(v(0.1, 0, -4), e, d); // 0.03 + 0.07/2 = 0.065, -0.03 + 0.13/2 = 0.035
    expect(behind.xRight).toBeCloseTo(0.065, 15);
    expect(behind.xLeft).toBeCloseTo(0.035, 15);
    expect(behind.dx).toBeCloseTo(0.03, 15);
    expect(behind.verdict).toBe('hinter');
    const on = parallax(v(0.1, 0, -d), e, d);
    expect(on.dx).toBeCloseTo(0, 15);
    expect(on.verdict).toBe('auf');
    const front = parallax(v(0.1, 0, -1), e, d); // 0.03 + 0.14 = 0.17, -0.03 + 0.26 = 0.23
    expect(front.dx).toBeCloseTo(-0.06, 15);
    expect(front.verdict).toBe('vor');
    // Δx does not depend on x: the same depth gives the same parallax anywhere on the screen.
    expect(parallax(v(-3, 1, -4), e, d).dx).toBeCloseTo(0.03, 15);
    expect(() => parallax(v(0, 0, 1), e, d)).toThrow(RangeError); // behind the cameras
  });

  it('the camera pair: the mono view moved relatively by -e and +e along x', () => {
    const mono = Mat4.lookAt(v(0, 0, 5), Vec3.ZERO, Vec3.E2);
    const rightView = Mat4.translate(-e, 0, 0).postMultiply(mono); // relative translation by +e (5.4.3)
    expect(rightView.inverse().transform(Vec3.ZERO)).toBeCloseToVec([e, 0, 5]);
  });
});
