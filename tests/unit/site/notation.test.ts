// One notation for the whole book (its foreword on the start page): the decimal comma, numbers
// in a bracket separated by semicolons, and one term for each thing. Checked on the pages as
// built, prose and formulas alike; code, listings and the figures' source are left as they are.
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { describe, expect, it } from 'vitest';
import type { Exercise } from '../../../src/gl/exercise';
import { correctionsPage } from '../../../src/site/build/corrections.ts';
import { loadDemoAspects } from '../../../src/site/build/headers.ts';
import { decodeEntities } from '../../../src/site/build/html.ts';
import { readShell, renderPage } from '../../../src/site/build/shell.ts';
import { loadSite } from '../../../src/site/build/site.ts';

const root = resolve(__dirname, '../../..');
const site = loadSite({ root, missingDemo: 'error', warn: () => {}, demoAspects: await loadDemoAspects(root) });
const built = (file: string): string => renderPage(readShell(readFileSync(resolve(root, file), 'utf8'), file), file, site);
const pages = [...site.chapters.map((ch) => ch.info.file), 'index.html', 'glossar.html', correctionsPage];
const html = new Map(pages.map((file) => [file, /<main\b[^>]*>([\s\S]*)<\/main>/.exec(built(file))![1]!]));

/** The reading text of a page: no code, no listings, no figure source, no formulas (checked apart), no numbering links, tags dropped. */
function prose(page: string): string {
  return decodeEntities(page
    .replace(/<(pre|code|kbd|script|style|math)\b[\s\S]*?<\/\1>/g, ' ')
    .replace(/<a class="(secnr|fig-nr|aufgabe-nr|listing-nr)"[^>]*>[^<]*<\/a>/g, ' ')
    .replace(/<[^>]*>/g, ' '))
    .replace(/\s+/g, ' ');
}

/** Numbers with a point that are not decimals: section and equation numbers, theorems, versions. */
const tags = new Set(site.chapters.flatMap((ch) => ch.result.equations.map((e) => e.tag)));
const sections = new Set<string>();
const collect = (entries: readonly { nr: string; children: readonly unknown[] }[]): void => {
  for (const e of entries) { sections.add(e.nr); collect(e.children as typeof entries); }
};
for (const ch of site.chapters) collect(ch.result.toc);
function isReference(text: string, at: number, number: string): boolean {
  const before = text.slice(Math.max(0, at - 14), at);
  if (/(OpenGL( ES)?|GLSL ES|WebGL|Version) $/.test(before) || text.startsWith(`${number}.x`, at)) return true;
  // the labels of figures, exercises and listings, as the links to them read
  if (/(Abbildung|Aufgabe|Listing) $/.test(before) && /^\d+\.\d+$/.test(number)) return true;
  if (/\($/.test(before) && text.startsWith(`${number})`, at)) return tags.has(number) || sections.has(number);
  return (sections.has(number) || tags.has(number) || /^\d+\.\d+\.\d+$/.test(number))
    && /(Abschnitt|Abschnitte|Satz|aus|in|und|Kapitel|Gleichung|Nummer|Beispiele?) $/.test(before);
}

/** Every number written with a decimal point in a text, with what stands around it. */
function decimalPoints(text: string): string[] {
  return [...text.matchAll(/(?<![\w.])\d+(?:\.\d+)+(?![\w])/g)]
    .filter((m) => !isReference(text, m.index, m[0]))
    .map((m) => text.slice(Math.max(0, m.index - 30), m.index + m[0].length + 10));
}

describe('the decimal comma', () => {
  it('no page writes a decimal point in its prose: only section and equation numbers and versions have points', () => {
    for (const [file, page] of html) expect(decimalPoints(prose(page)), file).toEqual([]);
  });

  it('no formula has a number with a decimal point (a period after a formula\'s last number is punctuation)', () => {
    for (const [file, page] of html) {
      const numbers = [...page.matchAll(/<mn>([^<]*)<\/mn>/g)].map((m) => m[1]!);
      if (file.startsWith('kapitel/')) expect(numbers.length, file).toBeGreaterThan(0);
      expect(numbers.filter((n) => /\.\d/.test(n)), file).toEqual([]);
      // Temml joins digits and commas without a space into one number: a list must be written with spaces
      expect(numbers.filter((n) => /,.*,/.test(n)), file).toEqual([]);
    }
  });

  it('separates numbers in a bracket with a semicolon, in every formula of every text', () => {
    const list = /\(\s*-?\d+(?:,\d+)?(?:\s*,\s+-?\d+(?:,\d+)?)+\s*\)/;
    for (const ch of site.chapters) {
      const formulas = [...ch.text.source.matchAll(/\$\$?((?:\\\$|[^$])+)\$\$?/g)].map((m) => m[1]!);
      expect(formulas.filter((f) => list.test(f)), ch.text.name).toEqual([]);
    }
    expect('(2, -1, 5)').toMatch(list);
    expect('(3,5, 0,5, 2)').toMatch(list);
    expect('(3,5; 0,5; 2) (x_1, x_2, 0) [0, 1]').not.toMatch(list);
  });

  it('the exercises\' hints and worked solutions write numbers the same way', () => {
    const modules = import.meta.glob<{ exercises: Record<string, Exercise> }>('../../../src/chapters/*/exercises.ts', { eager: true });
    for (const [path, { exercises }] of Object.entries(modules)) {
      for (const [name, ex] of Object.entries(exercises)) {
        const options = ex.kind === 'choice' ? ex.options.map((o) => o.label) : [];
        const texts = [...ex.hints, ...options, ...ex.solution().filter((l): l is string => typeof l === 'string')];
        expect(texts.flatMap(decimalPoints), `${path}: ${name}`).toEqual([]);
      }
    }
  });

  it('is written in the foreword, once', () => {
    const foreword = /<section class="foreword"[\s\S]*?<\/section>/.exec(html.get('index.html')!)![0];
    expect(prose(foreword)).toContain('mit Dezimalkomma: 3,5.');
    expect(prose(foreword)).toContain('(3,5; 0,5; 2)');
  });

  it('tells a decimal from a reference', () => {
    expect(decimalPoints('Nach (2.6) und Abschnitt 2.4.3, in OpenGL ES 3.0 und Satz 5.3.1')).toEqual([]);
    expect(decimalPoints('ambient 0.2, diffuse 0.4').length).toBe(2);
    expect(decimalPoints('mit s = 1.2 pro Bild').length).toBe(1);
  });
});

describe('one term for each thing', () => {
  it('writes the terms of the glossary, not their variants, and asks to predict before looking', () => {
    const variants = [/Halbvektor/, /Halfway-between-Vektor/, /Viewing-Volume/, /Erst tippen/, /perspektive[n]? (Division|Bild)/, /\bdas (Vertex-)?Array\b/];
    for (const [file, page] of html) {
      const text = prose(page);
      for (const v of variants) expect(text, `${file}: ${v}`).not.toMatch(v);
    }
  });

  it('names the lighting constants as chapter 2 does: I_ambient, a, b, p and the light vector ℓ', () => {
    const ch1 = html.get('kapitel/1.html')!;
    const formula = /<span class="equation">(?:(?!<\/span>)[\s\S])*?<mi>min<\/mi>[\s\S]*?<\/span>/.exec(ch1)?.[0] ?? '';
    expect(formula).toContain('<mtext>ambient</mtext>');
    expect(formula).toContain('<mi>ℓ</mi>');
    expect(formula).not.toMatch(/<mi>[dks]<\/mi>/);
    expect(ch1).not.toMatch(/<mi>l<\/mi><mo[^>]*>→<\/mo>/);
  });

  it('writes the glossary\'s adjectives small, as in a sentence, and its nouns capitalised', () => {
    // an adjective before a noun ("ambientes Licht"), a name's adjective apart ("Euler'sche Winkel")
    for (const { term } of site.glossary) {
      const [first, second] = term.split(' ');
      if (second && /^[A-ZÄÖÜ]/.test(second) && /(e|es|er|en)$/.test(first!) && !first!.includes("'")) expect(term, term).toMatch(/^[a-zäöü]/);
    }
    const terms = site.glossary.map((g) => g.term);
    for (const term of ['kollinear', 'bilinear', 'immutable', 'invertierbar', 'interleaved', 'ambientes Licht', 'homogene Koordinaten', 'perspektivische Division']) {
      expect(terms, term).toContain(term);
    }
  });
});
