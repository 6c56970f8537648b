// The cut-down math font (src/site/fonts, made by scripts/math-font.mts) must draw every
// character of every formula on the site; a character it lacks would fall back to another font.
import { readFileSync } from 'node:fs';
import * as fontkit from 'fontkit';
import { describe, expect, it } from 'vitest';
import { mathCodePoints, mathItalic, siteMathCodePoints } from '../../../src/site/build/math-font.ts';
import { renderMath } from '../../../src/site/build/math.ts';
import { loadSite } from '../../../src/site/build/site.ts';

const font = fontkit.create(readFileSync('src/site/fonts/latinmodern-math.woff2')) as fontkit.Font;
const hex = (cp: number) => `U+${cp.toString(16).toUpperCase().padStart(4, '0')} ${String.fromCodePoint(cp)}`;

describe('math font', () => {
  it('has a glyph for every character of every formula of the site', () => {
    // Only the formulas count here: no figure's place is needed, so no demo module is loaded.
    const site = loadSite({ root: process.cwd(), missingDemo: 'omit', warn: () => {}, demoAspects: new Map() });
    const points = siteMathCodePoints(site, readFileSync('src/chapters/literatur.html', 'utf8'));
    expect(points.size).toBeGreaterThan(150);
    const missing = [...points].filter((cp) => !font.hasGlyphForCodePoint(cp)).map(hex);
    expect(missing, 'run `npx tsx scripts/math-font.mts` to cut the font for these').toEqual([]);
  });

  it('is cut to what the book uses, and keeps the MATH table that stretches brackets and arrows', () => {
    expect(font.hasGlyphForCodePoint(0x1d504), 'Fraktur A, which no formula uses').toBe(false);
    expect((font as unknown as { directory: { tables: Record<string, unknown> } }).directory.tables).toHaveProperty('MATH');
  });

  it('collects the characters a formula shows, with the italic a single letter is drawn in', () => {
    const points = mathCodePoints(renderMath('$\\vec{x} + \\mathbf{M}_{ij} \\le \\alpha$', 'f').html);
    const shown = [...points].map((cp) => String.fromCodePoint(cp)).sort().join('');
    for (const ch of ['x', '𝑥', '→', '+', '𝐌', '𝑖', '𝑗', '≤', 'α', '𝛼']) expect(shown).toContain(ch);
    expect(mathItalic('h')).toBe(0x210e);
    expect(mathItalic('A')).toBe(0x1d434);
    expect(mathItalic('1')).toBe(0x31);
  });
});
