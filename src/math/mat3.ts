// Mat3: an immutable 3x3 matrix, the matrix of a linear map of R^3 (chapters 3 and 4).
// Same conventions as Mat4: column-major storage, column vectors, get(row, col) 0-based,
// a.postMultiply(b) = a*b, a.preMultiply(b) = b*a, angles in degrees.

import { mat3 } from 'gl-matrix';
import {
  EPSILON,
  approxEqual,
  cosSin,
  formatEntry,
  requireFinite,
  requireFiniteResult,
  isInvertibleMatrix,
  scaledInverse,
} from './common';
import { Vec3 } from './vec3';

/** Immutable 3x3 matrix, stored column-major. */
export class Mat3 {
  // Column-major: entry (row, col) is m[col * 3 + row]. Never handed out, so never mutated.
  private readonly m: number[];

  private constructor(columnMajor: number[]) {
    this.m = columnMajor;
  }

  /** The identity matrix I. */
  static identity(): Mat3 {
    return new Mat3([1, 0, 0, 0, 1, 0, 0, 0, 1]);
  }

  /** Builds a matrix from 9 numbers written row by row, as on paper. */
  static fromRows(...entries: number[]): Mat3 {
    if (entries.length !== 9) throw new RangeError(`Mat3.fromRows: need 9 numbers, got ${entries.length}`);
    requireFinite('Mat3.fromRows', ...entries);
    const e = entries as [number, number, number, number, number, number, number, number, number];
    return new Mat3([e[0], e[3], e[6], e[1], e[4], e[7], e[2], e[5], e[8]]);
  }

  /** Internal: 9 entries row by row, computed from checked input, so neither counted nor checked again. */
  private static rows(
    a00: number, a01: number, a02: number,
    a10: number, a11: number, a12: number,
    a20: number, a21: number, a22: number,
  ): Mat3 {
    return new Mat3([a00, a10, a20, a01, a11, a21, a02, a12, a22]);
  }

  /** Builds a matrix from its three columns, e.g. the images of e1, e2, e3 (4.3). */
  static fromColumns(c0: Vec3, c1: Vec3, c2: Vec3): Mat3 {
    return new Mat3([c0.x, c0.y, c0.z, c1.x, c1.y, c1.z, c2.x, c2.y, c2.z]);
  }

  /** Builds a matrix from 9 numbers in column-major order (the layout of toArray()). */
  static fromColumnMajor(values: ArrayLike<number>): Mat3 {
    if (values.length !== 9) throw new RangeError(`Mat3.fromColumnMajor: need 9 numbers, got ${values.length}`);
    const m = Array.from(values);
    requireFinite('Mat3.fromColumnMajor', ...m);
    return new Mat3(m);
  }

  /** Rotation about the axis through the origin, right-hand rule, Rodrigues (4.11). The axis need not be unit length. */
  static rotate(angleDeg: number, axis: Vec3): Mat3 {
    const len = axis.length();
    if (len === 0) throw new RangeError('Mat3.rotate: the rotation axis is the zero vector');
    const a1 = axis.x / len;
    const a2 = axis.y / len;
    const a3 = axis.z / len;
    const [c, s] = cosSin('Mat3.rotate', angleDeg);
    const t = 1 - c;
    // (4.11): R = (1-c) a a^T + c I + s A, A the cross-product matrix of a (4.6).
    return Mat3.rows(
      t * a1 * a1 + c,      t * a1 * a2 - s * a3, t * a1 * a3 + s * a2,
      t * a2 * a1 + s * a3, t * a2 * a2 + c,      t * a2 * a3 - s * a1,
      t * a3 * a1 - s * a2, t * a3 * a2 + s * a1, t * a3 * a3 + c,
    );
  }

  /** R1(phi): rotation about the x1-axis (4.2, example 2). */
  static rotateX(angleDeg: number): Mat3 {
    const [c, s] = cosSin('Mat3.rotateX', angleDeg);
    return Mat3.rows(
      1, 0, 0,
      0, c, -s,
      0, s, c,
    );
  }

  /** R2(phi): rotation about the x2-axis (4.2, example 2). */
  static rotateY(angleDeg: number): Mat3 {
    const [c, s] = cosSin('Mat3.rotateY', angleDeg);
    return Mat3.rows(
      c, 0, s,
      0, 1, 0,
      -s, 0, c,
    );
  }

  /** R3(phi): rotation about the x3-axis (4.2, example 2). */
  static rotateZ(angleDeg: number): Mat3 {
    const [c, s] = cosSin('Mat3.rotateZ', angleDeg);
    return Mat3.rows(
      c, -s, 0,
      s, c, 0,
      0, 0, 1,
    );
  }

  /** Scaling S(q1, q2, q3) along the axes (4.8). */
  static scale(sx: number, sy: number, sz: number): Mat3 {
    requireFinite('Mat3.scale', sx, sy, sz);
    return Mat3.rows(
      sx, 0, 0,
      0, sy, 0,
      0, 0, sz,
    );
  }

  /** The product a * b (3.3). */
  static multiply(a: Mat3, b: Mat3): Mat3 {
    const out = zeros9();
    mat3.multiply(out, a.m, b.m);
    requireFiniteResult('Mat3.multiply', out, 'the entries of the product overflow');
    return new Mat3(out);
  }

  /** Entry in row `row`, column `col`, both 0-based. */
  get(row: number, col: number): number {
    if (!(Number.isInteger(row) && Number.isInteger(col) && row >= 0 && row < 3 && col >= 0 && col < 3)) {
      throw new RangeError(`Mat3.get: index (${row}, ${col}) is outside 0..2`);
    }
    return this.m[col * 3 + row]!;
  }

  /** Column j as a vector: the image of the basis vector e_j (4.3). */
  column(col: number): Vec3 {
    return new Vec3(this.get(0, col), this.get(1, col), this.get(2, col));
  }

  /** this * m */
  postMultiply(m: Mat3): Mat3 {
    return Mat3.multiply(this, m);
  }

  /** m * this */
  preMultiply(m: Mat3): Mat3 {
    return Mat3.multiply(m, this);
  }

  /** The image this * v of a column vector (4.2). */
  transform(v: Vec3): Vec3 {
    const m = this.m;
    return new Vec3(
      m[0]! * v.x + m[3]! * v.y + m[6]! * v.z,
      m[1]! * v.x + m[4]! * v.y + m[7]! * v.z,
      m[2]! * v.x + m[5]! * v.y + m[8]! * v.z,
    );
  }

  /** this + m, entry by entry (3.2). */
  add(m: Mat3): Mat3 {
    const out = this.m.map((v, i) => v + m.m[i]!);
    requireFiniteResult('Mat3.add', out, 'the entries of the sum overflow');
    return new Mat3(out);
  }

  /** this - m, entry by entry (3.2). */
  subtract(m: Mat3): Mat3 {
    const out = this.m.map((v, i) => v - m.m[i]!);
    requireFiniteResult('Mat3.subtract', out, 'the entries of the difference overflow');
    return new Mat3(out);
  }

  /** s * this, entry by entry (3.2). */
  multiplyScalar(s: number): Mat3 {
    requireFinite('Mat3.multiplyScalar', s);
    const out = this.m.map((v) => s * v);
    requireFiniteResult('Mat3.multiplyScalar', out, `the entries times ${s} overflow`);
    return new Mat3(out);
  }

  /** The transpose A^T (3.2). */
  transpose(): Mat3 {
    const out = zeros9();
    mat3.transpose(out, this.m);
    return new Mat3(out);
  }

  /** The determinant. */
  determinant(): number {
    return mat3.determinant(this.m);
  }

  /** The inverse A^-1 (3.4); a singular matrix throws. Very small or large entries do not underflow. */
  inverse(): Mat3 {
    return new Mat3(scaledInverse('Mat3.inverse', this.m, 3, mat3.determinant, mat3.invert));
  }

  /** True when `inverse()` succeeds: the matrix is not singular by the tolerance policy (DEGENERATE). */
  isInvertible(): boolean {
    return isInvertibleMatrix(this.m, 3, mat3.determinant);
  }

  /** The trace a11 + a22 + a33; for a rotation 1 + 2 cos(phi) (4.12). */
  trace(): number {
    return this.m[0]! + this.m[4]! + this.m[8]!;
  }

  /** Entrywise comparison with the relative tolerance eps. */
  equals(m: Mat3, eps = EPSILON): boolean {
    return this.m.every((v, i) => approxEqual(v, m.m[i]!, eps));
  }

  /** A new Float32Array of the 9 entries in column-major order, ready for gl.uniformMatrix3fv. */
  toArray(): Float32Array {
    return new Float32Array(this.m);
  }

  /** The matrix row by row, one line per row. */
  toString(): string {
    const rows: string[] = [];
    for (let r = 0; r < 3; r++) {
      rows.push([0, 1, 2].map((c) => formatEntry(this.m[c * 3 + r]!)).join('  '));
    }
    return rows.join('\n');
  }
}

/** A fresh packed array for gl-matrix to write into (a literal allocates faster than new Array(9)). */
function zeros9(): number[] {
  return [0, 0, 0, 0, 0, 0, 0, 0, 0];
}
