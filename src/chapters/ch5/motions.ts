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

// Steps in a figure link (demo.state, docs/figure-links.md): `d` (Drehung) or `t` (Translation),
// the axis and the amount, e.g. `dz90` = R₃(90°), `tx-1.5` = T(−1,5; 0; 0); a list joined by `_`,
// `keine` for none. A camera's or aeroplane's move adds the mode in front: `a` absolut, `r` relativ.
const STEP_TEXT = /^([dt])([xyz])(-?\d+(?:\.\d+)?)$/;
const MAX_STEPS = 100;   // what a link may carry: more than a reader takes, few enough to replay at once
const MAX_AMOUNT = { rotate: 360, translate: 100 } as const;

/** A move of a system: a step taken absolutely or relatively. */
export interface Move extends Step {
  readonly mode: Mode;
}

/** A step as link text: `dz90`, `tx-1.5`. */
export function formatStep(step: Step): string {
  return `${step.kind === 'rotate' ? 'd' : 't'}${step.axis}${step.amount}`;
}

/** Link text back to a step; undefined when it is none or its amount is beyond any slider of the book. */
export function parseStep(text: string): Step | undefined {
  const m = STEP_TEXT.exec(text);
  if (!m) return undefined;
  const kind = m[1] === 'd' ? 'rotate' : 'translate';
  const amount = Number(m[3]);
  return Math.abs(amount) <= MAX_AMOUNT[kind] ? { kind, axis: m[2] as Axis, amount } : undefined;
}

/** A list of steps (or moves, `format` given) as link text: `dz90_tx2`, `keine` for none. */
export function formatSteps<S>(steps: readonly S[], format: (s: S) => string): string {
  return steps.length === 0 ? 'keine' : steps.map(format).join('_');
}

/** Link text back to a list; undefined when one entry cannot be read or the list is too long to be a reader's. */
export function parseSteps<S>(text: string, parse: (t: string) => S | undefined): S[] | undefined {
  if (text === 'keine') return [];
  const parts = text.split('_');
  if (parts.length > MAX_STEPS) return undefined;
  const steps = parts.map(parse);
  return steps.every((s) => s !== undefined) ? steps as S[] : undefined;
}

/** A move as link text: `rdy10` (relative rotation about y by 10°), `atx-1`. */
export function formatMove(move: Move): string {
  return `${move.mode === 'absolut' ? 'a' : 'r'}${formatStep(move)}`;
}

/** Link text back to a move. */
export function parseMove(text: string): Move | undefined {
  const mode = text[0] === 'a' ? 'absolut' : text[0] === 'r' ? 'relativ' : undefined;
  const step = mode && parseStep(text.slice(1));
  return step ? { ...step, mode } : undefined;
}
