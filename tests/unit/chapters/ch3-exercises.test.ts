// @vitest-environment happy-dom
// Chapter 3's exercises against the text and the figures they use: every exercise has its aside in
// text.html, the numbers the asides print are those the exercises compute with (exercises.ts
// `given`), and the figures start where the answers file says (tests/exercises/ch3.answers.ts).
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { describe, expect, it } from 'vitest';
import { exercises, given } from '../../../src/chapters/ch3/exercises';
import { encode, slug } from '../../../src/gl/link';
import { Mat3 } from '../../../src/math';
import { answers } from '../../exercises/ch3.answers';
import { initialState } from './demo-controls';

const ROOT = resolve(__dirname, '../../..');
const text = readFileSync(resolve(ROOT, 'src/chapters/ch3/text.html'), 'utf8');
const source = (demo: string) => readFileSync(resolve(ROOT, `src/chapters/ch3/${demo}.demo.ts`), 'utf8').replace(/\s+/g, '');
/** A number as the text writes it: with the decimal comma (the book's notation, its foreword). */
const de = (x: number) => String(x).replace('.', ',');
const tex = (rows: readonly (readonly number[])[]) => `\\begin{pmatrix} ${rows.map((r) => r.map(de).join(' & ')).join(' \\\\ ')} \\end{pmatrix}`;

describe('chapter 3 exercises in the text', () => {
  it('the asides print the numbers the exercises compute with', () => {
    for (const m of [given.falkA, given.falkB, given.D, given.D0, given.S, given.A, given.system]) expect(text).toContain(tex(m));
    const A = Mat3.fromRows(...given.system.flat());
    const det = A.determinant();
    const adj = [0, 1, 2].map((i) => [0, 1, 2].map((j) => Math.round(A.inverse().get(i, j) * det)));
    expect(adj.flat().every((x, k) => Math.abs(x - A.inverse().get(Math.floor(k / 3), k % 3) * det) < 1e-9)).toBe(true);
    expect(text).toContain(`A^{-1} = \\frac{1}{${Math.round(det)}} ${tex(adj)}`);
    expect(text).toContain(`b = (${given.b.map(de).join('; ')})^{T}`);
  });
});

describe('chapter 3 exercises and their figures', () => {
  it('the Falk example is the figure\'s start', () => {
    expect(source('falk')).toContain(`constA0=${JSON.stringify(given.falkA)};`);
    expect(source('falk')).toContain(`constB0=${JSON.stringify(given.falkB)};`);
  });

  it('the planes figure starts with the system of the exercise and has the singular example of the task', async () => {
    const planes = source('planes');
    expect(planes).toContain(`constA0=${JSON.stringify(given.system)};`);
    expect(planes).toContain(`constA_SINGULAR=${JSON.stringify(given.singular)};`);
    expect(planes).toContain(`constb_SINGULAR=${JSON.stringify(given.singularB.map((x) => [x]))};`);
    const initial = answers['ebenen-gerade']!.initial!;
    expect(await initialState('ch3/planes')).toEqual(initial);
    expect(initial[slug('A')]).toBe(encode(given.system));
    expect(Object.keys(initial)).toEqual([slug('A'), slug('b'), slug('Azimut'), slug('Elevation')]);
  });
});
