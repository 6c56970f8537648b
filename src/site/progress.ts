// Which exercises the reader has solved, kept in this browser (storage.ts; nothing leaves it):
// marked at the exercise itself, in the table of contents beside its section, and on the start
// page per chapter ("3 von 5 gelöst"), with a way to start over. The exercises say when one is
// solved (exerciseSolvedEvent, src/gl/exercise-view.ts). What is stored is checked data.
import { exerciseSolvedEvent } from '../gl';
import { forgetEvent, readStored, writeStored } from './storage';

const solvedKey = 'aufgaben';

/** An exercise's name as the text writes it, e.g. 'ch3/diagonal-inverse'. */
const namePattern = /^ch\d+\/[a-z0-9-]{1,60}$/;

/** The stored list of solved exercises; anything that is not such a list (tampered, an older format) is none. */
export function parseSolved(text: string | null): Set<string> {
  if (!text) return new Set();
  let value: unknown;
  try {
    value = JSON.parse(text);
  } catch {
    return new Set();
  }
  if (!Array.isArray(value)) return new Set();
  return new Set(value.filter((v): v is string => typeof v === 'string' && namePattern.test(v)));
}

export function solvedExercises(): Set<string> {
  return parseSolved(readStored(solvedKey));
}

function store(solved: ReadonlySet<string>): void {
  writeStored(solvedKey, solved.size === 0 ? null : JSON.stringify([...solved].sort()));
}

/** "3 von 5 gelöst", "5 Aufgaben" when none is. */
export function progressText(solved: number, total: number): string {
  if (solved === 0) return total === 1 ? '1 Aufgabe' : `${total} Aufgaben`;
  if (solved >= total) return total === 1 ? 'Aufgabe gelöst' : `alle ${total} Aufgaben gelöst`;
  return `${solved} von ${total} Aufgaben gelöst`;
}

const namesOf = (el: HTMLElement): string[] => (el.dataset.exercises ?? '').split(/\s+/).filter((n) => n !== '');

/** Marks what is solved: the exercises (data-solved, before they mount), the TOC's sections, the start page's chapters. */
function show(doc: Document, solved: ReadonlySet<string>): void {
  for (const aside of doc.querySelectorAll<HTMLElement>('aside[data-exercise]')) {
    if (solved.has(aside.dataset.exercise!)) aside.dataset.solved = 'true';
  }
  for (const link of doc.querySelectorAll<HTMLElement>('.toc a[data-exercises]')) {
    const names = namesOf(link);
    const done = names.filter((n) => solved.has(n)).length;
    let mark = link.querySelector<HTMLElement>('.toc-solved');
    if (done === 0) {
      mark?.remove();
      continue;
    }
    if (!mark) {
      mark = doc.createElement('span');
      mark.className = 'toc-solved';
      link.append(mark);
    }
    const sign = doc.createElement('span');
    sign.setAttribute('aria-hidden', 'true');
    sign.textContent = done === names.length ? ' ✓' : ` ${done}/${names.length}`;
    const words = doc.createElement('span');
    words.className = 'visually-hidden';
    words.textContent = ` (${progressText(done, names.length)})`;
    mark.replaceChildren(sign, words);
  }
  for (const count of doc.querySelectorAll<HTMLElement>('.chapter-progress[data-exercises]')) {
    const names = namesOf(count);
    const done = names.filter((n) => solved.has(n)).length;
    count.textContent = progressText(done, names.length);
    count.dataset.solved = String(done);
  }
}

/** On every page: show the progress, keep it when an exercise is solved, offer a reset on the start page. */
export function initProgress(doc: Document): void {
  const win = doc.defaultView;
  show(doc, solvedExercises());
  doc.addEventListener(exerciseSolvedEvent, (e) => {
    const name = (e as CustomEvent<unknown>).detail;
    if (typeof name !== 'string' || !namePattern.test(name)) return;
    const solved = solvedExercises();
    solved.add(name);
    store(solved);
    show(doc, solved);
  });
  const reset = doc.querySelector<HTMLButtonElement>('.remembered .reset-exercises');
  if (reset && solvedExercises().size > 0) {
    reset.hidden = false;
    reset.addEventListener('click', () => {
      store(new Set());
      show(doc, new Set());
      reset.hidden = true;
      const status = reset.parentElement?.querySelector<HTMLElement>('[role="status"]');
      if (status) status.textContent = 'Die gelösten Aufgaben sind zurückgesetzt.';
    });
  }
  win?.addEventListener(forgetEvent, () => {
    show(doc, new Set());
    if (reset) reset.hidden = true;
  });
}
