// Mat4: an immutable 4x4 matrix for affine maps in homogeneous coordinates (4.8), the view matrix
// (5.4) and the projection matrix (6).
//
// Conventions (the same as WebGL and gl-matrix):
// - storage is column-major: entry (row, col) is element [col * 4 + row] of toArray();
// - vectors are column vectors, a matrix acts from the left: x' = M * x;
// - a.postMultiply(b) = a * b (b acts first), a.preMultiply(b) = b * a (b acts last);
// - get(row, col) is 0-based; fromRows(...) takes the entries row by row, as written on paper;
// - normalised device coordinates have z in [-1, 1] (OpenGL, not WebGPU);
// - every angle of the public API is in degrees, positive by the right-hand rule.

import { mat4 } from 'gl-matrix';
import {
  DEGENERATE,
  EPSILON,
  approxEqual,
  cosSin,
  formatEntry,
  requireFinite,
  requireFiniteResult,
  isInvertibleMatrix,
  scaledInverse,
} from './common';
import { Mat3 } from './mat3';
import { Vec3 } from './vec3';
import { Vec4 } from './vec4';

/** Immutable 4x4 matrix, stored column-major. */
export class Mat4 {
  // Column-major: entry (row, col) is m[col * 4 + row]. Never handed out, so never mutated.
  private readonly m: number[];

  private constructor(columnMajor: number[]) {
    this.m = columnMajor;
  }

  /** The identity matrix I. */
  static identity(): Mat4 {
    return new Mat4([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]);
  }

  /** Builds a matrix from 16 numbers written row by row, as on paper. */
  static fromRows(...entries: number[]): Mat4 {
    if (entries.length !== 16) throw new RangeError(`Mat4.fromRows: need 16 numbers, got ${entries.length}`);
    requireFinite('Mat4.fromRows', ...entries);
    const m = zeros16();
    for (let row = 0; row < 4; row++) {
      for (let col = 0; col < 4; col++) m[col * 4 + row] = entries[row * 4 + col]!;
    }
    return new Mat4(m);
  }

  /** Internal: 16 entries row by row, computed from checked input, so neither counted nor checked again. */
  private static rows(
    a00: number, a01: number, a02: number, a03: number,
    a10: number, a11: number, a12: number, a13: number,
    a20: number, a21: number, a22: number, a23: number,
    a30: number, a31: number, a32: number, a33: number,
  ): Mat4 {
    return new Mat4([a00, a10, a20, a30, a01, a11, a21, a31, a02, a12, a22, a32, a03, a13, a23, a33]);
  }

  /** Internal: `m` itself after the finite check of its entries, which names `what` and says `why`. */
  private static checked(what: string, why: string, m: Mat4): Mat4 {
    requireFiniteResult(what, m.m, why);
    return m;
  }

  /** Builds a matrix from 16 numbers in column-major order (the layout of toArray() and gl-matrix). */
  static fromColumnMajor(values: ArrayLike<number>): Mat4 {
    if (values.length !== 16) throw new RangeError(`Mat4.fromColumnMajor: need 16 numbers, got ${values.length}`);
    const m = Array.from(values);
    requireFinite('Mat4.fromColumnMajor', ...m);
    return new Mat4(m);
  }

  /** The matrix of the affine map y = A0 x + v (4.15); with A0 = R it is the Lage-Matrix of a system (5.1). */
  static affine(linear: Mat3, translation: Vec3 = Vec3.ZERO): Mat4 {
    const a = (r: number, c: number) => linear.get(r, c);
    const v = translation;
    return Mat4.rows(
      a(0, 0), a(0, 1), a(0, 2), v.x,
      a(1, 0), a(1, 1), a(1, 2), v.y,
      a(2, 0), a(2, 1), a(2, 2), v.z,
      0,       0,       0,       1,
    );
  }

  /** Translation T(v1, v2, v3) (4.8). */
  static translate(tx: number, ty: number, tz: number): Mat4;
  /** Translation by the vector t (4.8). */
  static translate(t: Vec3): Mat4;
  static translate(txOrT: number | Vec3, ty = 0, tz = 0): Mat4 {
    if (typeof txOrT === 'number') requireFinite('Mat4.translate', txOrT, ty, tz);
    const t = typeof txOrT === 'number' ? new Vec3(txOrT, ty, tz) : txOrT;
    return Mat4.rows(
      1, 0, 0, t.x,
      0, 1, 0, t.y,
      0, 0, 1, t.z,
      0, 0, 0, 1,
    );
  }

  /** Rotation by angleDeg about the axis (x, y, z) through the origin, Rodrigues (4.11). */
  static rotate(angleDeg: number, x: number, y: number, z: number): Mat4;
  /** Rotation by angleDeg about `axis` through the origin, Rodrigues (4.11). The axis need not be unit length. */
  static rotate(angleDeg: number, axis: Vec3): Mat4;
  static rotate(angleDeg: number, xOrAxis: number | Vec3, y = 0, z = 0): Mat4 {
    if (typeof xOrAxis === 'number') requireFinite('Mat4.rotate', xOrAxis, y, z);
    const axis = typeof xOrAxis === 'number' ? new Vec3(xOrAxis, y, z) : xOrAxis;
    const len = axis.length();
    if (len === 0) throw new RangeError('Mat4.rotate: the rotation axis is the zero vector');
    const a1 = axis.x / len;
    const a2 = axis.y / len;
    const a3 = axis.z / len;
    const [c, s] = cosSin('Mat4.rotate', angleDeg);
    const t = 1 - c;
    // (4.11) extended to 4x4 (4.8, item 4): R = (1-c) a a^T + c I + s A.
    return Mat4.rows(
      a1 * a1 * t + c,      a1 * a2 * t - a3 * s, a1 * a3 * t + a2 * s, 0,
      a2 * a1 * t + a3 * s, a2 * a2 * t + c,      a2 * a3 * t - a1 * s, 0,
      a3 * a1 * t - a2 * s, a3 * a2 * t + a1 * s, a3 * a3 * t + c,      0,
      0,                    0,                    0,                    1,
    );
  }

  /** R1(phi): rotation about the x-axis (4.8, item 3). */
  static rotateX(angleDeg: number): Mat4 {
    const [c, s] = cosSin('Mat4.rotateX', angleDeg);
    return Mat4.rows(
      1, 0, 0,  0,
      0, c, -s, 0,
      0, s, c,  0,
      0, 0, 0,  1,
    );
  }

  /** R2(phi): rotation about the y-axis (4.8, item 3). */
  static rotateY(angleDeg: number): Mat4 {
    const [c, s] = cosSin('Mat4.rotateY', angleDeg);
    return Mat4.rows(
      c,  0, s, 0,
      0,  1, 0, 0,
      -s, 0, c, 0,
      0,  0, 0, 1,
    );
  }

  /** R3(phi): rotation about the z-axis (4.8, item 3). */
  static rotateZ(angleDeg: number): Mat4 {
    const [c, s] = cosSin('Mat4.rotateZ', angleDeg);
    return Mat4.rows(
      c, -s, 0, 0,
      s, c,  0, 0,
      0, 0,  1, 0,
      0, 0,  0, 1,
    );
  }

  /** Scaling S(q1, q2, q3) along the axes (4.8, item 2). */
  static scale(sx: number, sy: number, sz: number): Mat4 {
    requireFinite('Mat4.scale', sx, sy, sz);
    return Mat4.rows(
      sx, 0,  0,  0,
      0,  sy, 0,  0,
      0,  0,  sz, 0,
      0,  0,  0,  1,
    );
  }

  /**
   * The VIEW matrix (world to eye coordinates) of a camera at `eye` looking at `target`, with `up`
   * giving the upward direction (5.4.1, basis vectors as in 2.3): the eye maps to the origin and
   * the target onto the negative z-axis.
   */
  static lookAt(eye: Vec3, target: Vec3, up: Vec3): Mat4 {
    const ab = target.subtract(eye);
    if (ab.length() === 0) throw new RangeError('Mat4.lookAt: eye and target are the same point');
    if (up.length() === 0) throw new RangeError('Mat4.lookAt: the up vector is the zero vector');
    // Parallel when |d x u| of the unit vectors is zero up to rounding (the tolerance policy, common.ts).
    const unitSide = ab.normalize().cross(up.normalize());
    if (unitSide.length() <= DEGENERATE) throw new RangeError('Mat4.lookAt: up is parallel to the view direction');
    const side = ab.cross(up);
    const e3 = ab.negate().normalize(); // e3' = -AB, the negative view direction
    // e1' = AB x up; from the unit vectors if AB x up underflows to 0.
    const e1 = side.length() > 0 ? side.normalize() : unitSide.normalize();
    const e2 = e3.cross(e1); //            e2' = e3' x e1'
    // V = M^-1 = R^T * T(-A): the rows of R^T are the new basis vectors.
    return Mat4.checked('Mat4.lookAt', 'the eye is too far from the origin', Mat4.rows(
      e1.x, e1.y, e1.z, -e1.dot(eye),
      e2.x, e2.y, e2.z, -e2.dot(eye),
      e3.x, e3.y, e3.z, -e3.dot(eye),
      0,    0,    0,    1,
    ));
  }

  /**
   * The VIEW matrix of a camera at distance r from the origin in the direction given by azimuth
   * and elevation, looking at the origin (5.4.1): V = T(0, 0, -r) * R1(elevation) * R2(-azimuth).
   */
  static lookAt2(r: number, azimuthDeg: number, elevationDeg: number): Mat4 {
    requireFinite('Mat4.lookAt2', r, azimuthDeg, elevationDeg);
    if (r < 0) throw new RangeError(`Mat4.lookAt2: the distance r must not be negative, got ${r}`);
    return Mat4.translate(0, 0, -r)
      .postMultiply(Mat4.rotateX(elevationDeg))
      .postMultiply(Mat4.rotateY(-azimuthDeg));
  }

  /** Orthographic (normal) projection of the box l..r, b..t, -n..-f onto the standard cube (6.2). */
  static ortho(l: number, r: number, b: number, t: number, n: number, f: number): Mat4 {
    requireFinite('Mat4.ortho', l, r, b, t, n, f);
    if (l === r) throw new RangeError('Mat4.ortho: left and right must differ');
    if (b === t) throw new RangeError('Mat4.ortho: bottom and top must differ');
    if (n === f) throw new RangeError('Mat4.ortho: near and far must differ');
    return Mat4.checked('Mat4.ortho', 'the box is too thin or too large', Mat4.rows(
      2 / (r - l), 0,           0,            -(r + l) / (r - l),
      0,           2 / (t - b), 0,            -(t + b) / (t - b),
      0,           0,           -2 / (f - n), -(f + n) / (f - n),
      0,           0,           0,            1,
    ));
  }

  /** Perspective projection of the frustum l..r, b..t on the near plane, near..far, the matrix (6.2). */
  static perspective(l: number, r: number, b: number, t: number, n: number, f: number): Mat4 {
    requireFinite('Mat4.perspective', l, r, b, t, n, f);
    if (n <= 0) throw new RangeError(`Mat4.perspective: near must be positive, got ${n}`);
    if (f <= 0) throw new RangeError(`Mat4.perspective: far must be positive, got ${f}`);
    if (n === f) throw new RangeError('Mat4.perspective: near and far must differ');
    if (l === r) throw new RangeError('Mat4.perspective: left and right must differ');
    if (b === t) throw new RangeError('Mat4.perspective: bottom and top must differ');
    return Mat4.checked('Mat4.perspective', 'the frustum is too thin or too large', Mat4.rows(
      (2 * n) / (r - l), 0,                 (r + l) / (r - l),  0,
      0,                 (2 * n) / (t - b), (t + b) / (t - b),  0,
      0,                 0,                 -(f + n) / (f - n), (-2 * f * n) / (f - n),
      0,                 0,                 -1,                 0,
    ));
  }

  /** The product a * b (3.3): first b, then a (4.7). */
  static multiply(a: Mat4, b: Mat4): Mat4 {
    const out = zeros16();
    mat4.multiply(out, a.m, b.m);
    requireFiniteResult('Mat4.multiply', out, 'the entries of the product overflow');
    return new Mat4(out);
  }

  /** Entry in row `row`, column `col`, both 0-based. */
  get(row: number, col: number): number {
    if (!(Number.isInteger(row) && Number.isInteger(col) && row >= 0 && row < 4 && col >= 0 && col < 4)) {
      throw new RangeError(`Mat4.get: index (${row}, ${col}) is outside 0..3`);
    }
    return this.m[col * 4 + row]!;
  }

  /** this * m: m acts first; for a Lage-Matrix a relative motion (5.3). */
  postMultiply(m: Mat4): Mat4 {
    return Mat4.multiply(this, m);
  }

  /** m * this: m acts last; for a Lage-Matrix an absolute motion (5.3). */
  preMultiply(m: Mat4): Mat4 {
    return Mat4.multiply(m, this);
  }

  /** The plain product this * v of homogeneous coordinates. */
  transform(v: Vec4): Vec4;
  /** The image of the point v (w = 1), divided by the resulting w (4.8, 6.1). */
  transform(v: Vec3): Vec3;
  transform(v: Vec3 | Vec4): Vec3 | Vec4 {
    const m = this.m;
    const isVec4 = v instanceof Vec4;
    const w = isVec4 ? v.w : 1;
    const x = m[0]! * v.x + m[4]! * v.y + m[8]! * v.z + m[12]! * w;
    const y = m[1]! * v.x + m[5]! * v.y + m[9]! * v.z + m[13]! * w;
    const z = m[2]! * v.x + m[6]! * v.y + m[10]! * v.z + m[14]! * w;
    const w2 = m[3]! * v.x + m[7]! * v.y + m[11]! * v.z + m[15]! * w;
    if (isVec4) return new Vec4(x, y, z, w2);
    if (w2 === 0) throw new RangeError('Mat4.transform: the point maps to w = 0 (a point at infinity)');
    if (w2 === 1) return new Vec3(x, y, z);
    const p = [x / w2, y / w2, z / w2] as const;
    requireFiniteResult('Mat4.transform', p, `the point maps to w = ${w2}, too close to a point at infinity`);
    return new Vec3(p[0], p[1], p[2]);
  }

  /** The image of a direction (w = 0): the translation part does not act (4.8, remark). */
  transformDirection(v: Vec3): Vec3 {
    const m = this.m;
    return new Vec3(
      m[0]! * v.x + m[4]! * v.y + m[8]! * v.z,
      m[1]! * v.x + m[5]! * v.y + m[9]! * v.z,
      m[2]! * v.x + m[6]! * v.y + m[10]! * v.z,
    );
  }

  /** this + m, entry by entry (3.2). */
  add(m: Mat4): Mat4 {
    return Mat4.checked('Mat4.add', 'the entries of the sum overflow', new Mat4(this.m.map((v, i) => v + m.m[i]!)));
  }

  /** this - m, entry by entry (3.2). */
  subtract(m: Mat4): Mat4 {
    return Mat4.checked('Mat4.subtract', 'the entries of the difference overflow', new Mat4(this.m.map((v, i) => v - m.m[i]!)));
  }

  /** s * this, entry by entry (3.2). */
  multiplyScalar(s: number): Mat4 {
    requireFinite('Mat4.multiplyScalar', s);
    return Mat4.checked('Mat4.multiplyScalar', `the entries times ${s} overflow`, new Mat4(this.m.map((v) => s * v)));
  }

  /** Column j as a homogeneous vector: the image of the basis vector e_j (4.3). */
  column(col: number): Vec4 {
    return new Vec4(this.get(0, col), this.get(1, col), this.get(2, col), this.get(3, col));
  }

  /** The upper-left 3x3 block, the linear part A0 of an affine map (4.15). */
  toMat3(): Mat3 {
    const m = this.m;
    return Mat3.fromColumnMajor([m[0]!, m[1]!, m[2]!, m[4]!, m[5]!, m[6]!, m[8]!, m[9]!, m[10]!]);
  }

  /** The transpose M^T. */
  transpose(): Mat4 {
    const out = zeros16();
    mat4.transpose(out, this.m);
    return new Mat4(out);
  }

  /** The determinant. */
  determinant(): number {
    return mat4.determinant(this.m);
  }

  /** The inverse M^-1 (3.4); a singular matrix throws. Very small or large entries do not underflow. */
  inverse(): Mat4 {
    return new Mat4(scaledInverse('Mat4.inverse', this.m, 4, mat4.determinant, mat4.invert));
  }

  /** True when `inverse()` succeeds: the matrix is not singular by the tolerance policy (DEGENERATE). */
  isInvertible(): boolean {
    return isInvertibleMatrix(this.m, 4, mat4.determinant);
  }

  /** The trace, the sum of the diagonal (4.12). */
  trace(): number {
    return this.m[0]! + this.m[5]! + this.m[10]! + this.m[15]!;
  }

  /** Entrywise comparison with the relative tolerance eps. */
  equals(m: Mat4, eps = EPSILON): boolean {
    for (let i = 0; i < 16; i++) if (!approxEqual(this.m[i]!, m.m[i]!, eps)) return false;
    return true;
  }

  /** A new Float32Array of the 16 entries in column-major order, ready for gl.uniformMatrix4fv. */
  toArray(): Float32Array {
    return new Float32Array(this.m);
  }

  /** The matrix row by row, one line per row. */
  toString(): string {
    const rows: string[] = [];
    for (let r = 0; r < 4; r++) {
      rows.push([0, 1, 2, 3].map((c) => formatEntry(this.m[c * 4 + r]!)).join('  '));
    }
    return rows.join('\n');
  }
}

/** A fresh packed array for gl-matrix to write into (a literal allocates faster than new Array(16)). */
function zeros16(): number[] {
  return [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0];
}
