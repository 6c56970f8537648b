// Vec4: an immutable vector of R^4, used for homogeneous coordinates (4.8) and clip coordinates (6.1).

import { EPSILON, approxEqual, formatEntry, squaresInRange, toDegrees } from './common';
import { Vec3 } from './vec3';

/**
 * Immutable 4-vector with readonly components x, y, z, w: the algebra of Vec3 in R^4 (length add
 * subtract scale negate normalize dot distance angle projectOnto equals toArray toString). The
 * cross product exists only in R^3 and is left out.
 */
export class Vec4 {
  /** The zero vector. */
  static readonly ZERO = new Vec4(0, 0, 0, 0);

  constructor(
    readonly x: number,
    readonly y: number,
    readonly z: number,
    readonly w: number,
  ) {
    if (!(Number.isFinite(x) && Number.isFinite(y) && Number.isFinite(z) && Number.isFinite(w))) {
      throw new RangeError(`Vec4: components must be finite numbers, got (${x}, ${y}, ${z}, ${w})`);
    }
  }

  /** Homogeneous coordinates of a point (w = 1) (4.8). */
  static point(p: Vec3): Vec4 {
    return new Vec4(p.x, p.y, p.z, 1);
  }

  /** Homogeneous coordinates of a direction, e.g. a normal (w = 0) (4.8). */
  static direction(d: Vec3): Vec4 {
    return new Vec4(d.x, d.y, d.z, 0);
  }

  /** Builds a vector from the first four entries of an array. */
  static fromArray(a: ArrayLike<number>): Vec4 {
    if (a.length < 4) throw new RangeError(`Vec4.fromArray: need 4 numbers, got ${a.length}`);
    return new Vec4(a[0]!, a[1]!, a[2]!, a[3]!);
  }

  /** Euclidean norm in R^4, without underflow or overflow (see squaresInRange). */
  length(): number {
    const s = this.dot(this);
    return squaresInRange(s) ? Math.sqrt(s) : Math.hypot(this.x, this.y, this.z, this.w);
  }

  /** this + v */
  add(v: Vec4): Vec4 {
    return new Vec4(this.x + v.x, this.y + v.y, this.z + v.z, this.w + v.w);
  }

  /** this - v */
  subtract(v: Vec4): Vec4 {
    return new Vec4(this.x - v.x, this.y - v.y, this.z - v.z, this.w - v.w);
  }

  /** s * this */
  scale(s: number): Vec4 {
    return new Vec4(s * this.x, s * this.y, s * this.z, s * this.w);
  }

  /** -this */
  negate(): Vec4 {
    return new Vec4(-this.x, -this.y, -this.z, -this.w);
  }

  /** The unit vector v / |v|; only the zero vector throws (any tiny v works). */
  normalize(): Vec4 {
    const len = this.length();
    if (len === 0) throw new RangeError('Vec4.normalize: cannot normalize the zero vector');
    if (squaresInRange(len * len)) return this.scale(1 / len);
    return new Vec4(this.x / len, this.y / len, this.z / len, this.w / len); // 1 / len could overflow
  }

  /** Dot product in R^4. */
  dot(v: Vec4): number {
    return this.x * v.x + this.y * v.y + this.z * v.z + this.w * v.w;
  }

  /** Distance |v - this| in R^4. */
  distance(v: Vec4): number {
    return v.subtract(this).length();
  }

  /**
   * Angle between this and v in degrees, 0..180, the angle of (2.9) in R^4. Computed as
   * 2 atan2(|a |b| - b |a||, |a |b| + b |a||) (Kahan), which, unlike arccos, keeps its precision
   * near 0 and 180 degrees; the zero vector throws.
   */
  angle(v: Vec4): number {
    const la = this.length();
    const lb = v.length();
    if (la === 0 || lb === 0) throw new RangeError('Vec4.angle: the angle with a zero vector is undefined');
    const a = this.normalize();
    const b = v.normalize();
    return toDegrees(2 * Math.atan2(a.subtract(b).length(), a.add(b).length()));
  }

  /** Orthogonal projection onto the direction b: ((this.b) / (b.b)) b (2.2.3) in R^4; b = 0 throws. */
  projectOnto(b: Vec4): Vec4 {
    const bb = b.dot(b);
    if (squaresInRange(bb)) return b.scale(this.dot(b) / bb);
    if (b.length() === 0) throw new RangeError('Vec4.projectOnto: cannot project onto the zero vector');
    const u = b.normalize();
    return u.scale(this.dot(u));
  }

  /** The first three components, without division by w. */
  xyz(): Vec3 {
    return new Vec3(this.x, this.y, this.z);
  }

  /** Componentwise comparison with the relative tolerance eps. */
  equals(v: Vec4, eps = EPSILON): boolean {
    return (
      approxEqual(this.x, v.x, eps) &&
      approxEqual(this.y, v.y, eps) &&
      approxEqual(this.z, v.z, eps) &&
      approxEqual(this.w, v.w, eps)
    );
  }

  /** A new Float32Array [x, y, z, w], e.g. for gl.uniform4fv. */
  toArray(): Float32Array {
    return new Float32Array([this.x, this.y, this.z, this.w]);
  }

  toString(): string {
    return `(${formatEntry(this.x)}, ${formatEntry(this.y)}, ${formatEntry(this.z)}, ${formatEntry(this.w)})`;
  }
}
