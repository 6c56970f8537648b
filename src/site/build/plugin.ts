// Vite plugin: every HTML page of the site is a tiny shell (`<body data-page="ch1">` + the module
// script); this plugin builds the full document around it in dev and build (see src/site/README.md).
import { relative, sep } from 'node:path';
import type { Plugin } from 'vite';
import { readShell, renderPage } from './shell.ts';
import { searchEntries } from './search-index.ts';
import { loadSite, type Site } from './site.ts';

/** Where the build writes the search index, relative to the site root (src/site/search.ts reads it). */
export const searchIndexFile = 'suche/index.json';

export function sitePages(): Plugin {
  let root = process.cwd();
  let command: 'build' | 'serve' = 'build';
  let cached: Site | undefined;
  const warned = new Set<string>();
  const warn = (message: string): void => {
    if (warned.has(message)) return;
    warned.add(message);
    console.warn(`[site] ${message}`);
  };
  // In dev every request reads the texts afresh; a build reads them once.
  const site = (): Site => {
    if (command === 'serve') return loadSite({ root, missingDemo: 'placeholder', warn });
    // A shipped build never lacks a figure: a figure without its demo fails the build.
    // SITE_ALLOW_MISSING_DEMOS=1 leaves such figures out instead, while a chapter is being written.
    cached ??= loadSite({ root, missingDemo: process.env.SITE_ALLOW_MISSING_DEMOS ? 'omit' : 'error', warn });
    return cached;
  };

  return {
    name: 'site-pages',
    configResolved(config) {
      root = config.root;
      command = config.command;
    },
    buildStart() {
      cached = undefined;
    },
    transformIndexHtml: {
      order: 'pre',
      handler(html, ctx) {
        const page = relative(root, ctx.filename).split(sep).join('/');
        return renderPage(readShell(html, page), page, site());
      },
    },
    // The search index, from the pages as built (after Vite has written their final HTML).
    generateBundle: {
      order: 'post',
      handler(_options, bundle) {
        const pages = Object.values(bundle)
          .filter((f) => f.type === 'asset' && f.fileName.endsWith('.html'))
          .map((f) => ({ file: f.fileName, html: String((f as { source: string | Uint8Array }).source) }));
        const entries = searchEntries(pages);
        this.emitFile({ type: 'asset', fileName: searchIndexFile, source: JSON.stringify({ entries }) });
      },
    },
    configureServer(server) {
      // Chapter texts, demo sources and the files of listings (shaders, src/gl, src/math) are read
      // by this plugin, not imported: reload on change.
      const reload = (file: string): void => {
        const rel = relative(root, file).split(sep).join('/');
        if (/^src\/chapters\/([^/]+\/text|literatur)\.html$/.test(rel) || /^src\/chapters\/.*\.demo\.ts$/.test(rel) || /^src\/(site|gl|math)\/.*\.ts$/.test(rel)
          || /\.(vert|frag)$/.test(rel)) {
          server.ws.send({ type: 'full-reload' });
        }
      };
      server.watcher.add(`${root}/src/chapters`);
      server.watcher.on('change', reload);
      server.watcher.on('add', reload);
      server.watcher.on('unlink', reload);
    },
  };
}
