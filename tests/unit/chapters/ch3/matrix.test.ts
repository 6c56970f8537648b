import { mat3 } from 'gl-matrix';
import { describe, expect, it } from 'vitest';
import { canMultiply, equal, identity, multiply, power, productTerms, resize, size, transpose } from '../../../../src/chapters/ch3/matrix';

describe('ch3 matrix arithmetic', () => {
  it('computes the Falk example of 3.3: (2x2)(2x3) -> 2x3', () => {
    const A = [[-2, 3], [3, -2]];
    const B = [[4, -2, 2], [5, 2, -1]];
    expect(multiply(A, B)).toEqual([[7, 10, -7], [2, -10, 8]]);
  });

  it('computes the column-wise example of 3.3', () => {
    expect(multiply([[3, 2, 1], [2, 4, 1], [1, 2, 4]], [[2, 1], [3, 3], [1, 3]])).toEqual([[13, 12], [17, 17], [12, 19]]);
  });

  it('lists the terms of one cell: row 2 of A times column 2 of B gives 17 (3.3)', () => {
    const terms = productTerms([[0, 0, 0], [2, 4, 1], [0, 0, 0]], [[0, 2], [0, 3], [0, 1]], 1, 1);
    expect(terms).toEqual([[2, 2], [4, 3], [1, 1]]);
    expect(terms.reduce((s, [a, b]) => s + a * b, 0)).toBe(17);
  });

  it('refuses incompatible sizes with a RangeError', () => {
    expect(canMultiply([[1, 2]], [[1, 2]])).toBe(false);
    expect(() => multiply([[1, 2]], [[1, 2]])).toThrow(/1×2 times 1×2 is not defined/);
  });

  it('transposes the 3x4 example of 3.2', () => {
    expect(transpose([[3, 2, 1, 6], [0, 4, 5, 1], [2, 3, 1, 8]])).toEqual([[3, 0, 2], [2, 4, 3], [1, 5, 1], [6, 1, 8]]);
  });

  it('agrees with gl-matrix for 3x3 products', () => {
    const A = [[1, 2, 3], [-4, 5, 6], [7, -8, 9.5]];
    const B = [[0.5, -1, 2], [3, 0, 1], [-2, 4, 1]];
    // gl-matrix is column-major: transpose the rows into its layout.
    const colMajor = (m: number[][]) => mat3.fromValues(...(transpose(m).flat() as [number, number, number, number, number, number, number, number, number]));
    const expected = mat3.multiply(mat3.create(), colMajor(A), colMajor(B));
    const ours = transpose(multiply(A, B)).flat();
    ours.forEach((v, k) => expect(v).toBeCloseTo(expected[k]!, 5));
  });

  it('(AB)^τ = B^τ A^τ (3.4) and AB != BA in general', () => {
    const A = [[1, 2], [3, 4]];
    const B = [[0, 1], [1, 0]];
    expect(equal(transpose(multiply(A, B)), multiply(transpose(B), transpose(A)))).toBe(true);
    expect(equal(multiply(A, B), multiply(B, A))).toBe(false);
  });

  it('powers: A^0 = I, A^3 = A A A; non-square and negative exponents are refused', () => {
    const A = [[1, 1], [0, 1]];
    expect(power(A, 0)).toEqual(identity(2));
    expect(power(A, 3)).toEqual([[1, 3], [0, 1]]);
    expect(() => power([[1, 2]], 2)).toThrow(RangeError);
    expect(() => power(A, -1)).toThrow(RangeError);
  });

  it('size checks ragged input; resize keeps entries', () => {
    expect(() => size([[1, 2], [3]])).toThrow(RangeError);
    expect(resize([[1, 2], [3, 4]], 3, 1)).toEqual([[1], [3], [0]]);
  });
});
