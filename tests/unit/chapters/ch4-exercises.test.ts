// @vitest-environment happy-dom
// Chapter 4's exercises against the text and the figures they use: every exercise has its aside in
// text.html, the numbers the asides print are those the exercises compute with (exercises.ts
// `given`), and the figures start where the answers file and the solutions say.
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { describe, expect, it } from 'vitest';
import { exercises, given } from '../../../src/chapters/ch4/exercises';
import { reflection } from '../../../src/chapters/ch4/maps2d';
import { slug } from '../../../src/gl/link';
import { answers } from '../../exercises/ch4.answers';
import { initialState } from './demo-controls';

const ROOT = resolve(__dirname, '../../..');
const text = readFileSync(resolve(ROOT, 'src/chapters/ch4/text.html'), 'utf8');
const source = (demo: string) => readFileSync(resolve(ROOT, `src/chapters/ch4/${demo}.demo.ts`), 'utf8').replace(/\s+/g, '');
/** A number as the text writes it: with the decimal comma (the book's notation, its foreword). */
const de = (x: number) => String(x).replace('.', ',');
const tex = (rows: readonly (readonly number[])[]) => `\\begin{pmatrix} ${rows.map((r) => r.map(de).join(' & ')).join(' \\\\ ')} \\end{pmatrix}`;
const column = (v: readonly number[]) => `(${v.map(de).join('; ')})^{T}`;
const count = (s: string) => text.split(s).length - 1;

describe('chapter 4 exercises in the text', () => {
  it('the asides print the numbers the exercises compute with', () => {
    expect(text).toContain(`\\vv{w} = ${column(given.w)}`);
    expect(text).toContain(`etwa \$${column(given.wPerp)}\$`);
    expect(text).toContain(`$R(${given.turnDeg}^\\circ)$`);
    expect(text).toContain(`S = ${tex(reflection(0).map((r) => r.map((x) => Math.round(x))))}`);
    expect(text).toContain(`R = ${tex(given.R)}`);
    expect(text).toContain(`$R_1(${given.eulerTargetDeg}^\\circ)$`);
    expect(count(tex(given.A0))).toBe(2);   // the matrix of 4.2 and the aside of 4.8
    expect(text).toContain(`v = ${column(given.v)}`);
    expect(text).toContain(`$P(${given.x.map(de).join('; ')})$`);
  });
});

describe('chapter 4 exercises and their figures', () => {
  it('the Euler figure starts where the answers file says, with the keys the exercise reads', async () => {
    const initial = answers['euler-x-achse']!.initial!;
    expect(await initialState('ch4/euler')).toEqual(initial);
    expect(Object.keys(initial).slice(0, 3)).toEqual([slug('α (y-Achse)'), slug('β (z-Achse)'), slug('γ (y-Achse)')]);
    expect(Object.keys(initial)).toEqual(expect.arrayContaining([slug('Schritt'), slug('Azimut'), slug('Elevation')]));
  });

  it('the translation, normal and point of the choice are those of the affine figure', () => {
    const affine = source('affine');
    expect(affine).toContain(`constnormal=newVec4(${[...given.normal, 0].join(',')});`);
    expect(affine).toContain(`constpoint=newVec4(${[...given.point, 1].join(',')});`);
    given.translation.forEach((t, i) => expect(affine).toContain(`label:'v${'₁₂₃'[i]}',min:-2,max:2,step:0.1,value:${t}}`));
  });

  it('the figures named in the solutions have the controls the solutions name', () => {
    expect(source('cross-projection')).toContain("label:'a:Azimut'");
    expect(source('cross-projection')).toContain("projektion:'Projektion(x·a)a'");
    expect(source('rodrigues')).toMatch(/label:'Achse:Elevation',min:-90,max:90,step:0.01,/);   // 35,26° can be set
  });
});
