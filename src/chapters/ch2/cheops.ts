// The Cheops exercise of 2.2.2: the angle at the apex S of a side face of a square pyramid,
// between the edges SA and SB to two neighbouring corners of the base (2.9).
import { Vec3 } from '../../math';

/** Height and base edge of the Cheops pyramid in metres (2.2.2). */
export const CHEOPS = { h: 146, a: 230 } as const;

/**
 * Apex S and two neighbouring base corners A, B of a square pyramid with height h and base edge a,
 * the origin in the middle of the base, the x2-axis (y) upwards.
 */
export function pyramid(h: number, a: number): { S: Vec3; A: Vec3; B: Vec3 } {
  if (!(h > 0) || !(a > 0)) throw new RangeError(`pyramid: height and edge must be positive, got h = ${h}, a = ${a}`);
  return { S: new Vec3(0, h, 0), A: new Vec3(a / 2, 0, a / 2), B: new Vec3(a / 2, 0, -a / 2) };
}

/** The angle phi between SA and SB in degrees (2.9). */
export function apexAngle(h: number, a: number): number {
  const { S, A, B } = pyramid(h, a);
  return A.subtract(S).angle(B.subtract(S));
}
