// Mat4: layout, properties, cross-checks against gl-matrix, geometry of lookAt and the projections,
// degenerate cases, immutability.
import fc from 'fast-check';
import { mat4 } from 'gl-matrix';
import { describe, expect, it } from 'vitest';
import { Mat3, Mat4, Vec3, Vec4 } from '../../../src/math';
import { angleDeg, anyMat4, invertibleMat4, nonZeroVec3, vec3 } from './arbitraries';
import { cofactorDet, cofactorInverse, rowsOf } from './reference';

const gl16 = () => new Array<number>(16).fill(0);
const arr = (v: Vec3) => [v.x, v.y, v.z] as [number, number, number];

describe('Mat4', () => {
  it('fromRows reads row by row, get is 0-based, toArray is column-major for uniformMatrix4fv', () => {
    const m = Mat4.fromRows(1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16);
    expect(m.get(0, 3)).toBe(4);
    expect(m.get(3, 0)).toBe(13);
    expect(Array.from(m.toArray())).toEqual([1, 5, 9, 13, 2, 6, 10, 14, 3, 7, 11, 15, 4, 8, 12, 16]);
    expect(m.toArray()).toBeInstanceOf(Float32Array);
    expect(Array.from(Mat4.translate(1, 2, 3).toArray().slice(12, 15))).toEqual([1, 2, 3]); // translation in elements 12..14
    expect(m.column(3)).toBeCloseToVec([4, 8, 12, 16]);
    expect(m.trace()).toBe(34);
  });

  it('multiply follows (3.2); postMultiply = this * m, preMultiply = m * this', () => {
    fc.assert(
      fc.property(anyMat4, anyMat4, (a, b) => {
        const ab = Mat4.multiply(a, b);
        for (let i = 0; i < 4; i++) {
          for (let j = 0; j < 4; j++) {
            let sum = 0;
            for (let k = 0; k < 4; k++) sum += a.get(i, k) * b.get(k, j);
            expect(ab.get(i, j)).toBeCloseTo(sum, 9);
          }
        }
        expect(a.postMultiply(b)).toBeCloseToMat(ab);
        expect(b.preMultiply(a)).toBeCloseToMat(ab);
      }),
    );
  });

  it('(A B)^T = B^T A^T', () => {
    fc.assert(
      fc.property(anyMat4, anyMat4, (a, b) => {
        expect(a.postMultiply(b).transpose()).toBeCloseToMat(b.transpose().postMultiply(a.transpose()));
      }),
    );
  });

  it('M M^-1 = M^-1 M = I, and the inverse is adj(M) / det M by cofactors written in the test', () => {
    fc.assert(
      fc.property(invertibleMat4, (m) => {
        expect(m.postMultiply(m.inverse())).toBeCloseToMat(Mat4.identity(), 1e-9);
        expect(m.inverse().postMultiply(m)).toBeCloseToMat(Mat4.identity(), 1e-9);
        expect(m.inverse()).toBeCloseToMat(cofactorInverse(rowsOf(m, 4)), 1e-9);
      }),
    );
    fc.assert(
      fc.property(anyMat4.filter((m) => Math.abs(m.determinant()) > 10), (m) => {
        expect(m.postMultiply(m.inverse())).toBeCloseToMat(Mat4.identity(), 1e-6);
      }),
    );
  });

  it('determinant is the cofactor expansion written in the test, and det(A B) = det A det B', () => {
    fc.assert(
      fc.property(anyMat4, (a) => {
        const ref = cofactorDet(rowsOf(a, 4));
        expect(Math.abs(a.determinant() - ref)).toBeLessThanOrEqual(1e-12 * 10 ** 4 * Math.max(1, Math.abs(ref)));
      }),
    );
    fc.assert(
      fc.property(invertibleMat4, invertibleMat4, (a, b) => {
        expect(a.postMultiply(b).determinant()).toBeCloseTo(a.determinant() * b.determinant(), 6);
      }),
    );
  });

  it('a block-diagonal example worked by hand: det = (4 - 6)(40 - 42) = 4, the inverse block by block', () => {
    const m = Mat4.fromRows(1, 2, 0, 0, 3, 4, 0, 0, 0, 0, 5, 6, 0, 0, 7, 8);
    expect(m.determinant()).toBeCloseTo(4, 13);
    // (1 2; 3 4)^-1 = (-2 1; 1.5 -0.5), (5 6; 7 8)^-1 = -1/2 (8 -6; -7 5)
    expect(m.inverse()).toBeCloseToMat([[-2, 1, 0, 0], [1.5, -0.5, 0, 0], [0, 0, -4, 3], [0, 0, 3.5, -2.5]], 1e-14);
  });

  it('rotate: R^T R = I, det R = 1, equal to gl-matrix fromRotation; axis length does not matter', () => {
    fc.assert(
      fc.property(angleDeg, nonZeroVec3, (angle, axis) => {
        const r = Mat4.rotate(angle, axis);
        expect(r.transpose().postMultiply(r)).toBeCloseToMat(Mat4.identity(), 1e-12);
        expect(r.determinant()).toBeCloseTo(1, 12);
        expect(r).toBeCloseToMat(Mat4.fromColumnMajor(mat4.fromRotation(gl16(), (angle * Math.PI) / 180, arr(axis))!), 1e-12);
        expect(Mat4.rotate(angle, axis.x, axis.y, axis.z)).toBeCloseToMat(r);
        expect(Mat4.rotate(angle, axis.scale(7))).toBeCloseToMat(r, 1e-12);
        expect(r.toMat3()).toBeCloseToMat(Mat3.rotate(angle, axis), 1e-12);
      }),
    );
  });

  it('R1, R2, R3, translate and scale agree with gl-matrix', () => {
    fc.assert(
      fc.property(angleDeg, vec3, (a, t) => {
        const rad = (a * Math.PI) / 180;
        expect(Mat4.rotateX(a)).toBeCloseToMat(Mat4.fromColumnMajor(mat4.fromXRotation(gl16(), rad)), 1e-12);
        expect(Mat4.rotateY(a)).toBeCloseToMat(Mat4.fromColumnMajor(mat4.fromYRotation(gl16(), rad)), 1e-12);
        expect(Mat4.rotateZ(a)).toBeCloseToMat(Mat4.fromColumnMajor(mat4.fromZRotation(gl16(), rad)), 1e-12);
        expect(Mat4.translate(t)).toBeCloseToMat(Mat4.fromColumnMajor(mat4.fromTranslation(gl16(), arr(t))));
        expect(Mat4.translate(t.x, t.y, t.z)).toBeCloseToMat(Mat4.translate(t));
        expect(Mat4.scale(t.x, t.y, t.z)).toBeCloseToMat(Mat4.fromColumnMajor(mat4.fromScaling(gl16(), arr(t))));
      }),
    );
  });

  it('transform(Vec3) is the point with w = 1, divided by the resulting w; transform(Vec4) the plain product', () => {
    fc.assert(
      fc.property(invertibleMat4, vec3, (m, p) => {
        const h = m.transform(Vec4.point(p));
        expect(m.transform(p)).toBeCloseToVec(h.xyz().scale(1 / h.w));
        expect(m.transformDirection(p)).toBeCloseToVec(m.transform(Vec4.direction(p)).xyz());
      }),
    );
  });

  describe('lookAt (5.4.1), tested by geometry', () => {
    const setup = fc
      .tuple(vec3, vec3, nonZeroVec3)
      .filter(([eye, target, up]) => {
        const d = target.subtract(eye);
        return d.length() > 0.1 && d.normalize().cross(up.normalize()).length() > 0.05;
      });

    it('the eye maps to the origin, the target onto the negative z-axis, up into the y\'z\'-plane with y\' > 0', () => {
      fc.assert(
        fc.property(setup, ([eye, target, up]) => {
          const view = Mat4.lookAt(eye, target, up);
          expect(view.transform(eye)).toBeCloseToVec([0, 0, 0], 1e-9);
          const t = view.transform(target);
          expect(t).toBeCloseToVec([0, 0, -eye.distance(target)], 1e-9);
          const u = view.transformDirection(up);
          expect(Math.abs(u.x)).toBeLessThan(1e-9 * up.length());
          expect(u.y).toBeGreaterThan(0);
          const r = view.toMat3();
          expect(r.transpose().postMultiply(r)).toBeCloseToMat(Mat3.identity(), 1e-12);
          expect(r.determinant()).toBeCloseTo(1, 12);
        }),
      );
    });

    it('agrees with gl-matrix lookAt', () => {
      fc.assert(
        fc.property(setup, ([eye, target, up]) => {
          const g = mat4.lookAt(gl16(), arr(eye), arr(target), arr(up));
          expect(Mat4.lookAt(eye, target, up)).toBeCloseToMat(Mat4.fromColumnMajor(g), 1e-9);
        }),
      );
    });
  });

  it('lookAt2 (r, azimuth, elevation) equals lookAt from the point on the sphere to the origin with up e2', () => {
    const elevation = fc.double({ min: -89, max: 89, noNaN: true });
    const r = fc.double({ min: 0.5, max: 100, noNaN: true });
    fc.assert(
      fc.property(r, angleDeg, elevation, (rr, az, el) => {
        const d = Math.PI / 180;
        const eye = new Vec3(rr * Math.cos(el * d) * Math.sin(az * d), rr * Math.sin(el * d), rr * Math.cos(el * d) * Math.cos(az * d));
        expect(Mat4.lookAt2(rr, az, el)).toBeCloseToMat(Mat4.lookAt(eye, Vec3.ZERO, Vec3.E2), 1e-9);
      }),
    );
  });

  const frustum = fc
    .tuple(
      fc.double({ min: -5, max: 5, noNaN: true }),
      fc.double({ min: 0.1, max: 5, noNaN: true }),
      fc.double({ min: -5, max: 5, noNaN: true }),
      fc.double({ min: 0.1, max: 5, noNaN: true }),
      fc.double({ min: 0.01, max: 5, noNaN: true }),
      fc.double({ min: 0.1, max: 500, noNaN: true }),
    )
    .map(([l, w, b, h, n, depth]) => [l, l + w, b, b + h, n, n + depth] as const);

  it('perspective is the frustum matrix of gl-matrix; ortho is gl-matrix orthoNO (z in -1..1)', () => {
    fc.assert(
      fc.property(frustum, ([l, r, b, t, n, f]) => {
        expect(Mat4.perspective(l, r, b, t, n, f)).toBeCloseToMat(Mat4.fromColumnMajor(mat4.frustum(gl16(), l, r, b, t, n, f)), 1e-12);
        expect(Mat4.ortho(l, r, b, t, n, f)).toBeCloseToMat(Mat4.fromColumnMajor(mat4.orthoNO(gl16(), l, r, b, t, n, f)), 1e-12);
      }),
    );
  });

  it('perspective maps the near corners to z_n = -1 and the far corners to z_n = +1', () => {
    fc.assert(
      fc.property(frustum, ([l, r, b, t, n, f]) => {
        const p = Mat4.perspective(l, r, b, t, n, f);
        expect(p.transform(new Vec3(l, b, -n))).toBeCloseToVec([-1, -1, -1], 1e-9);
        expect(p.transform(new Vec3((r * f) / n, (t * f) / n, -f))).toBeCloseToVec([1, 1, 1], 1e-9);
      }),
    );
  });

  describe('degenerate input', () => {
    it('singular matrix: inverse throws', () => {
      expect(() => Mat4.scale(1, 1, 0).inverse()).toThrow(/singular/);
      expect(() => Mat4.fromRows(1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16).inverse()).toThrow(/singular/);
      expect(() => Mat4.fromRows(0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1).inverse()).toThrow(RangeError);
    });

    it('lookAt: eye = target, zero up, up parallel (or antiparallel) to the view direction', () => {
      const eye = new Vec3(1, 2, 3);
      expect(() => Mat4.lookAt(eye, eye, Vec3.E2)).toThrow(/same point/);
      expect(() => Mat4.lookAt(eye, Vec3.ZERO, Vec3.ZERO)).toThrow(/zero vector/);
      expect(() => Mat4.lookAt(new Vec3(0, 5, 0), Vec3.ZERO, Vec3.E2)).toThrow(/up is parallel to the view direction/);
      expect(() => Mat4.lookAt(new Vec3(0, -5, 0), Vec3.ZERO, Vec3.E2)).toThrow(/parallel/);
      expect(() => Mat4.lookAt(eye, eye.scale(3), eye.scale(-0.5))).toThrow(/parallel/);
    });

    it('perspective: near <= 0, far <= 0, near = far, empty rectangle, NaN', () => {
      expect(() => Mat4.perspective(-1, 1, -1, 1, 0, 10)).toThrow(/near must be positive/);
      expect(() => Mat4.perspective(-1, 1, -1, 1, -1, 10)).toThrow(/near must be positive/);
      expect(() => Mat4.perspective(-1, 1, -1, 1, 1, -10)).toThrow(/far must be positive/);
      expect(() => Mat4.perspective(-1, 1, -1, 1, 2, 2)).toThrow(/near and far must differ/);
      expect(() => Mat4.perspective(1, 1, -1, 1, 1, 10)).toThrow(/left and right/);
      expect(() => Mat4.perspective(-1, 1, 1, 1, 1, 10)).toThrow(/bottom and top/);
      expect(() => Mat4.perspective(-1, 1, -1, Number.NaN, 1, 10)).toThrow(/finite/);
    });

    it('ortho: empty box; negative near is allowed', () => {
      expect(() => Mat4.ortho(1, 1, -1, 1, 1, 10)).toThrow(/left and right/);
      expect(() => Mat4.ortho(-1, 1, 2, 2, 1, 10)).toThrow(/bottom and top/);
      expect(() => Mat4.ortho(-1, 1, -1, 1, 3, 3)).toThrow(/near and far/);
      expect(Mat4.ortho(-1, 1, -1, 1, -5, 5).get(2, 2)).toBeCloseTo(-0.2, 14);
    });

    it('ortho and perspective with a box 1e-320 thin are refused instead of giving Infinity', () => {
      expect(() => Mat4.ortho(0, 1e-320, -1, 1, 1, 10)).toThrow(/^Mat4\.ortho: the result is not finite .*the box is too thin/);
      expect(() => Mat4.ortho(-1, 1, 0, 1e-320, 1, 10)).toThrow(RangeError);
      expect(() => Mat4.perspective(0, 1e-320, -1, 1, 1, 10)).toThrow(/^Mat4\.perspective: the result is not finite/);
      expect(() => Mat4.perspective(-1, 1, -1, 1, 1e-300, 1e300)).not.toThrow(); // tiny near, huge far: finite
    });

    it('products and points that overflow throw a RangeError naming the function', () => {
      expect(() => Mat4.scale(1e200, 1, 1).postMultiply(Mat4.scale(1e200, 1, 1))).toThrow(/^Mat4\.multiply: the result is not finite/);
      expect(() => Mat4.scale(1e308, 1, 1).add(Mat4.scale(1e308, 1, 1))).toThrow(/^Mat4\.add: /);
      const p = Mat4.fromRows(1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1e-320);
      expect(() => p.transform(new Vec3(1e10, 0, 0))).toThrow(/^Mat4\.transform: the result is not finite/);
    });

    it('a tiny regular matrix is inverted without underflow: (1e-160 I)^-1 = 1e160 I', () => {
      const tiny = Mat4.scale(1e-160, 1e-160, 1e-160); // and 1 in the corner
      const m = Mat4.fromRows(1e-160, 0, 0, 0, 0, 1e-160, 0, 0, 0, 0, 1e-160, 0, 0, 0, 0, 1e-160);
      expect(m.inverse()).toBeCloseToMat(Mat4.fromRows(1e160, 0, 0, 0, 0, 1e160, 0, 0, 0, 0, 1e160, 0, 0, 0, 0, 1e160), 1e-15);
      expect(tiny.inverse()).toBeCloseToMat(Mat4.scale(1e160, 1e160, 1e160), 1e-15);
    });

    it('lookAt with very short vectors: no false "parallel" from underflow', () => {
      const v = Mat4.lookAt(Vec3.ZERO, new Vec3(0, 0, -1e-200), new Vec3(0, 1e-200, 0));
      expect(v).toBeCloseToMat(Mat4.identity(), 1e-15);
    });

    it('rotate about the zero axis, lookAt2 with negative r, wrong counts, bad index, point at infinity', () => {
      expect(() => Mat4.rotate(30, 0, 0, 0)).toThrow(/zero vector/);
      expect(() => Mat4.rotate(Number.NaN, 1, 0, 0)).toThrow(/finite/);
      expect(() => Mat4.rotateX(Number.NaN)).toThrow(/Mat4.rotateX: the angle must be a finite number/);
      expect(() => Mat4.rotateY(Infinity)).toThrow(RangeError);
      expect(() => Mat4.rotateZ(Number.NaN)).toThrow(RangeError);
      expect(() => Mat4.scale(1, Number.NaN, 1)).toThrow(/finite/);
      expect(() => Mat4.translate(1, Number.NaN, 1)).toThrow(/finite/);
      expect(() => Mat4.identity().multiplyScalar(Number.NaN)).toThrow(/finite/);
      expect(() => Mat4.lookAt2(-1, 0, 0)).toThrow(/negative/);
      expect(() => Mat4.fromRows(1, 2, 3)).toThrow(/16 numbers/);
      expect(() => Mat4.fromColumnMajor(new Float32Array(9))).toThrow(/16 numbers/);
      expect(() => Mat4.identity().get(0, 4)).toThrow(/outside/);
      expect(() => Mat4.perspective(-1, 1, -1, 1, 1, 10).transform(new Vec3(1, 0, 0))).toThrow(/w = 0/);
    });
  });

  it('operations leave their inputs unchanged and toArray returns a copy', () => {
    const a = Mat4.lookAt(new Vec3(1, 1, 1), new Vec3(5, 4, 1), Vec3.E3);
    const b = Mat4.rotate(30, 1, 1, 1);
    const before = [Array.from(a.toArray()), Array.from(b.toArray())];
    a.postMultiply(b);
    a.preMultiply(b);
    Mat4.multiply(a, b);
    a.transpose();
    a.inverse();
    a.add(b).subtract(b).multiplyScalar(2);
    a.transform(new Vec3(1, 2, 3));
    a.transform(new Vec4(1, 2, 3, 1));
    a.toMat3();
    expect([Array.from(a.toArray()), Array.from(b.toArray())]).toEqual(before);
    const out = a.toArray();
    out.fill(0);
    expect(a.get(3, 3)).toBe(1);
    const src = [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 4, 5, 6, 1];
    const m = Mat4.fromColumnMajor(src);
    src[12] = 0; // fromColumnMajor copies its input
    expect(m.get(0, 3)).toBe(4);
  });
});
