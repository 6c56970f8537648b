// Example 2 of 5.2: S' turned by phi has M = R(phi), and a fixed point has x' = R(-phi) · x (5.1).
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { mat2, vec2 } from 'gl-matrix';
import { Vec3 } from '../../../../src/math';
import { axesOf, fromRotatedSystem, inRotatedSystem, inverseRows, lageMatrix } from '../../../../src/chapters/ch5/drehung-ebene';

const angle = fc.double({ min: -360, max: 360, noNaN: true });
const coordinate = fc.double({ min: -10, max: 10, noNaN: true });

describe('rotation in the plane (5.2, example 2)', () => {
  it('the figure\'s start, φ = 30°, P = (3, 1): x\' = (3 cos 30° + sin 30°, −3 sin 30° + cos 30°), by hand', () => {
    const c = Math.sqrt(3) / 2;
    expect(inRotatedSystem(30, new Vec3(3, 1, 0))).toBeCloseToVec([3 * c + 0.5, -1.5 + c, 0], 1e-12);
    expect(inverseRows(30)).toBeCloseToMat([[c, 0.5], [-0.5, c]], 1e-12);
  });

  it('a quarter turn: the x\'-axis is the y-axis, so P = (3, 1) has x\' = 1 and y\' = −3', () => {
    expect(inRotatedSystem(90, new Vec3(3, 1, 0))).toBeCloseToVec([1, -3, 0], 1e-12);
    const [e1, e2] = axesOf(90);
    expect(e1).toBeCloseToVec([0, 1, 0], 1e-12);
    expect(e2).toBeCloseToVec([-1, 0, 0], 1e-12);
  });

  it('the axes of S\' are the columns of the Lage-Matrix R(φ) (5.1): (cos φ, sin φ) and (−sin φ, cos φ)', () => {
    const [e1, e2] = axesOf(40);
    const r = (40 * Math.PI) / 180;
    expect(e1).toBeCloseToVec([Math.cos(r), Math.sin(r), 0], 1e-12);
    expect(e2).toBeCloseToVec([-Math.sin(r), Math.cos(r), 0], 1e-12);
    expect(lageMatrix(40).transform(Vec3.E1)).toBeCloseToVec(e1, 1e-12);
  });

  it('x\' are the feet of the perpendiculars on the axes of S\': x\' = x · e1\', y\' = x · e2\'', () => {
    fc.assert(fc.property(angle, coordinate, coordinate, (phi, a, b) => {
      const x = new Vec3(a, b, 0);
      const [e1, e2] = axesOf(phi);
      expect(inRotatedSystem(phi, x)).toBeCloseToVec([x.dot(e1), x.dot(e2), 0], 1e-12);
    }));
  });

  it('agrees with gl-matrix: R(−φ) · x with mat2.fromRotation(−φ)', () => {
    fc.assert(fc.property(angle, coordinate, coordinate, (phi, a, b) => {
      const m = mat2.fromRotation(mat2.create(), (-phi * Math.PI) / 180);
      const g = vec2.transformMat2(vec2.create(), vec2.fromValues(a, b), m);
      const mine = inRotatedSystem(phi, new Vec3(a, b, 0));
      expect([mine.x, mine.y]).toBeCloseToVec(Array.from(g), 1e-5);   // gl-matrix computes in float32
    }));
  });

  it('both equations of (5.1): x = M · x\' undoes x\' = M⁻¹ · x, and the inputs stay unchanged', () => {
    fc.assert(fc.property(angle, coordinate, coordinate, (phi, a, b) => {
      const x = new Vec3(a, b, 0);
      expect(fromRotatedSystem(phi, inRotatedSystem(phi, x))).toBeCloseToVec(x, 1e-9);
      expect([x.x, x.y, x.z]).toEqual([a, b, 0]);
    }));
  });

  it('a point turned with S\' (Q = R(φ) · x) keeps in S\' the coordinates x it had in S', () => {
    fc.assert(fc.property(angle, coordinate, coordinate, (phi, a, b) => {
      const x = new Vec3(a, b, 0);
      expect(inRotatedSystem(phi, fromRotatedSystem(phi, x))).toBeCloseToVec(x, 1e-9);
    }));
  });

  it('φ = 0: S\' is S, and the coordinates agree', () => {
    expect(inRotatedSystem(0, new Vec3(3, 1, 0))).toBeCloseToVec([3, 1, 0], 0);
    expect(inverseRows(0)).toBeCloseToMat([[1, 0], [0, 1]], 0);
  });
});
