// The stereo configuration of 6.4 in the top view (Grundriss): two cameras at x = -e (left) and
// x = +e (right) looking along -z, the virtual screen at distance d. P' is the image of a point P
// on the screen seen by the right camera, P'' the one seen by the left camera.
import { approxEqual, EPSILON, type Vec3 } from '../../math';

/** x-coordinate on the screen plane z = -d of the ray from the camera at (cx, 0, 0) through P (intercept theorem). */
export function screenImageX(p: Vec3, cx: number, d: number): number {
  if (!(d > 0)) throw new RangeError(`screenImageX: the screen distance d must be positive, got ${d}`);
  if (!(p.z < 0)) throw new RangeError('screenImageX: P must lie in front of the cameras (z < 0)');
  return cx + ((p.x - cx) * d) / -p.z;
}

export type Verdict = 'hinter' | 'auf' | 'vor';

/** Parallax Δx = x_P' - x_P'' (6.4) and where P lies: Δx > 0 behind the screen, 0 on it, < 0 in front of it. */
export function parallax(p: Vec3, e: number, d: number, eps = EPSILON): { xRight: number; xLeft: number; dx: number; verdict: Verdict } {
  const xRight = screenImageX(p, e, d);
  const xLeft = screenImageX(p, -e, d);
  const dx = xRight - xLeft;
  const verdict: Verdict = approxEqual(xRight, xLeft, eps) ? 'auf' : dx > 0 ? 'hinter' : 'vor';
  return { xRight, xLeft, dx, verdict };
}
