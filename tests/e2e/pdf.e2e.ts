// The PDF edition (scripts/pdf.mts): printed once from the built site's buch.html, then read
// with pdf.js in Node. The outline names every chapter and its sections; the text holds every
// chapter's title and the formulas as text; no page is blank; every figure is an image with at
// least twice the pixels of its printed size; cross-references are links inside the document;
// each chapter has a named destination (the chapters' download link opens there); tagged.
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { getDocument, OPS } from 'pdfjs-dist/legacy/build/pdf.mjs';
import { buildPdf } from '../../scripts/pdf.mts';
import { chapters } from '../../src/site/pages';
import { expect, test } from './fixtures';

const dist = process.env.E2E_DIST ?? 'dist';

type Matrix = [number, number, number, number, number, number];
const multiply = (m: Matrix, t: Matrix): Matrix => [
  m[0] * t[0] + m[2] * t[1], m[1] * t[0] + m[3] * t[1], m[0] * t[2] + m[2] * t[3], m[1] * t[2] + m[3] * t[3],
  m[0] * t[4] + m[2] * t[5] + m[4], m[1] * t[4] + m[3] * t[5] + m[5],
];

interface OutlineItem { title: string; items: OutlineItem[] }

test('npm run pdf: one A4 document with outline, text, formulas as text, every figure at print resolution, internal links', async ({}, testInfo) => {
  test.setTimeout(300_000);
  const out = testInfo.outputPath('mathe-3d-grafik.pdf');
  const made = await buildPdf({ dir: dist, out });
  console.log(`PDF: ${(made.bytes / 1024 / 1024).toFixed(1)} MB, ${made.pages} pages, ${made.figures} figures, ${(made.ms / 1000).toFixed(1)} s`);
  const figures = [...readFileSync(join(dist, 'buch.html'), 'utf8').matchAll(/<figure class="demo"/g)].length;
  expect(made.figures).toBe(figures);

  const doc = await getDocument({ data: new Uint8Array(readFileSync(out)), verbosity: 0 }).promise;
  expect(doc.numPages).toBe(made.pages);
  expect((await doc.getMarkInfo())?.Marked, 'tagged PDF').toBe(true);

  // the outline: the chapters, each with its sections
  const outline = (await doc.getOutline()) as OutlineItem[];
  for (const ch of chapters) {
    const item = outline.find((o) => o.title.includes(ch.title));
    expect(item, `outline entry of chapter ${ch.number}`).toBeDefined();
    expect(item!.items.map((s) => s.title), `sections of chapter ${ch.number}`).toContainEqual(expect.stringMatching(new RegExp(`^${ch.number}\\.1 `)));
  }
  expect(outline.map((o) => o.title)).toEqual(expect.arrayContaining(['Glossar', 'Literatur']));

  // every page: its text, its images with the size they are drawn at, its links
  let text = '';
  const blank: number[] = [];
  const images: { page: number; width: number; height: number; drawnWidth: number; drawnHeight: number }[] = [];
  const internal: string[] = [];
  for (let n = 1; n <= doc.numPages; n++) {
    const page = await doc.getPage(n);
    const pageText = (await page.getTextContent()).items.map((i) => ('str' in i ? i.str : '')).join('');
    text += `${pageText}\n`;
    const ops = await page.getOperatorList();
    let ctm: Matrix = [1, 0, 0, 1, 0, 0];
    const saved: Matrix[] = [];
    let painted = 0;
    ops.fnArray.forEach((fn, i) => {
      const args = ops.argsArray[i] as unknown[];
      if (fn === OPS.save) saved.push(ctm);
      else if (fn === OPS.restore) ctm = saved.pop() ?? ctm;
      else if (fn === OPS.transform) ctm = multiply(ctm, args as Matrix);
      else if (fn === OPS.paintImageXObject) {
        painted++;
        // an image fills the unit square of the current matrix; PDF points -> CSS px
        const [, width, height] = args as [string, number, number];
        images.push({ page: n, width, height, drawnWidth: Math.hypot(ctm[0], ctm[1]) * 4 / 3, drawnHeight: Math.hypot(ctm[2], ctm[3]) * 4 / 3 });
      }
    });
    if (pageText.trim() === '' && painted === 0) blank.push(n);
    for (const a of await page.getAnnotations()) if (a.subtype === 'Link' && typeof a.dest === 'string') internal.push(a.dest);
    page.cleanup();
  }
  expect(blank, 'pages with neither text nor image').toEqual([]);
  for (const ch of chapters) expect(text, `chapter ${ch.number}'s title`).toContain(ch.title);
  // formulas are text in the math font's letters, numbered: (1.1) and (5.1)
  expect(text).toMatch(/𝐗\s*=\s*𝑀\s*⋅\s*𝐱\s*\(1\.1\)/u);
  expect(text).toMatch(/𝐱′\s*=\s*𝑀\s*−1\s*⋅\s*𝐱\s*\(5\.1\)/u);

  // The figures: the pictures drawn wider than 300 CSS px (labels, icons and formula parts are
  // small), one per figure, each with at least 2 pixels per CSS pixel of its printed size.
  const pictures = images.filter((i) => i.drawnWidth > 300);
  expect(pictures.length, 'pictures of figures').toBe(figures);
  const coarse = pictures.filter((i) => i.width < 2 * i.drawnWidth || i.height < 2 * i.drawnHeight - 1)
    .map((i) => `page ${i.page}: ${i.width}x${i.height} px drawn at ${i.drawnWidth.toFixed(1)}x${i.drawnHeight.toFixed(1)} CSS px`);
  expect(coarse, 'pictures below print resolution').toEqual([]);

  // cross-references: links to named destinations inside the document
  const dests = await doc.getDestinations();
  expect(internal.length).toBeGreaterThan(100);
  expect(internal).toEqual(expect.arrayContaining(['eq-1-1', 's-1-3', 'fig-coordinate-systems']));
  const missing = [...new Set(internal)].filter((d) => !(d in dests));
  expect(missing, 'links to destinations the PDF lacks').toEqual([]);
  const target = dests['eq-5-1'] as [{ num: number; gen: number }, ...unknown[]];
  expect(await doc.getPageIndex(target[0])).toBeGreaterThan(0);
  for (const ch of chapters) expect(dests, `named destination of chapter ${ch.number}`).toHaveProperty(`kapitel-${ch.number}`);
  await doc.destroy();
});
