// Small shared helpers of the math library: the one degree/radian conversion and the tolerance rules.

/** Default tolerance of the `equals` methods and of the degeneracy checks. */
export const EPSILON = 1e-9;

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

/** Throws a RangeError naming `what` unless every value is a finite number. */
export function requireFinite(what: string, ...values: number[]): void {
  for (const v of values) {
    if (!Number.isFinite(v)) throw new RangeError(`${what}: expected finite numbers, got ${v}`);
  }
}

/** Formats a number for toString(): at most 4 decimals, no "-0". */
export function formatNumber(v: number): string {
  const s = (Math.abs(v) < 5e-5 ? 0 : v).toFixed(4);
  return s.replace(/\.?0+$/, '');
}

/**
 * Relative singularity test for a square matrix given column-major: |det| is compared with the
 * product of the column lengths, its largest possible value (Hadamard), so the test does not
 * depend on the scale of the matrix.
 */
export function isSingular(m: ArrayLike<number>, n: number, det: number): boolean {
  // Compared squared, so no square roots: det^2 <= (1e-12)^2 * prod |column|^2.
  let boundSquared = 1;
  for (let col = 0; col < n; col++) {
    let sum = 0;
    for (let row = 0; row < n; row++) {
      const v = m[col * n + row]!;
      sum += v * v;
    }
    boundSquared *= sum;
  }
  return boundSquared === 0 || det * det <= 1e-24 * boundSquared;
}
