// @vitest-environment happy-dom
// Chapter 5's exercises against the text and the figures they use: every exercise has its aside in
// text.html, the asides print the numbers the exercises compute with (exercises.ts `given`), and
// the figure exercises read the link keys the figures write, starting where the answers file says.
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { describe, expect, it } from 'vitest';
import { exercises, given } from '../../../src/chapters/ch5/exercises';
import { formatStep, formatSteps } from '../../../src/chapters/ch5/motions';
import { initialState } from './demo-controls';
import { answers } from '../../exercises/ch5.answers';

const ROOT = resolve(__dirname, '../../..');
const text = readFileSync(resolve(ROOT, 'src/chapters/ch5/text.html'), 'utf8');
const source = (demo: string) => readFileSync(resolve(ROOT, `src/chapters/ch5/${demo}.demo.ts`), 'utf8');
/** A number as the text writes it: with the decimal comma (the book's notation, its foreword). */
const de = (x: number) => String(x).replace('.', ',');
const point = (v: { x: number; y: number; z: number }) => `(${de(v.x)}; ${de(v.y)}; ${de(v.z)})`;

describe('chapter 5 exercises in the text', () => {
  it('the asides print the numbers the exercises compute with', () => {
    expect(text).toContain(`$A = ${point(given.ortA)}$`);
    expect(text).toContain(`$M = T${point(given.ortA)} \\cdot R_2(${given.ortPsi}^\\circ)$`);
    expect(text).toContain(`$\\mathbf x = ${point(given.ortP)}$`);
    expect(text).toContain(`$\\alpha = ${given.genf.alpha.toFixed(2).replace('.', ',')}^\\circ$ östlicher Länge und $\\beta = ${given.genf.beta.toFixed(2).replace('.', ',')}^\\circ$`);
    expect(text).toContain(`$\\alpha_A = ${de(given.alphaA)}^\\circ$`);
    expect(text).toContain(`$r = ${given.rAstra}\\,\\text{km}$`);
    expect(text).toContain(`$A = ${point(given.lookAt.A)}$ und blickt zum Punkt $B = ${point(given.lookAt.B)}$`);
    expect(text).toContain('eine Drehung um die $z$-Achse um $90^\\circ$, dann eine Translation um $2$ in $x$-Richtung, dann eine Drehung um die $y$-Achse um $90^\\circ$');
    expect(formatSteps(given.target, formatStep)).toBe('dz90_tx2_dy90');
  });
});

describe('chapter 5 exercises and their figures', () => {
  it('the Earth figure starts where the answers file says, with the keys the exercise reads', async () => {
    const initial = answers['astra-horizont']!.initial!;
    expect(await initialState('ch5/erde')).toEqual(initial);
    expect(Object.keys(initial)).toEqual(expect.arrayContaining(['laenge-alpha-von-p-ost', 'breite-beta-von-p-nord', 'laenge-alpha-a-von-astra']));
    expect(Number(initial['laenge-alpha-a-von-astra'])).toBe(given.alphaA);
  });

  it('the figure of absolute and relative steps starts where the answers file says', async () => {
    const initial = answers['gleiche-endlage']!.initial!;
    // the steps are played on the animation clock, which the figure's link carries as well
    const { laeuft, zeit, ...state } = await initialState('ch5/absolut-relativ');
    expect(state).toEqual(initial);
    expect([laeuft, zeit]).toEqual(['aus', '0']);
    expect(initial.schritte).toBe('dz90_tx2');
  });

  it('the aeroplane pitches in the steps the choice counts with', () => {
    expect(source('flugzeug')).toContain(`const STEP = ${given.pitchStep};`);
  });
});
