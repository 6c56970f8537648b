// The page "Korrekturen zum Skript" (corrections.ts) and the marks it is built from
// (correction-marks.ts): every Erratum box and every misprint marker of the book is an entry,
// and every entry links to a place that exists.
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { describe, expect, it } from 'vitest';
import { processChapter } from '../../../src/site/build/chapter.ts';
import { correctionEntries, correctionsPage } from '../../../src/site/build/corrections.ts';
import { loadDemoAspects } from '../../../src/site/build/headers.ts';
import { readShell, renderPage } from '../../../src/site/build/shell.ts';
import { loadSite } from '../../../src/site/build/site.ts';

const root = resolve(__dirname, '../../..');
const site = loadSite({ root, missingDemo: 'error', warn: () => {}, demoAspects: await loadDemoAspects(root) });
const page = renderPage(readShell(readFileSync(resolve(root, correctionsPage), 'utf8'), correctionsPage), correctionsPage, site);
const main = /<main\b[^>]*>([\s\S]*)<\/main>/.exec(page)![1]!;
/** The chapter pages as built, by file. */
const chapterPages = new Map(site.chapters.map((ch) => [ch.info.file, renderPage(readShell(readFileSync(resolve(root, ch.info.file), 'utf8'), ch.info.file), ch.info.file, site)]));

describe('the page Korrekturen zum Skript', () => {
  it('lists every Erratum box of the book, as written in the chapter texts, once', () => {
    let boxes = 0;
    for (const ch of site.chapters) {
      const written = [...ch.text.source.matchAll(/<aside\b[^>]*\bclass="erratum"[^>]*\bid="([^"]+)"/g)].map((m) => m[1]!);
      expect(written.length, `${ch.text.name}: every Erratum box has an id`).toBe((ch.text.source.match(/<aside\b[^>]*\bclass="erratum"/g) ?? []).length);
      for (const id of written) expect(main.match(new RegExp(`<li id="k-${id}"`, 'g')), id).toHaveLength(1);
      boxes += written.length;
    }
    expect(boxes).toBeGreaterThanOrEqual(20);
    expect(correctionEntries(site).filter((e) => e.mark.kind === 'erratum')).toHaveLength(boxes);
  });

  it('lists every misprint marker too, and nothing else', () => {
    const markers = site.chapters.flatMap((ch) => [...ch.text.source.matchAll(/<span\b[^>]*\bclass="korrektur"[^>]*\bid="([^"]+)"/g)].map((m) => m[1]!));
    expect(markers.length).toBeGreaterThan(0);
    for (const id of markers) expect(main, id).toContain(`<li id="k-${id}"`);
    expect(main.match(/<li id="k-/g)).toHaveLength(correctionEntries(site).length);
  });

  it('links each entry to an anchor that exists in its chapter page', () => {
    const links = [...main.matchAll(/<a href="(kapitel\/\d+\.html)#([^"]+)"/g)];
    expect(links.length).toBeGreaterThanOrEqual(correctionEntries(site).length);
    for (const [, file, id] of links) {
      expect(chapterPages.get(file!), `${file}#${id}`).toContain(`id="${id}"`);
    }
    for (const e of correctionEntries(site)) expect(main, e.mark.id).toContain(`<a href="${e.href}">`);
  });

  it('gives each entry its section, what the notes have, what is right and why', () => {
    const entry = /<li id="k-erratum-glviewport"[\s\S]*?<\/li>/.exec(main)![0];
    expect(entry).toContain('<a href="kapitel/1.html#erratum-glviewport">Abschnitt 1.8 JOGL-Programme</a>');
    expect(entry).toContain('<dt>Im Skript</dt><dd>Parameter von <code>glViewport</code>: left, top, width, height');
    expect(entry).toContain('<dt>Richtig</dt><dd><code>glViewport(x, y, width, height)</code> mit der linken unteren Ecke');
    // the reason is the box's own text, its links rewritten for a page at the root
    expect(entry).toContain('<code>glViewport(x, y, width, height)</code>');
    const phong = /<li id="k-erratum-phong-skalarprodukt"[\s\S]*?<\/li>/.exec(main)![0];
    expect(phong).toContain('<a href="kapitel/2.html#eq-2-17">(2.17)</a>');
    expect(phong).toContain('<math>');
    // a marker's reason is its data-why
    const misprint = /<li id="k-korrektur-doppeltes-gleich"[\s\S]*?<\/li>/.exec(main)![0];
    expect(misprint).toContain('Druckfehler');
  });

  it('is linked from every page and from the foreword on the start page', () => {
    for (const [file, html] of chapterPages) expect(html, file).toMatch(/<footer[\s\S]*href="\.\.\/korrekturen\.html"/);
    const start = renderPage(readShell(readFileSync(resolve(root, 'index.html'), 'utf8'), 'index.html'), 'index.html', site);
    expect(start).toMatch(/<section class="foreword"[\s\S]*<a href="korrekturen\.html">Korrekturen zum Skript<\/a>/);
  });
});

describe('the marks in a chapter text', () => {
  const opts = { file: 'src/chapters/ch9/text.html', chapterNumber: 9, missingDemo: 'error' as const, warn: () => {}, demoSource: () => undefined };
  const text = (body: string): string => `<section id="s-9-1" data-nr="9.1">\n<h2>Eins</h2>\n${body}\n</section>`;

  it('records boxes and markers with their section, and shows them without their data', () => {
    const r = processChapter(text('<aside class="erratum" id="erratum-a" data-notes="$x$ falsch" data-fix="$y$"><p>Weil.</p></aside>\n<p>Text<span class="korrektur" id="korrektur-b" data-notes="n" data-fix="f" data-why="w"></span>.</p>'), opts);
    expect(r.corrections).toEqual([
      { kind: 'erratum', id: 'erratum-a', sectionNr: '9.1', notes: '$x$ falsch', fix: '$y$', why: undefined },
      { kind: 'list', id: 'korrektur-b', sectionNr: '9.1', notes: 'n', fix: 'f', why: 'w' },
    ]);
    expect(r.html).toContain('<aside class="erratum" id="erratum-a"><p>Weil.</p></aside>');
    expect(r.html).toContain('<p>Text<span class="korrektur" id="korrektur-b"></span>.</p>');
    expect(r.labels.get('erratum-a')).toBe('Erratum');
  });

  it('refuses a box or marker without its id or its data, naming file and line', () => {
    expect(() => processChapter(text('<aside class="erratum"><p>x</p></aside>'), opts)).toThrow(/ch9\/text\.html:3: <aside class="erratum"> without id/);
    expect(() => processChapter(text('<aside class="erratum" id="erratum-a" data-fix="f"><p>x</p></aside>'), opts)).toThrow(/erratum-a: data-notes .* is missing/);
    expect(() => processChapter(text('<aside class="erratum" id="fehler" data-notes="n" data-fix="f"><p>x</p></aside>'), opts)).toThrow(/must look like erratum-/);
    expect(() => processChapter(text('<span class="korrektur" id="korrektur-b" data-notes="n" data-fix="f"></span>'), opts)).toThrow(/korrektur-b: data-why .* is missing/);
    expect(() => processChapter(text('<aside class="erratum" id="erratum-a" data-notes="n" data-fix="f"><p>x</p></aside><aside class="erratum" id="erratum-a" data-notes="n" data-fix="f"><p>y</p></aside>'), opts))
      .toThrow(/id "erratum-a" used twice/);
  });
});
