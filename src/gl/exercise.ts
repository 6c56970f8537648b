// Exercises checked in the page: what the reader answers (a number, a vector, a matrix, a choice
// among predictions, or the state of a live figure), how it is checked, the hints for the typical
// mistakes and the worked solution. Nothing here touches the DOM (exercise-view.ts does), so every
// checker runs in Node's unit tests. A chapter's exercises live in src/chapters/<ch>/exercises.ts;
// the text places each as <aside class="aufgabe" data-exercise="ch3/diagonale-inverse">. See README.md.
import { formatNumber } from './format';
import type { Matrix } from './matrix-panel';

/** Sent (bubbling) on an exercise's aside and on its figure when it is solved; detail: the exercise's name. */
export const exerciseSolvedEvent = 'exercise-solved';

/** The outcome of checking one answer. */
export type Verdict =
  | { readonly status: 'right'; readonly text?: string }
  | { readonly status: 'wrong'; readonly hint: string }
  /** Not an answer yet (a field empty or not a number): says what to fix; not counted as an attempt. */
  | { readonly status: 'invalid'; readonly text: string };

/** One line of a worked solution: text, or a matrix/vector shown as a table with its name. */
export type SolutionLine = string | { readonly name: string; readonly matrix: Matrix; readonly decimals?: number };

/** A figure's state as its link writes it: link key -> link text (link.ts), e.g. 'azimut' -> '30'. */
export type FigureState = ReadonlyMap<string, string>;

interface Common {
  /** Hints given one at a time on request, the general ones first. */
  readonly hints: readonly string[];
  /** The worked solution, computed with the project's math and the notes' numbers. */
  solution(): readonly SolutionLine[];
  /** The id of the figure the exercise belongs to: told when it is solved (exercise-view.ts). */
  readonly figure?: string;
}

export interface NumberExercise extends Common {
  readonly kind: 'number';
  /** The field's label, e.g. 'φ' or 'Azimut'. */
  readonly label: string;
  /** Shown after the field and taken off a typed answer ('°', 'm'). */
  readonly unit?: string;
  check(value: number): Verdict;
}

export interface VectorExercise extends Common {
  readonly kind: 'vector';
  /** The vector's name, e.g. 'x'. */
  readonly label: string;
  /** The components' names, e.g. ['x₁', 'x₂', 'x₃']. */
  readonly components: readonly string[];
  check(value: readonly number[]): Verdict;
}

export interface MatrixExercise extends Common {
  readonly kind: 'matrix';
  readonly label: string;
  readonly rows: number;
  readonly cols: number;
  check(value: Matrix): Verdict;
}

export interface ChoiceExercise extends Common {
  readonly kind: 'choice';
  /** The predictions to choose from, in order; `value` is what check gets. */
  readonly options: readonly { readonly value: string; readonly label: string }[];
  check(value: string): Verdict;
}

export interface FigureExercise extends Common {
  readonly kind: 'figure';
  /** The figure whose state is the answer. */
  readonly figure: string;
  /** Checks the figure's state as its link carries it (never its pixels). */
  check(state: FigureState): Verdict;
}

export type Exercise = NumberExercise | VectorExercise | MatrixExercise | ChoiceExercise | FigureExercise;

/** A typical wrong answer and what to say about it. */
export interface Mistake<T> {
  readonly value: T;
  readonly hint: string;
}

const right: Verdict = { status: 'right' };
const wrong = (hint: string): Verdict => ({ status: 'wrong', hint });

/**
 * Numbers are compared as rounded in the notes: `decimals` is how many decimals the notes give
 * (63,4° has one). A value is close at that many decimals when |typed − exact| ≤ half a unit of
 * that decimal (plus a hair for the last digit's rounding). Used for the known mistakes; an
 * answer must also get its further digits right (roundedRight).
 */
export function closeTo(typed: number, exact: number, decimals: number): boolean {
  return Math.abs(typed - exact) <= 0.5 * 10 ** -decimals * (1 + 1e-9) + 1e-12;
}

/**
 * The decimals a typed number is written with: 0.326 -> 3, 120 -> 0, 1e-3 -> 3. Trailing zeros
 * are not seen (0,50 is 0.5), a fraction has as many as a double holds.
 */
export function writtenDecimals(x: number): number {
  const [mantissa = '', exponent = '0'] = String(Math.abs(x)).split('e');
  return Math.max(0, (mantissa.split('.')[1]?.length ?? 0) - Number(exponent));
}

/**
 * A right answer is the exact value rounded to at least `decimals` decimals, and every digit it
 * writes beyond them is right too: with exact 0.3266 and 2 decimals, 0,33, 0,327 and 0,3266 are
 * right, 0,326 is not (at three decimals it is 0,327).
 */
export function roundedRight(typed: number, exact: number, decimals: number): boolean {
  return closeTo(typed, exact, Math.max(decimals, writtenDecimals(typed)));
}

export interface NumberCheck {
  /** The exact value, computed with the project's math. */
  readonly exact: number;
  /** Decimals the notes round to (see closeTo). */
  readonly decimals: number;
  /** Typical wrong values and their hints, checked in order. */
  readonly mistakes?: readonly Mistake<number>[];
  /** 'deg': the answer is an angle in degrees; an answer in radians gets its hint. */
  readonly angle?: 'deg';
  /** Hint when the answer matches nothing known. */
  readonly otherwise: string;
}

/** The usual checks of a number: right, too coarsely rounded, a known mistake, the sign, radians. */
export function checkNumber(typed: number, c: NumberCheck): Verdict {
  if (roundedRight(typed, c.exact, c.decimals)) return right;
  if (closeTo(typed, c.exact, c.decimals)) return wrong(wronglyRounded(c.decimals));
  for (const m of c.mistakes ?? []) if (closeTo(typed, m.value, c.decimals)) return wrong(m.hint);
  if (c.exact !== 0 && closeTo(-typed, c.exact, c.decimals)) return wrong('Das Vorzeichen stimmt nicht.');
  if (c.angle === 'deg' && closeTo(typed, (c.exact * Math.PI) / 180, Math.max(c.decimals, 2) + 1)) {
    return wrong('Das ist der Winkel im Bogenmass; gefragt ist er in Grad (mal 180°/π).');
  }
  if (closeTo(typed, c.exact, c.decimals - 1)) return wrong(almost(c.decimals));
  return wrong(c.otherwise);
}

/** An answer right at the asked decimals whose further digits are not (0,326 for 0,3266). */
function wronglyRounded(decimals: number): string {
  return `Auf ${decimalWords(decimals)} stimmt es, aber Sie schreiben mehr Stellen hin, und die letzte ist falsch gerundet. Runden Sie den ungerundeten Wert (ab 5 aufwärts) oder geben Sie nur ${decimalWords(decimals)} an.`;
}

/** An answer right only to one decimal fewer than the notes give. */
function almost(decimals: number): string {
  return `Fast, aber auf ${decimalWords(decimals)} gerundet stimmt es noch nicht. Rechnen Sie mit ungerundeten Zwischenergebnissen und runden Sie erst am Schluss.`;
}

function decimalWords(n: number): string {
  return n <= 0 ? 'ganze Zahlen' : n === 1 ? 'eine Nachkommastelle' : `${n} Nachkommastellen`;
}

export interface ListCheck<T> {
  /** The right answers (more than one where several are right, e.g. q and −q). */
  readonly accept: readonly T[];
  readonly decimals: number;
  readonly mistakes?: readonly Mistake<T>[];
  readonly otherwise: string;
}

const flat = (m: Matrix): number[] => m.flat();

function allClose(a: readonly number[], b: readonly number[], decimals: number): boolean {
  return a.length === b.length && a.every((x, i) => closeTo(x, b[i]!, decimals));
}

/** Every component a right rounding of its exact value (roundedRight). */
function allRoundedRight(typed: readonly number[], exact: readonly number[], decimals: number): boolean {
  return typed.length === exact.length && typed.every((x, i) => roundedRight(x, exact[i]!, decimals));
}

/** A vector: right when it is one of `accept` componentwise, each component rounded right (roundedRight); then wrongly rounded, known mistakes, its negative, right to one decimal fewer. */
export function checkVector(typed: readonly number[], c: ListCheck<readonly number[]>): Verdict {
  if (c.accept.some((v) => allRoundedRight(typed, v, c.decimals))) return right;
  if (c.accept.some((v) => allClose(typed, v, c.decimals))) return wrong(wronglyRounded(c.decimals));
  for (const m of c.mistakes ?? []) if (allClose(typed, m.value, c.decimals)) return wrong(m.hint);
  if (c.accept.some((v) => allClose(typed.map((x) => -x), v, c.decimals))) return wrong('Alle Vorzeichen sind vertauscht: Sie haben das Negative des gesuchten Vektors.');
  if (c.accept.some((v) => allClose(typed, v, c.decimals - 1))) return wrong(almost(c.decimals));
  const wrongAt = c.accept[0]!.map((x, i) => (closeTo(typed[i]!, x, c.decimals) ? -1 : i)).filter((i) => i >= 0);
  if (wrongAt.length === 1) return wrong(`${c.otherwise} (Nur die ${wrongAt[0]! + 1}. Komponente stimmt nicht.)`);
  return wrong(c.otherwise);
}

/** A matrix: right when it is one of `accept`, each element rounded right; then wrongly rounded, known mistakes, the transpose of a right one, right to one decimal fewer. */
export function checkMatrix(typed: Matrix, c: ListCheck<Matrix>): Verdict {
  if (c.accept.some((m) => allRoundedRight(flat(typed), flat(m), c.decimals))) return right;
  if (c.accept.some((m) => allClose(flat(typed), flat(m), c.decimals))) return wrong(wronglyRounded(c.decimals));
  for (const m of c.mistakes ?? []) if (allClose(flat(typed), flat(m.value), c.decimals)) return wrong(m.hint);
  const transposed = (m: Matrix): number[][] => m[0]!.map((_, j) => m.map((row) => row[j]!));
  if (c.accept.some((m) => allClose(flat(typed), flat(transposed(m)), c.decimals))) {
    return wrong('Zeilen und Spalten sind vertauscht: Sie haben die transponierte Matrix. Die Spalten sind die Bilder der Basisvektoren.');
  }
  if (c.accept.some((m) => allClose(flat(typed), flat(m), c.decimals - 1))) return wrong(almost(c.decimals));
  const wrongCells = c.accept[0]!.flatMap((row, i) => row.map((x, j) => (closeTo(typed[i]![j]!, x, c.decimals) ? null : `(${i + 1}, ${j + 1})`))).filter((x) => x !== null);
  if (wrongCells.length <= 2) return wrong(`${c.otherwise} (Es fehlt noch an ${wrongCells.length === 1 ? 'dem Element' : 'den Elementen'} ${wrongCells.join(' und ')}.)`);
  return wrong(c.otherwise);
}

/** A choice: the option's own feedback; `rightValue` is right. */
export function checkChoice(value: string, rightValue: string, feedback: Readonly<Record<string, string>>): Verdict {
  if (value === rightValue) return feedback[value] ? { status: 'right', text: feedback[value] } : right;
  return wrong(feedback[value] ?? 'Diese Vorhersage trifft nicht zu.');
}

/** A number of a figure's state (its link text); throws when the figure carries no such number (a defect of the exercise). */
export function stateNumber(state: FigureState, key: string): number {
  const n = Number(state.get(key) ?? NaN);
  if (!Number.isFinite(n)) throw new Error(`exercise: the figure has no number '${key}' (it has ${[...state.keys()].join(', ')})`);
  return n;
}

/** A number with the decimals the notes use, German style, for hints and solutions. */
export function show(value: number, decimals = 2): string {
  return formatNumber(value, decimals);
}

const decimal = /^[-+]?(\d+\.?\d*|\.\d+)(e[-+]?\d+)?$/i;

/**
 * Typed text to a number as the exercises read it: "63,4", "63.4", "−2", "63,4°" (the unit taken
 * off), a fraction "1/4" or "-3/2"; null for anything else.
 */
export function readNumber(typed: string, unit?: string): number | null {
  let t = typed.trim();
  if (unit && t.endsWith(unit)) t = t.slice(0, -unit.length).trim();
  t = t.replace(/[−–]/g, '-').replace(/,/g, '.').replace(/\s+/g, '');
  const parts = t.split('/');
  if (parts.length > 2 || !parts.every((p) => decimal.test(p))) return null;
  const v = parts.length === 2 ? Number(parts[0]) / Number(parts[1]) : Number(parts[0]);
  return Number.isFinite(v) ? v : null;
}

/** What the reader typed or chose, by kind: a number's text, a vector's or matrix's field texts, a choice, a figure's state. */
export type TypedAnswer = string | readonly string[] | readonly (readonly string[])[] | FigureState;

/** The verdict on a typed answer, and which field (index in reading order) could not be read. */
export type TypedVerdict = Verdict & { readonly field?: number };

const invalidField = (text: string, field: number): TypedVerdict => ({ status: 'invalid', text, field });

/**
 * Reads what the reader typed as the exercise's kind asks and checks it: the one way the page
 * (exercise-view.ts) and the unit tests check an answer. Empty or unreadable fields are
 * 'invalid' with the field's index and a message naming it.
 */
export function checkTyped(ex: Exercise, typed: TypedAnswer): TypedVerdict {
  const readAll = (texts: readonly string[], names: (i: number) => string): number[] | TypedVerdict => {
    const values: number[] = [];
    for (const [i, text] of texts.entries()) {
      if (text.trim() === '') return invalidField(`Das Feld ${names(i)} ist noch leer.`, i);
      const v = readNumber(text);
      if (v === null) return invalidField(`«${text.trim()}» im Feld ${names(i)} ist keine Zahl. Schreiben Sie zum Beispiel 0,5 oder 1/2.`, i);
      values.push(v);
    }
    return values;
  };
  switch (ex.kind) {
    case 'number': {
      const text = String(typed);
      if (text.trim() === '') return invalidField(`Geben Sie zuerst ${ex.label} ein.`, 0);
      const v = readNumber(text, ex.unit);
      if (v === null) return invalidField(`«${text.trim()}» ist keine Zahl. Schreiben Sie zum Beispiel 45,2${ex.unit ? ` (in ${ex.unit})` : ''}.`, 0);
      return ex.check(v);
    }
    case 'vector': {
      const texts = typed as readonly string[];
      if (texts.length !== ex.components.length) throw new Error(`checkTyped: ${ex.label} has ${ex.components.length} components, got ${texts.length}`);
      const v = readAll(texts, (i) => ex.components[i]!);
      return Array.isArray(v) ? ex.check(v) : v as TypedVerdict;
    }
    case 'matrix': {
      const rows = typed as readonly (readonly string[])[];
      if (rows.length !== ex.rows || rows.some((r) => r.length !== ex.cols)) throw new Error(`checkTyped: ${ex.label} is ${ex.rows} x ${ex.cols}`);
      const v = readAll(rows.flat(), (i) => `${ex.label}, Zeile ${Math.floor(i / ex.cols) + 1}, Spalte ${(i % ex.cols) + 1}`);
      if (!Array.isArray(v)) return v as TypedVerdict;
      return ex.check(Array.from({ length: ex.rows }, (_, i) => v.slice(i * ex.cols, (i + 1) * ex.cols)));
    }
    case 'choice': {
      const value = String(typed);
      if (!ex.options.some((o) => o.value === value)) return invalidField('Wählen Sie zuerst eine Vorhersage.', 0);
      return ex.check(value);
    }
    case 'figure':
      return ex.check(typed as FigureState);
  }
}
