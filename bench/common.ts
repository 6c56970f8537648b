// Shared by the bench scripts: the pages of a build, medians, the tables they print, and the two
// measurements more than one script makes (every figure shown in turn, an animation's frame intervals).
import { existsSync, readdirSync } from 'node:fs';
import { join } from 'node:path';
import type { Browser, Page } from '@playwright/test';
import { chromiumArgs } from '../playwright.config';

/**
 * The benchmark browser's switches: the tests' (playwright.config.ts) and those in
 * BENCH_CHROMIUM_FLAGS, e.g. `--disable-gpu-compositing`, to measure Chromium as it runs on a
 * machine whose GPU it refuses (it composites the page in software there).
 */
export function benchChromiumArgs(): string[] {
  const extra = (process.env.BENCH_CHROMIUM_FLAGS ?? '').split(/\s+/).filter(Boolean);
  if (extra.length > 0) console.log(`with ${extra.join(' ')} (BENCH_CHROMIUM_FLAGS)`);
  return [...chromiumArgs, ...extra];
}

/** Every page of a build: the top-level pages, then the chapters in order (demos.html, the gallery, and buch.html, the print edition, apart). */
export function pages(dist = 'dist'): string[] {
  const top = readdirSync(dist).filter((f) => f.endsWith('.html') && f !== 'demos.html' && f !== 'buch.html');
  const chapters = existsSync(join(dist, 'kapitel'))
    ? readdirSync(join(dist, 'kapitel')).filter((f) => f.endsWith('.html')).map((f) => `kapitel/${f}`)
    : [];
  return [...top.sort(), ...chapters.sort((a, b) => a.localeCompare(b, 'de', { numeric: true }))];
}

/** The value of the command-line option `--name=value`, or undefined. */
export const arg = (name: string): string | undefined => process.argv.find((a) => a.startsWith(`--${name}=`))?.slice(name.length + 3);

/** --settle=MS of the first-frame benches: how long the page rests before the first figure is scrolled to. */
export function settle(): number {
  const ms = Number(arg('settle') ?? 0);
  if (!Number.isFinite(ms) || ms < 0) throw new Error(`--settle=${arg('settle')}: expected milliseconds ≥ 0`);
  return ms;
}

export const median = (xs: number[]) => quantile(xs, 0.5);
export function quantile(xs: number[], q: number): number {
  if (xs.length === 0) return NaN;
  const s = [...xs].sort((a, b) => a - b);
  return s[Math.min(s.length - 1, Math.floor(q * s.length))]!;
}

export const fmt = (x: number | null | undefined, digits = 1) => (x === null || x === undefined || Number.isNaN(x) ? '–' : x.toFixed(digits));
export const verdict = (met: boolean) => (met ? 'ok' : 'MISS');

export function table(title: string, head: string[], rows: (string | number)[][]): void {
  const cells = [head, ...rows.map((r) => r.map(String))];
  const widths = head.map((_, i) => Math.max(...cells.map((r) => r[i]!.length)));
  console.log(`\n${title}`);
  for (const [k, r] of cells.entries()) {
    console.log(r.map((c, i) => (i <= 1 ? c.padEnd(widths[i]!) : c.padStart(widths[i]!))).join('  '));
    if (k === 0) console.log(widths.map((w) => '-'.repeat(w)).join('  '));
  }
}

/** Scrolls every figure of a page (test mode, ready) into view in turn, each until it drew or failed. */
export async function showEveryFigure(page: Page, settleMs = settle()): Promise<void> {
  // --settle=MS: the reader waits that long on the first screen before scrolling (default 0: at once)
  if (settleMs > 0) await page.waitForTimeout(settleMs);
  const figures = page.locator('figure[data-demo]');
  for (let i = 0; i < await figures.count(); i++) {
    const figure = figures.nth(i);
    await figure.scrollIntoViewIfNeeded();
    await page.waitForFunction((el) => Number(el!.getAttribute('data-frames')) > 0 || el!.hasAttribute('data-error'), await figure.elementHandle(), { timeout: 20_000 });
  }
}

/**
 * One demo alone in the gallery in normal mode (time runs, autoplay on): the intervals between
 * the frames it drew (its data-frames counter, sampled every animation frame) over ~3 s.
 */
export async function frameIntervals(browser: Browser, root: string, demo: string): Promise<number[]> {
  const page = await browser.newPage({ viewport: { width: 1200, height: 900 } });
  await page.goto(`${root}demos.html?demo=${encodeURIComponent(demo)}`);
  await page.waitForFunction(() => Number(document.querySelector('figure[data-demo]')?.getAttribute('data-frames')) > 0);
  // A string, not a function: tsx would wrap named closures in a helper the page does not have.
  const out = await page.evaluate<number[]>(`new Promise((resolve) => {
    const figure = document.querySelector('figure[data-demo]');
    const out = [];
    let last = Number(figure.getAttribute('data-frames'));
    let lastT = performance.now();
    const t0 = lastT;
    function tick(t) {
      const n = Number(figure.getAttribute('data-frames'));
      if (n !== last) { out.push(t - lastT); last = n; lastT = t; }
      if (t - t0 < 3000) requestAnimationFrame(tick); else resolve(out);
    }
    requestAnimationFrame(tick);
  })`);
  await page.close();
  return out.slice(2);
}
