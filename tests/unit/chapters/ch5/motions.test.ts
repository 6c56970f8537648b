// Satz 5.3.1 on step sequences: absolute steps multiply from the left, relative ones from the right.
import { describe, expect, it } from 'vitest';
import { Mat4, Vec3 } from '../../../../src/math';
import fc from 'fast-check';
import {
  applyCameraStep, compose, formatMove, formatStep, formatSteps, parseMove, parseStep, parseSteps, productLabel, type Step, stepLabel, stepMatrix,
} from '../../../../src/chapters/ch5/motions';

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

describe('steps and moves in a figure link', () => {
  const step = fc.record({
    kind: fc.constantFrom('rotate' as const, 'translate' as const),
    axis: fc.constantFrom('x' as const, 'y' as const, 'z' as const),
    amount: fc.integer({ min: -720, max: 720 }).map((n) => n / 4),
  }).filter((s) => Math.abs(s.amount) <= (s.kind === 'rotate' ? 360 : 100));

  it('reads as the text writes it: dz90 is R3(90°), tx-1.5 is T(-1.5; 0; 0), a list joined by _', () => {
    expect(formatSteps(steps, formatStep)).toBe('dz90_tx2_dy-45');
    expect(parseStep('tx-1.5')).toEqual({ kind: 'translate', axis: 'x', amount: -1.5 });
    expect(formatMove({ mode: 'relativ', kind: 'rotate', axis: 'y', amount: 10 })).toBe('rdy10');
    expect(parseMove('atz-1')).toEqual({ mode: 'absolut', kind: 'translate', axis: 'z', amount: -1 });
    expect(formatSteps([], formatStep)).toBe('keine');
    expect(parseSteps('keine', parseStep)).toEqual([]);
  });

  it('round trip: any list of steps or moves comes back as it was', () => {
    fc.assert(fc.property(fc.array(step, { maxLength: 30 }), (list) => {
      expect(parseSteps(formatSteps(list, formatStep), parseStep)).toEqual(list);
    }));
    fc.assert(fc.property(fc.array(fc.tuple(step, fc.constantFrom('absolut' as const, 'relativ' as const)), { maxLength: 30 }), (pairs) => {
      const moves = pairs.map(([s, mode]) => ({ ...s, mode }));
      expect(parseSteps(formatSteps(moves, formatMove), parseMove)).toEqual(moves);
    }));
  });

  it('refuses what is no step, an amount beyond any slider and a list longer than a reader takes', () => {
    for (const bad of ['', 'dw90', 'd x90', 'dz', 'dz1e3', 'dz361', 'tx100.5', 'dz90_', '_dz90', 'xdz90', 'dz9O']) {
      expect(parseSteps(bad, parseStep), bad).toBeUndefined();
    }
    expect(parseSteps(Array(101).fill('dz15').join('_'), parseStep)).toBeUndefined();
    expect(parseSteps(Array(100).fill('dz15').join('_'), parseStep)).toHaveLength(100);
    // Text made of what moves are made of, so that some of it reads: whatever is taken is a list
    // of moves within the sliders' range that writes back to the same list.
    const amount = fc.oneof(
      { arbitrary: fc.integer({ min: -100, max: 100 }).map(String), weight: 5 },
      { arbitrary: fc.integer({ min: -400, max: 400 }).map(String), weight: 3 },
      fc.double().map(String),
      fc.constantFrom('', '1e3', '0x10', 'Infinity', '-', '1.5.2'),
    );
    const token = fc.tuple(fc.constantFrom('a', 'r', 'a', 'r', 'x'), fc.constantFrom('d', 't', 'd', 't', 's'), fc.constantFrom('x', 'y', 'z', 'w'), amount).map((t) => t.join(''));
    let read = 0;
    fc.assert(fc.property(fc.oneof(fc.array(token, { minLength: 1, maxLength: 3 }).map((ts) => ts.join('_')), fc.string()), (text) => {
      const list = parseSteps(text, parseMove);
      if (list === undefined) return;
      read++;
      for (const m of list) expect(Math.abs(m.amount), text).toBeLessThanOrEqual(m.kind === 'rotate' ? 360 : 100);
      expect(parseSteps(formatSteps(list, formatMove), parseMove), text).toEqual(list);
    }), { numRuns: 500 });
    expect(read, 'texts read as moves').toBeGreaterThan(10);
  });
});
