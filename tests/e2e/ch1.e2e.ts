// Chapter 1: the figures of sections 1.1-1.11 (the four programs of 1.8 are in programs.e2e.ts).
// Every demo: a strict screenshot of its canvas in test mode (the HTML labels over the canvas are
// hidden there, so fonts do not enter the baselines), and behaviour tests of its main controls.
import { type Locator, type Page } from '@playwright/test';
import { canvasOf, expect, openDemo, parseGerman, readMatrix, redrawn, sliderOf, test } from './fixtures';

const DEMOS = [
  'coordinate-systems',
];

/** The canvas as PNG, without the text labels over it. */
async function picture(page: Page, figure: Locator): Promise<Buffer> {
  await hideLabels(page);
  return canvasOf(figure).screenshot();
}

async function hideLabels(page: Page): Promise<void> {
  await page.addStyleTag({ content: '.gl-labels { visibility: hidden !important; }' });
}

/** Types a value into a slider's number field and waits for the redraw. */
async function setSlider(figure: Locator, label: string, value: string): Promise<void> {
  const { number } = sliderOf(figure, label);
  await redrawn(figure, async () => {
    await number.fill(value);
    await number.press('Enter');
  });
}

/** The visible 3D labels over the canvas. */
async function labelTexts(figure: Locator): Promise<string[]> {
  return figure.locator('.gl-label:not([hidden])').allTextContents();
}

/** The text of the readout `label`. */
function readout(figure: Locator, label: string): Locator {
  return figure.locator('.demo-text').filter({ has: figure.page().locator('.demo-label', { hasText: new RegExp(`^${label}: $`) }) }).locator('output');
}

for (const name of DEMOS) {
  test(`${name}: the picture matches its baseline`, async ({ page }) => {
    const figure = await openDemo(page, `ch1/${name}`);
    await hideLabels(page);
    await expect(canvasOf(figure)).toHaveScreenshot(`${name}.png`);
  });
}

test('coordinate-systems: sliders move the Objekt-System (M) and the camera (V); the view switch shows the camera', async ({ page }) => {
  const figure = await openDemo(page, 'ch1/coordinate-systems');
  expect(await labelTexts(figure)).toEqual(expect.arrayContaining(['X', 'Y', 'Z', 'x', 'y', 'z', "x'", "y'", "z'"]));
  const observer = await picture(page, figure);

  // M = T(1.5, 0, 0.5) · Ry(30°): the last column is the origin of the Objekt-System.
  expect((await readMatrix(figure, 'M')).map((r) => r[3])).toEqual([1.5, 0, 0.5, 1]);
  await setSlider(figure, 'Objekt: Verschiebung x', '-2');
  expect((await readMatrix(figure, 'M')).map((r) => r[3])).toEqual([-2, 0, 0.5, 1]);
  const moved = await picture(page, figure);
  expect(moved.equals(observer)).toBe(false);

  // Arrow keys turn the camera: V changes, and so does the picture of the camera from outside.
  const V = await readMatrix(figure, 'V');
  await canvasOf(figure).click();
  await redrawn(figure, () => page.keyboard.press('ArrowRight'));
  await expect(sliderOf(figure, 'Kamera: Azimut').number).toHaveValue('31');
  expect(await readMatrix(figure, 'V')).not.toEqual(V);
  expect((await picture(page, figure)).equals(moved)).toBe(false);

  // Through the camera: its own axes and volume are not in the picture.
  await redrawn(figure, () => figure.getByLabel('Blick der Kamera').check());
  expect(await labelTexts(figure)).not.toContain("x'");
  expect((await picture(page, figure)).equals(moved)).toBe(false);
});
