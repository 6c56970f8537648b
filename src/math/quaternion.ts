// Quaternion: q = (q0, q1, q2, q3) = (q0, q), scalar part FIRST as in chapter 7. Immutable.
// The rotation R(phi, n) has the unit quaternion (cos(phi/2), sin(phi/2) n) (7.10). Every
// operation that reads a quaternion as a rotation needs |q| = 1: it accepts the notes' rounded
// values (|q| within UNIT_TOLERANCE = 1e-3 of 1, e.g. 0.99996 in 7.4) and normalises them, and
// refuses a quaternion that is clearly not unit (call normalize() first).

import {
  DEGENERATE,
  EPSILON,
  approxEqual,
  formatEntry,
  isNegligible,
  isRoughlyUnit,
  requireFinite,
  squaresInRange,
  toDegrees,
  toRadians,
} from './common';
import { Mat3 } from './mat3';
import { Mat4 } from './mat4';
import { Vec3 } from './vec3';

// Below this sin(phi), slerp (7.17) divides 0 by 0; the normalised linear interpolation used
// instead differs from it by less than phi^2 ~ 1e-12, far inside EPSILON.
const SLERP_LINEAR_BELOW = Math.sqrt(DEGENERATE);

/** Immutable quaternion (q0, q1, q2, q3) with scalar part q0. */
export class Quaternion {
  constructor(
    readonly q0: number,
    readonly q1: number,
    readonly q2: number,
    readonly q3: number,
  ) {
    if (!(Number.isFinite(q0) && Number.isFinite(q1) && Number.isFinite(q2) && Number.isFinite(q3))) {
      throw new RangeError(`Quaternion: components must be finite numbers, got (${q0}, ${q1}, ${q2}, ${q3})`);
    }
  }

  /** The real quaternion 1 = (1, 0, 0, 0): the quaternion of the identity rotation (7.4, example 2). */
  static identity(): Quaternion {
    return new Quaternion(1, 0, 0, 0);
  }

  /** The pure quaternion (0, v) identified with the vector v (7.1). */
  static fromVector(v: Vec3): Quaternion {
    return new Quaternion(0, v.x, v.y, v.z);
  }

  /** The unit quaternion of the rotation by angleDeg about `axis`: (cos(phi/2), sin(phi/2) n), n = axis/|axis| (7.10). */
  static fromAxisAngle(angleDeg: number, axis: Vec3): Quaternion {
    requireFinite('Quaternion.fromAxisAngle', angleDeg);
    if (axis.length() === 0) throw new RangeError('Quaternion.fromAxisAngle: the rotation axis is the zero vector');
    const n = axis.normalize();
    const half = toRadians(angleDeg) / 2;
    const s = Math.sin(half);
    return new Quaternion(Math.cos(half), s * n.x, s * n.y, s * n.z);
  }

  /**
   * Spherical linear interpolation of unit quaternions (7.17):
   * q(t) = sin((1-t) phi) / sin(phi) * a + sin(t phi) / sin(phi) * b, with cos(phi) = a.b.
   * Like the notes it does not flip b: to take the shorter way round, pass b.negate() when a.dot(b) < 0.
   * If a = b the result is a; if a = -b (the same rotation, sin(phi) = 0) the result is a for every t.
   */
  static slerp(a: Quaternion, b: Quaternion, t: number): Quaternion {
    requireFinite('Quaternion.slerp', t);
    a = a.unit('Quaternion.slerp');
    b = b.unit('Quaternion.slerp');
    const cos = Math.min(1, Math.max(-1, a.dot(b)));
    const phi = Math.acos(cos);
    const sin = Math.sin(phi);
    if (sin < SLERP_LINEAR_BELOW) {
      // Nearly collinear: (7.17) divides 0 by 0; a and b give the same rotation.
      if (cos < 0) return a;
      return a.scale(1 - t).add(b.scale(t)).normalize();
    }
    const ka = Math.sin((1 - t) * phi) / sin;
    const kb = Math.sin(t * phi) / sin;
    // ka a + kb b, built in one step rather than with scale() and add().
    return new Quaternion(ka * a.q0 + kb * b.q0, ka * a.q1 + kb * b.q1, ka * a.q2 + kb * b.q2, ka * a.q3 + kb * b.q3);
  }

  /** The vector part (q1, q2, q3). */
  vector(): Vec3 {
    return new Vec3(this.q1, this.q2, this.q3);
  }

  /** this + b, componentwise as in R^4 (7.1). */
  add(b: Quaternion): Quaternion {
    return new Quaternion(this.q0 + b.q0, this.q1 + b.q1, this.q2 + b.q2, this.q3 + b.q3);
  }

  /** s * this, as in R^4. */
  scale(s: number): Quaternion {
    return new Quaternion(s * this.q0, s * this.q1, s * this.q2, s * this.q3);
  }

  /** -this: the same rotation as this (7.4). */
  negate(): Quaternion {
    return new Quaternion(-this.q0, -this.q1, -this.q2, -this.q3);
  }

  /** The quaternion product this * b (7.2). Not commutative. */
  multiply(b: Quaternion): Quaternion {
    const a = this;
    return new Quaternion(
      a.q0 * b.q0 - (a.q1 * b.q1 + a.q2 * b.q2 + a.q3 * b.q3),
      a.q0 * b.q1 + a.q1 * b.q0 + a.q2 * b.q3 - a.q3 * b.q2,
      a.q0 * b.q2 + a.q2 * b.q0 + a.q3 * b.q1 - a.q1 * b.q3,
      a.q0 * b.q3 + a.q3 * b.q0 + a.q1 * b.q2 - a.q2 * b.q1,
    );
  }

  /** The conjugate (q0, -q) (7.3). */
  conjugate(): Quaternion {
    return new Quaternion(this.q0, -this.q1, -this.q2, -this.q3);
  }

  /** The norm |q| in R^4, without underflow or overflow (see squaresInRange). */
  norm(): number {
    const s = this.dot(this);
    return squaresInRange(s) ? Math.sqrt(s) : Math.hypot(this.q0, this.q1, this.q2, this.q3);
  }

  /** The inverse conj(q) / |q|^2 (7.8); the zero quaternion throws. */
  inverse(): Quaternion {
    const n2 = this.dot(this);
    if (squaresInRange(n2)) return this.conjugate().scale(1 / n2);
    // |q|^2 underflows or overflows: divide by |q| twice.
    const n = this.norm();
    if (n === 0) throw new RangeError('Quaternion.inverse: the zero quaternion has no inverse');
    const c = this.conjugate();
    return new Quaternion(c.q0 / n / n, c.q1 / n / n, c.q2 / n / n, c.q3 / n / n);
  }

  /** q / |q|, a unit quaternion; only the zero quaternion throws (any tiny q works). */
  normalize(): Quaternion {
    const n = this.norm();
    if (n === 0) throw new RangeError('Quaternion.normalize: cannot normalize the zero quaternion');
    if (squaresInRange(n * n)) return this.scale(1 / n);
    return new Quaternion(this.q0 / n, this.q1 / n, this.q2 / n, this.q3 / n);
  }

  /** Dot product in R^4; for unit quaternions cos of the angle between them (7.5). */
  dot(b: Quaternion): number {
    return this.q0 * b.q0 + this.q1 * b.q1 + this.q2 * b.q2 + this.q3 * b.q3;
  }

  /**
   * Angle (degrees, 0..360) and unit axis of the rotation of this unit quaternion (7.11):
   * phi = 2 arccos(q0), n = q / |q|. The angle is computed as phi = 2 atan2(|q|, q0), the same
   * angle since q0 = cos(phi/2) and |q| = sin(phi/2), but precise for small angles, where arccos
   * near 1 loses half the digits. For q = (+-1, 0) the rotation is the identity and the axis is e1.
   */
  toAxisAngle(): { angle: number; axis: Vec3 } {
    const q = this.unit('Quaternion.toAxisAngle');
    const v = q.vector();
    const s = v.length();
    const angle = 2 * toDegrees(Math.atan2(s, q.q0));
    // |q| = sin(phi/2) vanishes only for the identity rotation (phi = 0 or 360), whose axis is arbitrary.
    const axis = isNegligible(s, 1, EPSILON) ? Vec3.E1 : v.normalize();
    return { angle, axis };
  }

  /** The image of v under the rotation of this unit quaternion: q * v * conj(q) (7.12). */
  rotate(v: Vec3): Vec3 {
    const q = this.unit('Quaternion.rotate');
    return q.multiply(Quaternion.fromVector(v)).multiply(q.conjugate()).vector();
  }

  /** The rotation matrix of this unit quaternion, without sine or cosine (7.16). */
  toMat3(): Mat3 {
    const { q0, q1, q2, q3 } = this.unit('Quaternion.toMat3');
    return Mat3.fromRows(
      2 * (q0 * q0 + q1 * q1) - 1, 2 * (q1 * q2 - q0 * q3),     2 * (q1 * q3 + q0 * q2),
      2 * (q1 * q2 + q0 * q3),     2 * (q0 * q0 + q2 * q2) - 1, 2 * (q2 * q3 - q0 * q1),
      2 * (q1 * q3 - q0 * q2),     2 * (q2 * q3 + q0 * q1),     2 * (q0 * q0 + q3 * q3) - 1,
    );
  }

  /** The rotation matrix (7.16) as a 4x4 matrix of homogeneous coordinates. */
  toMat4(): Mat4 {
    return Mat4.affine(this.toMat3());
  }

  /** Componentwise comparison with the relative tolerance eps (q and -q are different quaternions). */
  equals(b: Quaternion, eps = EPSILON): boolean {
    return (
      approxEqual(this.q0, b.q0, eps) &&
      approxEqual(this.q1, b.q1, eps) &&
      approxEqual(this.q2, b.q2, eps) &&
      approxEqual(this.q3, b.q3, eps)
    );
  }

  /** A new Float32Array [q0, q1, q2, q3] (scalar first, unlike gl-matrix's [x, y, z, w]). */
  toArray(): Float32Array {
    return new Float32Array([this.q0, this.q1, this.q2, this.q3]);
  }

  toString(): string {
    return `(${formatEntry(this.q0)}, ${formatEntry(this.q1)}, ${formatEntry(this.q2)}, ${formatEntry(this.q3)})`;
  }

  /**
   * This quaternion as a unit quaternion for `what`: itself if |q| = 1 up to rounding (as every
   * quaternion from fromAxisAngle or normalize()), normalised if |q| is within UNIT_TOLERANCE of 1
   * (the notes' rounded values), otherwise a RangeError.
   */
  private unit(what: string): Quaternion {
    const n = this.norm();
    if (isNegligible(n - 1, 1)) return this;
    if (!isRoughlyUnit(n)) {
      throw new RangeError(`${what}: needs a unit quaternion, |q| = ${n}; call normalize() first`);
    }
    return this.scale(1 / n);
  }
}
