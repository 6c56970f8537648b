import { describe, expect, it } from 'vitest';
import { Mat3, MatrixMN } from '../../../../src/math';
import { reflection, rotation, scaling, shear } from '../../../../src/chapters/ch4/maps2d';

const { multiply, transpose } = MatrixMN;

describe('ch4 maps of the plane', () => {
  it('rotation(phi) is the 2x2 block of Mat3.rotateZ (4.5)', () => {
    const R = rotation(37);
    const M = Mat3.rotateZ(37);
    for (const i of [0, 1]) for (const j of [0, 1]) expect(R[i]![j]).toBeCloseTo(M.get(i, j), 12);
  });

  it('R(phi)^-1 = R(-phi) = R(phi)^τ (4.4)', () => {
    expect(multiply(rotation(25), rotation(-25))).toBeCloseToMat([[1, 0], [0, 1]], 1e-15);
    expect(transpose(rotation(25))).toBeCloseToMat(rotation(-25), 1e-15);
    expect(rotation(30)).toBeCloseToMat([[Math.sqrt(3) / 2, -0.5], [0.5, Math.sqrt(3) / 2]], 1e-15); // by hand
  });

  it('reflections are their own inverse; the reflection in y = x swaps the coordinates', () => {
    expect(reflection(45)).toBeCloseToMat([[0, 1], [1, 0]], 1e-15);
    expect(reflection(0)).toEqual([[1, 0], [0, -1]]); // in the x-axis
    expect(multiply(reflection(20), reflection(20))).toBeCloseToMat([[1, 0], [0, 1]], 1e-15);
  });

  it('composition example of 4.3: first (1 3; 2 7), then (2 0; 1 1) gives (2 6; 3 10)', () => {
    expect(multiply([[2, 0], [1, 1]], [[1, 3], [2, 7]])).toEqual([[2, 6], [3, 10]]);
  });

  it('scaling and shear do not commute', () => {
    expect(multiply(scaling(2, 1), shear(1))).not.toEqual(multiply(shear(1), scaling(2, 1)));
  });
});
