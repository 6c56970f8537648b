// Vite plugin: every HTML page of the site is a tiny shell (`<body data-page="ch1">` + the module
// script); this plugin builds the full document around it in dev and build (see src/site/README.md).
import { relative, sep } from 'node:path';
import { createServerModuleRunner, type Plugin, type ViteDevServer } from 'vite';
import type { ModuleRunner } from 'vite/module-runner';
import { type DemoAspects, loadDemoAspects } from './headers.ts';
import { readShell, renderPage } from './shell.ts';
import { searchEntries } from './search-index.ts';
import { loadSite, type Site } from './site.ts';

/** Where the build writes the search index, relative to the site root (src/site/search.ts reads it). */
export const searchIndexFile = 'suche/index.json';

export function sitePages(): Plugin {
  let root = process.cwd();
  let command: 'build' | 'serve' = 'build';
  let cached: Site | undefined;
  let dev: ViteDevServer | undefined;
  let devRunner: ModuleRunner | undefined;
  // The demo modules' headers: loaded once for a build; in dev through the dev server, again after a change.
  let headers: Promise<DemoAspects> | undefined;
  const warned = new Set<string>();
  const warn = (message: string): void => {
    if (warned.has(message)) return;
    warned.add(message);
    console.warn(`[site] ${message}`);
  };
  const aspects = (): Promise<DemoAspects> => {
    if (command === 'serve' && dev) {
      // While a demo is being written it may not load: its page still shows, the figure's place not kept.
      const runner = (devRunner ??= createServerModuleRunner(dev.environments.ssr, { hmr: false }));
      headers ??= loadDemoAspects(root, { importModule: (path) => runner.import(path), onError: (e) => warn(e.message) });
    }
    headers ??= loadDemoAspects(root);
    return headers;
  };
  // In dev every request reads the texts afresh; a build reads them once.
  const site = async (): Promise<Site> => {
    const demoAspects = await aspects();
    if (command === 'serve') return loadSite({ root, missingDemo: 'placeholder', warn, demoAspects });
    // A shipped build never lacks a figure: a figure without its demo fails the build.
    // SITE_ALLOW_MISSING_DEMOS=1 leaves such figures out instead, while a chapter is being written.
    cached ??= loadSite({ root, missingDemo: process.env.SITE_ALLOW_MISSING_DEMOS ? 'omit' : 'error', warn, demoAspects });
    return cached;
  };

  return {
    name: 'site-pages',
    configResolved(config) {
      root = config.root;
      command = config.command;
    },
    async buildStart() {
      cached = undefined;
      if (command !== 'build') return;
      headers = undefined;
      await aspects();     // a module without a valid header fails the build here, named
    },
    transformIndexHtml: {
      order: 'pre',
      async handler(html, ctx) {
        const page = relative(root, ctx.filename).split(sep).join('/');
        return renderPage(readShell(html, page), page, await site());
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
      dev = server;
      // Chapter texts, demo sources and the files of listings (shaders, src/gl, src/math) are read
      // by this plugin, not imported: reload on change.
      const reload = (file: string): void => {
        const rel = relative(root, file).split(sep).join('/');
        if (/^src\/.*\.ts$|\.(vert|frag)$/.test(rel)) {
          // a header may take its sources from any module the demo imports
          headers = undefined;
          devRunner?.clearCache();
        }
        if (/^src\/chapters\/([^/]+\/text(\/[^/]+)?|literatur)\.html$/.test(rel) || /^src\/chapters\/.*\.demo\.ts$/.test(rel) || /^src\/(site|gl|math)\/.*\.ts$/.test(rel)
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
