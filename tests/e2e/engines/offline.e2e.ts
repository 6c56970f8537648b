// Offline reading in Firefox and WebKitGTK: the start page registers the service worker (sw.js
// at the site root, src/site/offline.ts), its install (the precache of the whole site) succeeds,
// and after a reload the page is controlled by it. An engine without service workers (or with
// them switched off under automation) is detected and named, not failed: the site works there
// as before, online. The whole offline read-through is tests/e2e/offline.e2e.ts in Chromium.
//
// A server of its own on a free port (so a new origin: the worker stays out of the other
// engine tests' pages), serving E2E_DIST like the Chromium suite.
import { resolve } from 'node:path';
import { serveSite } from '../../../scripts/serve-site.mts';
import { engineTest, ENGINES } from './bench';
import { expect, test } from '../fixtures';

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
