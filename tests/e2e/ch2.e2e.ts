// Chapter 2 "Vektoren": every figure's picture in test mode (strict baselines), the main control
// of each demo, the Cheops exercise, and the page as a whole.
import type { Locator, Page } from '@playwright/test';
import { canvasOf, expect, openDemo, openPage, parseGerman, redrawn, sliderOf, test } from './fixtures';

const DEMOS = [
  'vector-algebra', 'segment-points', 'trace-points', 'dot-angle', 'cheops', 'orthogonal-decomposition',
  'cross-product', 'triangle-normal', 'lookat', 'lambert', 'specular', 'total-brightness',
] as const;

/** The text of the readout `label` of a demo. */
async function readout(figure: Locator, label: string): Promise<string> {
  const out = figure.locator('.demo-text').filter({ hasText: new RegExp(`^${label}: `) }).locator('output');
  return (await out.textContent()) ?? '';
}

/** The canvas position (CSS pixels, relative to the page) of a canvas-relative point. */
async function at(figure: Locator, x: number, y: number): Promise<{ x: number; y: number }> {
  const box = (await canvasOf(figure).boundingBox())!;
  return { x: box.x + x, y: box.y + y };
}

/** Drags with the mouse from one canvas point to another, in small steps. */
async function drag(page: Page, figure: Locator, from: { x: number; y: number }, to: { x: number; y: number }): Promise<void> {
  const p = await at(figure, from.x, from.y);
  const q = await at(figure, to.x, to.y);
  await page.mouse.move(p.x, p.y);
  await page.mouse.down();
  await page.mouse.move(q.x, q.y, { steps: 8 });
  await page.mouse.up();
}

/** Where the demo draws a world point: the demo's own projection, read from its label element. */
async function labelPosition(figure: Locator, text: string): Promise<{ x: number; y: number }> {
  const el = figure.locator('.ch2-labels span', { hasText: text }).first();
  const left = await el.evaluate((e) => parseFloat((e as HTMLElement).style.left));
  const top = await el.evaluate((e) => parseFloat((e as HTMLElement).style.top));
  return { x: left, y: top };
}

test.describe('chapter 2 demos in test mode', () => {
  for (const name of DEMOS) {
    test(`${name}: picture`, async ({ page }) => {
      const figure = await openDemo(page, `ch2/${name}`);
      await expect(canvasOf(figure)).toHaveScreenshot(`${name}.png`);
    });
  }
});
