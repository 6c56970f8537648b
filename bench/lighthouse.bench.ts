// Lighthouse 12.2.3 (its default mobile preset: simulated slow 4G, 4x CPU slowdown, a 412 px phone
// screen) on every page of the built site, with Debian's Chromium + SwiftShader. Prints the scores
// and the main metrics with their targets (docs/architecture.md, Benchmarks: performance ≥ 90,
// accessibility 100, best practices 100 on every chapter page) and says which are met; never fails.
//   npm run bench:lighthouse [-- --only=kapitel/2.html] [--runs=N] [--compare=DIR]
// --runs: each page N times; --compare: an older build beside dist/, the two taking turns page
// by page (a single run scatters widely, bench/RESULTS.md: both builds meet the same moments).
import { spawn } from 'node:child_process';
import { resolve } from 'node:path';
import * as chromeLauncher from 'chrome-launcher';
import lighthouse from 'lighthouse';
import { chromiumExecutable } from '../playwright.config';
import { arg, benchChromiumArgs, fmt, pages, table, verdict } from './common';

const port = Number(process.env.BENCH_PORT ?? 4495);
const only = arg('only');
const runs = Number(arg('runs') ?? 1);
if (!Number.isInteger(runs) || runs < 1) throw new Error(`--runs=${arg('runs')}: expected a whole number ≥ 1`);
const compare = arg('compare');
const builds = [{ label: 'new', dir: resolve('dist'), port }];
if (compare) builds.unshift({ label: 'old', dir: resolve(compare), port: port + 1 });
const target = { performance: 90, accessibility: 100, 'best-practices': 100 };

async function main(): Promise<void> {
  const servers = builds.map((b) => spawn('node', ['scripts/serve.mjs', `--port=${b.port}`, '--base=/lehrbuch/', `--dir=${b.dir}`], { stdio: 'ignore' }));
  await new Promise((r) => setTimeout(r, 500));
  const chrome = await chromeLauncher.launch({
    // Through the tests' wrapper: chrome-launcher's --disable-features and ours are joined.
    chromePath: chromiumExecutable,
    chromeFlags: ['--headless=new', ...benchChromiumArgs()],
  });
  const rows: (string | number)[][] = [];
  const failed: string[] = [];
  try {
    for (let run = 1; run <= runs; run++) for (const path of only ? [only] : pages()) for (const build of builds) {
      const result = await lighthouse(`http://127.0.0.1:${build.port}/lehrbuch/${path}`, {
        port: chrome.port, output: 'json', logLevel: 'error', onlyCategories: ['performance', 'accessibility', 'best-practices'],
      });
      const lhr = result!.lhr;
      const score = (c: keyof typeof target) => Math.round((lhr.categories[c]?.score ?? 0) * 100);
      const ms = (a: string) => lhr.audits[a]?.numericValue;
      const chapter = path.startsWith('kapitel/');
      const met = (c: keyof typeof target) => (chapter ? verdict(score(c) >= target[c]) : '');
      rows.push([
        path, ...(compare ? [build.label] : []), ...(runs > 1 ? [run] : []), score('performance'), met('performance'), score('accessibility'), met('accessibility'), score('best-practices'), met('best-practices'),
        fmt((ms('first-contentful-paint') ?? NaN) / 1000, 1), fmt((ms('largest-contentful-paint') ?? NaN) / 1000, 1),
        fmt(ms('total-blocking-time'), 0), fmt(ms('cumulative-layout-shift'), 3), fmt((ms('interactive') ?? NaN) / 1000, 1),
      ]);
      for (const c of ['accessibility', 'best-practices'] as const) {
        for (const ref of lhr.categories[c]?.auditRefs ?? []) {
          const audit = lhr.audits[ref.id];
          if (ref.weight > 0 && audit && audit.score !== null && audit.score < 1) failed.push(`${path}${compare ? ` (${build.label})` : ''}: ${c} ${ref.id}: ${audit.title}`);
        }
      }
    }
  } finally {
    await chrome.kill();
    for (const server of servers) server.kill();
  }
  table(`Lighthouse 12.2.3, mobile preset (targets on chapter pages: performance ≥ ${target.performance}, accessibility ${target.accessibility}, best practices ${target['best-practices']})`,
    ['page', ...(compare ? ['build'] : []), ...(runs > 1 ? ['run'] : []), 'perf', 'met', 'a11y', 'met', 'best pr.', 'met', 'FCP s', 'LCP s', 'TBT ms', 'CLS', 'TTI s'], rows);
  if (failed.length) console.log(`\nAudits that cost points:\n${failed.map((f) => `  ${f}`).join('\n')}`);
}

await main();
