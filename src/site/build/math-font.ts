// Which characters the math font must draw: every character of a typeset formula, plus the
// italic form MathML Core gives a single-letter <mi> (text-transform: math-auto). The font in
// src/site/fonts is cut down to these (scripts/math-font.mts); a unit test checks it still covers them.
import { escapeHtml } from './html.ts';
import { renderMath } from './math.ts';
import type { Site } from './site.ts';

const tokenRe = /<(mi|mo|mn|mtext|ms)\b([^>]*)>([^<]*)</g;

export function mathCodePoints(html: string): Set<number> {
  const points = new Set<number>();
  for (const m of html.matchAll(tokenRe)) {
    const text = decodeText(m[3]!);
    for (const ch of text) points.add(ch.codePointAt(0)!);
    const chars = [...text];
    if (m[1] === 'mi' && chars.length === 1 && !/mathvariant="normal"/.test(m[2]!)) points.add(mathItalic(chars[0]!));
  }
  return points;
}

/** The code points of every formula on the site: chapters (with their TOC), glossary, references, the Quelltext page. */
export function siteMathCodePoints(site: Site, references: string): Set<number> {
  const html = [
    ...site.chapters.map((c) => c.result.html),
    ...site.glossary.map((g) => renderMath(escapeHtml(g.definition), g.term).html),
    renderMath(references, 'literatur.html').html,
    site.quelltext?.html ?? '',
  ];
  const points = new Set<number>();
  for (const h of html) for (const p of mathCodePoints(h)) points.add(p);
  return points;
}

function decodeText(s: string): string {
  return s
    .replace(/&#x([0-9a-f]+);/gi, (_, hex: string) => String.fromCodePoint(parseInt(hex, 16)))
    .replace(/&#([0-9]+);/g, (_, dec: string) => String.fromCodePoint(Number(dec)))
    .replace(/&lt;/g, '<').replace(/&gt;/g, '>').replace(/&quot;/g, '"').replace(/&nbsp;/g, '\u00a0').replace(/&amp;/g, '&');
}

/** MathML Core's math-auto transform of one letter: Latin and Greek to Mathematical Italic. */
export function mathItalic(ch: string): number {
  const cp = ch.codePointAt(0)!;
  if (ch === 'h') return 0x210e; // the italic h has its place in Letterlike Symbols
  if (ch === 'ı') return 0x1d6a4;
  if (ch === 'ȷ') return 0x1d6a5;
  if (cp >= 0x61 && cp <= 0x7a) return 0x1d44e + cp - 0x61;
  if (cp >= 0x41 && cp <= 0x5a) return 0x1d434 + cp - 0x41;
  if (cp >= 0x3b1 && cp <= 0x3c9) return 0x1d6fc + cp - 0x3b1;
  if (cp >= 0x391 && cp <= 0x3a9) return 0x1d6e2 + cp - 0x391;
  return cp;
}
