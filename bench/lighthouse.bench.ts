// Lighthouse 12.2.3 (its default mobile preset: simulated slow 4G, 4x CPU slowdown, a 412 px phone
// screen) on every page of the built site, with Debian's Chromium + SwiftShader. Prints the scores
// and the main metrics with their targets (issue 13: performance ≥ 90, accessibility 100,
// best practices 100 on every chapter page) and says which are met; never fails.
//   npm run bench:lighthouse [-- --only=kapitel/2.html]
import { spawn } from 'node:child_process';
import * as chromeLauncher from 'chrome-launcher';
import lighthouse from 'lighthouse';
import { chromiumExecutable } from '../playwright.config';
import { benchChromiumArgs, fmt, pages, table, verdict } from './common';

const port = Number(process.env.BENCH_PORT ?? 4495);
const only = process.argv.find((a) => a.startsWith('--only='))?.slice('--only='.length);
const target = { performance: 90, accessibility: 100, 'best-practices': 100 };

async function main(): Promise<void> {
  const server = spawn('node', ['scripts/serve.mjs', `--port=${port}`, '--base=/lehrbuch/'], { stdio: 'ignore' });
  await new Promise((r) => setTimeout(r, 500));
  const chrome = await chromeLauncher.launch({
    // Through the tests' wrapper: chrome-launcher's --disable-features and ours are joined.
    chromePath: chromiumExecutable,
    chromeFlags: ['--headless=new', ...benchChromiumArgs()],
  });
  const rows: (string | number)[][] = [];
  const failed: string[] = [];
  try {
    for (const path of only ? [only] : pages()) {
      const result = await lighthouse(`http://127.0.0.1:${port}/lehrbuch/${path}`, {
        port: chrome.port, output: 'json', logLevel: 'error', onlyCategories: ['performance', 'accessibility', 'best-practices'],
      });
      const lhr = result!.lhr;
      const score = (c: keyof typeof target) => Math.round((lhr.categories[c]?.score ?? 0) * 100);
      const ms = (a: string) => lhr.audits[a]?.numericValue;
      const chapter = path.startsWith('kapitel/');
      const met = (c: keyof typeof target) => (chapter ? verdict(score(c) >= target[c]) : '');
      rows.push([
        path, score('performance'), met('performance'), score('accessibility'), met('accessibility'), score('best-practices'), met('best-practices'),
        fmt((ms('first-contentful-paint') ?? NaN) / 1000, 1), fmt((ms('largest-contentful-paint') ?? NaN) / 1000, 1),
        fmt(ms('total-blocking-time'), 0), fmt(ms('cumulative-layout-shift'), 3), fmt((ms('interactive') ?? NaN) / 1000, 1),
      ]);
      for (const c of ['accessibility', 'best-practices'] as const) {
        for (const ref of lhr.categories[c]?.auditRefs ?? []) {
          const audit = lhr.audits[ref.id];
          if (ref.weight > 0 && audit && audit.score !== null && audit.score < 1) failed.push(`${path}: ${c} ${ref.id}: ${audit.title}`);
        }
      }
    }
  } finally {
    await chrome.kill();
    server.kill();
  }
  table(`Lighthouse 12.2.3, mobile preset (targets on chapter pages: performance ≥ ${target.performance}, accessibility ${target.accessibility}, best practices ${target['best-practices']})`,
    ['page', 'perf', 'met', 'a11y', 'met', 'best pr.', 'met', 'FCP s', 'LCP s', 'TBT ms', 'CLS', 'TTI s'], rows);
  if (failed.length) console.log(`\nAudits that cost points:\n${failed.map((f) => `  ${f}`).join('\n')}`);
}

await main();
