// Worked examples of chapter 3 (Matrix-Algebra). Our matrices are 3x3 and 4x4; the notes' smaller
// or non-square examples are embedded in them with zero rows and columns, which leaves the
// product of the original blocks unchanged.
import { describe, expect, it } from 'vitest';
import { Mat3, Mat4, Vec3 } from '../../../../src/math';

describe('3.2 Die Grundoperationen', () => {
  it('sum and scalar multiple of the 2x2 example', () => {
    const a = Mat3.fromRows(2, 4, 0, -1, 3, 0, 0, 0, 0);
    const b = Mat3.fromRows(1, 3, 0, 2, 0, 0, 0, 0, 0);
    expect(a.add(b)).toBeCloseToMat([[3, 7, 0], [1, 3, 0], [0, 0, 0]]);
    expect(a.multiplyScalar(2)).toBeCloseToMat([[4, 8, 0], [-2, 6, 0], [0, 0, 0]]);
  });

  it('transpose of the 3x4 example: the rows of A^T are the columns of A', () => {
    const a = Mat4.fromRows(
      3, 2, 1, 6,
      0, 4, 5, 1,
      2, 3, 1, 8,
      0, 0, 0, 0,
    );
    expect(a.transpose()).toBeCloseToMat([
      [3, 0, 2, 0],
      [2, 4, 3, 0],
      [1, 5, 1, 0],
      [6, 1, 8, 0],
    ]);
  });
});

describe('3.3 Das Matrixprodukt', () => {
  it('entry (2, 2) of the example is row (2, 4, 1) times column (2, 3, 1) = 17 (3.1)', () => {
    const a = Mat3.fromRows(0, 0, 0, 2, 4, 1, 0, 0, 0);
    const b = Mat3.fromRows(0, 2, 0, 0, 3, 0, 0, 1, 0);
    expect(Mat3.multiply(a, b).get(1, 1)).toBe(17);
  });

  it('Falk scheme: (-2 3; 3 -2) (4 -2 2; 5 2 -1) = (7 10 -7; 2 -10 8)', () => {
    const a = Mat3.fromRows(-2, 3, 0, 3, -2, 0, 0, 0, 0);
    const b = Mat3.fromRows(4, -2, 2, 5, 2, -1, 0, 0, 0);
    expect(a.postMultiply(b)).toBeCloseToMat([[7, 10, -7], [2, -10, 8], [0, 0, 0]]);
  });

  it('example 1: A x is the linear system 3x1 + 2x2 + x3, 2x1 + 4x2 + x3, 7x1 + 2x2 + 4x3 (3.3)', () => {
    const a = Mat3.fromRows(3, 2, 1, 2, 4, 1, 7, 2, 4);
    const [x1, x2, x3] = [1, -2, 5];
    expect(a.transform(new Vec3(x1, x2, x3))).toBeCloseToVec([
      3 * x1 + 2 * x2 + x3,
      2 * x1 + 4 * x2 + x3,
      7 * x1 + 2 * x2 + 4 * x3,
    ]);
  });

  it('example 2: column-wise product (3 2 1; 2 4 1; 1 2 4) (2 1; 3 3; 1 3) = (13 12; 17 17; 12 19)', () => {
    const a = Mat3.fromRows(3, 2, 1, 2, 4, 1, 1, 2, 4);
    const b = Mat3.fromRows(2, 1, 0, 3, 3, 0, 1, 3, 0);
    const ab = a.postMultiply(b);
    expect(ab).toBeCloseToMat([[13, 12, 0], [17, 17, 0], [12, 19, 0]]);
    // Column j of A B is A times column j of B.
    expect(ab.column(1)).toBeCloseToVec(a.transform(b.column(1)));
  });

  it('the product is not commutative, and (A B)^T = B^T A^T (3.4)', () => {
    const a = Mat3.fromRows(3, 2, 1, 2, 4, 1, 1, 2, 4);
    const b = Mat3.fromRows(2, 1, 0, 3, 3, 0, 1, 3, 0);
    expect(a.postMultiply(b).equals(a.preMultiply(b))).toBe(false);
    expect(a.postMultiply(b).transpose()).toBeCloseToMat(b.transpose().postMultiply(a.transpose()));
  });

  it('example: A (3B + 4A) - (2A + B) A = 2A^2 + 3AB - BA', () => {
    const a = Mat3.fromRows(1, 2, 0, -1, 3, 1, 2, 0, 1);
    const b = Mat3.fromRows(0, 1, 4, 2, -2, 1, 1, 1, 0);
    const left = a.postMultiply(b.multiplyScalar(3).add(a.multiplyScalar(4))).subtract(a.multiplyScalar(2).add(b).postMultiply(a));
    const right = a.postMultiply(a).multiplyScalar(2).add(a.postMultiply(b).multiplyScalar(3)).subtract(b.postMultiply(a));
    expect(left).toBeCloseToMat(right);
  });
});

describe('3.4 Die Inverse einer Matrix', () => {
  it('example 1: a diagonal matrix has the reciprocal diagonal as inverse', () => {
    expect(Mat3.fromRows(2, 0, 0, 0, -4, 0, 0, 0, 0.5).inverse()).toBeCloseToMat([
      [0.5, 0, 0],
      [0, -0.25, 0],
      [0, 0, 2],
    ]);
  });

  it('example 2: the swap of the 2nd and 3rd coordinate is its own inverse', () => {
    const a = Mat4.fromRows(
      1, 0, 0, 0,
      0, 0, 1, 0,
      0, 1, 0, 0,
      0, 0, 0, 1,
    );
    expect(a.inverse()).toBeCloseToMat(a);
    expect(a.postMultiply(a)).toBeCloseToMat(Mat4.identity());
  });

  it('example 3: A x = b is solved by x = A^-1 b (3.8)', () => {
    const a = Mat3.fromRows(3, 2, 1, 2, 4, 1, 7, 2, 4);
    const b = new Vec3(1, 2, 3);
    const x = a.inverse().transform(b);
    expect(a.transform(x)).toBeCloseToVec(b);
  });

  it('laws (A B)^-1 = B^-1 A^-1, (A^T)^-1 = (A^-1)^T, (A^-1)^-1 = A (3.7)', () => {
    const a = Mat3.fromRows(3, 2, 1, 2, 4, 1, 7, 2, 4);
    const b = Mat3.fromRows(1, 2, 0, -1, 3, 1, 2, 0, 1);
    expect(a.postMultiply(b).inverse()).toBeCloseToMat(b.inverse().postMultiply(a.inverse()));
    expect(a.transpose().inverse()).toBeCloseToMat(a.inverse().transpose());
    expect(a.inverse().inverse()).toBeCloseToMat(a);
  });
});
