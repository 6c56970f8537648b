// Every exercise of every chapter against what readers type (tests/exercises/chN.answers.ts),
// through checkTyped, the page's own reading of an answer.
import { resolve } from 'node:path';
import { describe, expect, it } from 'vitest';
import { checkTyped, type Exercise, type TypedAnswer } from '../../../src/gl/exercise';
import { readChapterText } from '../../../src/site/build/chapter-text.ts';
import { type ChapterAnswers, stateOf, type TypedInput } from '../../exercises/answers';

const modules = import.meta.glob<{ exercises: Record<string, Exercise> }>('../../../src/chapters/*/exercises.ts', { eager: true });
const answerFiles = import.meta.glob<{ answers: ChapterAnswers }>('../../exercises/*.answers.ts', { eager: true });
const chapterOf = (path: string): string => /(ch\d+)/.exec(path)![1]!;
const answersOf = new Map(Object.entries(answerFiles).map(([p, m]) => [chapterOf(p), m.answers]));

function typed(ex: Exercise, input: TypedInput, initial: Readonly<Record<string, string>> | undefined): TypedAnswer {
  if (typeof input === 'object' && 'figure' in input) {
    if (ex.kind !== 'figure' || !initial) throw new Error('a figure answer needs a figure exercise and its initial state');
    return stateOf(input.figure, ex.figure, initial);
  }
  return input;
}

for (const [path, { exercises }] of Object.entries(modules)) {
  const chapter = chapterOf(path);
  describe(`exercises of ${chapter}`, () => {
    const text = readChapterText(resolve(__dirname, '../../..'), chapter)?.source ?? '';
    it('the text places every exercise once, as aufgabe-<name>, and no other', () => {
      const placed = [...text.matchAll(new RegExp(`<aside class="aufgabe" id="aufgabe-([a-z0-9-]+)" data-exercise="${chapter}/([a-z0-9-]+)"`, 'g'))];
      expect(placed.every((m) => m[1] === m[2])).toBe(true);
      expect(placed.map((m) => m[2]).sort()).toEqual(Object.keys(exercises).sort());
      expect([...text.matchAll(/data-exercise="/g)].length).toBe(placed.length);
    });
    it('names only figures of its page', () => {
      for (const ex of Object.values(exercises)) if (ex.figure) expect(text, ex.figure).toContain(`id="${ex.figure}"`);
    });
    for (const [name, ex] of Object.entries(exercises)) {
      const answers = answersOf.get(chapter)?.[name];
      it(`${name}: has readers' answers to be tested with`, () => {
        expect(answers, `tests/exercises/${chapter}.answers.ts lacks '${name}'`).toBeDefined();
        expect(answers!.right.length).toBeGreaterThan(0);
        expect(answers!.wrong.length).toBeGreaterThan(0);
      });
      if (!answers) continue;
      for (const input of answers.right) {
        it(`${name}: accepts ${JSON.stringify(input)}`, () => {
          expect(checkTyped(ex, typed(ex, input, answers.initial))).toMatchObject({ status: 'right' });
        });
      }
      for (const { input, hint } of answers.wrong) {
        it(`${name}: refuses ${JSON.stringify(input)} with the hint on '${hint}'`, () => {
          const verdict = checkTyped(ex, typed(ex, input, answers.initial));
          expect(verdict.status).toBe('wrong');
          expect(verdict.status === 'wrong' ? verdict.hint : '').toContain(hint);
        });
      }
      it(`${name}: has hints and a worked solution with no NaN in it`, () => {
        expect(ex.hints.length).toBeGreaterThan(0);
        const lines = ex.solution();
        expect(lines.length).toBeGreaterThan(0);
        const text = JSON.stringify(lines);
        expect(text).not.toMatch(/NaN|undefined|Infinity/);
      });
    }
  });
}

describe('every chapter', () => {
  it('has at least four exercises, 32 in all', () => {
    const counts = Object.fromEntries(Object.entries(modules).map(([p, m]) => [chapterOf(p), Object.keys(m.exercises).length]));
    for (let n = 1; n <= 8; n++) expect(counts[`ch${n}`] ?? 0, `ch${n}`).toBeGreaterThanOrEqual(4);
    expect(Object.values(counts).reduce((a, b) => a + b, 0)).toBeGreaterThanOrEqual(32);
  });
});
