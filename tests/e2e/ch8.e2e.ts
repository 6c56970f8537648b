// Chapter 8 "Ergänzungen" (fog, textures) and the references page: strict baselines in test
// mode, behaviour of the main controls, textures surviving a context loss, and the pages.
import { type Locator } from '@playwright/test';
import { canvasOf, expect, openDemoWithoutLabels, openPage, parseGerman, picture, readout, redrawn, setSlider, test } from './fixtures';

async function choose(figure: Locator, name: string): Promise<void> {
  await redrawn(figure, () => figure.getByRole('radio', { name, exact: true }).check());
}

/** A radio of the radio group (fieldset) whose legend is `group`. */
async function chooseIn(figure: Locator, group: string, name: string): Promise<void> {
  await redrawn(figure, () => figure.getByRole('group', { name: group }).getByRole('radio', { name, exact: true }).check());
}

test.describe('8.1 fog', () => {
  test('baseline with the notes\' d = 0.015 and fog colour (0, 0, 0.8); s = exp(-(d z)^2)', { tag: '@every-path' }, async ({ page }) => {
    const figure = await openDemoWithoutLabels(page, 'ch8/fog');
    await expect(canvasOf(figure)).toHaveScreenshot('fog-exp.png');
    await expect(figure.locator('.gl-label:not([hidden])')).toHaveText(['50', '100', '150', 'z', 's', '1', '0,5']);
    await expect(readout(figure, 's bei z = 100')).toHaveText('0,105');   // e^-2.25
    await expect(readout(figure, 's bei z = 50')).toHaveText('0,57');     // e^-0.5625
  });

  test('linear fog, no fog and the density give different pictures and numbers', { tag: '@every-path' }, async ({ page }) => {
    const figure = await openDemoWithoutLabels(page, 'ch8/fog');
    const exp = await picture(figure);
    await choose(figure, 'linear');
    await expect(canvasOf(figure)).toHaveScreenshot('fog-linear.png');
    await expect(readout(figure, 's bei z = 50')).toHaveText('0,583');    // 1 - 50/120
    expect((await picture(figure)).equals(exp)).toBe(false);
    await choose(figure, 'kein Nebel');
    await expect(readout(figure, 's bei z = 100')).toHaveText('1');
    await choose(figure, 's = exp(−(d·z)²)');
    expect((await picture(figure)).equals(exp)).toBe(true);
    await setSlider(figure, 'Nebeldichte d', '0,03');
    expect(parseGerman(await readout(figure, 's bei z = 50').innerText())).toBeCloseTo(Math.exp(-2.25), 3);
    expect((await picture(figure)).equals(exp)).toBe(false);
  });
});

test.describe('8.2 textures', () => {
  test('baselines: checkerboard and picture, square and cube', { tag: '@every-path' }, async ({ page }) => {
    const figure = await openDemoWithoutLabels(page, 'ch8/texture');
    await expect(canvasOf(figure)).toHaveScreenshot('texture-checker.png');
    await choose(figure, 'Bild haus.png');
    await expect(readout(figure, 'Textur')).toHaveText('128 × 128 Texel');
    await expect(canvasOf(figure)).toHaveScreenshot('texture-photo.png');
    await choose(figure, 'Würfel');
    await setSlider(figure, 'Neigung', '25');
    await setSlider(figure, 'Drehung', '35');
    await expect(canvasOf(figure)).toHaveScreenshot('texture-photo-cube.png');
  });

  test('every wrap mode gives its own picture; inside [0, 1] they agree', { tag: '@every-path' }, async ({ page }) => {
    const figure = await openDemoWithoutLabels(page, 'ch8/texture');
    await choose(figure, 'Bild haus.png');
    await redrawn(figure, () => figure.getByRole('button', { name: 'Koordinaten [−1, 2]²' }).click());
    const shots: Record<string, Buffer> = {};
    for (const mode of ['REPEAT', 'MIRRORED_REPEAT', 'CLAMP_TO_EDGE']) {
      if (mode !== 'REPEAT') await choose(figure, mode);   // REPEAT is the default
      shots[mode] = await picture(figure);
      await expect(canvasOf(figure)).toHaveScreenshot(`texture-wrap-${mode.toLowerCase()}.png`);
    }
    expect(shots.REPEAT!.equals(shots.MIRRORED_REPEAT!)).toBe(false);
    expect(shots.REPEAT!.equals(shots.CLAMP_TO_EDGE!)).toBe(false);
    expect(shots.MIRRORED_REPEAT!.equals(shots.CLAMP_TO_EDGE!)).toBe(false);
    await redrawn(figure, () => figure.getByRole('button', { name: 'Koordinaten [0, 1]²' }).click());
    const clamp = await picture(figure);
    await choose(figure, 'REPEAT');
    expect((await picture(figure)).equals(clamp)).toBe(true);
  });

  test('zoomed in, NEAREST shows the texels and LINEAR blends them; mipmaps change the distant picture', { tag: '@every-path' }, async ({ page }) => {
    const figure = await openDemoWithoutLabels(page, 'ch8/texture');
    await setSlider(figure, 'Zoom', '8');
    const nearest = await picture(figure);
    await expect(canvasOf(figure)).toHaveScreenshot('texture-zoom-nearest.png');
    await chooseIn(figure, 'Vergrösserung (MAG_FILTER)', 'LINEAR');
    await expect(canvasOf(figure)).toHaveScreenshot('texture-zoom-linear.png');
    expect((await picture(figure)).equals(nearest)).toBe(false);
    await setSlider(figure, 'Zoom', '0,4');
    await setSlider(figure, 'Neigung', '-75');
    const mip = await picture(figure);
    await expect(canvasOf(figure)).toHaveScreenshot('texture-far-mipmaps.png');
    await chooseIn(figure, 'Verkleinerung (MIN_FILTER)', 'NEAREST');
    await expect(canvasOf(figure)).toHaveScreenshot('texture-far-nearest.png');
    expect((await picture(figure)).equals(mip)).toBe(false);
  });

  test('texture coordinates are editable; the two textures survive a context loss', async ({ page }) => {
    const figure = await openDemoWithoutLabels(page, 'ch8/texture');
    const before = await picture(figure);
    await setSlider(figure, 'C: s', '1,5');
    expect((await picture(figure)).equals(before)).toBe(false);
    const edited = await picture(figure);
    const resources = await page.evaluate(() => window.__gl!.resources());
    expect(resources.textures).toBe(2);
    await page.evaluate(() => window.__gl!.loseContext());
    await page.evaluate(() => window.__gl!.restoreContext());
    await expect.poll(async () => (await page.evaluate(() => window.__gl!.resources())).textures).toBe(2);
    expect((await picture(figure)).equals(edited)).toBe(true);
  });
});

test('chapter 8 page: formulas typeset, both figures mounted, no errors or foreign requests', async ({ page }) => {
  await openPage(page, 'kapitel/8.html');
  await expect(page.locator('main merror')).toHaveCount(0);
  expect(await page.locator('main math').count()).toBeGreaterThan(10);
  const figures = page.locator('figure.demo');
  await expect(figures).toHaveCount(2);
  for (let i = 0; i < 2; i++) {
    await figures.nth(i).scrollIntoViewIfNeeded();
    await expect(figures.nth(i)).toHaveAttribute('data-frames', /^[1-9]\d*$/);
  }
  await expect(page.locator('aside.erratum#erratum-texturfilter')).toContainText('NEAREST_MIPMAP_LINEAR');
});

test('references page: the notes\' four books and the sources of the additions', async ({ page }) => {
  await openPage(page, 'literatur.html');
  await expect(page.locator('h1')).toHaveText('Literatur');
  for (const id of ['ref-1', 'ref-2', 'ref-3', 'ref-4', 'ref-gles-texparameter', 'ref-shoemake']) await expect(page.locator(`#${id}`)).toBeVisible();
  await expect(page.locator('#ref-1')).toContainText('OpenGL Programming Guide');
  await expect(page.locator('#ref-4')).toContainText('Lengyel');
  const outside = await page.locator('main a[href^="https://"]').all();
  expect(outside.length, 'links to outside sources').toBeGreaterThan(3);
  for (const a of outside) await expect(a).toHaveAttribute('rel', 'noopener');
  await page.locator('main a[href$="kapitel/8.html#s-8-2"]').first().click();
  await expect(page).toHaveURL(/kapitel\/8\.html#s-8-2$/);
});

for (const path of ['kapitel/7.html', 'kapitel/8.html', 'literatur.html']) {
  // axe runs over every page in a11y.e2e.ts.
  test(`${path}: one h1, German`, async ({ page }) => {
    await openPage(page, path);
    await expect(page.locator('html')).toHaveAttribute('lang', 'de');
    await expect(page.locator('h1')).toHaveCount(1);
  });
}
