// An exercise in the page: <aside class="aufgabe" data-exercise="ch3/diagonale-inverse"> gets its
// answer fields, "Prüfen", hints one at a time, and the worked solution (after a right answer, or on
// "Lösung zeigen" after a first attempt). The checking is exercise.ts; this is only the form.
// Solved: the aside gets data-solved and sends `exerciseSolvedEvent` (the site keeps the progress);
// the figure it belongs to hears of it too, so a figure can show what the exercise asked for.
import './exercise.css';
import { figureState } from './demo';
import { checkTyped, type Exercise, exerciseSolvedEvent, type SolutionLine, type TypedAnswer, type TypedVerdict } from './exercise';
import { MatrixView } from './matrix-panel';

export { exerciseSolvedEvent };

/** What a chapter's exercises module exports (src/chapters/<ch>/exercises.ts). */
export interface ExerciseModule {
  readonly exercises: Readonly<Record<string, Exercise>>;
}

function el<K extends keyof HTMLElementTagNameMap>(tag: K, className?: string, text?: string): HTMLElementTagNameMap[K] {
  const e = document.createElement(tag);
  if (className) e.className = className;
  if (text !== undefined) e.textContent = text;
  return e;
}

function button(text: string, className = 'demo-button'): HTMLButtonElement {
  const b = el('button', className, text);
  b.type = 'button';
  return b;
}

/** A number field; `label` names it for screen readers. */
function field(label: string, size = 6): HTMLInputElement {
  const input = el('input', 'demo-number exercise-field');
  Object.assign(input, { type: 'text', inputMode: 'decimal', autocomplete: 'off', spellcheck: false, size });
  input.setAttribute('aria-label', label);
  return input;
}

/** The answer area of one exercise kind: its fields in reading order and what they hold. */
function answerArea(ex: Exercise, id: string): { area: HTMLElement; fields: HTMLInputElement[]; typed(): TypedAnswer | null } {
  switch (ex.kind) {
    case 'number': {
      const input = field(ex.label, 8);
      input.removeAttribute('aria-label');     // the label element names it
      const label = el('label', 'exercise-number');
      label.append(`${ex.label} = `, input, ex.unit ? ` ${ex.unit}` : '');
      return { area: label, fields: [input], typed: () => input.value };
    }
    case 'vector': {
      const fields = ex.components.map((c) => field(c));
      const area = el('div', 'exercise-vector');
      area.setAttribute('role', 'group');
      area.setAttribute('aria-label', `Vektor ${ex.label}`);
      area.append(`${ex.label} = (`);
      fields.forEach((f, i) => area.append(...(i > 0 ? ['; '] : []), f));
      area.append(')');
      return { area, fields, typed: () => fields.map((f) => f.value) };
    }
    case 'matrix': {
      const table = el('table', 'exercise-matrix');
      table.setAttribute('aria-label', `Matrix ${ex.label}`);
      const fields: HTMLInputElement[] = [];
      const body = el('tbody');
      for (let i = 0; i < ex.rows; i++) {
        const tr = el('tr');
        for (let j = 0; j < ex.cols; j++) {
          const f = field(`${ex.label}, Zeile ${i + 1}, Spalte ${j + 1}`, 4);
          fields.push(f);
          const td = el('td');
          td.append(f);
          tr.append(td);
        }
        body.append(tr);
      }
      table.append(body);
      const area = el('div', 'exercise-matrix-area');
      area.append(el('span', 'demo-matrix-name', ex.label), el('span', 'demo-matrix-eq', '='), table);
      const rows = (): string[][] => Array.from({ length: ex.rows }, (_, i) => fields.slice(i * ex.cols, (i + 1) * ex.cols).map((f) => f.value));
      return { area, fields, typed: rows };
    }
    case 'choice': {
      const set = el('fieldset', 'exercise-choice');
      set.append(el('legend', undefined, 'Ihre Vorhersage'));
      const radios = ex.options.map((o) => {
        const radio = el('input');
        Object.assign(radio, { type: 'radio', name: `${id}-wahl`, value: o.value });
        const label = el('label');
        label.append(radio, ` ${o.label}`);
        set.append(label);
        return radio;
      });
      return { area: set, fields: [], typed: () => radios.find((r) => r.checked)?.value ?? '' };
    }
    case 'figure': {
      const note = el('p', 'exercise-figure-note');
      const number = document.getElementById(ex.figure)?.querySelector('.fig-nr')?.textContent?.trim();
      const link = el('a', undefined, number ?? 'der Abbildung');
      link.href = `#${ex.figure}`;
      note.append('Stellen Sie Ihre Antwort in ', link, ' ein und prüfen Sie dann.');
      return {
        area: note,
        fields: [],
        typed: () => {
          const figure = document.getElementById(ex.figure);
          return (figure && figureState(figure)) ?? null;
        },
      };
    }
  }
}

function solutionLines(lines: readonly SolutionLine[]): HTMLElement[] {
  return lines.map((line) => {
    if (typeof line === 'string') return el('p', undefined, line);
    const view = new MatrixView(line.name, line.decimals ?? 2);
    view.set(line.matrix);
    return view.element;
  });
}

/** Builds the form of exercise `ex` in its aside. `solved`: solved on an earlier visit. */
export function mountExercise(aside: HTMLElement, name: string, ex: Exercise): void {
  const id = aside.id || `aufgabe-${name.replace(/\W+/g, '-')}`;
  const form = el('form', 'exercise-form');
  form.noValidate = true;
  const { area, fields, typed } = answerArea(ex, id);
  const submit = el('button', 'demo-button exercise-check', 'Prüfen');
  submit.type = 'submit';
  const hintButton = button('Tipp');
  const solutionButton = button('Lösung zeigen');
  solutionButton.hidden = true;
  const actions = el('div', 'exercise-actions');
  actions.append(submit, hintButton, solutionButton);
  const feedback = el('p', 'exercise-feedback');
  feedback.setAttribute('role', 'status');
  const hints = el('ol', 'exercise-hints');
  hints.setAttribute('aria-live', 'polite');     // a new hint is read out; the verdict stays
  hints.setAttribute('aria-label', 'Tipps');
  hints.hidden = true;
  const solution = el('div', 'exercise-solution');
  solution.hidden = true;
  const solutionTitle = el('p', 'exercise-solution-title', 'Lösung');
  solution.setAttribute('role', 'region');
  solutionTitle.id = `${id}-loesung`;
  solution.setAttribute('aria-labelledby', solutionTitle.id);
  form.append(area, actions, feedback, hints, solution);
  aside.append(form);
  aside.dataset.exerciseReady = 'true';

  let shownHints = 0;
  const showSolution = (): void => {
    if (!solution.hidden) return;
    solution.replaceChildren(solutionTitle, ...solutionLines(ex.solution()));
    solution.hidden = false;
    solutionButton.hidden = true;
  };
  const updateHintButton = (): void => {
    hintButton.hidden = shownHints >= ex.hints.length;
    hintButton.textContent = shownHints === 0 ? 'Tipp' : 'Noch ein Tipp';
  };
  updateHintButton();
  hintButton.addEventListener('click', () => {
    const hint = ex.hints[shownHints];
    if (hint === undefined) return;
    hints.append(el('li', undefined, hint));
    hints.hidden = false;
    shownHints++;
    updateHintButton();
  });
  solutionButton.addEventListener('click', showSolution);
  form.addEventListener('submit', (e) => {
    e.preventDefault();
    let verdict: TypedVerdict;
    try {
      const answer = typed();
      verdict = answer === null
        ? { status: 'invalid', text: 'Die Abbildung ist noch nicht bereit; scrollen Sie zu ihr und versuchen Sie es gleich noch einmal.' }
        : checkTyped(ex, answer);
    } catch (error) {
      console.error(error);
      verdict = { status: 'invalid', text: `Diese Aufgabe lässt sich gerade nicht prüfen: ${error instanceof Error ? error.message : String(error)}` };
    }
    feedback.dataset.status = verdict.status;
    fields.forEach((f, i) => {
      if (verdict.status === 'invalid' && verdict.field === i) f.setAttribute('aria-invalid', 'true');
      else f.removeAttribute('aria-invalid');
    });
    if (verdict.status === 'invalid') {
      feedback.textContent = verdict.text;
      if (verdict.field !== undefined) fields[verdict.field]?.focus();
      return;
    }
    if (verdict.status === 'wrong') {
      feedback.textContent = `Noch nicht richtig. ${verdict.hint}`;
      solutionButton.hidden = !solution.hidden;
      return;
    }
    feedback.textContent = `Richtig!${verdict.text ? ` ${verdict.text}` : ''}`;
    showSolution();
    markSolved(aside, name, ex);
  });
  if (aside.dataset.solved === 'true') {
    feedback.textContent = 'Auf diesem Gerät schon gelöst.';
    feedback.dataset.status = 'solved-before';
    tellFigure(name, ex);
  }
}

function markSolved(aside: HTMLElement, name: string, ex: Exercise): void {
  const first = aside.dataset.solved !== 'true';
  aside.dataset.solved = 'true';
  if (first) aside.dispatchEvent(new CustomEvent(exerciseSolvedEvent, { bubbles: true, detail: name }));
  tellFigure(name, ex);
}

function tellFigure(name: string, ex: Exercise): void {
  const figure = ex.figure ? document.getElementById(ex.figure) : null;
  if (!figure) return;
  figure.dataset.exerciseSolved = 'true';
  figure.dispatchEvent(new CustomEvent(exerciseSolvedEvent, { detail: name }));
}

/**
 * Mounts every `aside[data-exercise="<chapter>/<name>"]` under `root` once the page has painted
 * (a form is quick to build; the chapter's exercises module is loaded once). An unknown name shows
 * a visible message in the aside.
 */
export function mountExercises(root: ParentNode, loaders: Readonly<Record<string, () => Promise<ExerciseModule>>>): Promise<void> {
  const asides = [...root.querySelectorAll<HTMLElement>('aside[data-exercise]')].filter((a) => !a.dataset.exerciseReady);
  const byChapter = new Map<string, HTMLElement[]>();
  for (const aside of asides) {
    const chapter = aside.dataset.exercise!.split('/')[0]!;
    byChapter.set(chapter, [...(byChapter.get(chapter) ?? []), aside]);
  }
  const failed = (aside: HTMLElement, text: string): void => {
    const p = el('p', 'exercise-error', text);
    p.setAttribute('role', 'alert');
    aside.append(p);
  };
  return Promise.all([...byChapter].map(async ([chapter, list]) => {
    const load = loaders[chapter];
    let module: ExerciseModule | undefined;
    try {
      module = load ? await load() : undefined;
    } catch (error) {
      console.error(error);
    }
    for (const aside of list) {
      const name = aside.dataset.exercise!;
      const ex = module?.exercises[name.slice(chapter.length + 1)];
      if (ex) mountExercise(aside, name, ex);
      else {
        console.error(`mountExercises: unknown exercise '${name}'`);
        failed(aside, `Diese Aufgabe („${name}“) konnte nicht geladen werden.`);
      }
    }
  })).then(() => undefined);
}
