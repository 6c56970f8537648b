// Reliability over EVERY page of the built site, served under a sub-path (/lehrbuch/) with a
// strict Content-Security-Policy: hygiene, every canvas draws, context loss and a GPU-process
// crash are survived, number fields refuse garbage, mount/dispose leaks nothing.
import { type Locator, type Page } from '@playwright/test';
import { canvasPixels, expect, frames, test, waitReady } from './fixtures';
import { readingPages, sitePages } from './site-pages';

// A page holds up to ~25 figures, each drawn in SwiftShader: give each page test room.
test.describe.configure({ timeout: 240_000 });

/** Scrolls every figure of the page into view, one after the other, until each has drawn. */
async function showEveryFigure(page: Page): Promise<Locator[]> {
  const figures = await page.locator('figure[data-demo]').all();
  for (const figure of figures) {
    await figure.scrollIntoViewIfNeeded();
    await expect(figure).toHaveAttribute('data-frames', /^[1-9]\d*$/, { timeout: 20_000 });
  }
  return figures;
}

/** Figures whose picture is one colour by design: the notes' empty window (1.8, MyFirstGL). */
const UNIFORM_BY_DESIGN = new Set(['ch1/my-first-gl']);

/**
 * True when the demo's canvas shows a frame: opaque pixels, and more than one colour unless the
 * figure is one colour by design (read back through a 2D canvas).
 */
async function drawsSomething(figure: Locator): Promise<boolean> {
  const uniformOk = UNIFORM_BY_DESIGN.has((await figure.getAttribute('data-demo')) ?? '');
  const { opaque, varied } = await canvasPixels(figure.locator('canvas.demo-canvas'));
  return opaque && (varied || uniformOk);
}

/**
 * Collects what must not happen on any page: console errors and warnings, uncaught exceptions,
 * failed requests, HTTP errors, requests leaving the site, and Content-Security-Policy violations.
 */
async function watchHygiene(page: Page, baseURL: string | undefined): Promise<string[]> {
  const problems: string[] = [];
  const site = new URL(baseURL ?? 'http://127.0.0.1/lehrbuch/');
  page.on('console', (m) => {
    // the config blocks the service worker in the tests (playwright.config.ts), and says so
    if (m.text() === 'Service Worker registration blocked by Playwright') return;
    if (m.type() === 'error' || m.type() === 'warning') problems.push(`${m.type()}: ${m.text()}`);
  });
  page.on('pageerror', (e) => problems.push(`uncaught: ${e.message}`));
  page.on('requestfailed', (r) => problems.push(`failed: ${r.url()} ${r.failure()?.errorText ?? ''}`));
  page.on('response', (r) => { if (r.status() >= 400) problems.push(`HTTP ${r.status()}: ${r.url()}`); });
  page.on('request', (r) => {
    const url = new URL(r.url());
    if (url.protocol !== 'data:' && url.protocol !== 'blob:' && (url.origin !== site.origin || !url.pathname.startsWith(site.pathname))) {
      problems.push(`request outside the site: ${r.url()}`);
    }
  });
  await page.addInitScript(() => {
    document.addEventListener('securitypolicyviolation', (e) => {
      console.error(`CSP violation: ${e.violatedDirective} ${e.blockedURI}`);
    });
  });
  return problems;
}

/** The page declares a strict policy itself, so it holds on any static server too. */
async function expectStrictCsp(page: Page): Promise<void> {
  const csp = await page.locator('meta[http-equiv="Content-Security-Policy"]').getAttribute('content');
  expect(csp).toContain("script-src 'self'");
  expect(csp).not.toContain('unsafe-eval');
  expect(await page.locator('script:not([src])').count(), 'inline scripts').toBe(0);
}

/** Types each garbage value into every number field, committing it as typing would (input, Enter, change). */
async function typeGarbageIntoEveryNumberField(page: Page): Promise<number> {
  // In the page, as one batch: Playwright's fill and press per field cost minutes on the larger pages.
  return page.locator('figure[data-demo] input.demo-number:visible:enabled').evaluateAll((inputs) => {
    for (const input of inputs as HTMLInputElement[]) {
      for (const value of ['abc', '1e999', '-', '', '-1e9', '1e9']) {
        input.value = value;
        input.dispatchEvent(new Event('input', { bubbles: true }));
        input.dispatchEvent(new KeyboardEvent('keydown', { key: 'Enter', bubbles: true }));
        input.dispatchEvent(new Event('change', { bubbles: true }));
      }
    }
    return inputs.length;
  });
}

for (const path of sitePages().filter((p) => !readingPages().includes(p))) {
  test(`${path}: no console error or warning, no failed or foreign request, no CSP violation, under a sub-path`, async ({ page, baseURL }) => {
    expect(new URL(baseURL!).pathname).toBe('/lehrbuch/');
    const problems = await watchHygiene(page, baseURL);
    await page.goto(path);
    await expectStrictCsp(page);
    await page.waitForLoadState('networkidle');
    expect(problems).toEqual([]);
  });
}

for (const path of readingPages()) {
  // Every gate of a reading page in one pass over it, each figure checked after each step
  // (showing every figure is what costs the time): the page is served under a sub-path with a
  // strict CSP and stays free of console errors, warnings and failed or foreign requests; every
  // canvas draws something in test mode; garbage typed into every number field leaves the demos
  // drawing and free of NaN; every figure draws again after WEBGL_lose_context and restore; and
  // again after a real GPU-process crash, after which Chromium restores the context (on an
  // OffscreenCanvas it then hands out empty bitmaps from createImageBitmap(canvas), which is
  // why the runtime takes frames by transferToImageBitmap, see src/gl/host/presenter.ts). Chromium restarts a
  // crashed GPU process only a few times per browser, so each page gets a browser of its own.
  test(`${path}: clean under a sub-path with a strict CSP; every canvas draws, also after garbage input, a context loss and a GPU-process crash`, async ({ playwright, launchOptions, baseURL }) => {
    expect(new URL(baseURL!).pathname).toBe('/lehrbuch/');
    const browser = await playwright.chromium.launch(launchOptions);
    try {
      const context = await browser.newContext({
        baseURL, viewport: { width: 1200, height: 900 }, deviceScaleFactor: 1, colorScheme: 'light', locale: 'de-DE',
      });
      const page = await context.newPage();
      const problems = await watchHygiene(page, baseURL);
      await page.goto(`${path}?test`);
      await expectStrictCsp(page);
      await waitReady(page);
      const figures = await showEveryFigure(page);
      for (const figure of figures) {
        await expect(figure).not.toHaveAttribute('data-error');
        expect(await drawsSomething(figure), await figure.getAttribute('data-demo') ?? '').toBe(true);
      }
      await page.waitForLoadState('networkidle');
      if (figures.length === 0) {
        expect(problems).toEqual([]);
        return;
      }

      const fields = await typeGarbageIntoEveryNumberField(page);
      if (path.startsWith('kapitel/')) expect(fields).toBeGreaterThan(0);

      const drawsAgain = async (after: string, before: number[]) => {
        for (const [i, figure] of figures.entries()) {
          const name = await figure.getAttribute('data-demo');
          await figure.scrollIntoViewIfNeeded();
          await expect.poll(() => frames(figure), { timeout: 20_000, message: `${name} after ${after}` }).toBeGreaterThan(before[i]!);
          await expect(figure, `${name} after ${after}`).not.toHaveAttribute('data-error');
          expect(await drawsSomething(figure), `${name} after ${after}`).toBe(true);
          const text = await figure.locator('.demo-readouts, .demo-status').allTextContents();
          expect(text.join(' '), `${name}: readouts after ${after}`).not.toMatch(/NaN|Infinity|undefined/);
        }
      };

      await page.evaluate(() => window.scrollTo(0, 0));
      let before = await Promise.all(figures.map(frames));
      await page.evaluate(() => window.__gl!.loseContext());
      await page.evaluate(() => window.__gl!.restoreContext());
      await drawsAgain('garbage input and a context loss', before);
      expect(await page.evaluate(() => window.__gl!.contexts)).toBe(1);

      await page.evaluate(() => window.scrollTo(0, 0));
      before = await Promise.all(figures.map(frames));
      const cdp = await browser.newBrowserCDPSession();
      await cdp.send('Browser.crashGpuProcess' as never);
      await expect.poll(() => page.evaluate(() => window.__gl!.restores), { timeout: 20_000 }).toBe(2);
      expect(await page.evaluate(() => window.__gl!.losses)).toBe(2);
      await drawsAgain('a GPU-process crash', before);
      // Chromium's own notice of the loss this test caused with WEBGL_lose_context is expected.
      expect(problems.filter((p) => p !== 'warning: WebGL: CONTEXT_LOST_WEBGL: loseContext: context lost')).toEqual([]);
    } finally {
      await browser.close();
    }
  });
}

test('mounting and disposing every demo 200 times in all leaves the GL objects where they started', async ({ page }) => {
  test.setTimeout(180_000);
  await page.goto('demos.html?test');
  const names = await page.locator('.gallery-list a').allTextContents();
  expect(names.length).toBeGreaterThan(0);
  await page.goto(`demos.html?demo=${encodeURIComponent(names[0]!)}&test`);
  await waitReady(page);
  const result = await page.evaluate(async (all) => {
    // One round first, so caches that live as long as the page (compiled shaders) exist already.
    for (const name of all) (await window.__mountDemo!(name))();
    const before = window.__gl!.resources();
    for (let i = 0; i < 200; i++) {
      const dispose = await window.__mountDemo!(all[i % all.length]!);
      await window.__gl!.nextPass();
      dispose();
    }
    await window.__gl!.nextPass();
    return { before, after: window.__gl!.resources() };
  }, names);
  expect(result.after).toEqual(result.before);
});
