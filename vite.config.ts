import { readdirSync } from 'node:fs';
import { resolve } from 'node:path';
import { defineConfig } from 'vitest/config';
import { sitePages } from './src/site/build/plugin.ts';
import { serviceWorker } from './src/site/build/service-worker.ts';

const root = import.meta.dirname;

/** Every HTML page of the site is an entry: the top-level pages and kapitel/*.html. */
function pageEntries(): Record<string, string> {
  const entries: Record<string, string> = {};
  for (const file of readdirSync(root)) {
    if (file.endsWith('.html')) entries[file.replace(/\.html$/, '')] = resolve(root, file);
  }
  for (const file of readdirSync(resolve(root, 'kapitel'))) {
    if (file.endsWith('.html')) entries[`kapitel/${file.replace(/\.html$/, '')}`] = resolve(root, 'kapitel', file);
  }
  return entries;
}

export default defineConfig({
  // Relative base: dist/ works when copied under any sub-path of any static server.
  base: './',
  // A multi-page site: a missing page is a 404 in `vite` and `vite preview`, as on a static host,
  // not the start page in its place.
  appType: 'mpa',
  // serviceWorker() last: it precaches what every other plugin wrote (build only, never in dev).
  plugins: [sitePages(), serviceWorker()],
  build: {
    target: 'es2022',
    rolldownOptions: {
      input: pageEntries(),
      // Rolldown's notice that plugin hooks took longer than the bundling counts the search index
      // and the service worker, which are this build's own work, not a slow plugin to replace.
      checks: { bundlerTimings: false },
    },
  },
  test: {
    include: ['tests/unit/**/*.test.ts'],
    environment: 'node',
    setupFiles: ['tests/unit/setup.ts'],
  },
});
