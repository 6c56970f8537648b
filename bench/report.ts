// Shared by the bench scripts: the pages of a build, medians, and the tables they print.
import { existsSync, readdirSync } from 'node:fs';
import { join } from 'node:path';

/** Every page of a build: the top-level pages, then the chapters in order (demos.html, the gallery, apart). */
export function pages(dist = 'dist'): string[] {
  const top = readdirSync(dist).filter((f) => f.endsWith('.html') && f !== 'demos.html');
  const chapters = existsSync(join(dist, 'kapitel'))
    ? readdirSync(join(dist, 'kapitel')).filter((f) => f.endsWith('.html')).map((f) => `kapitel/${f}`)
    : [];
  return [...top.sort(), ...chapters.sort((a, b) => a.localeCompare(b, 'de', { numeric: true }))];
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
