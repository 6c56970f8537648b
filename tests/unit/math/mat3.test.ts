// Mat3: layout, properties, cross-checks against gl-matrix, degenerate cases, immutability.
import fc from 'fast-check';
import { mat3, mat4 } from 'gl-matrix';
import { describe, expect, it } from 'vitest';
import { Mat3, Vec3 } from '../../../src/math';
import { angleDeg, nonZeroVec3, vec3 } from './arbitraries';
import { cofactorDet, cofactorInverse, rowsOf } from './reference';

const coord = fc.double({ min: -10, max: 10, noNaN: true });
const anyMat3 = fc.array(coord, { minLength: 9, maxLength: 9 }).map((e) => Mat3.fromRows(...e));

describe('Mat3', () => {
  it('fromRows reads row by row, get is 0-based, storage is column-major', () => {
    const m = Mat3.fromRows(1, 2, 3, 4, 5, 6, 7, 8, 9);
    expect(m.get(0, 1)).toBe(2);
    expect(m.get(2, 0)).toBe(7);
    expect(Array.from(m.toArray())).toEqual([1, 4, 7, 2, 5, 8, 3, 6, 9]);
    expect(Mat3.fromColumnMajor(m.toArray())).toBeCloseToMat(m);
    expect(m.column(2)).toBeCloseToVec([3, 6, 9]);
    expect(m.toString()).toBe('1  2  3\n4  5  6\n7  8  9');
  });

  it('multiply follows (3.2), entry (i, j) = row i of A times column j of B', () => {
    fc.assert(
      fc.property(anyMat3, anyMat3, (a, b) => {
        const ab = Mat3.multiply(a, b);
        for (let i = 0; i < 3; i++) {
          for (let j = 0; j < 3; j++) {
            let sum = 0;
            for (let k = 0; k < 3; k++) sum += a.get(i, k) * b.get(k, j);
            expect(ab.get(i, j)).toBeCloseTo(sum, 9);
          }
        }
        expect(a.postMultiply(b)).toBeCloseToMat(ab);
        expect(b.preMultiply(a)).toBeCloseToMat(ab);
      }),
    );
  });

  it('(A B)^T = B^T A^T and det(A B) = det A det B', () => {
    fc.assert(
      fc.property(anyMat3, anyMat3, (a, b) => {
        expect(a.postMultiply(b).transpose()).toBeCloseToMat(b.transpose().postMultiply(a.transpose()));
        const d = a.determinant() * b.determinant();
        expect(Math.abs(a.postMultiply(b).determinant() - d)).toBeLessThan(1e-9 * Math.max(1, Math.abs(d)) + 1e-6);
      }),
    );
  });

  it('A A^-1 = I for well-conditioned matrices, and the inverse is adj(A) / det A by cofactors written in the test', () => {
    fc.assert(
      fc.property(anyMat3.filter((m) => Math.abs(m.determinant()) > 1), (a) => {
        expect(a.postMultiply(a.inverse())).toBeCloseToMat(Mat3.identity(), 1e-7);
        expect(a.inverse()).toBeCloseToMat(cofactorInverse(rowsOf(a, 3)), 1e-9);
      }),
    );
  });

  it('determinant is the cofactor expansion written in the test', () => {
    fc.assert(
      fc.property(anyMat3, (a) => {
        const ref = cofactorDet(rowsOf(a, 3));
        expect(Math.abs(a.determinant() - ref)).toBeLessThanOrEqual(1e-12 * 10 ** 3 * Math.max(1, Math.abs(ref)));
      }),
    );
  });

  it('the matrix of the system in 3.3 worked by hand: det = 16, A^-1 = (14 -6 -2; -1 5 -1; -24 8 8) / 16', () => {
    const a = Mat3.fromRows(3, 2, 1, 2, 4, 1, 7, 2, 4);
    expect(a.determinant()).toBeCloseTo(16, 13);
    expect(a.inverse()).toBeCloseToMat([[14, -6, -2], [-1, 5, -1], [-24, 8, 8]].map((r) => r.map((v) => v / 16)), 1e-14);
  });

  it('rotations: R^T R = I, det R = 1, the same matrix as gl-matrix fromRotation', () => {
    fc.assert(
      fc.property(angleDeg, nonZeroVec3, (angle, axis) => {
        const r = Mat3.rotate(angle, axis);
        expect(r.transpose().postMultiply(r)).toBeCloseToMat(Mat3.identity(), 1e-12);
        expect(r.determinant()).toBeCloseTo(1, 12);
        const g = mat4.fromRotation(new Array<number>(16), (angle * Math.PI) / 180, [axis.x, axis.y, axis.z])!;
        const g3 = mat3.fromMat4(new Array<number>(9), g);
        expect(r).toBeCloseToMat(Mat3.fromColumnMajor(g3), 1e-12);
      }),
    );
  });

  it('rotation is right-handed: a small positive turn moves x towards axis x x', () => {
    fc.assert(
      fc.property(nonZeroVec3, vec3, (axis, x) => {
        const moved = Mat3.rotate(1e-4, axis).transform(x).subtract(x);
        const dir = axis.normalize().cross(x);
        fc.pre(dir.length() > 1e-3);
        expect(moved.dot(dir)).toBeGreaterThan(0);
      }),
    );
  });

  it('R1, R2, R3 are rotate about e1, e2, e3', () => {
    fc.assert(
      fc.property(angleDeg, (a) => {
        expect(Mat3.rotateX(a)).toBeCloseToMat(Mat3.rotate(a, Vec3.E1), 1e-12);
        expect(Mat3.rotateY(a)).toBeCloseToMat(Mat3.rotate(a, Vec3.E2), 1e-12);
        expect(Mat3.rotateZ(a)).toBeCloseToMat(Mat3.rotate(a, Vec3.E3), 1e-12);
      }),
    );
  });

  describe('degenerate input', () => {
    it('singular matrix: inverse throws, also when rounding leaves a tiny determinant', () => {
      expect(() => Mat3.fromRows(1, 2, 3, 2, 4, 6, 0, 1, 1).inverse()).toThrow(/singular/);
      const nearly = Mat3.fromRows(1, 2, 3, 4, 5, 6, 7, 8, 9); // rank 2, det evaluates to ~7e-16
      expect(() => nearly.inverse()).toThrow(RangeError);
      expect(() => Mat3.scale(1, 0, 1).inverse()).toThrow(/singular/);
      // A tiny but regular matrix is not singular: the test is relative to the scale.
      expect(Mat3.scale(1e-6, 1e-6, 1e-6).inverse().get(0, 0)).toBeCloseTo(1e6, 3);
    });

    it('errors name the Mat3 function that was called, as Mat4\'s do', () => {
      expect(() => Mat3.rotateX(Number.NaN)).toThrow(/^Mat3\.rotateX: the angle must be a finite number/);
      expect(() => Mat3.rotateY(Infinity)).toThrow(/^Mat3\.rotateY: /);
      expect(() => Mat3.rotateZ(Number.NaN)).toThrow(/^Mat3\.rotateZ: /);
      expect(() => Mat3.rotate(Number.NaN, Vec3.E1)).toThrow(/^Mat3\.rotate: /);
      expect(() => Mat3.scale(1, Number.NaN, 1)).toThrow(/^Mat3\.scale: /);
      expect(() => Mat3.identity().multiplyScalar(Infinity)).toThrow(/^Mat3\.multiplyScalar: /);
      expect(() => Mat3.scale(1e200, 1, 1).postMultiply(Mat3.scale(1e200, 1, 1))).toThrow(/^Mat3\.multiply: the result is not finite/);
    });

    it('a tiny or huge regular matrix is inverted without underflow: (1e-160 I)^-1 = 1e160 I', () => {
      expect(Mat3.scale(1e-160, 1e-160, 1e-160).inverse()).toBeCloseToMat(Mat3.scale(1e160, 1e160, 1e160), 1e-15);
      expect(Mat3.scale(1e150, 2e150, 4e150).inverse()).toBeCloseToMat(Mat3.scale(1e-150, 0.5e-150, 0.25e-150), 1e-15);
      expect(() => Mat3.fromRows(1e-160, 2e-160, 0, 2e-160, 4e-160, 0, 0, 0, 1e-160).inverse()).toThrow(/singular/);
    });

    it('zero rotation axis, wrong entry count, bad index, NaN entries', () => {
      expect(() => Mat3.rotate(30, Vec3.ZERO)).toThrow(/zero vector/);
      expect(() => Mat3.fromRows(1, 2, 3)).toThrow(/9 numbers/);
      expect(() => Mat3.fromRows(1, 2, 3, 4, 5, 6, 7, 8, Number.NaN)).toThrow(/finite/);
      expect(() => Mat3.identity().get(3, 0)).toThrow(/outside/);
      expect(() => Mat3.identity().get(0.5, 0)).toThrow(RangeError);
    });
  });

  it('operations leave their inputs unchanged and toArray returns a copy', () => {
    const a = Mat3.fromRows(2, 4, 3, -1, 3, 2, 4, -2, 1);
    const b = Mat3.rotate(30, new Vec3(1, 1, 1));
    const before = [Array.from(a.toArray()), Array.from(b.toArray())];
    a.postMultiply(b);
    a.preMultiply(b);
    a.transpose();
    a.inverse();
    a.add(b);
    a.subtract(b);
    a.multiplyScalar(3);
    a.transform(new Vec3(1, 2, 3));
    expect([Array.from(a.toArray()), Array.from(b.toArray())]).toEqual(before);
    const arr = a.toArray();
    arr[0] = 100;
    expect(a.get(0, 0)).toBe(2);
  });
});
