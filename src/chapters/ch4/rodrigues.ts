// The pieces of Rodrigues' formula (4.5) as the figure shows them. Pure, no DOM.
import { isRoughlyUnit, toDegrees, toRadians, UNIT_TOLERANCE, type Mat3, type Vec3 } from '../../math';

/** x = x0 + u with x0 = (x · a) a along the unit axis a, u perpendicular to it; v = a × x (4.5). */
export function decompose(x: Vec3, a: Vec3): { x0: Vec3; u: Vec3; v: Vec3 } {
  const x0 = a.scale(x.dot(a));
  return { x0, u: x.subtract(x0), v: a.cross(x) };
}

/**
 * x' = (1 - cos phi)(x · a) a + cos phi x + sin phi a × x, |a| = 1 (4.9). An axis rounded as the
 * notes print it (|a| within UNIT_TOLERANCE of 1, e.g. (0,577; 0,577; 0,577)) is normalised;
 * one that is clearly not a unit vector is refused.
 */
export function rodrigues(x: Vec3, axis: Vec3, phiDeg: number): Vec3 {
  const length = axis.length();
  if (!isRoughlyUnit(length)) {
    throw new RangeError(`rodrigues: the axis must be a unit vector (|a| = 1 within ${UNIT_TOLERANCE}), but |a| = ${length}`);
  }
  const a = axis.scale(1 / length);
  const c = Math.cos(toRadians(phiDeg));
  const s = Math.sin(toRadians(phiDeg));
  return a.scale((1 - c) * x.dot(a)).add(x.scale(c)).add(a.cross(x).scale(s));
}

/** The rotation angle in degrees (0..180) from the trace: Spur(R) = 1 + 2 cos phi (4.12). */
export function angleFromTrace(R: Mat3): number {
  const c = (R.trace() - 1) / 2;
  return toDegrees(Math.acos(Math.max(-1, Math.min(1, c))));   // clamp rounding noise
}
