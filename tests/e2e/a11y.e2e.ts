// Accessibility over EVERY page: axe-core (figures included), keyboard reachability with a
// visible focus ring, accessible names and live descriptions of the canvases, reduced motion.
import AxeBuilder from '@axe-core/playwright';
import { animationFrames, expect, guardPage, redrawn, test, waitReady } from './fixtures';
import { readingPages, sitePages } from './site-pages';

// A page holds up to ~25 figures, each drawn in SwiftShader: give each page test room.
test.describe.configure({ timeout: 240_000 });

for (const path of sitePages()) {
  test(`${path}: axe finds no serious or critical violation`, async ({ page }) => {
    await page.goto(`${path}?test`);
    await waitReady(page);
    // Formulas are MathML, read by assistive technology as they are shown; asking for
    // violations only saves most of axe's time on formula-heavy pages.
    const axe = await new AxeBuilder({ page }).options({ resultTypes: ['violations'] }).analyze();
    const serious = axe.violations.filter((v) => v.impact === 'serious' || v.impact === 'critical');
    expect(serious.map((v) => `${v.id}: ${v.nodes.slice(0, 3).map((n) => n.target.join(' ')).join(', ')}`)).toEqual([]);
  });
}

for (const path of readingPages()) {
  test.describe(path, () => {
    // A radio group is one Tab stop (the arrow keys move inside it), so a group counts as
    // reached when any of its radios took the focus.
    test('every control is reached by Tab with a visible focus ring, and sliders and canvases answer their keys', async ({ page }) => {
      await page.goto(`${path}?test`);
      await waitReady(page);
      // Every element that takes the focus is numbered; those in figures are noted with their focus ring.
      await page.evaluate(() => {
        let n = 0;
        const unringed: string[] = [];
        (window as unknown as { __unringed: string[] }).__unringed = unringed;
        document.addEventListener('focusin', (e) => {
          const el = e.target as HTMLElement;
          if (el.dataset.tabStop) return;
          el.dataset.tabStop = String(++n);
          const s = getComputedStyle(el);
          const ring = (s.outlineStyle !== 'none' && parseFloat(s.outlineWidth) > 0) || s.boxShadow !== 'none';
          const figure = el.closest<HTMLElement>('figure[data-demo]');
          if (figure && !ring) unringed.push(`${figure.dataset.demo}: ${el.tagName.toLowerCase()} ${el.getAttribute('aria-label') ?? ''}`);
        });
      });
      // Tab through the whole page once: until the focus comes back to the first stop.
      await page.locator('body').focus();
      for (let i = 0; i < 3000; i++) {
        await page.keyboard.press('Tab');
        const stop = await page.evaluate(() => (document.activeElement as HTMLElement | null)?.dataset.tabStop);
        if (i > 0 && stop === '1') break;
      }
      const controls = page.locator('figure[data-demo] :is(input, button, select, textarea, summary, [tabindex="0"]):visible:not(:disabled)');
      if (path.startsWith('kapitel/')) expect(await controls.count()).toBeGreaterThan(0);
      const missed = await controls.evaluateAll((els) => els.filter((e) => {
        const group = e instanceof HTMLInputElement && e.type === 'radio'
          ? [...document.querySelectorAll<HTMLElement>(`input[type="radio"][name="${e.name}"]`)] : [e as HTMLElement];
        return !group.some((g) => g.dataset.tabStop);
      }).map((e) => `${e.closest('figure')?.getAttribute('data-demo')}: ${e.tagName.toLowerCase()} ${e.getAttribute('aria-label') ?? e.textContent?.trim().slice(0, 30) ?? ''}`));
      expect(missed, 'controls that Tab never reached').toEqual([]);
      expect(await page.evaluate(() => (window as unknown as { __unringed: string[] }).__unringed), 'Tab stops without a visible focus ring').toEqual([]);

      // Usable, not only reachable: in every figure the first slider moves by an arrow key, and a
      // canvas with key bindings (aria-keyshortcuts) reacts to its first key; each time the demo redraws.
      const unusable: string[] = [];
      for (const figure of await page.locator('figure[data-demo]').all()) {
        const name = await figure.getAttribute('data-demo');
        await figure.scrollIntoViewIfNeeded();
        await expect(figure).toHaveAttribute('data-frames', /^[1-9]\d*$/);
        const slider = figure.locator('input[type="range"]:visible:enabled').first();
        if (await slider.count()) {
          const atMax = await slider.evaluate((el: HTMLInputElement) => Number(el.value) >= Number(el.max));
          const before = await slider.inputValue();
          await redrawn(figure, async () => {
            await slider.focus();
            await page.keyboard.press(atMax ? 'ArrowLeft' : 'ArrowRight');
          });
          if (await slider.inputValue() === before) unusable.push(`${name}: slider did not move`);
        }
        const canvas = figure.locator('canvas.demo-canvas[aria-keyshortcuts]');
        if (await canvas.count()) {
          const key = (await canvas.getAttribute('aria-keyshortcuts'))!.split(' ')[0]!;
          await redrawn(figure, async () => {
            await canvas.focus();
            await page.keyboard.press(key);
          });
        }
      }
      expect(unusable).toEqual([]);
    });

    // One pass over the page in normal mode, as a reader who asked for reduced motion sees it.
    test('every canvas has an accessible name and a live description with its current values; with prefers-reduced-motion no animation starts by itself', async ({ browser, baseURL }) => {
      const context = await browser.newContext({ reducedMotion: 'reduce' });
      const page = await context.newPage();
      const check = guardPage(page, baseURL);
      await page.goto(path);
      for (const figure of await page.locator('figure[data-demo]').all()) {
        const name = await figure.getAttribute('data-demo');
        // outside test mode a figure mounts when the reader comes near it (mount.ts)
        await figure.scrollIntoViewIfNeeded();
        await expect(figure).toHaveAttribute('data-frames', /^[1-9]\d*$/, { timeout: 20_000 });
        const canvas = figure.locator('canvas.demo-canvas');
        expect((await canvas.getAttribute('aria-label'))?.trim(), `${name}: aria-label`).toBeTruthy();
        const describedBy = await canvas.getAttribute('aria-describedby');
        expect(describedBy, `${name}: aria-describedby`).toBeTruthy();
        const status = page.locator(`[id="${describedBy}"]`);
        await expect(status).toHaveAttribute('aria-live', /polite|assertive/);
        await expect(status, `${name}: description`).not.toBeEmpty();
        // A figure with sliders names their current values, so its description carries numbers.
        if (await figure.locator('input[type="range"]').count() > 0) {
          expect(await status.textContent(), `${name}: description with its current values`).toMatch(/\d/);
        }
        const play = figure.locator('.demo-play');
        if (await play.count()) await expect(play, `${name}: play button`).toHaveAttribute('aria-pressed', 'false');
      }
      const counts = () => page.locator('figure[data-demo]').evaluateAll((fs) => fs.map((f) => f.getAttribute('data-frames')));
      const before = await counts();
      // outside test mode, where nothing tells what is scheduled: in 10 frames an animation that
      // started would have drawn (the host draws a playing figure on the screen every frame)
      await animationFrames(page, 10);
      expect(await counts()).toEqual(before);
      check();
      await context.close();
    });
  });
}
