// What a reader might type into each exercise, right and wrong, for the unit tests (through
// checkTyped, the page's own reading of an answer) and the e2e test (typed into the page). One
// file per chapter, tests/exercises/chN.answers.ts, exporting `answers`.
//
// The inputs are typed by hand, as a reader would; the expected values are never here: each
// exercise computes its own with the project's math.

/** A typed answer: a number's text; a vector's component texts; a matrix's rows of texts; a choice's value; a figure's link query. */
export type TypedInput = string | readonly string[] | readonly (readonly string[])[] | { readonly figure: string };

export interface ExerciseAnswers {
  /** Every accepted form: rounded like the notes, with comma and with point, equivalent forms (q and −q). */
  readonly right: readonly TypedInput[];
  /** Typical wrong answers with a word of the hint each must earn (checked as a substring). */
  readonly wrong: readonly { readonly input: TypedInput; readonly hint: string }[];
  /** A figure kind: the figure's whole state at the start (link key -> text), which a query changes (stateOf). */
  readonly initial?: Readonly<Record<string, string>>;
}

export type ChapterAnswers = Readonly<Record<string, ExerciseAnswers>>;

/** The figure state a link query sets: `?fig-x.azimut=30&fig-x.elevation=10` -> azimut -> 30, … (for figure kinds in unit tests). */
export function stateOf(query: string, figure: string, initial: Readonly<Record<string, string>>): Map<string, string> {
  const state = new Map(Object.entries(initial));
  for (const [name, value] of new URLSearchParams(query)) {
    if (name.startsWith(`${figure}.`)) state.set(name.slice(figure.length + 1), value);
  }
  return state;
}
