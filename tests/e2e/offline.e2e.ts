// Offline after one visit (src/site/offline.ts, src/site/build/service-worker.ts): the start
// page installs the service worker, which precaches every file of the built site; then the
// server is stopped and the context goes offline, and every reading page still loads, its
// fonts load and its figures draw. And a rebuilt site with one changed file makes the open page
// say "Neue Version verfügbar – neu laden"; the click reloads it under the new worker. A chapter
// opened while the first worker still installs does not say so (tests/e2e/first-visit.ts).
//
// Each test runs its own server (scripts/serve.mjs) on a free port, so it can stop it (nothing
// can then come from the network) or change the files it serves.
import { cpSync, mkdtempSync, readdirSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, relative, resolve } from 'node:path';
import type { Browser, BrowserContext, Page } from '@playwright/test';
import { generateServiceWorker, notPrecached, serviceWorkerFile } from '../../src/site/build/service-worker';
import { serveSite } from '../../scripts/serve-site.mts';
import { expect, guardPage, test, waitReady } from './fixtures';
import { holdBack, recordRegistration, registering, settledFirstInstall } from './first-visit';

const dist = resolve(process.env.E2E_DIST ?? 'dist');
const updateText = 'Neue Version verfügbar – neu laden';

/** Every file under `dir`, as paths relative to it with '/'. */
function filesOf(dir: string): string[] {
  return readdirSync(dir, { recursive: true, withFileTypes: true })
    .filter((e) => e.isFile())
    .map((e) => relative(dir, join(e.parentPath, e.name)).split('\\').join('/'))
    .sort();
}

/** notPrecached's globs ('**' any folders, '*' within a name) as one test. */
function excluded(path: string): boolean {
  return notPrecached.some(({ glob }) => new RegExp(`^${glob.replace(/[.+^${}()|[\]\\]/g, '\\$&').replace(/\*\*\//g, '(?:.*/)?').replace(/\*/g, '[^/]*')}$`).test(path));
}

/** A new context and page on `base`, watched for console errors and requests leaving the site. */
async function openContext(browser: Browser, base: string): Promise<{ context: BrowserContext; page: Page; check: () => void }> {
  const context = await browser.newContext({ baseURL: base, serviceWorkers: 'allow', viewport: { width: 1200, height: 900 }, locale: 'de-DE' });
  const page = await context.newPage();
  return { context, page, check: guardPage(page, base) };
}

/** Waits until the worker is active (its precache complete: install succeeded) and controls the page. */
async function controlled(page: Page): Promise<string> {
  return page.evaluate(async () => {
    const registration = await navigator.serviceWorker.ready;
    if (!navigator.serviceWorker.controller) {
      await new Promise((r) => navigator.serviceWorker.addEventListener('controllerchange', r, { once: true }));
    }
    return `${registration.scope} ${navigator.serviceWorker.controller!.scriptURL}`;
  });
}

/** The paths (relative to `base`, without the query) of everything in the page's caches. */
async function cached(page: Page, base: string): Promise<string[]> {
  const urls = await page.evaluate(async () => {
    const all: string[] = [];
    for (const name of await caches.keys()) for (const r of await (await caches.open(name)).keys()) all.push(r.url);
    return all;
  });
  return urls.map((u) => new URL(u).pathname.slice(new URL(base).pathname.length)).sort();
}

test('after one visit every page reads offline: text, fonts, figures and the search', async ({ browser }) => {
  test.setTimeout(120_000);
  const started = Date.now();
  const { base, server } = await serveSite(dist);
  const { context, page, check } = await openContext(browser, base);
  try {
    await page.goto('index.html');
    expect(await controlled(page)).toBe(`${base} ${base}${serviceWorkerFile}`);
    // Everything the build wrote is in the precache, except what is excluded on purpose.
    const expected = filesOf(dist).filter((f) => f !== serviceWorkerFile && !excluded(f));
    expect(await cached(page, base)).toEqual(expected);
    const installed = Date.now();

    // No network at all from here: the server is gone, the context offline.
    server.kill();
    await context.setOffline(true);
    const pages = expected.filter((f) => f.endsWith('.html') && f !== 'demos.html');
    expect(pages).toEqual(expect.arrayContaining(['index.html', 'glossar.html', 'literatur.html', 'quelltext.html', ...[1, 2, 3, 4, 5, 6, 7, 8].map((n) => `kapitel/${n}.html`)]));
    const times: string[] = [];
    for (const path of pages) {
      const t0 = Date.now();
      await page.goto(`${path}?test`);
      await expect(page.locator('h1').first(), path).toBeVisible();
      await waitReady(page);
      const fonts = await page.evaluate(async () => {
        await document.fonts.ready;
        return [...document.fonts].filter((f) => f.status === 'error').map((f) => f.family);
      });
      expect(fonts, `${path}: fonts that failed`).toEqual([]);
      // A few figures per chapter draw: those in view at the top (test mode's data-ready waited
      // for them) and the last one, scrolled into view: each loads its module, shaders and
      // textures from the cache.
      const figures = page.locator('figure[data-demo]');
      const n = await figures.count();
      if (path.startsWith('kapitel/')) expect(n, `${path}: figures`).toBeGreaterThan(0);
      for (const i of [...new Set([0, n - 1])].filter((k) => k >= 0 && k < n)) {
        const figure = figures.nth(i);
        await figure.scrollIntoViewIfNeeded();
        await expect(figure, `${path}: figure ${i + 1} of ${n} draws`).toHaveAttribute('data-frames', /^[1-9]\d*$/, { timeout: 15_000 });
        await expect(figure, `${path}: figure ${i + 1} of ${n}`).not.toHaveAttribute('data-error', /.*/);
      }
      times.push(`${path} ${((Date.now() - t0) / 1000).toFixed(1)}`);
    }
    // The search, its script and its index from the cache: on the last page, a word of chapter 8.
    expect(expected).toContain('suche/index.json');
    await page.keyboard.press('/');
    await page.getByRole('searchbox', { name: 'Suchbegriffe' }).fill('Nebel');
    await expect(page.getByRole('dialog', { name: 'Im Buch suchen' }).getByRole('status')).toHaveText(/^\d+ Treffer für «Nebel»/);
    await expect(page.locator('.search-results a').first()).toContainText('Kapitel 8');
    test.info().annotations.push({ type: 'time', description: `install ${((installed - started) / 1000).toFixed(1)} s, ${pages.length} pages offline ${((Date.now() - installed) / 1000).toFixed(1)} s (${times.join(', ')})` });
    check();
  } finally {
    await context.close();
    server.kill();
  }
});

test('a rebuilt site with a changed file shows "Neue Version verfügbar – neu laden", and the click reloads it under the new worker', async ({ browser }) => {
  test.setTimeout(90_000);
  const dir = mkdtempSync(join(tmpdir(), 'lehrbuch-update-'));
  cpSync(dist, dir, { recursive: true });
  const { base, server } = await serveSite(dir);
  const { context, page, check } = await openContext(browser, base);
  try {
    await page.goto('index.html');
    await controlled(page);
    const notice = page.getByRole('status').filter({ hasText: updateText });
    await expect(notice).toHaveCount(0);

    // The new version: one byte more in one precached page, and its worker generated anew.
    const start = join(dir, 'index.html');
    writeFileSync(start, readFileSync(start, 'utf8').replace('</head>', '<meta name="lehrbuch-version" content="2">\n</head>'));
    await generateServiceWorker(dir);

    // The old worker still serves the old page, and the page says a new version waits.
    await page.reload();
    await expect(page.locator('meta[name="lehrbuch-version"]')).toHaveCount(0);
    const button = notice.getByRole('button', { name: updateText });
    await expect(button).toBeVisible({ timeout: 30_000 });
    // By keyboard: it is a button in the tab order.
    await button.focus();
    const reloaded = page.waitForEvent('load');
    await page.keyboard.press('Enter');
    await reloaded;
    await expect(page.locator('meta[name="lehrbuch-version"]')).toHaveCount(1);
    await expect(page.getByRole('button', { name: updateText })).toHaveCount(0);
    expect(await page.evaluate(async () => {
      const registration = await navigator.serviceWorker.getRegistration();
      return [registration?.waiting === null, navigator.serviceWorker.controller?.state];
    })).toEqual([true, 'activated']);
    check();
  } finally {
    await context.close();
    server.kill();
    rmSync(dir, { recursive: true, force: true });
  }
});

test('a chapter opened while the first worker installs shows no update notice', async ({ browser }) => {
  test.setTimeout(90_000);
  const { base: upstream, server } = await serveSite(dist);
  const held = await holdBack(upstream);
  const { context, page, check } = await openContext(browser, held.base);
  try {
    await page.goto('index.html');
    // The start page registered the worker and its precache is under way (and held back).
    await held.requested;
    await page.locator('a[href="kapitel/1.html"]').first().click();
    await page.waitForURL('**/kapitel/1.html');
    await page.waitForFunction(registering);
    const before = await page.evaluate(recordRegistration);
    held.release();
    const after = await page.evaluate(settledFirstInstall);
    test.info().annotations.push({ type: 'chromium', description: `chapter page, before the install ended: ${before}; then ${after.trace.join(' | ')}` });
    expect(after).toEqual({ notice: null, controller: `${held.base}${serviceWorkerFile}`, waiting: false, offline: 'registered', trace: after.trace });
    await expect(page.getByRole('button', { name: updateText })).toHaveCount(0);
    check();
  } finally {
    await context.close();
    held.close();
    server.kill();
  }
});
