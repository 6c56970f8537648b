// Helpers of chapter 6: the central projection, the perspective division, the viewport transform
// and the viewing volumes of a stereo camera pair.

import { requireFinite, requireFiniteResult } from './common';
import { Vec3 } from './vec3';
import { Vec4 } from './vec4';

/**
 * Central projection from the origin onto the image plane z = -n (6.1): x' = -n x / z, y' = -n y / z,
 * z' = -n. A point with z = 0 has no image and throws.
 */
export function centralProjection(p: Vec3, n: number): Vec3 {
  if (!(n > 0)) throw new RangeError(`centralProjection: the distance n of the image plane must be positive, got ${n}`);
  if (p.z === 0) throw new RangeError('centralProjection: a point with z = 0 has no image');
  const image = [(-n * p.x) / p.z, (-n * p.y) / p.z, -n] as const;
  requireFiniteResult('centralProjection', image, `the point lies too close to the plane z = 0 (z = ${p.z})`);
  return new Vec3(image[0], image[1], image[2]);
}

/** Perspective division (6.1): clip coordinates (x, y, z, w) to normalised device coordinates (x/w, y/w, z/w). */
export function perspectiveDivide(clip: Vec4): Vec3 {
  if (clip.w === 0) throw new RangeError('perspectiveDivide: w = 0, the point lies in the plane of the eye');
  const ndc = [clip.x / clip.w, clip.y / clip.w, clip.z / clip.w] as const;
  requireFiniteResult('perspectiveDivide', ndc, `w = ${clip.w}, the point lies too close to the plane of the eye`);
  return new Vec3(ndc[0], ndc[1], ndc[2]);
}

/** A viewport rectangle in window pixels: lower-left corner (x0, y0), width w, height h (6.3). */
export interface Viewport {
  readonly x0: number;
  readonly y0: number;
  readonly width: number;
  readonly height: number;
}

/** Viewport transform (6.3): x_w = x0 + w/2 (x_n + 1), y_w = y0 + h/2 (y_n + 1). */
export function viewportTransform(ndc: Vec3, viewport: Viewport): { x: number; y: number } {
  const { x0, y0, width, height } = viewport;
  requireFinite('viewportTransform', x0, y0, width, height);
  if (!(width > 0 && height > 0)) {
    throw new RangeError(`viewportTransform: width and height must be positive, got ${width} x ${height}`);
  }
  return { x: x0 + (width / 2) * (ndc.x + 1), y: y0 + (height / 2) * (ndc.y + 1) };
}

/** Which eye of a stereo pair. */
export type Eye = 'left' | 'right';

/**
 * The bounds left/right on the near plane of one camera of a stereo pair (6.4). The cameras sit at
 * x = -e (left) and x = +e (right), the virtual screen of width w at distance d, the near plane at n:
 * for the right camera x_A = -w/2 - e, x_B = w/2 - e and left = (n/d) x_A, right = (n/d) x_B;
 * for the left camera -e becomes +e. Both cameras then see the same rectangle of the screen.
 */
export function stereoFrustumBounds(eye: Eye, e: number, d: number, w: number, n: number): { left: number; right: number } {
  requireFinite('stereoFrustumBounds', e);
  if (!(d > 0)) throw new RangeError(`stereoFrustumBounds: the screen distance d must be positive, got ${d}`);
  if (!(n > 0)) throw new RangeError(`stereoFrustumBounds: near must be positive, got ${n}`);
  if (!(w > 0)) throw new RangeError(`stereoFrustumBounds: the screen width w must be positive, got ${w}`);
  const shift = eye === 'right' ? -e : e;
  const xA = -w / 2 + shift;
  const xB = w / 2 + shift;
  return { left: (n / d) * xA, right: (n / d) * xB };
}
