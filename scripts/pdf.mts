// The PDF edition: prints buch.html of a built site (the whole book in one document, see
// src/site/build/book.ts) through headless Chromium's page.pdf and the site's print stylesheet
// into <dir>/mathe-3d-grafik.pdf. Every figure is drawn in its initial state at print
// resolution (the page is laid out at the printed width with `scale` device pixels per CSS
// pixel, so each canvas, and the image the print hook copies it into, has `scale` times its
// printed size); formulas stay text (MathML in the math font); section, equation and figure
// numbers and cross-references are links inside the PDF; outline from the headings, tagged,
// page numbers in the footer. Printed into its directory, it is then linked from the pages,
// which the build wrote saying it is not there (src/site/build/pdf-link.ts).
//
//   node --import tsx scripts/pdf.mts [--dir=dist] [--out=<dir>/mathe-3d-grafik.pdf] [--scale=2] [--if-browser]
//
// --if-browser: without a browser (CHROMIUM_PATH or /usr/bin/chromium) say so and exit 0 (npm run build).
import { existsSync, readdirSync, readFileSync, statSync, writeFileSync } from 'node:fs';
import { join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { parseArgs } from 'node:util';
import { chromium } from '@playwright/test';
import { chromiumArgs, chromiumExecutable } from '../playwright.config.ts';
import { bookPdf } from '../src/site/build/book.ts';
import { withPdfLinks } from '../src/site/build/pdf-link.ts';
import { generateServiceWorker } from '../src/site/build/service-worker.ts';
import { serveSite } from './serve-site.mts';

export interface PdfOptions {
  /** The built site, e.g. 'dist'. */
  readonly dir: string;
  /** Where the PDF goes; default <dir>/mathe-3d-grafik.pdf. */
  readonly out?: string;
  /** Device pixels per CSS pixel of the figures' pictures (2 or 3). */
  readonly scale?: number;
  readonly executablePath?: string;
  /** Progress lines on stdout. */
  readonly log?: (line: string) => void;
}

export interface PdfResult {
  readonly file: string;
  readonly bytes: number;
  readonly pages: number;
  readonly figures: number;
  readonly ms: number;
}

const mm = (x: number): number => (x / 25.4) * 96;      // CSS px
export const pageMargin = { top: 16, bottom: 16, left: 18, right: 18 } as const;   // mm
/**
 * The width the page is laid out at before printing, in CSS px: a little more than the printed
 * column of an A4 page (657.6 px), so that each figure's picture has at least `scale` pixels
 * per CSS pixel of its printed width.
 */
export const layoutWidth = Math.ceil(mm(210 - pageMargin.left - pageMargin.right)) + 12;

/** The browser the e2e tests drive (playwright.config.ts), or undefined when there is none. */
export function browserPath(): string | undefined {
  return existsSync(process.env.CHROMIUM_PATH ?? '/usr/bin/chromium') ? chromiumExecutable : undefined;
}

const header = `<div style="width:100%; margin:0 ${pageMargin.right}mm 0 ${pageMargin.left}mm; font:7.5pt sans-serif; color:#666; text-align:right">Mathematische Grundlagen der 3D-Grafik</div>`;
const footer = `<div style="width:100%; font:8pt sans-serif; color:#444; text-align:center"><span class="pageNumber"></span> / <span class="totalPages"></span></div>`;

/** Prints <dir>/buch.html into the PDF; throws when a figure has no picture. */
export async function buildPdf(opts: PdfOptions): Promise<PdfResult> {
  const t0 = performance.now();
  const dir = resolve(opts.dir);
  const out = resolve(opts.out ?? join(dir, bookPdf));
  const scale = opts.scale ?? 2;
  const log = opts.log ?? (() => {});
  if (!existsSync(join(dir, 'buch.html'))) throw new Error(`${dir}/buch.html is missing: build the site first (npx vite build)`);
  const executablePath = opts.executablePath ?? browserPath();
  if (!executablePath) throw new Error('no browser: set CHROMIUM_PATH or install chromium');
  log(`PDF: printing ${join(opts.dir, 'buch.html')} with Chromium (a while: every figure is drawn at print resolution)`);
  const { base, server } = await serveSite(dir);
  // The figures size their canvases by the device-pixel box (src/gl/host/layout.ts), which follows the
  // browser's own scale, not the page's emulated one: both are set.
  const browser = await chromium.launch({ executablePath, args: [...chromiumArgs, `--force-device-scale-factor=${scale}`] });
  try {
    const context = await browser.newContext({
      viewport: { width: layoutWidth, height: 1000 }, deviceScaleFactor: scale,
      colorScheme: 'light', locale: 'de-DE', reducedMotion: 'reduce',
    });
    const page = await context.newPage();
    const errors: string[] = [];
    page.on('pageerror', (e) => errors.push(e.message));
    page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
    // laid out as printed from the start, so every canvas has its printed width
    await page.emulateMedia({ media: 'print' });
    // test mode: time stands at 0 and nothing plays, each figure is in its initial state
    await page.goto(`${base}buch.html?test`, { waitUntil: 'domcontentloaded', timeout: 120_000 });
    await page.waitForFunction(() => document.documentElement.dataset.ready === 'true', undefined, { timeout: 120_000 });
    const figures = await page.locator('figure[data-demo]').count();
    // every figure mounted (those far from the screen mount in idle time), and the fonts are there
    await page.waitForFunction((n) => document.querySelectorAll('figure[data-demo]:is(:has(canvas.demo-canvas), [data-error])').length === n,
      figures, { timeout: 120_000, polling: 250 });
    await page.evaluate(() => document.fonts.ready.then(() => undefined));
    log(`buch.html: ${figures} figures mounted after ${((performance.now() - t0) / 1000).toFixed(1)} s`);
    // The print hook (src/site/ui.ts): every figure draws now and is copied into an image, which
    // is decoded before printing starts (page.pdf's own beforeprint keeps these pictures).
    const snapshots = await page.evaluate(async () => {
      dispatchEvent(new Event('beforeprint'));
      const imgs = [...document.querySelectorAll<HTMLImageElement>('figure.demo img.print-snapshot')];
      await Promise.all(imgs.map((img) => img.decode()));
      return imgs.length;
    });
    const failed = await page.locator('figure[data-demo][data-error]').evaluateAll((fs) => fs.map((f) => f.getAttribute('data-demo')));
    log(`${snapshots} pictures after ${((performance.now() - t0) / 1000).toFixed(1)} s`);
    if (failed.length > 0 || snapshots !== figures) {
      throw new Error(`${figures} figures, ${snapshots} pictures; failed: ${failed.join(', ') || 'none'}; page errors: ${errors.join(' | ') || 'none'}`);
    }
    await page.pdf({
      path: out, format: 'A4', printBackground: true,
      margin: { top: `${pageMargin.top}mm`, bottom: `${pageMargin.bottom}mm`, left: `${pageMargin.left}mm`, right: `${pageMargin.right}mm` },
      displayHeaderFooter: true, headerTemplate: header, footerTemplate: footer,
      outline: true, tagged: true,
    });
    log(`printed after ${((performance.now() - t0) / 1000).toFixed(1)} s`);
    if (errors.length > 0) throw new Error(`page errors: ${errors.join(' | ')}`);
    const bytes = statSync(out).size;
    const pages = pageCount(readFileSync(out));
    return { file: out, bytes, pages, figures, ms: performance.now() - t0 };
  } finally {
    await browser.close();
    server.kill();
  }
}

/**
 * Links <dir>/mathe-3d-grafik.pdf from the pages of the built site in `dir`: each page's note that
 * there is no PDF becomes the download link, and the service worker is generated again, since the
 * pages it precaches changed. Returns how many pages changed (none when they linked it already).
 */
export async function linkPdf(dir: string): Promise<number> {
  const pdf = join(dir, bookPdf);
  if (!existsSync(pdf) || readFileSync(pdf).subarray(0, 5).toString('latin1') !== '%PDF-') {
    throw new Error(`${pdf} is missing or not a PDF: print it first (npm run pdf)`);
  }
  let pages = 0;
  for (const file of readdirSync(dir, { recursive: true, encoding: 'utf8' })) {
    if (!file.endsWith('.html')) continue;
    const path = join(dir, file);
    const { html, count } = withPdfLinks(readFileSync(path, 'utf8'));
    if (count === 0) continue;
    writeFileSync(path, html);
    pages++;
  }
  if (pages > 0) await generateServiceWorker(dir);
  return pages;
}

/** Pages of a PDF as Chromium (Skia) writes it: its page objects, each `/Type /Page`. */
export function pageCount(pdf: Buffer): number {
  return pdf.toString('latin1').match(/\/Type\s*\/Page(?![a-zA-Z])/g)?.length ?? 0;
}

async function main(): Promise<void> {
  const { values: args } = parseArgs({
    options: { dir: { type: 'string', default: 'dist' }, out: { type: 'string' }, scale: { type: 'string' }, 'if-browser': { type: 'boolean', default: false } },
  });
  const dir = args.dir;
  if (args['if-browser'] && !browserPath()) {
    console.log(`PDF: not printed, no browser (set CHROMIUM_PATH or install chromium); the pages say there is no PDF`);
    return;
  }
  const scale = args.scale === undefined ? undefined : Number(args.scale);
  const r = await buildPdf({ dir, out: args.out, scale, log: (line) => console.log(line) });
  // printed elsewhere (--out), it is not the PDF beside the pages
  const linked = r.file === resolve(dir, bookPdf) ? await linkPdf(dir) : 0;
  console.log(`PDF: ${r.file}, ${(r.bytes / 1024 / 1024).toFixed(1)} MB, ${r.pages} pages, ${r.figures} figures, ${(r.ms / 1000).toFixed(1)} s${linked > 0 ? `, linked from ${linked} pages` : ''}`);
}

if (process.argv[1] && resolve(process.argv[1]) === fileURLToPath(import.meta.url)) {
  main().catch((e: unknown) => {
    console.error(e instanceof Error ? e.message : e);
    process.exit(1);
  });
}
