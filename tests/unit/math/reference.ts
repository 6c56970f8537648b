// Independent reference computations for the tests, written out here rather than taken from the
// code under test or from gl-matrix (which Mat3/Mat4 use for products, determinants, inverses).

/** det A by cofactor (Laplace) expansion along the first row, A given as rows. */
export function cofactorDet(a: readonly (readonly number[])[]): number {
  if (a.length === 1) return a[0]![0]!;
  let sum = 0;
  for (let j = 0; j < a.length; j++) {
    const minor = a.slice(1).map((row) => row.filter((_, c) => c !== j));
    sum += (j % 2 === 0 ? 1 : -1) * a[0]![j]! * cofactorDet(minor);
  }
  return sum;
}

/** A^-1 = adj(A) / det A, the adjugate being the transposed matrix of cofactors (Cramer's rule). */
export function cofactorInverse(a: readonly (readonly number[])[]): number[][] {
  const det = cofactorDet(a);
  const minor = (i: number, j: number) => a.filter((_, r) => r !== i).map((row) => row.filter((_, c) => c !== j));
  // (A^-1)_ij = C_ji / det, C_ji = (-1)^(i+j) det(minor without row j and column i).
  return a.map((_, i) => a.map((__, j) => (((i + j) % 2 === 0 ? 1 : -1) * cofactorDet(minor(j, i))) / det));
}

/** The rows of a Mat3 or Mat4 (anything with get(row, col)) of size n. */
export function rowsOf(m: { get(row: number, col: number): number }, n: number): number[][] {
  return Array.from({ length: n }, (_, r) => Array.from({ length: n }, (_, c) => m.get(r, c)));
}
