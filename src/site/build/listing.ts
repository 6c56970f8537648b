// Listings: a source file of the project (a shader the demos compile, a class of src/gl or src/math)
// shown in a page as it is, read at build time, highlighted, one element per line with an anchor.
// Used by the chapter texts (`<pre class="listing" data-listing="…">`, chapter.ts) and by the
// Quelltext page (quelltext.ts). The format is documented in src/site/README.md.
import { highlightLines, type Language } from './highlight.ts';

/**
 * The lines of a listing as `<pre><code>`: line n is `<span id="<prefix>-n">…</span>` (its number
 * is drawn by CSS, so it is neither selected nor copied with the code), a marked line has
 * `class="mark"`, and `anchors` puts empty named anchors (`<span id="…"></span>`) at the start of
 * lines. The text of the element is exactly `source`: the line breaks stand between the lines'
 * elements (which CSS sets as inline blocks, so a break inside one would add an empty line).
 */
export function listingCode(
  source: string,
  language: Language,
  idPrefix: string,
  marks: ReadonlySet<number> = new Set(),
  anchors: ReadonlyMap<number, readonly string[]> = new Map(),
): string {
  const lines = highlightLines(source, language);
  const body = lines.map((html, i) => {
    const n = i + 1;
    const named = (anchors.get(n) ?? []).map((id) => `<span id="${id}"></span>`).join('');
    return `<span id="${idPrefix}-${n}"${marks.has(n) ? ' class="mark"' : ''}>${named}${html}</span>`;
  }).join('\n') + (source.endsWith('\n') ? '\n' : '');
  // files of 100 lines and more get a wider gutter for their numbers
  const wide = lines.length >= 100 ? ' wide' : '';
  return `<pre><code class="language-${language}${wide}">${body}</code></pre>`;
}

/** The number of lines of a source as listingCode shows them. */
export function lineCount(source: string): number {
  if (source === '') return 1;
  const n = source.split('\n').length;
  return source.endsWith('\n') ? n - 1 : n;
}

/**
 * The lines of `data-mark="24-26 31"`: single lines and ranges, separated by spaces or commas.
 * Returns an error message for a malformed value or a line outside 1 … count.
 */
export function parseMarks(value: string, count: number): { lines: Set<number> } | { error: string } {
  const lines = new Set<number>();
  const parts = value.trim() === '' ? [] : value.trim().split(/[\s,]+/);
  for (const part of parts) {
    const m = /^(\d+)(?:-(\d+))?$/.exec(part);
    if (!m) return { error: `data-mark="${value}": "${part}" is neither a line (31) nor a range (24-26)` };
    const from = Number(m[1]);
    const to = m[2] === undefined ? from : Number(m[2]);
    if (to < from) return { error: `data-mark="${value}": the range ${part} runs backwards` };
    if (from < 1 || to > count) return { error: `data-mark="${value}": line ${from < 1 ? from : to} is outside the file (lines 1-${count})` };
    for (let n = from; n <= to; n++) lines.add(n);
  }
  return { lines };
}

/** Where a file of the project is served: `public/shaders/x.frag` at `shaders/x.frag`; undefined for files that are not. */
export function servedPath(file: string): string | undefined {
  return file.startsWith('public/') ? file.slice('public/'.length) : undefined;
}
