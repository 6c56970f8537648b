import { describe, expect, it } from 'vitest';
import { Mat3 } from '../../../../src/math';
import { multiply, transpose } from '../../../../src/chapters/ch3/matrix';
import { reflection, rotation, scaling, shear } from '../../../../src/chapters/ch4/maps2d';

describe('ch4 maps of the plane', () => {
  it('rotation(phi) is the 2x2 block of Mat3.rotateZ (4.5)', () => {
    const R = rotation(37);
    const M = Mat3.rotateZ(37);
    for (const i of [0, 1]) for (const j of [0, 1]) expect(R[i]![j]).toBeCloseTo(M.get(i, j), 12);
  });

  it('R(phi)^-1 = R(-phi) = R(phi)^τ (4.4)', () => {
    const p = multiply(rotation(25), rotation(-25));
    expect(p[0]![0]).toBeCloseTo(1);
    expect(p[0]![1]).toBeCloseTo(0);
    expect(transpose(rotation(25))[0]![1]).toBeCloseTo(rotation(-25)[0]![1]!);
  });

  it('reflections are their own inverse; the reflection in y = x swaps the coordinates', () => {
    const D = reflection(45);
    expect(D[0]![0]).toBeCloseTo(0);
    expect(D[0]![1]).toBeCloseTo(1);
    const I = multiply(reflection(20), reflection(20));
    expect(I[0]![0]).toBeCloseTo(1);
    expect(I[1]![0]).toBeCloseTo(0);
  });

  it('composition example of 4.3: first (1 3; 2 7), then (2 0; 1 1) gives (2 6; 3 10)', () => {
    expect(multiply([[2, 0], [1, 1]], [[1, 3], [2, 7]])).toEqual([[2, 6], [3, 10]]);
  });

  it('scaling and shear do not commute', () => {
    expect(multiply(scaling(2, 1), shear(1))).not.toEqual(multiply(shear(1), scaling(2, 1)));
  });
});
