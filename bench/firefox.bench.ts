// First frames and animations in Firefox (Mesa llvmpipe under Xvfb, the browser-engines suite's
// setup: tests/e2e/engines/drivers.ts), beside the Chromium figures of site.bench.ts. Firefox
// has no target of its own (docs/architecture.md, Benchmarks); this prints the figures. Never fails.
//   npm run bench:firefox [-- --only=kapitel/8.html]   (Firefox ESR, Xvfb; the build in dist/)
// - first frame: each figure of every chapter scrolled into view in turn (test mode), the
//   runtime's own clock from "became visible" to "frame on its canvas" (window.__gl.stats());
// - animations: the rotating triangle and SLERP alone in the gallery (normal mode), the intervals
//   between the frames each drew over 3 s (its data-frames counter, sampled every animation frame).
import { serveSite } from '../scripts/serve-site.mts';
import { launchFirefox, missing } from '../tests/e2e/engines/drivers';
import startXvfb from '../tests/e2e/engines/xvfb';
import { fmt, median, pages, quantile, table } from './common';

const only = process.argv.find((a) => a.startsWith('--only='))?.slice('--only='.length);
const ANIMATIONS: Record<string, number> = { 'ch1/rotating-triangle': 20, 'ch7/slerp': 25 };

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
  const figure = document.querySelector<HTMLElement>('figure[data-demo]')!;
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

async function main(): Promise<void> {
  const stopXvfb = await startXvfb();
  const why = missing('firefox');
  if (why) {
    console.log(`Firefox bench skipped: ${why}`);
    stopXvfb?.();
    return;
  }
  const { base: root, server } = await serveSite('dist');
  const firefox = await launchFirefox();
  try {
    const all: number[] = [];
    const rows: (string | number)[][] = [];
    for (const path of only ? [only] : pages().filter((p) => p.startsWith('kapitel/'))) {
      await firefox.open(`${root}${path}?test`);
      await firefox.run(async () => {
        const t0 = performance.now();
        while (document.documentElement.dataset.ready !== 'true' && performance.now() - t0 < 60_000) await new Promise((r) => setTimeout(r, 50));
      });
      const frames = await firefox.run(showAllAndRead);
      const ms = frames.map((f) => f.firstFrameMs).filter((x): x is number => x !== null);
      all.push(...ms);
      const worst = frames.reduce((a, f) => ((f.firstFrameMs ?? Infinity) > (a.firstFrameMs ?? -1) ? f : a), frames[0]!);
      rows.push([path, frames.length, ms.length, fmt(median(ms)), fmt(quantile(ms, 0.95)), fmt(Math.max(...ms)), `${worst.demo}`]);
    }
    rows.push(['all chapters', all.length, all.length, fmt(median(all)), fmt(quantile(all, 0.95)), fmt(Math.max(...all)), `${all.filter((x) => x > 100).length} over 100 ms`]);
    table('Firefox: first frame after scrolling into view, ms (Chromium targets: p95 ≤ 100, max ≤ 150; none set for Firefox)',
      ['page', 'figures', 'drawn', 'median', 'p95', 'max', 'slowest'], rows);

    const animRows: (string | number)[][] = [];
    for (const [demo, target] of Object.entries(ANIMATIONS)) {
      await firefox.open(`${root}demos.html?demo=${encodeURIComponent(demo)}`);
      const intervals = await firefox.run(frameIntervals);
      animRows.push([demo, intervals.length, fmt(median(intervals)), fmt(quantile(intervals, 0.95)), `${target} (Chromium)`]);
    }
    table('Firefox: animations, frame interval over 3 s', ['demo', 'frames', 'median ms', 'p95 ms', 'target ms'], animRows);
  } finally {
    await firefox.close();
    server.kill();
    stopXvfb?.();
  }
}

await main();
