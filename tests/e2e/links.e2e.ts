// Figure links (src/gl/link.ts): on every page, every figure with its controls changed is copied
// as a link ("Link kopieren") and opened in a fresh page: the same values, the same picture, the
// other figures at their start. Garbage links, the clipboard refused, no history entries.
import { type Locator, type Page } from '@playwright/test';
import { changeFigure, figureState, lastCopied, recordClipboard } from './engines/in-page';
import { canvasOf, canvasPicture, channelDifference, expect, fingerprint, glPathParam, openPage, samePixels, scrollAtRest, settled, test, twoFrames, waitReady } from './fixtures';

/** The text of figure `id` (readouts, matrices, tables, labels). */
const textOf = async (page: Page, id: string) => (await page.evaluate(figureState, { id })).text;

/**
 * The same picture: a figure's first frame and a later frame of the same state may round a few
 * channels the other way (by 1 of 255: SwiftShader, as with the chromium-element path), nothing more.
 */
async function expectSamePicture(first: Locator, second: Locator, what: string): Promise<void> {
  const [a, b] = [await canvasPicture(canvasOf(first)), await canvasPicture(canvasOf(second))];
  expect(`${b.width}x${b.height}`, what).toBe(`${a.width}x${a.height}`);
  if (samePixels(a, b)) return;
  const { most, share } = channelDifference(a, b);
  expect(most, `${what}: the largest difference of a channel`).toBeLessThanOrEqual(1);
  expect(share, `${what}: channels off by 1`).toBeLessThan(0.05);
}

async function drawn(figure: Locator): Promise<void> {
  await figure.scrollIntoViewIfNeeded();
  await figure.page().mouse.move(0, 0);      // beside the text column: no point of a figure is hovered
  await expect(figure).toHaveAttribute('data-frames', /^[1-9]/, { timeout: 20_000 });   // a busy CI machine
  await figure.page().evaluate(() => window.__gl!.nextPass());
}

async function figureIds(page: Page): Promise<string[]> {
  return page.locator('figure[data-demo]').evaluateAll((fs) => fs.map((f) => f.id));
}

// Each figure's own link is checked as copied; then one fresh page opens with all the chapter's
// links at once (a link may carry several figures, see below), so the page loads once, not once a figure.
for (let n = 1; n <= 8; n++) {
  test(`kapitel/${n}: every figure, its controls changed, comes back from its link with the same values and picture`, async ({ page, context }) => {
    test.setTimeout(300_000);
    await context.addInitScript(recordClipboard);
    await openPage(page, `kapitel/${n}.html`);
    const ids = await figureIds(page);
    expect(ids.length).toBeGreaterThan(0);
    const copied: { id: string; state: Awaited<ReturnType<typeof figureState>>; params: string; picture: string }[] = [];
    for (const id of ids) {
      const figure = page.locator(`#${id}`);
      await drawn(figure);
      await page.evaluate(changeFigure, { id });
      await drawn(figure);
      const state = await page.evaluate(figureState, { id });
      await figure.getByRole('button', { name: 'Link kopieren' }).click();
      await expect(figure.locator('.demo-link-line')).toHaveText('Link kopiert.');
      const link = (await page.evaluate(lastCopied))!;
      expect(link, 'the figure\'s anchor, only its own state').toMatch(new RegExp(`/kapitel/${n}\\.html\\?test(&${id}\\.[\\w-]+=[^&#]+)*#${id}$`));
      copied.push({ id, state, params: link.slice(link.indexOf('?test') + 5, link.indexOf('#')), picture: fingerprint(await canvasPicture(canvasOf(figure))) });
    }

    const other = await context.newPage();
    await other.goto(`kapitel/${n}.html?test${glPathParam()}${copied.map((c) => c.params).join('')}#${ids[0]}`);
    await waitReady(other);
    for (const { id, state, picture } of copied) {
      const restored = other.locator(`#${id}`);
      await drawn(restored);
      expect(await other.evaluate(figureState, { id }), `${id}: its controls' values and its text`).toEqual(state);
      if (fingerprint(await canvasPicture(canvasOf(restored))) !== picture) {
        await drawn(page.locator(`#${id}`));    // the first page's picture again, to compare pixel by pixel
        await expectSamePicture(page.locator(`#${id}`), restored, `${id}: the same picture`);
      }
      await expect(restored.locator('.demo-link-line')).toHaveCount(0);
    }
    await other.close();
  });
}

test('a link with garbage, unknown names and values out of range takes what it can and says so quietly', async ({ page }) => {
  const id = 'fig-my-first-2d';
  await page.goto(`kapitel/1.html?test${glPathParam()}&${id}.seitenlaenge-s=99&${id}.unbekannt=1&${id}.seitenlaenge-s=abc&fig-gibt-es-nicht.x=1&%E0%A4%A#${id}`);
  await waitReady(page);
  const figure = page.locator(`#${id}`);
  await drawn(figure);
  await expect(figure.locator('.demo-slider input.demo-number').first()).toHaveValue('2,00');    // clamped to the slider's end
  await expect(figure.locator('.demo-link-line')).toHaveText('Teile des Links wurden nicht übernommen.');
  await expect(figure.locator('.demo-link-line')).toHaveAttribute('role', 'status');
  // the other figures are at their start and say nothing
  await expect(page.locator('.demo-link-line')).toHaveCount(1);
});

test('the clipboard refused: the link is shown selected in a field; copying changes neither the address nor the history', async ({ page }) => {
  await page.addInitScript(() => {
    Object.defineProperty(navigator, 'clipboard', { value: { writeText: () => Promise.reject(new DOMException('no', 'NotAllowedError')) }, configurable: true });
  });
  await openPage(page, 'kapitel/1.html');
  const figure = page.locator('#fig-my-first-2d');
  await drawn(figure);
  const address = page.url();
  const entries = await page.evaluate(() => history.length);
  await figure.locator('.demo-slider input[type=range]').first().fill('1.5');
  await figure.getByRole('button', { name: 'Link kopieren' }).click();
  const field = figure.getByRole('textbox', { name: 'Link zu dieser Abbildung' });
  await expect(field).toBeFocused();
  await expect(field).toHaveValue(/\/kapitel\/1\.html\?test(&glpath=[^&]+)?&fig-my-first-2d\.seitenlaenge-s=1\.5#fig-my-first-2d$/);
  expect(await field.evaluate((f: HTMLInputElement) => [f.selectionStart, f.selectionEnd, f.value.length])).toEqual([0, expect.any(Number), expect.any(Number)]);
  expect(page.url()).toBe(address);
  expect(await page.evaluate(() => history.length)).toBe(entries);
});

test('several figures in one link, each restored before its first frame', async ({ page }) => {
  // A frame with the start state would show as a second frame: the first is the restored one.
  await page.goto(`kapitel/1.html?test${glPathParam()}&fig-my-first-2d.seitenlaenge-s=0.5&fig-my-first-gl.rot=0.2#fig-my-first-gl`);
  await waitReady(page);
  for (const id of ['fig-my-first-gl', 'fig-my-first-2d']) {
    const figure = page.locator(`#${id}`);
    await figure.scrollIntoViewIfNeeded();
    await expect(figure).toHaveAttribute('data-frames', '1');
  }
  await expect(page.locator('#fig-my-first-2d .demo-slider input.demo-number').first()).toHaveValue('0,50');
  await expect(page.locator('.demo-link-line')).toHaveCount(0);
  expect(await canvasOf(page.locator('#fig-my-first-gl')).count()).toBe(1);
});

test('what the pointer marks and the figure keeps (a pixel, a cell, an array element, a point of the sphere) comes back from the link', async ({ page, context }) => {
  test.setTimeout(180_000);
  await context.addInitScript(recordClipboard);
  const marked = [
    { path: 'kapitel/3.html', id: 'fig-bitmap', cell: 'table.ch-bitmap td[data-i="5"][data-j="7"]', param: 'markiert-zeile-spalte=6_8' },
    { path: 'kapitel/3.html', id: 'fig-falk', cell: 'table.ch-falk td[data-i="0"][data-j="0"]', param: 'markiert-zeile-spalte=1_1' },
    { path: 'kapitel/4.html', id: 'fig-links-rechts', cell: 'table.ch-float32 td[data-index="12"]', param: 'markiertes-element=12' },
    { path: 'kapitel/2.html', id: 'fig-total-brightness', cell: null, param: 'messpunkt=' },
  ];
  const other = await context.newPage();
  for (const { path, id, cell, param } of marked) {
    await openPage(page, path);
    const figure = page.locator(`#${id}`);
    await drawn(figure);
    const before = await textOf(page, id);
    if (cell) {
      await figure.locator(cell).dispatchEvent('pointerover');
    } else {
      const box = (await canvasOf(figure).boundingBox())!;
      await page.mouse.move(box.x + box.width * 0.55, box.y + box.height * 0.45);
    }
    await expect.poll(() => textOf(page, id), `${id}: the mark moved`).not.toBe(before);
    await page.mouse.move(0, 0);
    await page.evaluate(() => window.__gl!.nextPass());
    const written = await textOf(page, id);
    await figure.getByRole('button', { name: 'Link kopieren' }).click();
    const link = (await page.evaluate(lastCopied))!;
    expect(link, id).toContain(`${id}.${param}`);
    await other.goto(link.replace('?test', `?test${glPathParam()}`));
    await waitReady(other);
    const restored = other.locator(`#${id}`);
    await drawn(restored);
    expect(await textOf(other, id), id).toBe(written);
    await expectSamePicture(figure, restored, `${id}: the same picture`);
  }
  await other.close();
});

test('a link to a figure far down its page shows that figure at the top once the figures above have mounted; the reader\'s scrolling ends the hold', async ({ page }) => {
  const id = 'fig-absolut-relativ';
  await page.goto(`kapitel/5.html?test${glPathParam()}&${id}.schritte=dx90_ty2_dz-45#${id}`);
  await waitReady(page);
  const top = () => page.locator(`#${id}`).evaluate((f) => f.getBoundingClientRect().top);
  // the figures above it grew by their controls as they mounted: the figure is still where the link put it
  expect(await page.locator('figure[data-mounted]').count()).toBeGreaterThan(1);
  await expect.poll(top).toBeLessThan(40);
  expect(await top()).toBeGreaterThan(-5);
  await page.mouse.move(600, 450);
  await page.mouse.wheel(0, 500);
  await expect.poll(top).toBeLessThan(-300);
  await scrollAtRest(page);   // the wheel's scroll, which the browser animates, has ended
  // the page grows (every figure has mounted by now: as one would that grows by its readouts
  // when first drawn); once that is laid out and the page settled, a hold still on would have
  // put the figure back at the top
  await page.evaluate(() => {
    const grown = document.createElement('div');
    grown.style.height = '600px';
    document.querySelector('main')!.append(grown);
  });
  await settled(page);
  expect(await top(), 'no jump back after the reader scrolled').toBeLessThan(-300);
});

test('a scroll that sends no input (the scroll bar dragged) ends a link\'s hold too: the page is not pulled back when it grows', async ({ page }) => {
  const id = 'fig-absolut-relativ';
  await page.goto(`kapitel/5.html?test${glPathParam()}#${id}`);
  await twoFrames(page);   // the hold has put the figure at the top, and holds it for ten seconds
  expect(await page.evaluate(() => scrollY)).toBeGreaterThan(1000);
  await page.evaluate(() => scrollTo(0, 0));   // no wheel, key, touch or pointer event, as a scroll bar drag
  await twoFrames(page);
  await page.evaluate(() => {
    const grown = document.createElement('div');
    grown.style.height = '600px';
    document.querySelector('main')!.append(grown);
  });
  // the figures still mounting grow the page as well: once they all have, and drawn, a hold
  // still on would have pulled the page back (its ResizeObserver scrolls at once)
  await settled(page);
  expect(await page.evaluate(() => scrollY), 'still where the reader went').toBeLessThan(50);
});
