// Formulas at build time: `$…$` inline and `$$…$$` display math in a page text become MathML
// (by Temml), which all three browser engines lay out natively in the Latin Modern Math font
// (src/site/fonts). One <math> element is what the reader sees and what a screen reader reads:
// a tenth of the size of KaTeX's HTML rendering beside its MathML, and no script runs for it.
import temml from 'temml';
import { decodeEntities, escapeHtml, lineOf, SiteBuildError } from './html.ts';

/** Macros available in every formula of the site. */
export const mathMacros: Readonly<Record<string, string>> = {
  '\\R': '\\mathbb{R}',
  '\\vv': '\\vec{#1}',
};

export interface Equation {
  /** The tag as written in `\tag{…}`, e.g. '1.3'. */
  readonly tag: string;
  /** The anchor id, e.g. 'eq-1-3'. */
  readonly id: string;
}

export interface MathResult {
  readonly html: string;
  readonly equations: Equation[];
}

/** The anchor id of an equation tag: '1.3' -> 'eq-1-3'. */
export function equationId(tag: string): string {
  return `eq-${tag.replace(/[^A-Za-z0-9]+/g, '-')}`;
}

// Regions in which `$` is not a math delimiter: comments, pre, code, script, style, and tags
// themselves (attribute values). Tags are matched quote-aware so `>` inside a value is fine.
const skipRe = /<!--[\s\S]*?-->|<(pre|code|script|style)\b[\s\S]*?<\/\1\s*>|<[A-Za-z/!](?:[^>"']|"[^"]*"|'[^']*')*>/g;

/**
 * Typeset every formula of an HTML fragment. A literal dollar sign is written `\$` (outside a
 * formula; inside a formula `\$` is Temml's own dollar). A broken formula throws, naming the
 * file, the line and the formula.
 */
export function renderMath(html: string, file: string): MathResult {
  const equations: Equation[] = [];
  let out = '';
  let last = 0;
  for (const m of html.matchAll(skipRe)) {
    out += renderText(html, last, m.index, file, equations) + m[0];
    last = m.index + m[0].length;
  }
  out += renderText(html, last, html.length, file, equations);
  return { html: out, equations };
}

function renderText(html: string, start: number, end: number, file: string, equations: Equation[]): string {
  let out = '';
  let i = start;
  let textStart = start;
  while (i < end) {
    const ch = html[i];
    if (ch === '\\' && html[i + 1] === '$') {
      out += html.slice(textStart, i) + '$';
      i += 2;
      textStart = i;
      continue;
    }
    if (ch !== '$') { i++; continue; }
    const display = html[i + 1] === '$';
    const open = display ? 2 : 1;
    const close = findClose(html, i + open, end, display);
    if (close < 0) {
      throw new SiteBuildError(file, lineOf(html, i), `formula opened with ${display ? '$$' : '$'} is not closed (a literal dollar is written \\$; math cannot span tags): ${snippet(html, i, end)}`);
    }
    const tex = decodeEntities(html.slice(i + open, close));
    let rendered = typeset(tex, display, file, lineOf(html, i), equations);
    const after = close + open;
    // Punctuation right after inline math goes into the formula's last piece, so that it stays on
    // the formula's (last) line even where the formula breaks.
    const punct = display ? '' : (/^[.,;:!?)]+/.exec(html.slice(after, Math.min(end, after + 4)))?.[0] ?? '');
    if (punct !== '') rendered = rendered.replace(/(<\/mrow>)?<\/math>$/, `<mtext>${punct}</mtext>$1</math>`);
    out += html.slice(textStart, i) + rendered;
    i = after + punct.length;
    textStart = i;
  }
  return out + html.slice(textStart, end);
}

/** Offset of the closing delimiter, skipping `\$` and `\\`; -1 if there is none. */
function findClose(html: string, from: number, end: number, display: boolean): number {
  for (let j = from; j < end; j++) {
    const ch = html[j];
    if (ch === '\\') { j++; continue; }
    if (ch !== '$') continue;
    if (!display) return j;
    if (html[j + 1] === '$') return j;
    return -1; // a single $ inside display math
  }
  return -1;
}

function typeset(tex: string, display: boolean, file: string, line: number, equations: Equation[]): string {
  if (tex.trim() === '') throw new SiteBuildError(file, line, 'empty formula');
  const tagged = display ? /\\tag\s*\{([^}]*)\}/.exec(tex) : null;
  // The number is set beside the formula by the page, not inside it: centred formula, number at the margin, in every engine.
  const body = tagged ? tex.slice(0, tagged.index) + tex.slice(tagged.index + tagged[0].length) : tex;
  let rendered: string;
  try {
    // wrap 'tex': inline math may break after a top-level relation or operator, as in TeX
    rendered = temml.renderToString(body, { displayMode: display, wrap: 'tex', throwOnError: true, macros: { ...mathMacros } });
  } catch (err) {
    const reason = err instanceof Error ? err.message : String(err);
    throw new SiteBuildError(file, line, `cannot typeset ${display ? '$$' : '$'}${tex.trim()}${display ? '$$' : '$'}: ${reason.trim()}`);
  }
  if (!display) return rendered;
  if (!tagged) return `<span class="equation">${rendered}</span>`;
  const eq: Equation = { tag: tagged[1]!.trim(), id: equationId(tagged[1]!.trim()) };
  if (eq.tag === '') throw new SiteBuildError(file, line, 'empty \\tag{}');
  if (/\\tag\b/.test(body)) throw new SiteBuildError(file, line, `a formula has one \\tag, this one more: ${snippet(tex, 0, tex.length)}`);
  if (equations.some((e) => e.id === eq.id)) throw new SiteBuildError(file, line, `equation (${eq.tag}) is tagged twice`);
  equations.push(eq);
  return `<span class="equation tagged" id="${eq.id}">${rendered}<span class="eq-tag">(${escapeHtml(eq.tag)})</span></span>`;
}

function snippet(html: string, at: number, end: number): string {
  return JSON.stringify(html.slice(at, Math.min(end, at + 60)));
}
