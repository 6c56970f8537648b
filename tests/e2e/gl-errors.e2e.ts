// Every figure of every chapter draws without a GL error, on the runtime path of the project
// (chromium: OffscreenCanvas + ImageBitmaps; chromium-element: a <canvas> + drawImage): each
// figure is scrolled into view until it drew, its pixels are read back (not one uniform colour
// unless it is the cleared canvas of 1.8.1), and then the shared context reports NO_ERROR.
import { canvasPixels, expect, glPathParam, test, waitReady } from './fixtures';
import { readingPages } from './site-pages';

for (const path of readingPages().filter((p) => p.startsWith('kapitel/'))) {
  test(`${path}: every figure draws and leaves gl.getError() === NO_ERROR`, { tag: '@every-path' }, async ({ page }) => {
    test.setTimeout(120_000);
    await page.goto(`${path}?test${glPathParam()}`);
    await waitReady(page);
    const figures = await page.locator('figure[data-demo]').all();
    expect(figures.length).toBeGreaterThan(0);
    for (const figure of figures) {
      const demo = await figure.getAttribute('data-demo');
      await figure.locator('canvas.demo-canvas').scrollIntoViewIfNeeded();
      await expect(figure).toHaveAttribute('data-frames', /^[1-9]\d*$/);
      const pixels = await canvasPixels(figure.locator('canvas.demo-canvas'));
      expect(pixels.opaque, `${demo} is drawn`).toBe(true);
      if (demo !== 'ch1/my-first-gl') expect(pixels.varied, `${demo} shows more than one colour`).toBe(true);
      expect(await page.evaluate(() => window.__gl!.glError()), `${demo}: gl.getError()`).toBe(0);
    }
  });
}
