// A vector as the linear combination of the standard basis (2.1), as fig-standardbasis writes it.
import { describe, expect, it } from 'vitest';
import { linearCombination } from '../../../../src/chapters/ch2/standardbasis.demo';
import { Vec3 } from '../../../../src/math';

describe('x as a linear combination of e1, e2, e3 (2.1)', () => {
  it('writes the notes\' example (2, −5, 3) = 2 e1 − 5 e2 + 3 e3', () => {
    expect(linearCombination(new Vec3(2, -5, 3))).toBe('2 e₁ − 5 e₂ + 3 e₃');
  });

  it('keeps every coefficient, a zero too, and signs the first one only when negative', () => {
    expect(linearCombination(new Vec3(-1, 0, 2.5))).toBe('−1 e₁ + 0 e₂ + 2,5 e₃');
    expect(linearCombination(Vec3.ZERO)).toBe('0 e₁ + 0 e₂ + 0 e₃');
  });

  it('writes a coefficient that rounds to zero without a sign (no "− 0")', () => {
    expect(linearCombination(new Vec3(1e-9, -1e-9, -0))).toBe('0 e₁ + 0 e₂ + 0 e₃');
  });

  it('shows a typed coefficient with up to three decimals', () => {
    expect(linearCombination(new Vec3(0.125, -3.25, 6))).toBe('0,125 e₁ − 3,25 e₂ + 6 e₃');
  });
});
