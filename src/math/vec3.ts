// Vec3: an immutable vector of R^3 (chapter 2). Every operation returns a new vector.

import { EPSILON, approxEqual, formatEntry, squaresInRange, toDegrees } from './common';

/** Immutable 3-vector with readonly components x, y, z. */
export class Vec3 {
  /** The zero vector. */
  static readonly ZERO = new Vec3(0, 0, 0);
  /** Unit vector e1 along the x-axis. */
  static readonly E1 = new Vec3(1, 0, 0);
  /** Unit vector e2 along the y-axis. */
  static readonly E2 = new Vec3(0, 1, 0);
  /** Unit vector e3 along the z-axis. */
  static readonly E3 = new Vec3(0, 0, 1);

  constructor(
    readonly x: number,
    readonly y: number,
    readonly z: number,
  ) {
    if (!(Number.isFinite(x) && Number.isFinite(y) && Number.isFinite(z))) {
      throw new RangeError(`Vec3: components must be finite numbers, got (${x}, ${y}, ${z})`);
    }
  }

  /** Builds a vector from the first three entries of an array. */
  static fromArray(a: ArrayLike<number>): Vec3 {
    if (a.length < 3) throw new RangeError(`Vec3.fromArray: need 3 numbers, got ${a.length}`);
    return new Vec3(a[0]!, a[1]!, a[2]!);
  }

  /** Euclidean norm |v| = sqrt(v.v) (2.2), without underflow or overflow (see squaresInRange). */
  length(): number {
    const s = this.x * this.x + this.y * this.y + this.z * this.z;
    return squaresInRange(s) ? Math.sqrt(s) : Math.hypot(this.x, this.y, this.z);
  }

  /** this + v */
  add(v: Vec3): Vec3 {
    return new Vec3(this.x + v.x, this.y + v.y, this.z + v.z);
  }

  /** this - v */
  subtract(v: Vec3): Vec3 {
    return new Vec3(this.x - v.x, this.y - v.y, this.z - v.z);
  }

  /** s * this */
  scale(s: number): Vec3 {
    return new Vec3(s * this.x, s * this.y, s * this.z);
  }

  /** -this */
  negate(): Vec3 {
    return new Vec3(-this.x, -this.y, -this.z);
  }

  /** The unit vector v / |v|; only the zero vector has no direction and throws (any tiny v works). */
  normalize(): Vec3 {
    const len = this.length();
    if (len === 0) throw new RangeError('Vec3.normalize: cannot normalize the zero vector');
    return new Vec3(this.x / len, this.y / len, this.z / len);
  }

  /** Dot product a.b = a1 b1 + a2 b2 + a3 b3 (2.2). */
  dot(v: Vec3): number {
    return this.x * v.x + this.y * v.y + this.z * v.z;
  }

  /** Cross product this x v (2.3). */
  cross(v: Vec3): Vec3 {
    return new Vec3(this.y * v.z - this.z * v.y, this.z * v.x - this.x * v.z, this.x * v.y - this.y * v.x);
  }

  /** Distance |v - this| between the points this and v (2.1, example 2). */
  distance(v: Vec3): number {
    return v.subtract(this).length();
  }

  /**
   * Angle between this and v in degrees, 0..180: phi = arccos(a.b / (|a| |b|)) (2.9). Computed as
   * atan2(|a x b|, a.b), the same angle, because arccos loses precision near 0 and 180 degrees.
   */
  angle(v: Vec3): number {
    const la = this.length();
    const lb = v.length();
    if (la === 0 || lb === 0) throw new RangeError('Vec3.angle: the angle with a zero vector is undefined');
    // Very small or large vectors are normalised first, so a x b and a.b neither underflow nor overflow.
    const [a, b] = squaresInRange(la * la * lb * lb) ? [this, v] : [this.normalize(), v.normalize()];
    return toDegrees(Math.atan2(a.cross(b).length(), a.dot(b)));
  }

  /** Orthogonal projection onto the direction b: ((this.b) / (b.b)) b (2.2.3, 2.11). */
  projectOnto(b: Vec3): Vec3 {
    const bb = b.dot(b);
    if (squaresInRange(bb)) return b.scale(this.dot(b) / bb);
    // b.b underflows or overflows: project onto the unit vector u = b / |b| instead, (this.u) u.
    if (b.length() === 0) throw new RangeError('Vec3.projectOnto: cannot project onto the zero vector');
    const u = b.normalize();
    return u.scale(this.dot(u));
  }

  /** Componentwise comparison with the relative tolerance eps. */
  equals(v: Vec3, eps = EPSILON): boolean {
    return approxEqual(this.x, v.x, eps) && approxEqual(this.y, v.y, eps) && approxEqual(this.z, v.z, eps);
  }

  /** A new Float32Array [x, y, z], e.g. for gl.uniform3fv. */
  toArray(): Float32Array {
    return new Float32Array([this.x, this.y, this.z]);
  }

  toString(): string {
    return `(${formatEntry(this.x)}, ${formatEntry(this.y)}, ${formatEntry(this.z)})`;
  }
}
