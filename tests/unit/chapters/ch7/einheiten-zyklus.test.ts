// The products of the units i, j, k (7.1) and the circle i → j → k → i.
import { describe, expect, it } from 'vitest';
import { Quaternion, Vec3 } from '../../../../src/math';
import { basisVector, CYCLE, crossText, next, productQuaternion, productText, type Unit, unitProduct } from '../../../../src/chapters/ch7/einheiten-zyklus';

const pairs: [Unit, Unit][] = CYCLE.flatMap((a) => CYCLE.map((b) => [a, b] as [Unit, Unit]));

describe('products of the units (7.1)', () => {
  it('the nine equations of (7.1), written out as in the notes', () => {
    const table = Object.fromEntries(pairs.map(([a, b]) => [`${a}${b}`, productText(a, b)]));
    expect(table).toEqual({
      ii: 'i · i = −1', jj: 'j · j = −1', kk: 'k · k = −1',
      ij: 'i · j = k', jk: 'j · k = i', ki: 'k · i = j',
      ji: 'j · i = −k', kj: 'k · j = −i', ik: 'i · k = −j',
    });
  });

  it('the circle: i → j → k → i', () => {
    expect(CYCLE.map(next)).toEqual(['j', 'k', 'i']);
  });

  it('along the arrows +, against them −: swapping the factors changes the sign only', () => {
    for (const [a, b] of pairs) {
      if (a === b) continue;
      const p = unitProduct(a, b), q = unitProduct(b, a);
      expect(q.unit).toBe(p.unit);
      expect(q.sign).toBe(-p.sign);
      expect(p.sign).toBe(next(a) === b ? 1 : -1);
    }
  });

  it('agrees with the quaternion product (7.2) of src/math for every pair', () => {
    for (const [a, b] of pairs) {
      const product = Quaternion.fromVector(basisVector(a)).multiply(Quaternion.fromVector(basisVector(b)));
      expect(productQuaternion(unitProduct(a, b))).toBeCloseToVec(product, 0);
    }
  });

  it('the vector part is the cross product of the basis vectors, the scalar part minus their dot product (7.3)', () => {
    for (const [a, b] of pairs) {
      const q = productQuaternion(unitProduct(a, b));
      const ea = basisVector(a), eb = basisVector(b);
      expect(q.vector()).toBeCloseToVec(ea.cross(eb), 0);
      expect(q.q0 + ea.dot(eb)).toBe(0);
    }
  });

  it('the cross products as the figure writes them', () => {
    expect(crossText('j', 'k')).toBe('e₂ × e₃ = e₁');
    expect(crossText('k', 'j')).toBe('e₃ × e₂ = −e₁');
    expect(crossText('i', 'j')).toBe('e₁ × e₂ = e₃');
    expect(crossText('i', 'i')).toBe('e₁ × e₁ = 0');
  });

  it('i, j, k are e1, e2, e3', () => {
    expect(CYCLE.map(basisVector)).toEqual([Vec3.E1, Vec3.E2, Vec3.E3]);
  });
});
