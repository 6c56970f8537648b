// Chromium without WebGL: every demo shows the German fallback message, the text stays.
import { chromiumArgs, chromiumExecutable } from '../../playwright.config';
import { expect, openPage, test } from './fixtures';

test.use({
  launchOptions: { executablePath: chromiumExecutable, args: [...chromiumArgs, '--disable-webgl'] },
});

test('without WebGL every demo shows the fallback message and the page text stays readable', async ({ page }) => {
  await openPage(page, 'demos.html?demo=ch1/my-first-gl,ch1/my-first-2d,ch1/rotating-triangle,ch1/my-first-3d');
  expect(await page.evaluate(() => !!document.createElement('canvas').getContext('webgl2'))).toBe(false);
  const messages = page.locator('figure .demo-message.demo-nowebgl');
  await expect(messages).toHaveCount(4);
  for (const m of await messages.all()) {
    await expect(m).toBeVisible();
    await expect(m).toContainText('WebGL2 ist in diesem Browser nicht verfügbar');
  }
  await expect(page.locator('canvas.demo-canvas:visible')).toHaveCount(0);
  await expect(page.getByRole('heading', { name: 'Demo-Galerie' })).toBeVisible();
  await expect(page.locator('figcaption').first()).toBeVisible();
  expect(await page.evaluate(() => window.__gl!.contexts)).toBe(0);
  await page.locator('figure').first().screenshot({ path: test.info().outputPath('nowebgl.png') });
});
