// The service worker that makes the book readable offline after one visit: Workbox's generateSW
// writes dist/sw.js with a precache of every file of the built site (pages, scripts, styles,
// fonts, shaders, textures, the search index, icons), run by the Vite plugin below once the
// bundle is written. The page side (registration, "Neue Version verfügbar") is src/site/offline.ts.
//
// - Everything in the directory is precached except what a reader does not need for reading:
//   the PDF edition (*.pdf, several MB, a download of its own), the page it is printed from
//   (buch.html, every chapter again in one document, linked from nowhere) and source maps.
// - The worker's runtime is inlined into sw.js (no importScripts, no request leaving the site).
// - A new worker waits (no skipWaiting on install): the page offers to reload, and on the
//   reader's click posts {type: 'SKIP_WAITING'}, which generateSW's worker answers. So a page
//   never mixes the files of two versions.
// - The query is ignored when matching the precache (`?test`, `?demo=…`, figure links), and
//   Vite's hashed files under assets/ are not cache-busted (their name is their revision).
import { resolve } from 'node:path';
import { existsSync } from 'node:fs';
import type { Plugin, ResolvedConfig } from 'vite';

/** Files of the built site that the service worker does not precache, and why. */
export const notPrecached: readonly { glob: string; why: string }[] = [
  { glob: '**/*.pdf', why: 'the PDF edition: several MB, a download of its own, not needed for reading' },
  { glob: 'buch.html', why: 'the source page of the PDF edition: the text of every chapter again, 1.4 MB, linked from no page' },
  { glob: '**/*.map', why: 'source maps: for debugging only' },
];

/** The worker's file name at the site root; its scope is the site root. */
export const serviceWorkerFile = 'sw.js';

/** What one generation precached. */
export interface ServiceWorkerReport {
  /** Files in the precache. */
  readonly count: number;
  /** Their total size in bytes. */
  readonly size: number;
  /** Workbox's warnings (e.g. a file over the size limit, which is then left out). */
  readonly warnings: readonly string[];
}

/**
 * Writes `<dir>/sw.js` precaching every file under `dir` (a built site) except `notPrecached`.
 * Run it again on a changed directory and the worker differs exactly when a file did.
 */
export async function generateServiceWorker(dir: string): Promise<ServiceWorkerReport> {
  const { generateSW } = await import('workbox-build');
  const result = await generateSW({
    globDirectory: dir,
    globPatterns: ['**/*'],
    globIgnores: notPrecached.map((n) => n.glob),
    swDest: resolve(dir, serviceWorkerFile),
    mode: 'production',
    sourcemap: false,
    inlineWorkboxRuntime: true,
    babelPresetEnvTargets: ['chrome >= 111', 'firefox >= 111', 'safari >= 16.4'],
    skipWaiting: false,
    // The first worker takes the open page at once, so the figures it loads later come from the cache.
    clientsClaim: true,
    cleanupOutdatedCaches: true,
    cacheId: 'lehrbuch',
    ignoreURLParametersMatching: [/.*/],
    dontCacheBustURLsMatching: /^assets\/.+-[\w-]{8}\.\w+$/,
    // A chapter page is about 250 kB; the limit only guards against a stray big file.
    maximumFileSizeToCacheInBytes: 8 * 1024 * 1024,
  });
  return { count: result.count, size: result.size, warnings: result.warnings };
}

/** The Vite plugin: after `vite build` has written everything, generates the worker (never in `vite` dev). */
export function serviceWorker(): Plugin {
  let config: ResolvedConfig | undefined;
  return {
    name: 'lehrbuch:service-worker',
    apply: 'build',
    configResolved(resolved) {
      config = resolved;
    },
    closeBundle: {
      // Last: after every other plugin's output (the search index, ...) is in the directory.
      // (Rolldown runs closeBundle hooks one after the other, in this order.)
      order: 'post',
      async handler(error?: Error) {
        if (error || !config || !config.build.write) return;
        const dir = resolve(config.root, config.build.outDir);
        if (!existsSync(resolve(dir, 'index.html'))) return;
        const report = await generateServiceWorker(dir);
        for (const w of report.warnings) config.logger.warn(`service worker: ${w}`);
        config.logger.info(`${serviceWorkerFile}: precaches ${report.count} files, ${(report.size / 1024).toFixed(0)} kB (not: ${notPrecached.map((n) => n.glob).join(', ')})`);
      },
    },
  };
}
