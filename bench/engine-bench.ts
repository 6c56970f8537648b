// First frames and animations in another engine (Firefox ESR or WebKitGTK's MiniBrowser, Mesa
// llvmpipe under Xvfb, the browser-engines suite's setup: tests/e2e/engines/drivers.ts), with
// headless Chromium (SwiftShader, the other benches' browser) measured the same way in the same
// run beside it, the two taking turns page by page. Neither engine has a target of its own
// (docs/architecture.md, Benchmarks); this prints the figures. Never fails. Used by
// firefox.bench.ts and webkit.bench.ts:
//   npm run bench:firefox | bench:webkit [-- --only=kapitel/8.html]   (the build in dist/, or BENCH_DIST)
// - first frame: each figure of every chapter scrolled into view in turn (test mode), the
//   runtime's own clock from "became visible" to "frame on its canvas" (window.__gl.stats());
// - animations: the rotating triangle and SLERP alone in the gallery (normal mode), the intervals
//   between the frames each drew over 3 s (its data-frames counter, sampled every animation frame).
import { existsSync } from 'node:fs';
import { join } from 'node:path';
import { chromium } from '@playwright/test';
import { chromiumExecutable } from '../playwright.config';
import { serveSite } from '../scripts/serve-site.mts';
import { type Engine, type EngineName, launch, missing, VIEWPORT } from '../tests/e2e/engines/drivers';
import { isReady } from '../tests/e2e/engines/in-page';
import startXvfb from '../tests/e2e/engines/xvfb';
import { arg, benchChromiumArgs, fmt, median, pages, quantile, table } from './common';

const ENGINE_LABELS: Record<EngineName, string> = { firefox: 'Firefox', webkit: 'WebKit' };
const ANIMATIONS: Record<string, number> = { 'ch1/rotating-triangle': 20, 'ch7/slerp': 25 };

/** What the bench asks of a browser: the engines' drivers, and Chromium through Playwright. */
type Browser = Pick<Engine, 'open' | 'run' | 'waitFor' | 'close'>;

interface FirstFrame { demo: string; firstFrameMs: number | null }

/** In the page (sent as source: no named inner functions): every figure in view in turn, until it drew. */
async function showAllAndRead(): Promise<FirstFrame[]> {
  const figures = [...document.querySelectorAll<HTMLElement>('figure[data-demo]')];
  for (const figure of figures) {
    figure.scrollIntoView({ block: 'center' });
    const t0 = performance.now();
    while (Number(figure.dataset.frames ?? 0) === 0 && !figure.hasAttribute('data-error') && performance.now() - t0 < 20_000) {
      await new Promise((r) => requestAnimationFrame(r));
    }
  }
  return (window as unknown as { __gl: { stats(): { demos: FirstFrame[] } } }).__gl.stats().demos
    .map((d) => ({ demo: d.demo, firstFrameMs: d.firstFrameMs }));
}

/** In the page: intervals between the frames the gallery's one figure drew over 3 s. */
async function frameIntervals(): Promise<number[]> {
  const figure = document.querySelector<HTMLElement>('figure[data-demo]');
  if (!figure) throw new Error(`no figure in ${location.href} (${document.readyState})`);
  const t00 = performance.now();
  while (Number(figure.dataset.frames ?? 0) === 0 && performance.now() - t00 < 20_000) await new Promise((r) => requestAnimationFrame(r));
  const out: number[] = [];
  let last = Number(figure.dataset.frames);
  let lastT = performance.now();
  const t0 = lastT;
  while (performance.now() - t0 < 3000) {
    const t = await new Promise<number>((r) => requestAnimationFrame(r));
    const n = Number(figure.dataset.frames);
    if (n !== last) {
      out.push(t - lastT);
      last = n;
      lastT = t;
    }
  }
  return out.slice(2);
}

/** Headless Chromium with the benches' switches (common.ts), one page, driven like the engines. */
async function launchChromium(): Promise<Browser> {
  const browser = await chromium.launch({ executablePath: chromiumExecutable, args: benchChromiumArgs() });
  const page = await browser.newPage({ viewport: VIEWPORT });
  // The engines' drivers send functions as source text; Playwright gets the same text.
  const call = (fn: (...args: never[]) => unknown, args: unknown[]) => `(${fn.toString()})(...${JSON.stringify(args)})`;
  return {
    async open(url) {
      await page.goto(url, { waitUntil: 'load' });
    },
    async run<T>(fn: (...args: never[]) => T | Promise<T>, ...args: unknown[]) {
      return (await page.evaluate(call(fn, args))) as T;
    },
    async waitFor(predicate) {
      // The function itself: a string would be evaluated with eval(), which the site's CSP forbids.
      await page.waitForFunction(predicate, undefined, { timeout: 60_000 });
    },
    close: () => browser.close(),
  };
}

/** First frames of one chapter in `browser`, which then shows a blank page (nothing of it runs during the other's turn). */
async function firstFrames(browser: Browser, url: string): Promise<FirstFrame[]> {
  await browser.open(url);
  await browser.waitFor(isReady);
  const frames = await browser.run(showAllAndRead);
  await browser.open('about:blank');
  return frames;
}

/** Frame intervals of one demo alone in the gallery, then a blank page (an animation left running would take the CPU). */
async function animation(browser: Browser, url: string): Promise<number[]> {
  await browser.open(url);
  const intervals = await browser.run(frameIntervals);
  await browser.open('about:blank');
  return intervals;
}

/** `measure` in the engine and in Chromium, taking turns: the engine first on even turns, Chromium on odd ones. */
async function inTurn<T>(turn: number, engine: Browser, chrome: Browser, measure: (browser: Browser) => Promise<T>): Promise<[T, T]> {
  if (turn % 2 === 0) {
    const first = await measure(engine);
    return [first, await measure(chrome)];
  }
  const first = await measure(chrome);
  return [await measure(engine), first];
}

/** Median, p95 and max of the drawn figures' first frames. */
function spread(frames: FirstFrame[]): { drawn: number[]; cells: string[] } {
  const drawn = frames.map((f) => f.firstFrameMs).filter((x): x is number => x !== null);
  return { drawn, cells: [fmt(median(drawn)), fmt(quantile(drawn, 0.95)), fmt(drawn.length ? Math.max(...drawn) : NaN)] };
}

/** The bench in `name` beside Chromium: prints the first-frame and the animation tables. */
export async function engineBench(name: EngineName): Promise<void> {
  const label = ENGINE_LABELS[name];
  const dist = process.env.BENCH_DIST ?? 'dist';
  if (!existsSync(join(dist, 'index.html'))) throw new Error(`${dist}/ is missing: run \`npx vite build\` first (npm run bench does)`);
  const stopXvfb = await startXvfb();
  const why = missing(name);
  if (why) {
    console.log(`${label} bench skipped: ${why}`);
    stopXvfb?.();
    return;
  }
  const only = arg('only');
  const { base: root, server } = await serveSite(dist);
  const engine = await launch(name);
  const chrome = await launchChromium();
  try {
    const all: number[] = [];
    const allChromium: number[] = [];
    const rows: (string | number)[][] = [];
    for (const [k, path] of (only ? [only] : pages(dist).filter((p) => p.startsWith('kapitel/'))).entries()) {
      const url = `${root}${path}?test`;
      const [frames, chromiumFrames] = await inTurn(k, engine, chrome, (b) => firstFrames(b, url));
      const ours = spread(frames);
      const theirs = spread(chromiumFrames);
      all.push(...ours.drawn);
      allChromium.push(...theirs.drawn);
      const worst = frames.reduce((a, f) => ((f.firstFrameMs ?? Infinity) > (a.firstFrameMs ?? -1) ? f : a), frames[0]!);
      rows.push([path, frames.length, ours.drawn.length, ...ours.cells, `${worst.demo}`, theirs.drawn.length, ...theirs.cells]);
    }
    const total = spread(all.map((ms) => ({ demo: '', firstFrameMs: ms })));
    const totalChromium = spread(allChromium.map((ms) => ({ demo: '', firstFrameMs: ms })));
    rows.push(['all chapters', all.length, all.length, ...total.cells, `${all.filter((x) => x > 100).length} over 100 ms`, allChromium.length, ...totalChromium.cells]);
    table(`${label}: first frame after scrolling into view, ms, beside Chromium in the same run (Chromium targets: p95 ≤ 100, max ≤ 150; none set for ${label})`,
      ['page', 'figures', 'drawn', 'median', 'p95', 'max', 'slowest', 'Chromium drawn', 'median', 'p95', 'max'], rows);

    const animRows: (string | number)[][] = [];
    for (const [k, [demo, target]] of Object.entries(ANIMATIONS).entries()) {
      const url = `${root}demos.html?demo=${encodeURIComponent(demo)}`;
      const [intervals, chromiumIntervals] = await inTurn(k, engine, chrome, (b) => animation(b, url));
      animRows.push([demo, intervals.length, fmt(median(intervals)), fmt(quantile(intervals, 0.95)),
        chromiumIntervals.length, fmt(median(chromiumIntervals)), fmt(quantile(chromiumIntervals, 0.95)), `${target} (Chromium)`]);
    }
    table(`${label}: animations, frame interval over 3 s, beside Chromium in the same run`,
      ['demo', 'frames', 'median ms', 'p95 ms', 'Chromium frames', 'median ms', 'p95 ms', 'target ms'], animRows);
  } finally {
    await engine.close();
    await chrome.close();
    server.kill();
    stopXvfb?.();
  }
}
