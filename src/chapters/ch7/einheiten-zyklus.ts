// The products of the basis units i, j, k (7.1), read off the circle i → j → k → i: a unit with
// itself gives -1; two different units give the third one, with + when the second factor follows
// the first along the arrows and - against them. The mixed products are the cross products of the
// basis vectors e1, e2, e3 of R³ (pure quaternions, 7.3: a·b = (-a·b, a×b)).
import { Quaternion, Vec3 } from '../../math';

export type Unit = 'i' | 'j' | 'k';

/** The units in the order of the circle i → j → k → i. */
export const CYCLE: readonly Unit[] = ['i', 'j', 'k'];

/** A product of two units: sign times the unit, or sign times the real number 1 when `unit` is null. */
export interface UnitProduct {
  readonly sign: 1 | -1;
  readonly unit: Unit | null;
}

/** The unit after u on the circle (along the arrows). */
export function next(u: Unit): Unit {
  return CYCLE[(CYCLE.indexOf(u) + 1) % 3]!;
}

/** a · b by (7.1): i·i = j·j = k·k = -1, i·j = k, j·k = i, k·i = j, and the reversed ones negative. */
export function unitProduct(a: Unit, b: Unit): UnitProduct {
  if (a === b) return { sign: -1, unit: null };
  const third = CYCLE.find((u) => u !== a && u !== b)!;
  return { sign: next(a) === b ? 1 : -1, unit: third };
}

/** The basis vector of R³ that the unit stands for: i = e1, j = e2, k = e3. */
export function basisVector(u: Unit): Vec3 {
  return u === 'i' ? Vec3.E1 : u === 'j' ? Vec3.E2 : Vec3.E3;
}

/** The product as a quaternion (q0, q1, q2, q3): -1 = (-1, 0, 0, 0), -k = (0, 0, 0, -1). */
export function productQuaternion(p: UnitProduct): Quaternion {
  return p.unit === null ? new Quaternion(p.sign, 0, 0, 0) : Quaternion.fromVector(basisVector(p.unit).scale(p.sign));
}

const SUB: Record<Unit, string> = { i: '₁', j: '₂', k: '₃' };

/** 'j · k = i', 'k · j = −i', 'i · i = −1'. */
export function productText(a: Unit, b: Unit): string {
  const p = unitProduct(a, b);
  return `${a} · ${b} = ${p.sign < 0 ? '−' : ''}${p.unit ?? '1'}`;
}

/** The matching cross product of the basis vectors: 'e₂ × e₃ = e₁', 'e₃ × e₂ = −e₁', 'e₁ × e₁ = 0'. */
export function crossText(a: Unit, b: Unit): string {
  const p = unitProduct(a, b);
  const result = p.unit === null ? '0' : `${p.sign < 0 ? '−' : ''}e${SUB[p.unit]}`;
  return `e${SUB[a]} × e${SUB[b]} = ${result}`;
}
