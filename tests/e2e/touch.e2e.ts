// Figures on a phone (390 x 844, touch): a vertical swipe that starts on a figure scrolls the
// page, a sideways drag orbits (azimuth only), two fingers change the elevation, and a finger on
// a draggable point drags the point instead of the page. The touches go through CDP
// (Input.dispatchTouchEvent), so Chromium runs its own gesture handling and touch-action as on a
// phone. Then, on the desktop: an orbit drag past 180° azimuth wraps round to −180°, and the
// bitmap of chapter 3 marks the pixel under the mouse.
import type { CDPSession, Locator, Page } from '@playwright/test';
import { canvasOf, expect, openDemo, openPage, parseGerman, sliderOf, test } from './fixtures';

interface Point {
  x: number;
  y: number;
}

/** Touch points moved in `steps` steps from `from` to `to` (all fingers by the same offset), then lifted. */
async function touchDrag(cdp: CDPSession, from: Point[], dx: number, dy: number, steps = 12): Promise<void> {
  const at = (k: number) => from.map((p, id) => ({ x: p.x + (dx * k) / steps, y: p.y + (dy * k) / steps, id }));
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: at(0) });
  for (let k = 1; k <= steps; k++) await cdp.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: at(k) });
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
}

/** The client position of a point given as fractions of the canvas box. */
async function onCanvas(figure: Locator, fx: number, fy: number): Promise<Point> {
  const box = (await canvasOf(figure).boundingBox())!;
  return { x: box.x + fx * box.width, y: box.y + fy * box.height };
}

async function sliderValue(figure: Locator, label: string): Promise<number> {
  return parseGerman(await sliderOf(figure, label).number.inputValue());
}

const scrollY = (page: Page) => page.evaluate(() => window.scrollY);

/** The text of the readout `label` of a demo. */
async function readout(figure: Locator, label: string): Promise<string> {
  return (await figure.locator('.demo-text').filter({ hasText: new RegExp(`^${label}: `) }).locator('output').textContent()) ?? '';
}

test.describe('on a phone', () => {
  test.use({ viewport: { width: 390, height: 844 }, hasTouch: true, isMobile: true, deviceScaleFactor: 1 });

  test('a vertical swipe that starts on a figure scrolls the page and leaves the camera alone', async ({ page }) => {
    await openPage(page, 'kapitel/1.html');
    const figure = page.locator('figure[data-demo="ch1/my-first-3d"]');
    await canvasOf(figure).scrollIntoViewIfNeeded();
    const az = await sliderValue(figure, 'Azimut'), el = await sliderValue(figure, 'Elevation');
    const before = await scrollY(page);
    const cdp = await page.context().newCDPSession(page);
    await touchDrag(cdp, [await onCanvas(figure, 0.5, 0.8)], 0, -150);
    await expect.poll(() => scrollY(page)).toBeGreaterThan(before + 50);
    expect(await sliderValue(figure, 'Azimut')).toBe(az);
    expect(await sliderValue(figure, 'Elevation')).toBe(el);
  });

  test('a sideways drag with one finger orbits: the azimuth changes, the elevation does not', async ({ page }) => {
    const figure = await openDemo(page, 'ch1/my-first-3d');
    const az = await sliderValue(figure, 'Azimut'), el = await sliderValue(figure, 'Elevation');
    const before = await scrollY(page);
    const cdp = await page.context().newCDPSession(page);
    await touchDrag(cdp, [await onCanvas(figure, 0.3, 0.5)], 120, 10);
    // Dragging right turns the scene to the right: 0.5° per pixel (what the gesture left after the touch slop).
    await expect.poll(() => sliderValue(figure, 'Azimut')).toBeLessThan(az - 30);
    expect(await sliderValue(figure, 'Elevation')).toBe(el);
    expect(await scrollY(page)).toBe(before);
  });

  test('a two-finger drag changes the elevation and does not scroll', async ({ page }) => {
    const figure = await openDemo(page, 'ch1/my-first-3d');
    const az = await sliderValue(figure, 'Azimut'), el = await sliderValue(figure, 'Elevation');
    const before = await scrollY(page);
    const cdp = await page.context().newCDPSession(page);
    await touchDrag(cdp, [await onCanvas(figure, 0.35, 0.3), await onCanvas(figure, 0.65, 0.3)], 0, 80);
    // Down by 80 px: seen from 40° higher up.
    await expect.poll(() => sliderValue(figure, 'Elevation')).toBe(el + 40);
    expect(await sliderValue(figure, 'Azimut')).toBe(az);
    expect(await scrollY(page)).toBe(before);
  });

  test('a finger on a draggable point drags the point, even straight down, and the page stays (ch2 plane figure)', async ({ page }) => {
    await openPage(page, 'kapitel/2.html');
    const figure = page.locator('figure[data-demo="ch2/vector-algebra"]');
    await canvasOf(figure).scrollIntoViewIfNeeded();
    await expect(figure).toHaveAttribute('data-frames', /^[1-9]\d*$/);
    const before = await scrollY(page);
    expect(before).toBeGreaterThan(0);                   // the page could scroll up under the finger
    const box = (await canvasOf(figure).boundingBox())!;
    const unit = 10 / box.width;                         // extent 5: the picture is 10 units wide
    const tip = { x: box.x + box.width / 2 + 1 / unit, y: box.y + box.height / 2 - 2.5 / unit };   // b = (1, 2.5)
    const cdp = await page.context().newCDPSession(page);
    await touchDrag(cdp, [tip], 0, 3.5 / unit);          // straight down to (1, −1): a page swipe, were it not on b
    await expect.poll(() => readout(figure, 'b')).toBe('(1,0; −1,0)');
    expect(await scrollY(page)).toBe(before);
  });

  test('ch6 stereo: a finger on P drags it; a swipe beside it scrolls the page', async ({ page }) => {
    const figure = await openDemo(page, 'ch6/stereo');
    const box = (await canvasOf(figure).boundingBox())!;
    const x = await sliderValue(figure, 'P: x'), z = await sliderValue(figure, 'P: z');
    // P = (0.6, 0, -7) in the top view (the left half): x in ±s, -z from -0.8 (bottom) to 12.5 (top).
    const half = Math.floor((box.width - 4) / 2), s = (13.3 * half) / box.height / 2;
    const p = { x: box.x + half / 2 + (x / s) * (half / 2), y: box.y + box.height * (1 - (-z + 0.8) / 13.3) };
    const cdp = await page.context().newCDPSession(page);
    await touchDrag(cdp, [p], 0, 60);                    // down by 60 px: -z smaller by 60 · 13.3 / height
    const dz = (60 * 13.3) / box.height;
    await expect.poll(() => sliderValue(figure, 'P: z')).toBeGreaterThan(z + dz - 0.1);
    expect(await sliderValue(figure, 'P: z')).toBeLessThan(z + dz + 0.1);
    // Beside P: the page scrolls and P stays.
    const moved = await sliderValue(figure, 'P: z');
    const before = await scrollY(page);
    await touchDrag(cdp, [{ x: box.x + box.width * 0.75, y: box.y + box.height * 0.8 }], 0, -120);
    await expect.poll(() => scrollY(page)).toBeGreaterThan(before + 30);
    expect(await sliderValue(figure, 'P: z')).toBe(moved);
  });
});

test('orbit dragging wraps past ±180° azimuth (mouse)', async ({ page }) => {
  const figure = await openDemo(page, 'ch1/my-first-3d');
  const az = await sliderValue(figure, 'Azimut');
  const box = (await canvasOf(figure).boundingBox())!;
  const y = box.y + box.height / 2;
  await page.mouse.move(box.x + box.width - 20, y);
  await page.mouse.down();
  // Left by 2 (180 - az) + 20 pixels: the azimuth grows by 180 - az + 10 degrees, past 180.
  await page.mouse.move(box.x + box.width - 20 - 2 * (180 - az) - 20, y, { steps: 10 });
  await page.mouse.up();
  await expect.poll(() => sliderValue(figure, 'Azimut')).toBe(-170);
});

test('ch3 bitmap: the pixel under the mouse (viewPointAt of gl/pointer.ts) is the one marked', async ({ page }) => {
  const bitmap = await openDemo(page, 'ch3/bitmap');
  const marked = bitmap.locator('.demo-text').filter({ hasText: 'Markiert' });
  const box = (await canvasOf(bitmap).boundingBox())!;
  // 10 columns, 8 rows: the middle of column 7 (0-based 6) and row 3 (0-based 2), counted from the top.
  await page.mouse.move(box.x + (6.5 / 10) * box.width, box.y + (2.5 / 8) * box.height);
  await expect(marked).toContainText('(Zeile 3, Spalte 7)');
});
