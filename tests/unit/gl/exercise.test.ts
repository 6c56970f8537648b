// The checking of exercises (src/gl/exercise.ts): numbers rounded like the notes, vectors and
// matrices with their typical mistakes, choices, figure states, and reading what readers type.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { checkChoice, checkMatrix, checkNumber, checkTyped, checkVector, closeTo, type Exercise, readNumber, roundedRight, stateNumber, writtenDecimals } from '../../../src/gl/exercise';

describe('reading a typed number', () => {
  it('takes comma and point, a real minus, a unit, a fraction', () => {
    expect(readNumber('63,5')).toBe(63.5);
    expect(readNumber(' 63.5 ')).toBe(63.5);
    expect(readNumber('−2')).toBe(-2);
    expect(readNumber('63,5°', '°')).toBe(63.5);
    expect(readNumber('63,5 °', '°')).toBe(63.5);
    expect(readNumber('1/4')).toBe(0.25);
    expect(readNumber('-3/2')).toBe(-1.5);
    expect(readNumber('1e-3')).toBe(0.001);
  });

  it('refuses what is no number', () => {
    for (const t of ['', 'abc', '1,2,3', '1/0', '1/2/3', '63,5°', '--1', '0x10', 'NaN', 'Infinity']) expect(readNumber(t), t).toBeNull();
  });
});

describe('numbers rounded like the notes', () => {
  const c = { exact: 63.4961, decimals: 1, angle: 'deg' as const, mistakes: [{ value: 116.5039, hint: 'Nebenwinkel' }], otherwise: 'Tipp' };

  it('accepts the value rounded to the notes\' decimals or finer', () => {
    for (const v of [63.5, 63.496, 63.4961, 63.50]) expect(checkNumber(v, c).status, String(v)).toBe('right');
  });

  it('refuses further digits rounded wrongly: 63,45 for 63,4961 is 63,5 at one decimal, but 63,50 at two', () => {
    for (const v of [63.45, 63.54, 63.49, 63.495]) {
      const r = checkNumber(v, c);
      expect(r.status, String(v)).toBe('wrong');
      expect(r.status === 'wrong' ? r.hint : '').toContain('falsch gerundet');
    }
    // the brief's example: 0,3266 with two decimals
    const d = { exact: 0.32660, decimals: 2, otherwise: 'Tipp' };
    expect(['0.33', '0.327', '0.3266', '0.32660'].map((t) => checkNumber(Number(t), d).status)).toEqual(['right', 'right', 'right', 'right']);
    expect(checkNumber(0.326, d)).toMatchObject({ status: 'wrong', hint: expect.stringContaining('falsch gerundet') });
  });

  it('writtenDecimals: the decimals a typed number shows; roundedRight asks every one of them to be right', () => {
    expect([0.326, 120, 63.5, 1e-3, 1.5e-7, 1e21, -2.25].map(writtenDecimals)).toEqual([3, 0, 1, 3, 8, 0, 2]);
    expect(roundedRight(1 / 3, 1 / 3, 2)).toBe(true);        // a fraction typed is the value itself
    expect(roundedRight(0.3, 1 / 3, 2)).toBe(false);         // too coarse for two decimals
    expect(roundedRight(0.3333, 1 / 3, 2)).toBe(true);
    expect(roundedRight(0.3334, 1 / 3, 2)).toBe(false);
  });

  it('names the mistake, the sign, radians, a rounding off in the last digit', () => {
    const hint = (v: number) => { const r = checkNumber(v, c); return r.status === 'wrong' ? r.hint : r.status; };
    expect(hint(116.5)).toContain('Nebenwinkel');
    expect(hint(-63.5)).toContain('Vorzeichen');
    expect(hint(1.108)).toContain('Bogenmass');
    expect(hint(63.4)).toContain('ungerundeten');
    expect(hint(63)).toContain('ungerundeten');
    expect(hint(60)).toBe('Tipp');
  });

  it('closeTo is symmetric and takes exactly half a unit of the last decimal', () => {
    expect(closeTo(0.25, 0.2, 1)).toBe(true);    // half a unit: both ways of rounding 0,25 are taken
    expect(closeTo(0.26, 0.2, 1)).toBe(false);
    expect(closeTo(63.54, 63.5, 1)).toBe(true);
    fc.assert(fc.property(fc.double({ min: -1e3, max: 1e3, noNaN: true }), fc.double({ min: -1e3, max: 1e3, noNaN: true }), fc.integer({ min: 0, max: 4 }),
      (a, b, d) => closeTo(a, b, d) === closeTo(b, a, d)));
  });
});

describe('vectors and matrices', () => {
  const v = { accept: [[1, 2, 2]], decimals: 2, mistakes: [{ value: [3, 6, 6], hint: 'normiert' }], otherwise: 'Tipp' };
  it('a vector: right, a known mistake, the negative, one wrong component', () => {
    expect(checkVector([1, 2, 2], v).status).toBe('right');
    expect(checkVector([3, 6, 6], v)).toMatchObject({ hint: 'normiert' });
    expect(checkVector([-1, -2, -2], v)).toMatchObject({ hint: expect.stringContaining('Negative') });
    expect(checkVector([1, 2, 5], v)).toMatchObject({ hint: expect.stringContaining('3. Komponente') });
    expect(checkVector([1, 2, 2], { ...v, accept: [[0, 0, 1], [1, 2, 2]] }).status).toBe('right');
    expect(checkVector([1.001, 2, 2], v)).toMatchObject({ hint: expect.stringContaining('falsch gerundet') });
  });

  const m = { accept: [[[0, -1], [1, 0]]], decimals: 2, otherwise: 'Tipp' };
  it('a matrix: right, transposed, one or two wrong elements', () => {
    expect(checkMatrix([[0, -1], [1, 0]], m).status).toBe('right');
    expect(checkMatrix([[0, 1], [-1, 0]], m)).toMatchObject({ hint: expect.stringContaining('transponierte') });
    expect(checkMatrix([[0, -1], [1, 1]], m)).toMatchObject({ hint: expect.stringContaining('dem Element (2, 2)') });
    expect(checkMatrix([[5, 5], [5, 5]], m)).toMatchObject({ hint: 'Tipp' });
    expect(checkMatrix([[0, -1], [1, 0.004]], m)).toMatchObject({ hint: expect.stringContaining('falsch gerundet') });
  });

  it('a choice gives each option its own feedback', () => {
    const feedback = { a: 'Genau so.', b: 'Nein: …' };
    expect(checkChoice('a', 'a', feedback)).toEqual({ status: 'right', text: 'Genau so.' });
    expect(checkChoice('b', 'a', feedback)).toEqual({ status: 'wrong', hint: 'Nein: …' });
  });

  it('a figure state is read by its link keys; a key the figure lacks is a defect, said so', () => {
    const state = new Map([['azimut', '30'], ['an', 'an']]);
    expect(stateNumber(state, 'azimut')).toBe(30);
    expect(() => stateNumber(state, 'elevation')).toThrow(/no number 'elevation'.*azimut/);
    expect(() => stateNumber(state, 'an')).toThrow();
  });
});

describe('checkTyped: the page\'s reading of an answer', () => {
  const base = { hints: ['h'], solution: () => ['s'] };
  const number: Exercise = { ...base, kind: 'number', label: 'φ', unit: '°', check: (x) => checkNumber(x, { exact: 45, decimals: 0, otherwise: 'Tipp' }) };
  const vector: Exercise = { ...base, kind: 'vector', label: 'x', components: ['x₁', 'x₂'], check: (x) => checkVector(x, { accept: [[1, 2]], decimals: 1, otherwise: 'Tipp' }) };
  const matrix: Exercise = { ...base, kind: 'matrix', label: 'A', rows: 2, cols: 2, check: (x) => checkMatrix(x, { accept: [[[1, 0], [0, 0.25]]], decimals: 2, otherwise: 'Tipp' }) };
  const choice: Exercise = { ...base, kind: 'choice', options: [{ value: 'a', label: 'A' }, { value: 'b', label: 'B' }], check: (x) => checkChoice(x, 'a', {}) };

  it('says which field is empty or no number, and checks the rest', () => {
    expect(checkTyped(number, '')).toMatchObject({ status: 'invalid', field: 0 });
    expect(checkTyped(number, 'viel')).toMatchObject({ status: 'invalid', text: expect.stringContaining('«viel»') });
    expect(checkTyped(number, '45°').status).toBe('right');
    expect(checkTyped(vector, ['1', ''])).toMatchObject({ status: 'invalid', field: 1, text: expect.stringContaining('x₂') });
    expect(checkTyped(vector, ['1,0', '2.0']).status).toBe('right');
    expect(checkTyped(matrix, [['1', '0'], ['0', 'x']])).toMatchObject({ status: 'invalid', field: 3, text: expect.stringContaining('Zeile 2, Spalte 2') });
    expect(checkTyped(matrix, [['1', '0'], ['0', '1/4']]).status).toBe('right');
    expect(checkTyped(choice, '')).toMatchObject({ status: 'invalid' });
    expect(checkTyped(choice, 'z')).toMatchObject({ status: 'invalid' });
    expect(checkTyped(choice, 'b').status).toBe('wrong');
  });
});
