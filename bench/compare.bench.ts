// Two builds side by side, in one run, taking turns page by page (on a busy machine the load
// changes from minute to minute, so turns are fairer than one run after the other):
//   npx vite build --outDir /tmp/old (at the old commit), npx vite build (new), then
//   BENCH_PORT=4621 node --import tsx bench/compare.bench.ts /tmp/old dist --rounds=3
// Per figure the median over the rounds of its first frame after scrolling into view, and for
// the two animations with targets (docs/architecture.md) the frame intervals over 3 s (the same
// measurements as site.bench.ts). Prints figures, never passes or fails. --only=pages or
// --only=animation; --settle=MS waits that long after a page is ready before its first figure is
// scrolled to.
import { spawn, type ChildProcess } from 'node:child_process';
import { existsSync, readdirSync } from 'node:fs';
import { join } from 'node:path';
import { chromium, type Browser } from '@playwright/test';
import { chromiumExecutable } from '../playwright.config';
import { arg, benchChromiumArgs, fmt, frameIntervals, median, quantile, settle, showEveryFigure } from './common';

const dirs = process.argv.slice(2).filter((a) => !a.startsWith('--'));
const rounds = Number(arg('rounds') ?? 3);
const only = arg('only');
const port = Number(process.env.BENCH_PORT ?? 4490);
if (dirs.length !== 2) throw new Error('usage: compare.bench.ts <old dist> <new dist> [--rounds=3] [--only=pages|animation] [--settle=MS]');

async function firstFrames(browser: Browser, root: string, path: string): Promise<Map<string, number>> {
  const page = await browser.newPage({ viewport: { width: 1200, height: 900 } });
  await page.goto(`${root}${path}?test`);
  await page.waitForFunction(() => document.documentElement.dataset.ready === 'true');
  await showEveryFigure(page);
  const stats = await page.evaluate(() => window.__gl!.stats().demos);
  await page.close();
  return new Map(stats.map((s) => [`${s.demo} (${path})`, s.firstFrameMs ?? NaN]));
}

async function main(): Promise<void> {
  const servers: ChildProcess[] = dirs.map((dir, i) => {
    if (!existsSync(join(dir, 'index.html'))) throw new Error(`${dir}: no built site`);
    return spawn('node', ['scripts/serve.mjs', `--port=${port + i}`, '--base=/lehrbuch/', `--dir=${dir}`], { stdio: 'ignore' });
  });
  await new Promise((r) => setTimeout(r, 400));
  const roots = dirs.map((_, i) => `http://127.0.0.1:${port + i}/lehrbuch/`);
  const browser = await chromium.launch({ executablePath: chromiumExecutable, args: benchChromiumArgs() });
  try {
    console.log(`${dirs[0]} (old) vs ${dirs[1]} (new), ${rounds} rounds, first figure scrolled to ${settle()} ms after ready, ${new Date().toISOString().slice(0, 16)}`);
    if (only !== 'animation') {
      const pages = readdirSync(join(dirs[1]!, 'kapitel')).filter((f) => f.endsWith('.html')).map((f) => `kapitel/${f}`)
        .sort((a, b) => a.localeCompare(b, 'de', { numeric: true }));
      const ms = [new Map<string, number[]>(), new Map<string, number[]>()];
      for (let r = 0; r < rounds; r++) {
        for (const path of pages) {
          for (const b of r % 2 ? [1, 0] : [0, 1]) {
            for (const [k, v] of await firstFrames(browser, roots[b]!, path)) ms[b]!.set(k, [...(ms[b]!.get(k) ?? []), v]);
          }
        }
      }
      console.log('\nFirst frame after scrolling into view, ms (median over the rounds)');
      const names = [...ms[1]!.keys()];
      const w = Math.max(...names.map((n) => n.length));
      console.log(`${'figure'.padEnd(w)}  ${'old'.padStart(7)}  ${'new'.padStart(7)}`);
      const per = ms.map((m) => names.map((n) => median(m.get(n) ?? [])));
      for (const [i, n] of names.entries()) console.log(`${n.padEnd(w)}  ${fmt(per[0]![i]!).padStart(7)}  ${fmt(per[1]![i]!).padStart(7)}`);
      for (const [b, label] of ['old', 'new'].entries()) {
        const xs = per[b]!.filter(Number.isFinite);
        const over = xs.filter((x) => x > 100).length;
        console.log(`${label}: ${xs.length} figures, median ${fmt(median(xs))}, p95 ${fmt(quantile(xs, 0.95))}, max ${fmt(Math.max(...xs))} ms, ${over} over 100 ms`
          + ` (target p95 <= 100: ${quantile(xs, 0.95) <= 100 ? 'met' : 'MISS'}, max <= 150: ${Math.max(...xs) <= 150 ? 'met' : 'MISS'})`);
      }
    }
    if (only !== 'pages') {
      console.log('\nAnimation frame interval over 3 s, ms (all rounds pooled)');
      for (const [demo, target] of [['ch1/rotating-triangle', 20], ['ch7/slerp', 25]] as const) {
        const all: number[][] = [[], []];
        for (let r = 0; r < rounds; r++) for (const b of r % 2 ? [1, 0] : [0, 1]) all[b]!.push(...await frameIntervals(browser, roots[b]!, demo));
        for (const [b, label] of ['old', 'new'].entries()) {
          const p95 = quantile(all[b]!, 0.95);
          console.log(`${demo} ${label}: ${all[b]!.length} frames, median ${fmt(median(all[b]!))}, p95 ${fmt(p95)} (target p95 <= ${target}: ${p95 <= target ? 'met' : 'MISS'})`);
        }
      }
    }
  } finally {
    await browser.close();
    for (const s of servers) s.kill();
  }
}

await main();
