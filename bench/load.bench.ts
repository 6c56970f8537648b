// Page load of the built site in headless Chromium + SwiftShader (this machine), every page cold
// (a new browser context each load), median of 5 loads, served on loopback like an offline host.
// Prints the figures with their targets (docs/architecture.md, Benchmarks) and says which are
// met; never fails.
//   npm run bench:load                      the build in dist/
//   npm run bench:load -- --compare=DIR     and an older build beside it, loads interleaved
// Measured per page: HTML bytes, elements, first contentful paint, DOMContentLoaded, the longest
// main-thread task while loading (PerformanceObserver 'longtask', from before the first byte
// is parsed) and the sum of task time over 50 ms (what Lighthouse calls blocking time).
import { spawn, type ChildProcess } from 'node:child_process';
import { existsSync, readFileSync, statSync } from 'node:fs';
import { join, resolve } from 'node:path';
import { chromium, type Browser } from '@playwright/test';
import { chromiumExecutable } from '../playwright.config';
import { arg, benchChromiumArgs, fmt, median, pages, table, verdict } from './common';

const LOADS = Number(process.env.BENCH_LOADS ?? 5);
const target = { fcp: 600, dcl: 900, longTask: 200, htmlKb: 400 };

interface Build { readonly label: string; readonly dir: string; readonly port: number; server?: ChildProcess }

const builds: Build[] = [{ label: 'new', dir: 'dist', port: Number(process.env.BENCH_PORT ?? 4490) }];
const compare = arg('compare');
if (compare) builds.unshift({ label: 'old', dir: resolve(compare), port: builds[0]!.port + 1 });

const observeLongTasks = () => {
  const w = window as unknown as { __longTasks: number[] };
  w.__longTasks = [];
  new PerformanceObserver((list) => { for (const e of list.getEntries()) w.__longTasks.push(e.duration); }).observe({ type: 'longtask', buffered: true });
};

interface Load { fcp: number; dcl: number; longest: number; blocking: number; elements: number }

async function load(browser: Browser, build: Build, path: string): Promise<Load> {
  // The service worker registers after load and then fetches the whole site: it would still be
  // at work during the next load. A first visit's own load is over before it starts.
  const context = await browser.newContext({ viewport: { width: 1200, height: 900 }, serviceWorkers: 'block' });
  const page = await context.newPage();
  await page.addInitScript(observeLongTasks);
  await page.goto(`http://127.0.0.1:${build.port}/lehrbuch/${path}`, { waitUntil: 'load' });
  await page.waitForTimeout(500); // let the figures in view draw: their work counts as loading
  const r = await page.evaluate(() => {
    const nav = performance.getEntriesByType('navigation')[0] as PerformanceNavigationTiming;
    const fcp = performance.getEntriesByName('first-contentful-paint')[0]?.startTime ?? NaN;
    const tasks = (window as unknown as { __longTasks: number[] }).__longTasks;
    return {
      fcp, dcl: nav.domContentLoadedEventEnd, elements: document.getElementsByTagName('*').length,
      longest: Math.max(0, ...tasks), blocking: tasks.reduce((a, d) => a + Math.max(0, d - 50), 0),
    };
  });
  await context.close();
  return r;
}

async function main(): Promise<void> {
  for (const b of builds) {
    b.server = spawn('node', ['scripts/serve.mjs', `--port=${b.port}`, '--base=/lehrbuch/', `--dir=${b.dir}`], { stdio: 'ignore' });
  }
  await new Promise((r) => setTimeout(r, 500));
  const browser = await chromium.launch({ executablePath: chromiumExecutable, args: benchChromiumArgs() });
  try {
    console.log(`Page load, ${new Date().toISOString().slice(0, 10)}, ${readFileSync('/proc/cpuinfo', 'utf8').match(/model name\s*:\s*(.*)/)?.[1] ?? 'unknown CPU'}, headless Chromium + SwiftShader, median of ${LOADS} cold loads`);
    const rows: (string | number)[][] = [];
    for (const path of pages(builds.at(-1)!.dir)) {
      const present = builds.filter((b) => existsSync(join(b.dir, path)));   // an older build may lack a page
      const runs = new Map<string, Load[]>(present.map((b) => [b.label, []]));
      for (let i = 0; i < LOADS; i++) for (const b of present) runs.get(b.label)!.push(await load(browser, b, path));
      for (const b of present) {
        const r = runs.get(b.label)!;
        const m = (k: keyof Load) => median(r.map((x) => x[k]));
        const kb = statSync(join(b.dir, path)).size / 1024;
        const chapter = path.startsWith('kapitel/');
        rows.push([
          path, b.label, fmt(kb, 0), chapter ? verdict(kb <= target.htmlKb) : '', m('elements'),
          fmt(m('fcp'), 0), verdict(m('fcp') <= target.fcp), fmt(m('dcl'), 0), verdict(m('dcl') <= target.dcl),
          fmt(m('longest'), 0), verdict(m('longest') <= target.longTask), fmt(m('blocking'), 0),
        ]);
      }
    }
    table(`Page load (targets: HTML ≤ ${target.htmlKb} kB per chapter, FCP ≤ ${target.fcp} ms, DCL ≤ ${target.dcl} ms, no task over ${target.longTask} ms)`,
      ['page', 'build', 'HTML kB', 'met', 'elements', 'FCP ms', 'met', 'DCL ms', 'met', 'longest task ms', 'met', 'blocking ms'], rows);
  } finally {
    await browser.close();
    for (const b of builds) b.server?.kill();
  }
}

await main();
