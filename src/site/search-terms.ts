// The words of the search, the same at build time (tests) and in the reader's browser: German
// Snowball stems, plus the Latin and Greek plurals the stemmer cannot know ("Matrizen" and
// "Matrix" both become "matrix"), and the snippet around the first hit. No DOM here.
import { stemmer } from '@orama/stemmers/german';

/** Words too common to find anything (they are dropped from the index and from the query). */
const stopWords = new Set((
  'der die das den dem des ein eine einer eines einem einen und oder ist sind wird werden'
  + ' mit von zu zum zur im in an am auf aus bei für als auch so es sich nicht nur wie wir man'
  + ' dass wenn dann hier sie er ihr ihre sein seine diese dieser dieses'
).split(' '));

// Endings of stems whose plural the stemmer leaves different from the singular, with the
// stem of the singular: Matrizen, Drehmatrizen; Indizes; Vertices; Basen, Ortsbasen.
const irregular: readonly (readonly [ending: string, singular: string])[] = [
  ['matriz', 'matrix'], ['indiz', 'index'], ['vertic', 'vertex'], ['bas', 'basis'],
];

/** The word as the index keeps it, or null for a word not worth finding. */
export function searchTerm(word: string): string | null {
  const lower = word.toLowerCase().replace(/ß/g, 'ss');
  if (lower.length < 2 || stopWords.has(lower)) return null;
  if (/^\d+$/.test(lower)) return lower;
  const stem = stemmer(lower);
  for (const [ending, singular] of irregular) {
    if (stem.endsWith(ending)) return stem.slice(0, stem.length - ending.length) + singular;
  }
  return stem;
}

/** An inline formula's text stands between these two characters: shown in a snippet, not indexed. */
export const formulaStart = '\ue000';
export const formulaEnd = '\ue001';
const formulaPattern = /\ue000[^\ue001]*\ue001/g;
/** Inside a formula's text, a script that Unicode cannot write (x_left) stands between these: the dialog sets it as <sup> or <sub>. */
export const supStart = '\ue002';
export const supEnd = '\ue003';
export const subStart = '\ue004';
export const subEnd = '\ue005';

/** Letters and digits make a word; "2.1" is kept whole, so section numbers can be searched. */
const wordPattern = /\d+(?:\.\d+)+|[\p{L}\p{N}]+/gu;

/** The words of a text, for the index. */
export function searchWords(text: string): string[] {
  return text.replace(formulaPattern, ' ').match(wordPattern) ?? [];
}

/** A piece of a snippet: plain text, a hit to be marked, or an inline formula's text. */
export interface SnippetPart {
  readonly text: string;
  readonly kind: 'text' | 'hit' | 'formula';
}

/**
 * The part of `text` around its first word whose term is one of `terms` (about `length`
 * characters, cut at spaces and never inside a formula, with "…" where it was cut), as parts.
 * Without a hit: the beginning of the text.
 */
export function snippet(text: string, terms: ReadonlySet<string>, length = 180): SnippetPart[] {
  // the same positions, with the formulas blanked out: their letters are no words
  const prose = text.replace(formulaPattern, (f) => ' '.repeat(f.length));
  const words = [...prose.matchAll(wordPattern)];
  const isHit = (w: string): boolean => {
    const t = searchTerm(w);
    return t !== null && terms.has(t);
  };
  const first = words.find((m) => isHit(m[0]));
  let start = first ? Math.max(0, first.index! - Math.floor(length / 3)) : 0;
  let end = Math.min(text.length, start + length);
  if (start > 0) {
    const space = prose.indexOf(' ', start);
    if (space >= 0 && space < (first?.index ?? end)) start = space + 1;
  }
  if (end < text.length) {
    const space = prose.lastIndexOf(' ', end);
    if (space > start) end = space;
  }
  const opened = text.lastIndexOf(formulaStart, start);
  if (opened >= 0 && text.lastIndexOf(formulaEnd, start) < opened) start = opened;
  const openedAtEnd = text.lastIndexOf(formulaStart, end);
  if (openedAtEnd >= 0 && text.lastIndexOf(formulaEnd, end - 1) < openedAtEnd) end = text.indexOf(formulaEnd, end) + 1 || text.length;

  const parts: SnippetPart[] = [];
  const push = (piece: string, kind: SnippetPart['kind']): void => {
    if (piece.length === 0) return;
    const last = parts[parts.length - 1];
    if (last && last.kind === kind) parts[parts.length - 1] = { text: last.text + piece, kind };
    else parts.push({ text: piece, kind });
  };
  const pushPlain = (piece: string): void => {
    for (const [i, bit] of piece.split(/[\ue000\ue001]/).entries()) push(bit, i % 2 === 1 ? 'formula' : 'text');
  };
  if (start > 0) push('… ', 'text');
  let at = start;
  for (const m of words) {
    const from = m.index!;
    const to = from + m[0].length;
    if (from < start || to > end || !isHit(m[0])) continue;
    pushPlain(text.slice(at, from));
    push(m[0], 'hit');
    at = to;
  }
  pushPlain(text.slice(at, end));
  if (end < text.length) push(' …', 'text');
  return parts;
}
