// Performance figures of the built site in headless Chromium with SwiftShader (this machine).
// Prints tables, never passes or fails. Run: npm run bench (builds dist/ first).
//
// What is measured, and how:
// - first frame: every figure of every page is scrolled into view one after the other; the
//   runtime's own clock (window.__gl.stats(), test mode) gives the ms from "became visible" to
//   "frame handed to its canvas". Budget: 100 ms.
// - animated demos: each alone in the gallery, in normal mode (time runs, autoplay on); the
//   intervals between frames the demo actually drew (its data-frames counter, sampled every
//   animation frame) over ~3 s, median and p95; and the CPU ms the runtime spends per frame
//   (test mode with __gl.motion on, 120 single steps). Budget: p95 frame within 16.7 ms; the
//   targets (docs/architecture.md, Benchmarks): p95 20 ms for the rotating triangle, 25 ms for SLERP.
// - idle: every page in normal mode with the reader doing nothing for 3 s after load and after
//   scrolling to the end; GL draw calls per second, counted by wrapping
//   WebGL2RenderingContext.drawArrays/drawElements before any page script runs. Budget: 0 with
//   prefers-reduced-motion (no animation runs by itself); the default column shows what visible
//   autoplaying animations cost.
// - the book's files: the search index (entries, kB raw and gzipped), what the service
//   worker precaches (files and MB, read from dist/sw.js), the PDF edition (MB and pages, read with
//   pdf.js; npm run bench builds it with npm run build when a browser is there).
// Run one part alone: npm run bench:site -- --only=files, --only=pages (the first three tables) or --only=animation.
// --settle=MS: each page rests that long after it is ready before its first figure is scrolled
// to (default 0, at once; a reader reads the first screen first).
//
// - JavaScript per page: every script the page loaded while all its figures were shown,
//   gzipped; CSS and fonts (mostly KaTeX) counted apart. Budget: JS under 80 kB gzip.
import { spawn } from 'node:child_process';
import { existsSync, readFileSync, statSync } from 'node:fs';
import { join } from 'node:path';
import { gzipSync } from 'node:zlib';
import { chromium, type Browser } from '@playwright/test';
import { chromiumExecutable } from '../playwright.config';
import { arg, benchChromiumArgs, fmt, frameIntervals, median, pages, quantile, settle, showEveryFigure, table } from './common';

const port = Number(process.env.BENCH_PORT ?? 4490);
const only = arg('only');
if (only && !['files', 'pages', 'animation'].includes(only)) throw new Error(`--only=${only}: expected --only=files, --only=pages or --only=animation`);
const root = `http://127.0.0.1:${port}/lehrbuch/`;
// BENCH_DIST=dir measures another build (e.g. the old one, built with vite build --outDir).
const dist = process.env.BENCH_DIST ?? 'dist';

/** The targets for the p95 frame interval (ms) of these animations (docs/architecture.md, Benchmarks). */
const ANIMATION_TARGETS: Record<string, number> = { 'ch1/rotating-triangle': 20, 'ch7/slerp': 25 };

/** Counts GL draw calls of every context in the page, installed before any page script. */
const countDraws = () => {
  const w = window as unknown as { __draws: number };
  w.__draws = 0;
  const proto = WebGL2RenderingContext.prototype as unknown as Record<string, (...a: unknown[]) => unknown>;
  for (const name of ['drawArrays', 'drawElements', 'drawArraysInstanced', 'drawElementsInstanced', 'drawRangeElements']) {
    const original = proto[name]!;
    proto[name] = function (this: unknown, ...args: unknown[]) { w.__draws++; return original.apply(this, args); };
  }
};

async function firstFrames(browser: Browser, path: string) {
  const page = await browser.newPage({ viewport: { width: 1200, height: 900 } });
  const scripts = new Map<string, number>();
  const styles = new Map<string, number>();
  page.on('response', async (r) => {
    const url = r.url();
    try {
      const body = await r.body();
      const size = gzipSync(body).length;
      if (/\.js(\?|$)/.test(url)) scripts.set(url, size);
      else if (/\.(css|woff2?|ttf)(\?|$)/.test(url)) styles.set(url, size);
    } catch { /* redirects have no body */ }
  });
  await page.goto(`${root}${path}?test`);
  await page.waitForFunction(() => document.documentElement.dataset.ready === 'true');
  await showEveryFigure(page);
  const stats = await page.evaluate(() => window.__gl!.stats().demos);
  await page.waitForLoadState('networkidle');
  await page.close();
  const sum = (m: Map<string, number>) => [...m.values()].reduce((a, b) => a + b, 0) / 1024;
  return { stats, jsKb: sum(scripts), cssFontKb: sum(styles) };
}

/** Idle draw calls per second, and the draw calls counted during load (proves the counter works). */
async function idleDraws(browser: Browser, path: string, reducedMotion: boolean): Promise<{ perSecond: number; atLoad: number }> {
  const context = await browser.newContext({ viewport: { width: 1200, height: 900 }, reducedMotion: reducedMotion ? 'reduce' : 'no-preference' });
  const page = await context.newPage();
  await page.addInitScript(countDraws);
  await page.goto(`${root}${path}`);
  await page.waitForLoadState('networkidle');
  await page.waitForTimeout(1000); // let the first frames of the visible demos settle
  const atLoad = await page.evaluate(() => (window as unknown as { __draws: number }).__draws);
  const rate = async () => {
    const d0 = await page.evaluate(() => (window as unknown as { __draws: number }).__draws);
    await page.waitForTimeout(3000);
    const d1 = await page.evaluate(() => (window as unknown as { __draws: number }).__draws);
    return (d1 - d0) / 3;
  };
  const top = await rate();
  await page.evaluate(() => window.scrollTo(0, document.documentElement.scrollHeight));
  await page.waitForTimeout(1000);
  const bottom = await rate();
  await context.close();
  return { perSecond: Math.max(top, bottom), atLoad };
}

async function animation(browser: Browser, demo: string) {
  // Normal mode: intervals between the frames the demo drew, sampled every animation frame.
  const intervals = await frameIntervals(browser, root, demo);
  // Test mode: the runtime's own CPU ms per frame, 120 single steps.
  const tpage = await browser.newPage({ viewport: { width: 1200, height: 900 } });
  await tpage.goto(`${root}demos.html?demo=${encodeURIComponent(demo)}&test`);
  await tpage.waitForFunction(() => document.documentElement.dataset.ready === 'true');
  // Frames in motion, as while playing outside test mode (a build before __gl.motion draws them still).
  await tpage.evaluate(() => window.__gl!.motion?.(true));
  await tpage.locator('.demo-play').first().click();
  const cpu = await tpage.evaluate(async () => {
    const ms: number[] = [];
    for (let i = 0; i < 120; i++) {
      await window.__gl!.step(1);
      const last = window.__gl!.stats().frameMs.at(-1);
      if (last) ms.push(last.total);
    }
    return ms;
  });
  await tpage.close();
  return { intervals, cpu };
}

/** Intervals of requestAnimationFrame on a page without demos: what the browser itself delivers here. */
async function rafBaseline(browser: Browser): Promise<number[]> {
  const page = await browser.newPage();
  await page.goto(`${root}index.html`);
  const out = await page.evaluate<number[]>(`new Promise((resolve) => {
    const out = []; let last = performance.now(); const t0 = last;
    function tick(t) { out.push(t - last); last = t; if (t - t0 < 3000) requestAnimationFrame(tick); else resolve(out); }
    requestAnimationFrame(tick);
  })`);
  await page.close();
  return out.slice(2);
}

async function animatedDemos(browser: Browser): Promise<string[]> {
  const page = await browser.newPage();
  await page.goto(`${root}demos.html`);
  const names = await page.locator('.gallery-list a').allTextContents();
  const animated: string[] = [];
  for (const name of names) {
    await page.goto(`${root}demos.html?demo=${encodeURIComponent(name)}&test`);
    await page.waitForFunction(() => document.documentElement.dataset.ready === 'true');
    if (await page.locator('.demo-play').count()) animated.push(name);
  }
  await page.close();
  return animated;
}

/** The search index, the service worker's precache and the PDF edition of dist/. */
async function bookFiles(): Promise<(string | number)[][]> {
  const rows: (string | number)[][] = [];
  const kb = (bytes: number): string => fmt(bytes / 1024);
  const indexFile = join('dist', 'suche', 'index.json');
  if (existsSync(indexFile)) {
    const raw = readFileSync(indexFile);
    const entries = (JSON.parse(raw.toString('utf8')) as { entries: unknown[] }).entries.length;
    rows.push(['search index suche/index.json', `${entries} entries`, `${kb(raw.length)} kB`, `${kb(gzipSync(raw).length)} kB gzip`]);
  } else {
    rows.push(['search index suche/index.json', 'missing', '', '']);
  }
  const worker = join('dist', 'sw.js');
  if (existsSync(worker)) {
    // generateSW writes its manifest as [{url:"…",revision:…}, …] into sw.js
    const urls = [...readFileSync(worker, 'utf8').matchAll(/url:"([^"]+)"/g)].map((m) => decodeURIComponent(m[1]!));
    const bytes = urls.reduce((sum, u) => sum + (existsSync(join('dist', u)) ? statSync(join('dist', u)).size : 0), 0);
    rows.push(['service worker precache (sw.js)', `${urls.length} files`, `${fmt(bytes / 1024 / 1024, 2)} MB`, '']);
  }
  const pdf = join('dist', 'mathe-3d-grafik.pdf');
  if (existsSync(pdf)) {
    const { getDocument } = await import('pdfjs-dist/legacy/build/pdf.mjs');
    const data = new Uint8Array(readFileSync(pdf));
    const doc = await getDocument({ data: data.slice(), verbosity: 0 }).promise;
    rows.push(['PDF edition mathe-3d-grafik.pdf', `${doc.numPages} pages`, `${fmt(data.length / 1024 / 1024, 1)} MB`, '']);
    await doc.destroy();
  } else {
    rows.push(['PDF edition mathe-3d-grafik.pdf', 'not built (npm run pdf)', '', '']);
  }
  return rows;
}

async function main(): Promise<void> {
  if (!existsSync(join(dist, 'index.html'))) throw new Error('dist/ is missing: run `npx vite build` first (npm run bench does)');
  const server = spawn('node', ['scripts/serve.mjs', `--port=${port}`, '--base=/lehrbuch/', `--dir=${dist}`], { stdio: 'ignore' });
  await new Promise((r) => setTimeout(r, 400));
  const browser = await chromium.launch({ executablePath: chromiumExecutable, args: benchChromiumArgs() });
  try {
    console.log(`Site benchmark, ${new Date().toISOString().slice(0, 10)}, ${readFileSync('/proc/cpuinfo', 'utf8').match(/model name\s*:\s*(.*)/)?.[1] ?? 'unknown CPU'}, headless Chromium + SwiftShader`);

    if (only !== 'animation') table('The book\'s files', ['file', 'count', 'size', 'gzip'], await bookFiles());
    if (only === 'files') return;

    const firstRows: (string | number)[][] = [];
    const pageRows: (string | number)[][] = [];
    for (const path of only === 'animation' ? [] : pages()) {
      const { stats, jsKb, cssFontKb } = await firstFrames(browser, path);
      for (const s of stats) firstRows.push([s.demo, path, fmt(s.firstFrameMs), s.firstFrameMs !== null && s.firstFrameMs <= 100 ? 'ok' : 'MISS']);
      const idle = await idleDraws(browser, path, true);
      const idleDefault = await idleDraws(browser, path, false);
      pageRows.push([path, stats.length, idle.atLoad, fmt(idle.perSecond), fmt(idleDefault.perSecond), fmt(jsKb), jsKb < 80 ? 'ok' : 'MISS', fmt(cssFontKb)]);
    }
    if (only !== 'animation') {
      table(`First frame after scrolling into view${settle() > 0 ? `, the first ${settle()} ms after the page is ready` : ''} (budget 100 ms)`, ['demo', 'page', 'ms', 'budget'], firstRows);
      const ff = firstRows.map((r) => Number(r[2])).filter(Number.isFinite);
      const p95 = quantile(ff, 0.95), max = Math.max(...ff);
      console.log(`all ${ff.length} figures: median ${fmt(median(ff))} ms, p95 ${fmt(p95)} ms, max ${fmt(max)} ms`
        + ` (target p95 <= 100 ms: ${p95 <= 100 ? 'met' : 'MISS'}, max <= 150 ms: ${max <= 150 ? 'met' : 'MISS'})`);
      table('Pages: idle GL draw calls per second, JavaScript loaded (gzip)', ['page', 'figures', 'draws at load', 'idle draws/s (reduced motion)', 'idle draws/s (default)', 'JS kB', 'budget 80', 'CSS+fonts kB'], pageRows);
    }
    if (only === 'pages') return;

    const raf = await rafBaseline(browser);
    const animRows: (string | number)[][] = [['(browser rAF, no demo)', raf.length, fmt(median(raf)), fmt(quantile(raf, 0.95)), '', '', '', '', '']];
    for (const demo of await animatedDemos(browser)) {
      const { intervals, cpu } = await animation(browser, demo);
      const p95 = quantile(intervals, 0.95);
      const target = ANIMATION_TARGETS[demo];
      animRows.push([demo, intervals.length, fmt(median(intervals)), fmt(p95), p95 <= 16.7 ? 'ok' : 'MISS',
        target ? `p95 <= ${target}` : '', target ? (p95 <= target ? 'met' : 'MISS') : '', fmt(median(cpu), 2), fmt(quantile(cpu, 0.95), 2)]);
    }
    table('Animated demos: frame interval over 3 s (budget p95 16.7 ms, targets of issue 13) and runtime CPU per frame', ['demo', 'frames', 'median ms', 'p95 ms', 'budget', 'target ms', 'met', 'CPU median ms', 'CPU p95 ms'], animRows);
  } finally {
    await browser.close();
    server.kill();
  }
}

await main();
