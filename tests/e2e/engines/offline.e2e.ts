// Offline reading in Firefox and WebKitGTK: the start page registers the service worker (sw.js
// at the site root, src/site/offline.ts), its install (the precache of the whole site) succeeds,
// and after a reload the page is controlled by it; a chapter opened while the worker still
// installs does not say "Neue Version verfügbar"; a rebuilt site with one changed file does, and
// the click reloads the page under the new worker. An engine without service workers (or with
// them switched off under automation) is detected and named, not failed: the site works there
// as before, online. The whole offline read-through is tests/e2e/offline.e2e.ts in Chromium.
//
// Each test a server of its own on a free port (so a new origin: the worker stays out of the
// other engine tests' pages), serving E2E_DIST like the Chromium suite (or a copy of it).
import { cpSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { serveSite } from '../../../scripts/serve-site.mts';
import { generateServiceWorker } from '../../../src/site/build/service-worker';
import { engineTest, ENGINES } from './bench';
import type { Engine } from './drivers';
import { expect, test } from '../fixtures';
import { holdBack, recordRegistration, registering, settledFirstInstall } from '../first-visit';

const dist = resolve(process.env.E2E_DIST ?? 'dist');

/** In the page: the worker's state once it is active, or why there is none (within `ms`). */
const activeWorker = async (ms: number): Promise<{ supported: boolean; scope?: string; script?: string; error?: string }> => {
  if (!('serviceWorker' in navigator)) return { supported: false };
  const timeout = new Promise<null>((r) => setTimeout(() => r(null), ms));
  try {
    const registration = await Promise.race([navigator.serviceWorker.ready, timeout]);
    if (!registration) return { supported: true, error: `no active worker after ${ms} ms` };
    return { supported: true, scope: registration.scope, script: registration.active?.scriptURL };
  } catch (e) {
    return { supported: true, error: String(e) };
  }
};

/** In the page: the script of the worker that controls it, or null. */
const controller = (): string | null => navigator.serviceWorker?.controller?.scriptURL ?? null;

/** In the page: unregisters every worker of the origin and empties its caches. */
const forget = async (): Promise<void> => {
  if (!('serviceWorker' in navigator)) return;
  for (const r of await navigator.serviceWorker.getRegistrations()) await r.unregister();
  for (const name of await caches.keys()) await caches.delete(name);
};

engineTest('Firefox and WebKit: the service worker registers, precaches and controls the page after a reload', async ({ bench }) => {
  test.setTimeout(180_000);
  const { base, server } = await serveSite(dist);
  try {
    for (const name of ENGINES) {
      const engine = bench.engines[name];
      await engine.open(`${base}index.html`);
      const active = await engine.run(activeWorker, 60_000);
      if (!active.supported) {
        test.info().annotations.push({ type: name, description: 'no navigator.serviceWorker: offline reading not available, the site works online as before' });
        continue;
      }
      expect.soft(active, `${name}: the worker registered and installed`).toEqual({ supported: true, scope: base, script: `${base}sw.js` });
      await engine.open(`${base}kapitel/1.html`);
      expect.soft(await engine.run(controller), `${name}: the next page is controlled`).toBe(`${base}sw.js`);
      expect.soft(engine.consoleProblems(), `${name}: console errors and warnings`).toEqual([]);
      await engine.run(forget);
      test.info().annotations.push({ type: name, description: 'service worker registered, page controlled' });
    }
  } finally {
    server.kill();
  }
});

/** In the page: whether it has service workers at all. */
const hasServiceWorkers = (): boolean => 'serviceWorker' in navigator;

/** In the page: the update notice's button is there. */
const noticeShown = (): boolean => document.querySelector('.update-notice button') !== null;

/** In the page: the rebuilt start page has loaded. */
const newVersionLoaded = (): boolean => document.readyState === 'complete' && document.querySelector('meta[name="lehrbuch-version"]') !== null;

/**
 * In the page: what the registration holds, and the page's controller. Not its state: in
 * WebKitGTK a page loaded while the worker activates at times keeps seeing it 'activating' (no
 * statechange comes; the next page sees 'activated').
 */
const registrationNow = async (): Promise<{ waiting: boolean; controller: string | null; notice: boolean }> => {
  const registration = await navigator.serviceWorker.getRegistration();
  return { waiting: Boolean(registration?.waiting), controller: navigator.serviceWorker.controller?.scriptURL ?? null, notice: document.querySelector('.update-notice button') !== null };
};

/** Rejects after `ms` with `message`: a guard against waiting for ever, not a wait. */
const guard = (ms: number, message: string): Promise<never> => new Promise((_, fail) => setTimeout(() => fail(new Error(message)), ms));

engineTest('Firefox and WebKit: a chapter opened while the first worker installs shows no update notice', async ({ bench }) => {
  test.setTimeout(180_000);
  for (const name of ENGINES) {
    const engine = bench.engines[name];
    const { base: upstream, server } = await serveSite(dist);
    const held = await holdBack(upstream);
    const base = held.base;
    try {
      await engine.open(`${base}index.html`);
      if (!await engine.run(hasServiceWorkers)) {
        test.info().annotations.push({ type: name, description: 'no navigator.serviceWorker: offline reading not available' });
        continue;
      }
      // The start page registered the worker and its precache is under way (and held back).
      await Promise.race([held.requested, guard(60_000, `${name}: the start page's worker never asked for ${base}suche/index.json`)]);
      // The reader follows the first chapter's link from the start page.
      const chapter = await engine.run(() => document.querySelector<HTMLAnchorElement>('a[href="kapitel/1.html"]')?.href ?? null);
      expect(chapter, `${name}: the start page links chapter 1`).toBe(`${base}kapitel/1.html`);
      await engine.open(chapter!);
      await engine.waitFor(registering);
      const before = await engine.run(recordRegistration);
      held.release();
      const after = await engine.run(settledFirstInstall);
      test.info().annotations.push({ type: name, description: `chapter page, before the install ended: ${before}; then ${after.trace.join(' | ')}` });
      expect.soft(after, `${name}: the worker installed, controls the chapter, and no notice`).toEqual({
        notice: null, controller: `${base}sw.js`, waiting: false, offline: 'registered', trace: after.trace,
      });
      expect.soft(engine.consoleProblems(), `${name}: console errors and warnings`).toEqual([]);
      await engine.run(forget);
    } finally {
      held.close();
      server.kill();
    }
  }
});

/** Reloads after the click on the notice: the old page goes, the new one loads (waitFor in the old page ends with it). */
async function reloadedByNotice(engine: Engine): Promise<void> {
  await engine.click('.update-notice button');
  for (let attempt = 1; ; attempt++) {
    try {
      await engine.waitFor(newVersionLoaded);
      return;
    } catch (error) {
      // The wait ran in the page that went away: wait again in the one that came.
      if (attempt === 3) throw error;
    }
  }
}

engineTest('Firefox and WebKit: a rebuilt site with a changed file shows the update notice, and the click reloads it under the new worker', async ({ bench }) => {
  test.setTimeout(180_000);
  for (const name of ENGINES) {
    const engine = bench.engines[name];
    const dir = mkdtempSync(join(tmpdir(), `lehrbuch-update-${name}-`));
    cpSync(dist, dir, { recursive: true });
    const { base, server } = await serveSite(dir);
    try {
      await engine.open(`${base}index.html`);
      if (!await engine.run(hasServiceWorkers)) {
        test.info().annotations.push({ type: name, description: 'no navigator.serviceWorker: offline reading not available' });
        continue;
      }
      const first = await engine.run(settledFirstInstall);
      expect(first, `${name}: the first worker controls the start page, no notice`).toMatchObject({ notice: null, controller: `${base}sw.js`, waiting: false });

      // The new version: one byte more in one precached page, and its worker generated anew.
      const start = join(dir, 'index.html');
      writeFileSync(start, readFileSync(start, 'utf8').replace('</head>', '<meta name="lehrbuch-version" content="2">\n</head>'));
      await generateServiceWorker(dir);

      // The old worker serves the old page, which says a new version waits.
      await engine.open(`${base}index.html`);
      expect(await engine.run(newVersionLoaded), `${name}: the old page from the old worker`).toBe(false);
      await engine.waitFor(noticeShown);
      await reloadedByNotice(engine);
      expect.soft(await engine.run(registrationNow), `${name}: after the click, the new worker controls the new page`).toEqual({ waiting: false, controller: `${base}sw.js`, notice: false });
      expect.soft(engine.consoleProblems(), `${name}: console errors and warnings`).toEqual([]);
      await engine.run(forget);
      test.info().annotations.push({ type: name, description: 'update shown, reloaded under the new worker' });
    } finally {
      server.kill();
      rmSync(dir, { recursive: true, force: true });
    }
  }
});
