// Satz 5.3.1 on step sequences: absolute steps multiply from the left, relative ones from the right.
import { describe, expect, it } from 'vitest';
import { Mat4, Vec3 } from '../../../../src/math';
import { applyCameraStep, compose, productLabel, type Step, stepLabel, stepMatrix } from '../../../../src/chapters/ch5/motions';

const steps: Step[] = [
  { kind: 'rotate', axis: 'z', amount: 90 },
  { kind: 'translate', axis: 'x', amount: 2 },
  { kind: 'rotate', axis: 'y', amount: -45 },
];

describe('step sequences (5.3)', () => {
  it('absolute: M = S3 S2 S1; relative: M = S1 S2 S3', () => {
    const [a, b, c] = steps.map((s) => stepMatrix(s));
    expect(compose(steps, 'absolut')).toBeCloseToMat(Mat4.multiply(c!, Mat4.multiply(b!, a!)));
    expect(compose(steps, 'relativ')).toBeCloseToMat(Mat4.multiply(a!, Mat4.multiply(b!, c!)));
  });

  it('R3(90°) then T(2, 0, 0): absolute origin at (2, 0, 0), relative at (0, 2, 0)', () => {
    const two = steps.slice(0, 2);
    expect(compose(two, 'absolut').transform(Vec3.ZERO)).toBeCloseToVec([2, 0, 0]);
    expect(compose(two, 'relativ').transform(Vec3.ZERO)).toBeCloseToVec([0, 2, 0]);
  });

  it('a partial step interpolates the angle: half of R3(90°) is R3(45°)', () => {
    expect(compose(steps, 'relativ', { index: 0, t: 0.5 })).toBeCloseToMat(Mat4.rotateZ(45));
    expect(compose([], 'absolut')).toBeCloseToMat(Mat4.identity());
  });

  it('labels as in the text', () => {
    expect(stepLabel(steps[0]!)).toBe('R₃(90°)');
    expect(stepLabel(steps[1]!)).toBe('T(2; 0; 0)');
    expect(productLabel(steps.slice(0, 2), 'absolut')).toBe('M = T(2; 0; 0) · R₃(90°)');
    expect(productLabel(steps.slice(0, 2), 'relativ')).toBe('M = R₃(90°) · T(2; 0; 0)');
  });

  it('camera: V = V S⁻¹ is the inverse of M = S M, V = S⁻¹ V that of M = M S (5.4.3)', () => {
    const M = compose(steps, 'relativ');
    const S = Mat4.rotate(30, 1, 2, 0).postMultiply(Mat4.translate(1, 0, -2));
    expect(applyCameraStep(M.inverse(), S, 'absolut')).toBeCloseToMat(M.preMultiply(S).inverse());
    expect(applyCameraStep(M.inverse(), S, 'relativ')).toBeCloseToMat(M.postMultiply(S).inverse());
  });
});
