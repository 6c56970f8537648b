// Matrices of any size m x n (up to what the Falk scheme shows), as rows of numbers: the
// arithmetic of 3.2 and 3.3 for sizes that Mat3 / Mat4 do not cover. Pure, no DOM.

/** A matrix as its rows, written as on paper: m[i][j] is the element in row i, column j (0-based). */
export type Matrix = readonly (readonly number[])[];

/** Rows and columns of `a`; throws on a ragged or empty array. */
export function size(a: Matrix): { rows: number; cols: number } {
  const rows = a.length;
  const cols = a[0]?.length ?? 0;
  if (rows === 0 || cols === 0) throw new RangeError('matrix: needs at least one row and one column');
  if (a.some((r) => r.length !== cols)) throw new RangeError('matrix: rows of different length');
  return { rows, cols };
}

/** The m x n matrix with entries f(i, j). */
export function build(rows: number, cols: number, f: (i: number, j: number) => number): number[][] {
  return Array.from({ length: rows }, (_, i) => Array.from({ length: cols }, (_, j) => f(i, j)));
}

/** The n x n identity. */
export function identity(n: number): number[][] {
  return build(n, n, (i, j) => (i === j ? 1 : 0));
}

/** True when A · B is defined: A has as many columns as B has rows (3.3). */
export function canMultiply(a: Matrix, b: Matrix): boolean {
  return size(a).cols === size(b).rows;
}

/** The one term a_ik b_kj of (3.2) for every k: what the Falk scheme adds up in cell (i, j). */
export function productTerms(a: Matrix, b: Matrix, i: number, j: number): [number, number][] {
  if (!canMultiply(a, b)) throw new RangeError(`multiply: ${describe(a)} times ${describe(b)} is not defined`);
  return a[i]!.map((aik, k) => [aik, b[k]![j]!]);
}

/** A · B by (3.2): (AB)_ij = a_i1 b_1j + ... + a_in b_nj. Throws when the sizes do not fit. */
export function multiply(a: Matrix, b: Matrix): number[][] {
  if (!canMultiply(a, b)) throw new RangeError(`multiply: ${describe(a)} times ${describe(b)} is not defined`);
  const { rows } = size(a);
  const { cols } = size(b);
  return build(rows, cols, (i, j) => productTerms(a, b, i, j).reduce((s, [x, y]) => s + x * y, 0));
}

/** A^τ: (A^τ)_ij = A_ji (3.2). */
export function transpose(a: Matrix): number[][] {
  const { rows, cols } = size(a);
  return build(cols, rows, (i, j) => a[j]![i]!);
}

/** A^n = A · A ··· A (n factors), A^0 = I; A must be square and n a whole number >= 0. */
export function power(a: Matrix, n: number): number[][] {
  const { rows, cols } = size(a);
  if (rows !== cols) throw new RangeError(`power: ${describe(a)} is not square`);
  if (!Number.isInteger(n) || n < 0) throw new RangeError(`power: exponent must be a whole number >= 0, got ${n}`);
  let p: number[][] = identity(rows);
  for (let k = 0; k < n; k++) p = multiply(p, a);
  return p;
}

/** Same size and every entry within eps (relative for large entries). */
export function equal(a: Matrix, b: Matrix, eps = 1e-9): boolean {
  const sa = size(a);
  const sb = size(b);
  if (sa.rows !== sb.rows || sa.cols !== sb.cols) return false;
  return a.every((r, i) => r.every((x, j) => Math.abs(x - b[i]![j]!) <= eps * Math.max(1, Math.abs(x), Math.abs(b[i]![j]!))));
}

/** "m×n". */
export function describe(a: Matrix): string {
  const { rows, cols } = size(a);
  return `${rows}×${cols}`;
}

/** Keeps the entries of `a` that fit and fills the rest with `fill`: resizing an editor keeps what was typed. */
export function resize(a: Matrix, rows: number, cols: number, fill = 0): number[][] {
  return build(rows, cols, (i, j) => a[i]?.[j] ?? fill);
}
