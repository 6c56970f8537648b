// Interpolation of rotations (7.5): SLERP and the naive ways it is compared with. Pure math,
// no DOM. Key orientations are given by three angles: R = Rz(gamma)·Ry(beta)·Rx(alpha)
// (first about x, then y, then z, all about the axes of the Welt-System).
import { isNegligible, Mat3, Quaternion, Vec3 } from '../../math';

export interface EulerAngles {
  readonly x: number;
  readonly y: number;
  readonly z: number;
}

export type Method = 'slerp' | 'nlerp' | 'matrix' | 'euler';

/** The quaternion of Rz·Ry·Rx: by the composition rule (7.4) the product qz·qy·qx. */
export function eulerQuaternion(a: EulerAngles): Quaternion {
  return Quaternion.fromAxisAngle(a.z, Vec3.E3)
    .multiply(Quaternion.fromAxisAngle(a.y, Vec3.E2))
    .multiply(Quaternion.fromAxisAngle(a.x, Vec3.E1));
}

/** The matrix Rz·Ry·Rx. */
export function eulerMatrix(a: EulerAngles): Mat3 {
  return Mat3.rotateZ(a.z).postMultiply(Mat3.rotateY(a.y)).postMultiply(Mat3.rotateX(a.x));
}

/** Linear interpolation (1-t)·a + t·b of quaternions, as vectors of R^4: NOT a unit quaternion in between. */
export function lerp(a: Quaternion, b: Quaternion, t: number): Quaternion {
  return a.scale(1 - t).add(b.scale(t));
}

/** Normalised linear interpolation: the chord point pushed back onto the unit sphere. */
export function nlerp(a: Quaternion, b: Quaternion, t: number): Quaternion {
  const q = lerp(a, b, t);
  if (isNegligible(q.norm(), Math.max(a.norm(), b.norm()))) throw new RangeError('nlerp: a = -b, the chord passes through 0');
  return q.normalize();
}

/** Entry by entry (1-t)·A + t·B: in general no rotation matrix (the body shrinks and shears). */
export function lerpMatrix(A: Mat3, B: Mat3, t: number): Mat3 {
  return A.multiplyScalar(1 - t).add(B.multiplyScalar(t));
}

/** The angles interpolated one by one. */
export function lerpEuler(a: EulerAngles, b: EulerAngles, t: number): EulerAngles {
  return { x: a.x + t * (b.x - a.x), y: a.y + t * (b.y - a.y), z: a.z + t * (b.z - a.z) };
}

/** The matrix of the orientation at t by the given method. */
export function interpolatedMatrix(method: Method, a: EulerAngles, b: EulerAngles, t: number, shortest: boolean): Mat3 {
  if (method === 'matrix') return lerpMatrix(eulerMatrix(a), eulerMatrix(b), t);
  if (method === 'euler') return eulerMatrix(lerpEuler(a, b, t));
  const { q0, q1 } = keys(a, b, shortest);
  return (method === 'slerp' ? Quaternion.slerp(q0, q1, t) : nlerp(q0, q1, t)).toMat3();
}

/** The key quaternions; with `shortest`, q1 is replaced by -q1 (the same rotation) when q0·q1 < 0. */
export function keys(a: EulerAngles, b: EulerAngles, shortest: boolean): { q0: Quaternion; q1: Quaternion } {
  const q0 = eulerQuaternion(a);
  let q1 = eulerQuaternion(b);
  if (shortest && q0.dot(q1) < 0) q1 = q1.negate();
  return { q0, q1 };
}

/** The angle phi = arccos(q0·q1) between two unit quaternions in R^4, in degrees (7.17). */
export function angleBetween(q0: Quaternion, q1: Quaternion): number {
  return (Math.acos(Math.min(1, Math.max(-1, q0.dot(q1)))) * 180) / Math.PI;
}

/**
 * Coordinates of q in the plane of q0 and q1, in the orthonormal basis q0, q2 of the derivation
 * of (7.17): q2 = (q1 - cos(phi) q0) / sin(phi). Unit quaternions of that plane lie on the unit
 * circle; SLERP runs along its arc from (1, 0) to (cos phi, sin phi). Null when q0, q1 are collinear.
 */
export function planeCoordinates(q0: Quaternion, q1: Quaternion, q: Quaternion): { x: number; y: number } | null {
  const cos = q0.dot(q1);
  const sin = Math.sqrt(Math.max(0, 1 - cos * cos));
  if (isNegligible(sin * sin, 1)) return null;   // sin² = 1 - cos² is zero up to rounding: collinear
  const q2 = q1.add(q0.scale(-cos)).scale(1 / sin);
  return { x: q.dot(q0), y: q.dot(q2) };
}

/** The rotation angle (degrees, 0..180) that takes orientation q0 to orientation q: 2·arccos|q0·q|. */
export function rotationAngleBetween(q0: Quaternion, q: Quaternion): number {
  return (2 * Math.acos(Math.min(1, Math.abs(q0.dot(q)) / (q0.norm() * q.norm()))) * 180) / Math.PI;
}
