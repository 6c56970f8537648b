// Small shared helpers of the math library: the one degree/radian conversion and the one
// tolerance policy.
//
// Tolerance policy. Every comparison in src/math is RELATIVE, in the form gl-matrix uses:
// |a - b| <= eps * max(1, |a|, |b|), so it means the same for numbers of any size. There are
// three named tolerances, each for one question, and no other literal tolerance in src/math:
// - EPSILON (1e-9): are two results equal? `approxEqual` and every `equals` method.
// - DEGENERATE (1e-12): is a quantity zero against the size of what produced it? A singular
//   matrix (|det| against the product of the column lengths), up parallel to the view direction
//   (|d x u| of the unit vectors), three points on one line (|AB x AC| against |AB| |AC|).
//   Smaller than EPSILON: only values that are zero up to the rounding of a few operations count.
// - UNIT_TOLERANCE (1e-3): may an input that should have length 1 be used (after normalising)?
//   The notes print unit quaternions to three or four digits, e.g. |q| = 0.99996 in 7.4; such a
//   value is accepted and normalised, one that is clearly not unit (|q| = 0.9 or 2) is refused.
// Exact 0 is tested only where any nonzero value is good enough: a vector has a direction as soon
// as one component is nonzero, however small (lengths are computed without underflow).

/** Relative tolerance of the `equals` methods and of `approxEqual`. */
export const EPSILON = 1e-9;

/** Relative size below which a quantity counts as zero against what produced it (degeneracy tests). */
export const DEGENERATE = 1e-12;

/** How far |v| may be from 1 for v to be accepted (and normalised) where a unit value is required. */
export const UNIT_TOLERANCE = 1e-3;

/** Degrees to radians. The public API takes angles in degrees, as the notes do. */
export function toRadians(angleDeg: number): number {
  return (angleDeg * Math.PI) / 180;
}

/** Radians to degrees. */
export function toDegrees(angleRad: number): number {
  return (angleRad * 180) / Math.PI;
}

/** Relative comparison |a - b| <= eps * max(1, |a|, |b|), the rule gl-matrix uses. */
export function approxEqual(a: number, b: number, eps = EPSILON): boolean {
  return Math.abs(a - b) <= eps * Math.max(1, Math.abs(a), Math.abs(b));
}

/** True when |value| <= eps * scale: `value` is zero against `scale`, the size of what produced it. */
export function isNegligible(value: number, scale: number, eps = DEGENERATE): boolean {
  return Math.abs(value) <= eps * Math.abs(scale);
}

/** True when a norm n may stand for 1: |n - 1| <= UNIT_TOLERANCE (the notes' rounded unit values). */
export function isRoughlyUnit(n: number): boolean {
  return Math.abs(n - 1) <= UNIT_TOLERANCE;
}

// A sum of squares inside this range was computed without underflow or overflow of its largest
// term, so its square root is the length to full precision; outside it the length is taken with
// Math.hypot, which scales. (The largest square is at least a third of the sum.)
const SQUARES_MIN = 1e-290;
const SQUARES_MAX = 1e290;

/**
 * True when the square root of this sum of squares is a vector's length to full precision (no
 * underflow, no overflow); otherwise the caller takes Math.hypot of the components, which scales,
 * so (1e-200, 0, 0) has length 1e-200, not 0. Math.sqrt of the sum stays the common path: the
 * same value and several times faster in V8.
 */
export function squaresInRange(sumOfSquares: number): boolean {
  return sumOfSquares > SQUARES_MIN && sumOfSquares < SQUARES_MAX;
}

/** Throws a RangeError naming `what` unless every value is a finite number. */
export function requireFinite(what: string, ...values: number[]): void {
  for (const v of values) {
    if (!Number.isFinite(v)) throw new RangeError(`${what}: expected finite numbers, got ${v}`);
  }
}

/**
 * Throws a RangeError naming `what` unless every entry of a computed result is finite: the finite
 * check on the output of a factory, so e.g. a box of width 1e-320 is refused instead of giving
 * a matrix with Infinity in it. `why` says what makes the result overflow.
 */
export function requireFiniteResult(what: string, values: ArrayLike<number>, why: string): void {
  // Fast path: a sum of finite entries is finite unless it overflows, and then the loop decides.
  let sum = 0;
  for (let i = 0; i < values.length; i++) sum += values[i]!;
  if (Number.isFinite(sum)) return;
  for (let i = 0; i < values.length; i++) {
    if (!Number.isFinite(values[i]!)) throw new RangeError(`${what}: the result is not finite (${values[i]}): ${why}`);
  }
}

/** cos and sin of an angle in degrees; a non-finite angle throws, naming the caller. */
export function cosSin(what: string, angleDeg: number): [number, number] {
  if (!Number.isFinite(angleDeg)) throw new RangeError(`${what}: the angle must be a finite number, got ${angleDeg}`);
  const phi = toRadians(angleDeg);
  return [Math.cos(phi), Math.sin(phi)];
}

/** Formats one entry for toString() of the math values: at most 4 decimals, no "-0". */
export function formatEntry(v: number): string {
  const s = (Math.abs(v) < 5e-5 ? 0 : v).toFixed(4);
  return s.replace(/\.?0+$/, '');
}

/**
 * Column scales for inverting an n x n matrix (column-major) without underflow or overflow: a
 * power of two k_j per column j that brings the column's largest entry near 1, or null when every
 * column is of ordinary size (2^-100 .. 2^100), the common case. With A = M K, K = diag(k),
 * M^-1 = K A^-1; multiplying by powers of two is exact, and the relative singularity test does
 * not change under column scaling, so 1e-160 I is inverted, not called singular.
 */
export function columnScales(m: ArrayLike<number>, n: number): number[] | null {
  let scales: number[] | null = null;
  for (let col = 0; col < n; col++) {
    let max = 0;
    for (let row = 0; row < n; row++) max = Math.max(max, Math.abs(m[col * n + row]!));
    if (max === 0 || (max >= 2 ** -100 && max <= 2 ** 100)) continue;
    const e = -Math.floor(Math.log2(max));
    if (Math.abs(e) > 1000) continue; // subnormal entries: no representable scale, the finite check decides
    scales ??= new Array<number>(n).fill(1);
    scales[col] = 2 ** e;
  }
  return scales;
}

/** m with its columns scaled by `columnScales` (k null: m itself). */
function scaledColumns(m: readonly number[], n: number): { k: number[] | null; a: number[] } {
  const k = columnScales(m, n);
  return { k, a: k === null ? (m as number[]) : m.map((v, i) => v * k[Math.floor(i / n)]!) };
}

/** Whether `scaledInverse` inverts m: it is not singular by `isSingular` (the DEGENERATE test). */
export function isInvertibleMatrix(m: readonly number[], n: number, determinant: (a: number[]) => number): boolean {
  const { a } = scaledColumns(m, n);
  return !isSingular(a, n, determinant(a));
}

/** inverse(m) by `invert` (gl-matrix's kernel) with the column scales of `columnScales`. */
export function scaledInverse(
  what: string,
  m: readonly number[],
  n: number,
  determinant: (a: number[]) => number,
  invert: (out: number[], a: number[]) => unknown,
): number[] {
  const { k, a } = scaledColumns(m, n);
  // gl-matrix refuses only an exact zero determinant; isSingular also catches rounding residue.
  if (isSingular(a, n, determinant(a))) {
    throw new RangeError(`${what}: the matrix is singular (determinant 0) and has no inverse`);
  }
  const out = new Array<number>(n * n).fill(0);
  invert(out, a);
  // M^-1 = K A^-1: row j of A^-1 times k_j (entry i is in row i % n).
  if (k !== null) for (let i = 0; i < n * n; i++) out[i] = out[i]! * k[i % n]!;
  requireFiniteResult(what, out, 'the inverse overflows');
  return out;
}

/**
 * Relative singularity test for a square matrix given column-major: |det| is compared with the
 * product of the column lengths, its largest possible value (Hadamard), so the test does not
 * depend on the scale of the matrix: singular when |det| <= DEGENERATE * prod |column|.
 */
export function isSingular(m: ArrayLike<number>, n: number, det: number): boolean {
  // Compared squared, so no square roots: det^2 <= DEGENERATE^2 * prod |column|^2.
  let boundSquared = 1;
  for (let col = 0; col < n; col++) {
    let sum = 0;
    for (let row = 0; row < n; row++) {
      const v = m[col * n + row]!;
      sum += v * v;
    }
    boundSquared *= sum;
  }
  return boundSquared === 0 || det * det <= DEGENERATE * DEGENERATE * boundSquared;
}
