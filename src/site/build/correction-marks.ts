// The places where the book deliberately differs from the lecture notes, as the chapter texts
// mark them: an Erratum box, or for a plain misprint an empty marker in the text.
//
//   <aside class="erratum" id="erratum-glviewport" data-notes="…" data-fix="…"><p>why…</p></aside>
//   <span class="korrektur" id="korrektur-doppeltes-gleich" data-notes="…" data-fix="…" data-why="…"></span>
//
// data-notes is what the notes have, data-fix what is right (both may contain `$…$` and code in
// backticks); a box's
// reason is its text, a marker's its data-why. The page "Korrekturen zum Skript" (corrections.ts)
// is built from these marks alone, so it and the places can never disagree.
import { formatAttributes } from './html.ts';

export interface CorrectionMark {
  /** 'erratum': a box in the text; 'list': only a line on the corrections page (a misprint). */
  readonly kind: 'erratum' | 'list';
  /** Its anchor in the chapter page, e.g. 'erratum-glviewport'. */
  readonly id: string;
  /** The innermost section it stands in, e.g. '1.8'; undefined in a chapter's opening. */
  readonly sectionNr: string | undefined;
  /** What the notes have (may contain `$…$`). */
  readonly notes: string;
  /** What is right (may contain `$…$`). */
  readonly fix: string;
  /** A marker's reason (may contain `$…$`); a box gives its reason as its text. */
  readonly why: string | undefined;
}

/** The marker element in a text: `<span class="korrektur" …></span>`, empty. */
export const correctionMarkerPattern = `<span\\b(?=[^>]*\\sclass="korrektur")((?:[^>"']|"[^"]*"|'[^']*')*)>\\s*<\\/span\\s*>`;

/**
 * Reads one mark from its element's attributes: the mark, and the element's start tag as the page
 * shows it (without the data attributes, which only the corrections page uses); or what is wrong.
 */
export function readCorrectionMark(kind: CorrectionMark['kind'], attrs: Map<string, string>, sectionNr: string | undefined):
  { mark: CorrectionMark; tag: string } | { error: string } {
  const what = kind === 'erratum' ? '<aside class="erratum">' : '<span class="korrektur">';
  const prefix = kind === 'erratum' ? 'erratum' : 'korrektur';
  const id = attrs.get('id');
  if (id === undefined) return { error: `${what} without id (${prefix}-…)` };
  if (!new RegExp(`^${prefix}-[a-z0-9-]+$`).test(id)) return { error: `${what} id "${id}" must look like ${prefix}-glviewport` };
  const field = (name: string): string | undefined => attrs.get(name)?.trim() || undefined;
  const notes = field('data-notes');
  const fix = field('data-fix');
  const why = field('data-why');
  if (notes === undefined) return { error: `${id}: data-notes (what the notes have) is missing` };
  if (fix === undefined) return { error: `${id}: data-fix (what is right) is missing` };
  if (kind === 'list' && why === undefined) return { error: `${id}: data-why (why it is right) is missing` };
  if (kind === 'erratum' && why !== undefined) return { error: `${id}: an Erratum box gives its reason as its text, not in data-why` };
  const shown = new Map([...attrs].filter(([name]) => !['data-notes', 'data-fix', 'data-why'].includes(name)));
  const tag = kind === 'erratum' ? `<aside${formatAttributes(shown)}>` : `<span${formatAttributes(shown)}></span>`;
  return { mark: { kind, id, sectionNr, notes, fix, why }, tag };
}
