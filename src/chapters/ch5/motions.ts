// Motions of a coordinate system (5.3, 5.4.2, 5.4.3): elementary steps (a rotation about a
// coordinate axis, a translation along one) and the Lage-Matrix M that a sequence of them
// builds when every step is absolute (M = S·M) or relative (M = M·S), Satz 5.3.1.
import { Mat4 } from '../../math';
import { formatNumber } from '../../gl';

export type Axis = 'x' | 'y' | 'z';
export type Mode = 'absolut' | 'relativ';

/** One elementary motion: rotation by `amount` degrees about an axis, or translation by `amount` along it. */
export interface Step {
  readonly kind: 'rotate' | 'translate';
  readonly axis: Axis;
  readonly amount: number;
}

const AXIS_INDEX: Record<Axis, 1 | 2 | 3> = { x: 1, y: 2, z: 3 };
const SUB = ['', '₁', '₂', '₃'];

/** The matrix of a step, or of the fraction t of it (for animations): R_i(t·φ) or T(t·a along the axis). */
export function stepMatrix(step: Step, t = 1): Mat4 {
  const a = step.amount * t;
  if (step.kind === 'rotate') {
    return step.axis === 'x' ? Mat4.rotateX(a) : step.axis === 'y' ? Mat4.rotateY(a) : Mat4.rotateZ(a);
  }
  return Mat4.translate(step.axis === 'x' ? a : 0, step.axis === 'y' ? a : 0, step.axis === 'z' ? a : 0);
}

/** Applies one step to M: absolute M' = S·M (5.2), relative M' = M·S (5.3). */
export function applyStep(M: Mat4, S: Mat4, mode: Mode): Mat4 {
  return mode === 'absolut' ? M.preMultiply(S) : M.postMultiply(S);
}

/**
 * The Lage-Matrix after the steps, starting from M = I. With `partial` the step at `partial.index`
 * is applied only by the fraction `partial.t` and later steps not at all (an animation in progress).
 */
export function compose(steps: readonly Step[], mode: Mode, partial?: { index: number; t: number }): Mat4 {
  let M = Mat4.identity();
  const last = partial ? partial.index : steps.length - 1;
  for (let i = 0; i <= last && i < steps.length; i++) {
    const t = partial && i === partial.index ? partial.t : 1;
    M = applyStep(M, stepMatrix(steps[i]!, t), mode);
  }
  return M;
}

/** The step as written in the text: R₁(90°) about x, R₂ about y, R₃ about z; T(2; 0; 0). */
export function stepLabel(step: Step): string {
  if (step.kind === 'rotate') return `R${SUB[AXIS_INDEX[step.axis]]}(${formatNumber(step.amount, 0)}°)`;
  const c = (axis: Axis) => formatNumber(step.axis === axis ? step.amount : 0, 1).replace(/,0$/, '');
  return `T(${c('x')}; ${c('y')}; ${c('z')})`;
}

/** The product that gives M: absolute steps stand from right to left, relative ones from left to right. */
export function productLabel(steps: readonly Step[], mode: Mode): string {
  if (steps.length === 0) return 'M = I';
  const labels = steps.map(stepLabel);
  if (mode === 'absolut') labels.reverse();
  return `M = ${labels.join(' · ')}`;
}

/**
 * How a camera motion changes its View-Matrix V = M⁻¹ (table of 5.4.3): absolute V' = V·S⁻¹,
 * relative V' = S⁻¹·V.
 */
export function applyCameraStep(V: Mat4, S: Mat4, mode: Mode): Mat4 {
  const inv = S.inverse();
  return mode === 'absolut' ? V.postMultiply(inv) : V.preMultiply(inv);
}
