// Exercises in Firefox and WebKit: every kind answered through the page, wrong and then right, by
// a real click on "Prüfen" (the typed values set as a reader's typing sets them), a figure's state
// through its link; the progress is kept over a reload.
import { engineTest, ENGINES } from './bench';
import { clearVerdict, exercisesReady, exerciseVerdict, figureDrawn, fillExercise, isReady, pageErrors } from './in-page';
import { expect, test } from '../fixtures';
import type { ChapterAnswers, TypedInput } from '../../exercises/answers';

/** Per page, the exercises to answer: one of each kind across the two pages. */
const PAGES: [number, string[]][] = [
  [1, ['reihenfolge-pvm', 'viewport-pixel', 'seitenverhaeltnis', 'drehen-verschieben']],   // choice, vector, number, figure
  [3, ['diagonal-inverse']],                                                                 // matrix
];

engineTest('every kind of exercise is answered wrong and right in Firefox and WebKit, and stays solved', async ({ bench }) => {
  test.setTimeout(240_000);
  for (const [chapter, names] of PAGES) {
    const { answers } = (await import(`../../exercises/ch${chapter}.answers.ts`)) as { answers: ChapterAnswers };
    for (const engineName of ENGINES) {
      const engine = bench.engines[engineName];
      const open = async (query: string): Promise<void> => {
        await engine.open(`${bench.base}kapitel/${chapter}.html${query === '' ? '?test' : `${query}&test`}`);
        await engine.waitFor(isReady);
        expect(await engine.run(exercisesReady, { count: 4 }), `${engineName}: forms`).toBeGreaterThanOrEqual(4);
      };
      await open('');
      const answerWith = async (full: string, input: TypedInput): Promise<{ status: string | null; text: string }> => {
        const selector = `aside[data-exercise="${full}"]`;
        if (typeof input === 'object' && 'figure' in input) {
          await open(input.figure);
          const id = await engine.run((sel: string) => document.querySelector<HTMLAnchorElement>(`${sel} .exercise-figure-note a`)!.hash.slice(1), selector);
          expect(await engine.run(figureDrawn, { id }), `${engineName}: ${id} drew`).toBe(true);
        } else if (typeof input === 'string' && !/^[-−\d]/.test(input)) {
          await engine.click(`${selector} input[type="radio"][value="${input}"]`);
        } else {
          const texts = typeof input === 'string' ? [input] : (input as readonly (string | readonly string[])[]).flat();
          expect(await engine.run(fillExercise, { name: full, texts })).toBe(texts.length);
        }
        await engine.run(clearVerdict, { name: full });
        await engine.click(`${selector} button.exercise-check`);
        return engine.run(exerciseVerdict, { name: full });
      };
      for (const name of names) {
        const full = `ch${chapter}/${name}`;
        const a = answers[name]!;
        const wrong = await answerWith(full, a.wrong[0]!.input);
        expect.soft(wrong.status, `${engineName} ${full}: wrong answer`).toBe('wrong');
        expect.soft(wrong.text, `${engineName} ${full}: its hint`).toContain(a.wrong[0]!.hint);
        const right = await answerWith(full, a.right[0]!);
        expect.soft(right.status, `${engineName} ${full}: right answer`).toBe('right');
      }
      await open('');
      for (const name of names) {
        expect.soft((await engine.run(exerciseVerdict, { name: `ch${chapter}/${name}` })).status, `${engineName}: ${name} solved after a reload`).toBe('solved-before');
      }
      expect.soft(await engine.run(pageErrors), `${engineName}: errors the page recorded`).toEqual([]);
      expect.soft(engine.consoleProblems(), `${engineName}: console errors and warnings`).toEqual([]);
    }
  }
});
