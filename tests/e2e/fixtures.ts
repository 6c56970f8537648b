// Shared Playwright fixtures for every e2e test of the site. Use them instead of
// '@playwright/test' directly:
//
//   import { test, expect, openDemo, redrawn, readMatrix } from './fixtures';
//   test('the slider turns the camera', async ({ page }) => {
//     const figure = await openDemo(page, 'ch1/my-first-3d');
//     const before = await readMatrix(figure, 'V');
//     await redrawn(figure, () => page.keyboard.press('ArrowLeft'));   // after a click on the canvas
//     ...
//   });
//
// Every test using `page` fails at the end when the page logged a console error (or threw),
// or when a request left the site's origin. A test that expects a console error declares it:
//   test.use({ allowConsoleErrors: [/Shader/] });
import { test as base, expect, type Locator, type Page } from '@playwright/test';
import { animationFrames as animationFramesInPage, isReady, scrollAtRest as scrollAtRestInPage, settled as settledInPage } from './engines/in-page';
import { canvasPicture, pixel, type Rgba } from './pixels';

export { expect };
export * from './pixels';

interface GuardOptions {
  /** Console errors matching one of these do not fail the test. */
  allowConsoleErrors: RegExp[];
}

/**
 * Watches `page` for console errors (except those matching `allow`), uncaught exceptions and
 * requests leaving `baseURL`'s origin; the returned check fails the test on any of them.
 */
export function guardPage(page: Page, baseURL: string | undefined, allow: RegExp[] = []): () => void {
  const origin = new URL(baseURL ?? 'http://127.0.0.1/').origin;
  const errors: string[] = [];
  const foreign: string[] = [];
  page.on('console', (m) => {
    if (m.type() === 'error' && !allow.some((re) => re.test(m.text()))) errors.push(m.text());
  });
  page.on('pageerror', (e) => errors.push(`uncaught: ${e.message}`));
  page.on('request', (r) => {
    const url = new URL(r.url());
    if (url.protocol === 'data:' || url.protocol === 'blob:') return;
    if (url.origin !== origin) foreign.push(r.url());
  });
  return () => {
    expect(foreign, 'requests that left the site').toEqual([]);
    expect(errors, 'console errors').toEqual([]);
  };
}

export const test = base.extend<GuardOptions>({
  allowConsoleErrors: [[], { option: true }],
  page: async ({ page, baseURL, allowConsoleErrors }, use) => {
    const check = guardPage(page, baseURL, allowConsoleErrors);
    await use(page);
    check();
  },
});

/**
 * Every figure of the page is mounted: its canvas is in place and it reported no error. Whether
 * each one also draws (scrolled into view, after a context loss, after a GPU crash) is checked
 * once per page by the reliability suite, since drawing every figure is what costs the time.
 */
export async function expectEveryFigureMounted(page: Page, count: number): Promise<void> {
  await expect(page.locator('figure[data-demo]')).toHaveCount(count);
  await expect(page.locator('figure[data-demo][data-mounted] canvas.demo-canvas')).toHaveCount(count);
  await expect(page.locator('figure[data-demo][data-error]')).toHaveCount(0);
}

/** Waits until the page in test mode reports every visible demo drawn (in-page.ts isReady). */
export async function waitReady(page: Page): Promise<void> {
  await page.waitForFunction(isReady);
}

/** Waits until the page has shown two more frames: what a change started has been laid out and drawn. */
export async function twoFrames(page: Page): Promise<void> {
  await animationFrames(page, 2);
}

/** Waits until the page has shown `n` more frames (outside test mode, where `settled` is not there). */
export async function animationFrames(page: Page, n: number): Promise<void> {
  await page.evaluate(animationFramesInPage, { n });
}

/**
 * Test mode: waits until nothing of the runtime is scheduled (in-page.ts settled): before a test
 * asserts that something did not happen (no frame drawn, no figure mounted, no jump).
 */
export async function settled(page: Page, timeoutMs?: number): Promise<void> {
  await page.evaluate(settledInPage, { timeoutMs });
}

/** Waits until the page's scroll position stood still over two frames (in-page.ts scrollAtRest). */
export async function scrollAtRest(page: Page): Promise<void> {
  await page.evaluate(scrollAtRestInPage);
}

/**
 * The runtime path this Playwright project forces (`metadata.glPath` in playwright.config.ts,
 * e.g. 'element+2d'), as the query parameter test mode reads; '' for the browser's own choice.
 */
export function glPathParam(): string {
  const path = test.info().project.metadata?.glPath as string | undefined;
  return path ? `&glpath=${encodeURIComponent(path)}` : '';
}

/** Opens a site page (e.g. 'kapitel/1.html') in test mode and waits until its visible demos drew. */
export async function openPage(page: Page, path: string): Promise<void> {
  const [address = '', hash] = path.split('#');
  await page.goto(address + (address.includes('?') ? '&test' : '?test') + glPathParam() + (hash === undefined ? '' : `#${hash}`));
  await waitReady(page);
}

/** Opens one demo in the gallery in test mode and waits until it drew; returns its <figure>. */
export async function openDemo(page: Page, name: string): Promise<Locator> {
  await openPage(page, `demos.html?demo=${encodeURIComponent(name)}`);
  const figure = page.locator(`figure[data-demo="${name}"]`).first();
  await expect(figure).toHaveAttribute('data-frames', /^[1-9]\d*$/);
  return figure;
}

/** openDemo with the HTML text labels hidden (hideLabels), for strict screenshots of figures with labels. */
export async function openDemoWithoutLabels(page: Page, name: string): Promise<Locator> {
  const figure = await openDemo(page, name);
  await hideLabels(page);
  return figure;
}

/**
 * One test per demo `<chapter>/<name>` of `names`: its canvas in the gallery in test mode against
 * the strict baseline `<prefix><name>.png` of the calling test file (playwright.config.ts
 * snapshotPathTemplate), tagged `@every-path`: it runs on every runtime path. `labels: 'hidden'`: the HTML labels over the canvas are hidden first,
 * so fonts stay out of the picture.
 */
export function everyFigureAgainstItsBaseline(chapter: string, names: readonly string[], { labels = 'shown', prefix = '' }: { labels?: 'shown' | 'hidden'; prefix?: string } = {}): void {
  for (const name of names) {
    // the demo's whole name in the title: Playwright reports these tests at this line, not in the chapter's file
    test(`${chapter}/${name}: the picture matches its baseline`, { tag: '@every-path' }, async ({ page }) => {
      const figure = await (labels === 'hidden' ? openDemoWithoutLabels : openDemo)(page, `${chapter}/${name}`);
      await expect(canvasOf(figure)).toHaveScreenshot(`${prefix}${name}.png`);
    });
  }
}

/** The demo's canvas: the element to screenshot. */
export function canvasOf(figure: Locator): Locator {
  return figure.locator('canvas.demo-canvas');
}

/** Frames the demo in `figure` has drawn so far. */
export async function frames(figure: Locator): Promise<number> {
  return Number(await figure.getAttribute('data-frames'));
}

/** Runs `action` and waits until the demo drew at least one more frame. */
export async function redrawn(figure: Locator, action: () => Promise<unknown>): Promise<void> {
  const before = await frames(figure);
  await action();
  await expect.poll(() => frames(figure)).toBeGreaterThan(before);
}

/** Test mode: advances every playing animation of the page by n frames of 1/60 s. */
export async function step(page: Page, n: number): Promise<void> {
  await page.evaluate((k) => window.__gl!.step(k), n);
}

/** The matrix readout `label` ('M', 'V', 'P', ...) of a demo, as rows of numbers. */
export async function readMatrix(figure: Locator, label: string): Promise<number[][]> {
  const rows = await figure.locator(`[data-matrix="${label}"] tr`).evaluateAll((trs) =>
    trs.map((tr) => [...tr.querySelectorAll('td')].map((td) => td.textContent ?? '')));
  return rows.map((r) => r.map(parseGerman));
}

/** Parses a number as the readouts show it: '−0,50' -> -0.5. */
export function parseGerman(text: string): number {
  return Number(text.trim().replace('−', '-').replace(',', '.'));
}

/** The slider of a demo by its label, with its number field. */
export function sliderOf(figure: Locator, label: string): { range: Locator; number: Locator } {
  const control = figure.locator('.demo-slider').filter({ has: figure.page().getByText(label, { exact: true }) });
  return { range: control.locator('input[type="range"]'), number: control.locator('input.demo-number') };
}

/** RGBA of the demo's canvas at (x, y) in canvas pixels (from the top left). Default: the centre. */
export async function pixelAt(figure: Locator, x?: number, y?: number): Promise<Rgba> {
  const p = await canvasPicture(canvasOf(figure));
  return pixel(p, x ?? p.width >> 1, y ?? p.height >> 1);
}

/** Types `value` into the number field of the slider `label`, presses Enter and waits for the redraw. */
export async function setSlider(figure: Locator, label: string, value: string): Promise<void> {
  const { number } = sliderOf(figure, label);
  await redrawn(figure, async () => {
    await number.fill(value);
    await number.press('Enter');
  });
}

/**
 * Runs `action` (which may scroll the canvas out of view, e.g. typing into a table below it), then
 * brings the canvas back into view and waits until the demo drew the change.
 */
export async function redrawnBelow(figure: Locator, action: () => Promise<unknown>): Promise<void> {
  const before = await frames(figure);
  await action();
  await canvasOf(figure).scrollIntoViewIfNeeded();
  await expect.poll(() => frames(figure)).toBeGreaterThan(before);
}

/** Hides the HTML text labels over every canvas of the page, so fonts stay out of the pictures. */
export async function hideLabels(page: Page): Promise<void> {
  await page.addStyleTag({ content: '.gl-labels { visibility: hidden !important; }' });
}

/** The demo's canvas as it looks now (with any HTML labels over it), for before/after comparisons. */
export function picture(figure: Locator): Promise<Buffer> {
  return canvasOf(figure).screenshot();
}

/** The demo's canvas without the HTML labels over it (they stay hidden on the page afterwards). */
export async function pictureWithoutLabels(figure: Locator): Promise<Buffer> {
  await hideLabels(figure.page());
  return picture(figure);
}

function escapeRegExp(text: string): string {
  return text.replace(/[.*+?^${}()|[\]\\]/g, '\\$&');
}

/** The output of the text readout whose label is exactly `label` ("label: value"). */
export function readout(figure: Locator, label: string): Locator {
  return figure.locator('.demo-text').filter({ has: figure.page().locator('.demo-label', { hasText: new RegExp(`^${escapeRegExp(label)}: $`) }) }).locator('output');
}

/** The output of the text readout whose label starts with `start`. */
export function readoutStartingWith(figure: Locator, start: string): Locator {
  return figure.locator('.demo-text').filter({ has: figure.page().locator('.demo-label', { hasText: new RegExp(`^${escapeRegExp(start)}`) }) }).locator('output');
}
