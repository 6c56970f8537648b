// The index rule of the cross product (2.3) as the figure fig-kreuzprodukt-index writes it.
import fc from 'fast-check';
import { vec3 as glVec3 } from 'gl-matrix';
import { describe, expect, it } from 'vitest';
import { componentFormula, crossComponent, cycle } from '../../../../src/chapters/ch2/kreuzprodukt-index.demo';
import { Vec3 } from '../../../../src/math';
import { vec3 } from '../../math/arbitraries';

// The example of 2.3: (1, −2, 3) × (3, −2, 4) = (−8 + 6, 9 − 4, −2 + 6) = (−2, 5, 4).
const a = new Vec3(1, -2, 3);
const b = new Vec3(3, -2, 4);

describe('the cyclic index rule of the cross product (2.3)', () => {
  it('runs the indices 1 → 2 → 3, 2 → 3 → 1, 3 → 1 → 2 as in the notes', () => {
    expect(cycle(1)).toEqual([1, 2, 3]);
    expect(cycle(2)).toEqual([2, 3, 1]);
    expect(cycle(3)).toEqual([3, 1, 2]);
  });

  it('gives the components (−2, 5, 4) of the notes\' example', () => {
    expect([crossComponent(1, a, b), crossComponent(2, a, b), crossComponent(3, a, b)]).toEqual([-2, 5, 4]);
  });

  it('writes each line of the example with its numbers, negative factors in brackets', () => {
    // By hand: a2 b3 − a3 b2 = (−2)·4 − 3·(−2) = −8 + 6; a3 b1 − a1 b3 = 9 − 4; a1 b2 − a2 b1 = −2 + 6.
    expect(componentFormula(1, a, b)).toBe('c₁ = a₂b₃ − a₃b₂ = (−2)·4 − 3·(−2) = −2');
    expect(componentFormula(2, a, b)).toBe('c₂ = a₃b₁ − a₁b₃ = 3·3 − 1·4 = 5');
    expect(componentFormula(3, a, b)).toBe('c₃ = a₁b₂ − a₂b₁ = 1·(−2) − (−2)·3 = 4');
  });

  it('writes decimals with a comma and zero without a sign', () => {
    expect(componentFormula(1, new Vec3(0, 0.5, 0), new Vec3(0, 0, -1.25))).toBe('c₁ = a₂b₃ − a₃b₂ = 0,5·(−1,25) − 0·0 = −0,625');
    // e1 × e1 = 0 (a × a = 0).
    expect(componentFormula(3, Vec3.E1, Vec3.E1)).toBe('c₃ = a₁b₂ − a₂b₁ = 1·0 − 0·1 = 0');
  });

  it('gives e1 × e2 = e3, e2 × e3 = e1 and e3 × e1 = e2', () => {
    expect(crossComponent(3, Vec3.E1, Vec3.E2)).toBe(1);
    expect(crossComponent(1, Vec3.E2, Vec3.E3)).toBe(1);
    expect(crossComponent(2, Vec3.E3, Vec3.E1)).toBe(1);
  });

  it('agrees with gl-matrix\'s cross product for any vectors', () => {
    fc.assert(fc.property(vec3, vec3, (u, v) => {
      const expected = glVec3.cross([0, 0, 0], [u.x, u.y, u.z], [v.x, v.y, v.z]);
      const c = [crossComponent(1, u, v), crossComponent(2, u, v), crossComponent(3, u, v)];
      // On plain arrays (not its Float32Array) gl-matrix computes in float64: only rounding separates the two.
      expect(c).toBeCloseToVec(Array.from(expected), 1e-12);
    }));
  });

  it('leaves its input vectors unchanged', () => {
    componentFormula(2, a, b);
    expect([a.x, a.y, a.z, b.x, b.y, b.z]).toEqual([1, -2, 3, 3, -2, 4]);
  });
});
