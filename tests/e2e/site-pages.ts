// The pages of the built site (dist/, or E2E_DIST as in playwright.config.ts), for the suites
// that must cover every page.
import { existsSync, readdirSync } from 'node:fs';
import { join } from 'node:path';

const dist = process.env.E2E_DIST ?? 'dist';

/** Every HTML page of the built site to read: the top-level pages, then kapitel/1.html … in order (the print edition apart). */
export function sitePages(): string[] {
  if (!existsSync(join(dist, 'index.html'))) throw new Error(`${dist}/ is missing: build the site first (npm run test:e2e does)`);
  // buch.html is the print edition: the chapters again in one document, printed by scripts/pdf.mts
  const top = readdirSync(dist).filter((f) => f.endsWith('.html') && f !== 'buch.html').sort();
  const chapters = existsSync(join(dist, 'kapitel'))
    ? readdirSync(join(dist, 'kapitel')).filter((f) => f.endsWith('.html')).map((f) => `kapitel/${f}`)
      .sort((a, b) => a.localeCompare(b, 'de', { numeric: true }))
    : [];
  return [...top, ...chapters];
}

/** Pages that carry figures (reading pages); the gallery shows figures only on request. */
export function readingPages(): string[] {
  return sitePages().filter((p) => p !== 'demos.html');
}
