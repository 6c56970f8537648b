// matrix-mn.ts: m x n matrices as rows. Reference values: the notes' examples of chapter 3, hand
// calculations, published inverses (the Hilbert matrix), a cofactor expansion written here, and
// Mat4's inverse (gl-matrix's cofactor formula) as an oracle independent of the Gauss algorithm.
import fc from 'fast-check';
import { mat3 } from 'gl-matrix';
import { describe, expect, it } from 'vitest';
import { Mat4, MatrixMN } from '../../../src/math';
import { cofactorDet, cofactorInverse } from './reference';

const M = MatrixMN;
const coord = fc.double({ min: -10, max: 10, noNaN: true, noDefaultInfinity: true });
const square = (n: number) => fc.array(fc.array(coord, { minLength: n, maxLength: n }), { minLength: n, maxLength: n });


describe('MatrixMN: products (3.2, 3.3)', () => {
  it('the Falk example of 3.3: (2x2)(2x3) -> 2x3', () => {
    expect(M.multiply([[-2, 3], [3, -2]], [[4, -2, 2], [5, 2, -1]])).toEqual([[7, 10, -7], [2, -10, 8]]);
  });

  it('the column-wise example of 3.3', () => {
    expect(M.multiply([[3, 2, 1], [2, 4, 1], [1, 2, 4]], [[2, 1], [3, 3], [1, 3]])).toEqual([[13, 12], [17, 17], [12, 19]]);
  });

  it('productTerms lists one cell: row 2 of A times column 2 of B gives 17 (3.3)', () => {
    const terms = M.productTerms([[0, 0, 0], [2, 4, 1], [0, 0, 0]], [[0, 2], [0, 3], [0, 1]], 1, 1);
    expect(terms).toEqual([[2, 2], [4, 3], [1, 1]]);
    expect(() => M.productTerms([[1, 2]], [[1], [2]], 0, 1)).toThrow(/outside the 1×1 product/);
  });

  it('agrees with gl-matrix for 3x3 products (an independent kernel)', () => {
    const a = [[1, 2, 3], [-4, 5, 6], [7, -8, 9.5]];
    const b = [[0.5, -1, 2], [3, 0, 1], [-2, 4, 1]];
    const colMajor = (m: number[][]) => M.transpose(m).flat() as unknown as mat3;
    const expected = mat3.multiply(mat3.create(), colMajor(a), colMajor(b));
    const ours = M.transpose(M.multiply(a, b)).flat();
    ours.forEach((v, k) => expect(v).toBeCloseTo(expected[k]!, 5)); // gl-matrix computes in float32
  });

  it('incompatible sizes are a RangeError naming both sizes', () => {
    expect(M.canMultiply([[1, 2]], [[1, 2]])).toBe(false);
    expect(() => M.multiply([[1, 2]], [[1, 2]])).toThrow(/MatrixMN\.multiply: 1×2 times 1×2 is not defined/);
  });

  it('(AB)^τ = B^τ A^τ (3.4), AB != BA in general, powers A^0 = I and A^3', () => {
    const a = [[1, 2], [3, 4]];
    const b = [[0, 1], [1, 0]];
    expect(M.equal(M.transpose(M.multiply(a, b)), M.multiply(M.transpose(b), M.transpose(a)))).toBe(true);
    expect(M.equal(M.multiply(a, b), M.multiply(b, a))).toBe(false);
    expect(M.power([[1, 1], [0, 1]], 0)).toEqual(M.identity(2));
    expect(M.power([[1, 1], [0, 1]], 3)).toEqual([[1, 3], [0, 1]]);
    expect(() => M.power([[1, 2]], 2)).toThrow(/not square/);
    expect(() => M.power(a, -1)).toThrow(RangeError);
  });
});

describe('MatrixMN: entrywise operations and shape (3.2)', () => {
  it('transposes the 3x4 example of 3.2', () => {
    expect(M.transpose([[3, 2, 1, 6], [0, 4, 5, 1], [2, 3, 1, 8]])).toEqual([[3, 0, 2], [2, 4, 3], [1, 5, 1], [6, 1, 8]]);
  });

  it('add, subtract, multiplyScalar; sizes must agree', () => {
    expect(M.add([[1, 2, 3]], [[4, 5, 6]])).toEqual([[5, 7, 9]]);
    expect(M.subtract([[1, 2], [3, 4]], [[1, 1], [1, 1]])).toEqual([[0, 1], [2, 3]]);
    expect(M.multiplyScalar([[1, -2]], 3)).toEqual([[3, -6]]);
    expect(() => M.add([[1, 2]], [[1], [2]])).toThrow(/1×2 and 2×1 differ in size/);
  });

  it('the type MatrixMN.Matrix is read-only rows; functions return fresh number[][]', () => {
    const a: MatrixMN.Matrix = [[1, 2], [3, 4]];
    const t: number[][] = M.transpose(a);
    t[0]![0] = 9;
    expect(a[0]![0]).toBe(1);
  });

  it('size refuses empty, ragged and non-finite input; describe, resize, build, clone', () => {
    expect(() => M.size([])).toThrow(/at least one row/);
    expect(() => M.size([[1, 2], [3]])).toThrow(/rows of different length/);
    expect(() => M.size([[1, Number.NaN]])).toThrow(/finite/);
    expect(M.describe([[1, 2, 3], [4, 5, 6]])).toBe('2×3');
    expect(M.resize([[1, 2], [3, 4]], 3, 1)).toEqual([[1], [3], [0]]);
    expect(M.build(2, 2, (i, j) => 10 * i + j)).toEqual([[0, 1], [10, 11]]);
    expect(() => M.build(0, 2, () => 0)).toThrow(RangeError);
    expect(M.clone([[1, 2]])).toEqual([[1, 2]]);
  });

  it('equal is relative (EPSILON by default), and false for different sizes', () => {
    expect(M.equal([[1e9]], [[1e9 + 0.5]])).toBe(true);
    expect(M.equal([[1]], [[1 + 1e-6]])).toBe(false);
    expect(M.equal([[1]], [[1 + 1e-6]], 1e-5)).toBe(true);
    expect(M.equal([[1, 0]], [[1], [0]])).toBe(false);
  });

  it('products that overflow throw instead of returning Infinity', () => {
    expect(() => M.multiply([[1e200]], [[1e200]])).toThrow(/MatrixMN\.multiply: the result is not finite/);
  });
});

describe('MatrixMN: inverse, determinant, solve (3.4, Gauss algorithm)', () => {
  it('3.4 example 1: the inverse of a diagonal matrix has the reciprocals on its diagonal', () => {
    expect(M.inverse([[2, 0, 0], [0, -4, 0], [0, 0, 0.5]])).toEqual([[0.5, 0, 0], [0, -0.25, 0], [0, 0, 2]]);
  });

  it('3.4 example 2: the permutation matrix that swaps the 2nd and 3rd coordinate is its own inverse', () => {
    const a = [[1, 0, 0, 0], [0, 0, 1, 0], [0, 1, 0, 0], [0, 0, 0, 1]];
    expect(M.inverse(a)).toEqual(a);
    expect(M.determinant(a)).toBe(-1);
  });

  it('3.4 example 3: A x = b is solved by x = A^-1 b (3.8), hand check x = (1, 2, -1), det A = 16', () => {
    const a = [[3, 2, 1], [2, 4, 1], [7, 2, 4]];
    expect(M.solve(a, [6, 9, 7])).toBeCloseToVec([1, 2, -1], 1e-14);
    expect(M.multiply(M.inverse(a), [[6], [9], [7]]).flat()).toBeCloseToVec([1, 2, -1], 1e-14);
    // det by hand, first row: 3 (16 - 2) - 2 (8 - 7) + 1 (4 - 28) = 16.
    expect(M.determinant(a)).toBeCloseTo(16, 13);
  });

  it('the 4x4 Hilbert matrix: its published integer inverse and det = 1/6048000', () => {
    const h = M.build(4, 4, (i, j) => 1 / (i + j + 1));
    const published = [
      [16, -120, 240, -140],
      [-120, 1200, -2700, 1680],
      [240, -2700, 6480, -4200],
      [-140, 1680, -4200, 2800],
    ];
    expect(M.inverse(h)).toBeCloseToMat(published, 1e-10); // cond(H4) ~ 1.6e4
    expect(M.determinant(h) * 6048000).toBeCloseTo(1, 10);
  });

  it('a 5x5 matrix (beyond Mat4): the bidiagonal J with 1 on and above the diagonal has (J^-1)_ij = (-1)^(j-i) for j >= i', () => {
    const j = M.build(5, 5, (r, c) => (c === r || c === r + 1 ? 1 : 0));
    expect(M.inverse(j)).toEqual(M.build(5, 5, (r, c) => (c >= r ? (-1) ** (c - r) : 0)));
    expect(M.determinant(j)).toBe(1);
  });

  it('determinant equals the cofactor expansion for random 2x2 to 5x5 matrices', () => {
    for (const n of [2, 3, 4, 5]) {
      fc.assert(
        fc.property(square(n), (a) => {
          const ref = cofactorDet(a);
          expect(Math.abs(M.determinant(a) - ref)).toBeLessThanOrEqual(1e-9 * Math.max(1, Math.abs(ref)) * 10 ** n);
        }),
        { numRuns: 50 },
      );
    }
  });

  it('A A^-1 = A^-1 A = I, and the inverse of a 4x4 agrees with Mat4.inverse (gl-matrix\'s cofactor formula)', () => {
    fc.assert(
      fc.property(square(4).filter((a) => Math.abs(cofactorDet(a)) > 1), (a) => {
        const inv = M.inverse(a);
        expect(M.multiply(a, inv)).toBeCloseToMat(M.identity(4), 1e-8);
        expect(M.multiply(inv, a)).toBeCloseToMat(M.identity(4), 1e-8);
        expect(inv).toBeCloseToMat(Mat4.fromRows(...a.flat()).inverse(), 1e-8);
        expect(inv).toBeCloseToMat(cofactorInverse(a), 1e-8);
      }),
      { numRuns: 100 },
    );
  });

  it('the laws (3.7): (A B)^-1 = B^-1 A^-1, (A^τ)^-1 = (A^-1)^τ, (A^-1)^-1 = A', () => {
    const a = [[2, 1, 0], [1, 3, 1], [0, 1, 4]];
    const b = [[1, 2, 0], [0, 1, 5], [3, 0, 1]];
    expect(M.inverse(M.multiply(a, b))).toBeCloseToMat(M.multiply(M.inverse(b), M.inverse(a)), 1e-12);
    expect(M.inverse(M.transpose(a))).toBeCloseToMat(M.transpose(M.inverse(a)), 1e-12);
    expect(M.inverse(M.inverse(a))).toBeCloseToMat(a, 1e-12);
  });

  describe('degenerate input', () => {
    it('singular matrix: a zero column, a row that is the sum of two others, rounding residue', () => {
      expect(() => M.inverse([[1, 0], [0, 0]])).toThrow(/MatrixMN\.inverse: the 2×2 matrix is singular/);
      expect(() => M.inverse([[1, 0, 1], [0, 1, 1], [1, 1, 2]])).toThrow(/singular/);
      expect(M.determinant([[1, 0, 1], [0, 1, 1], [1, 1, 2]])).toBe(0);
      const nearly = [[1, 2, 3], [4, 5, 6], [7, 8, 9]]; // rank 2; elimination leaves ~1e-16
      expect(M.isInvertible(nearly)).toBe(false);
      expect(() => M.solve(nearly, [1, 2, 3])).toThrow(/no unique solution/);
    });

    it('the singularity test is relative: tiny or huge but regular matrices are invertible', () => {
      expect(M.inverse([[1e-200, 0], [0, 1e-200]])).toBeCloseToMat([[1e200, 0], [0, 1e200]], 1e-15);
      expect(M.inverse([[1e-6, 0], [0, 1e6]])).toBeCloseToMat([[1e6, 0], [0, 1e-6]], 1e-15);
      expect(M.isInvertible([[1e-200, 2e-200], [2e-200, 4e-200]])).toBe(false);
    });

    it('non-square matrices and a right-hand side of the wrong length are refused', () => {
      expect(() => M.inverse([[1, 2, 3], [4, 5, 6]])).toThrow(/MatrixMN\.inverse: 2×3 is not square/);
      expect(() => M.determinant([[1, 2]])).toThrow(/not square/);
      expect(() => M.solve([[1, 0], [0, 1]], [1, 2, 3])).toThrow(/do not fit/);
    });
  });

  it('leaves its inputs unchanged', () => {
    const a = [[3, 2, 1], [2, 4, 1], [7, 2, 4]];
    const b = [6, 9, 7];
    const before = JSON.stringify([a, b]);
    M.inverse(a);
    M.solve(a, b);
    M.determinant(a);
    M.multiply(a, a);
    M.transpose(a);
    M.add(a, a);
    M.resize(a, 2, 2);
    expect(JSON.stringify([a, b])).toBe(before);
  });
});
