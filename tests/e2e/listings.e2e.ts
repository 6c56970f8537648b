// The listings of the shaders (1.8.1, 1.9, 8.1, 8.2) and the Quelltext page: each shows its file
// exactly as the site serves it (or as it lies in the project, where it is not served), its line
// numbers stay out of the text, and a link from the text to a line brings that line into view.
import { readFileSync } from 'node:fs';
import { type Locator, type Page } from '@playwright/test';
import { expect, openPage, test } from './fixtures';

/** The file of a listing: fetched from the site where it is served (public/…), else read from the project. */
async function fileText(page: Page, file: string): Promise<string> {
  if (!file.startsWith('public/')) return readFileSync(file, 'utf8');
  const response = await page.request.get(file.slice('public/'.length));   // relative to baseURL
  expect(response.status(), file).toBe(200);
  return response.text();
}

/** True once the element is the document's :target. */
async function isTarget(page: Page, id: string): Promise<boolean> {
  return page.evaluate((i) => document.getElementById(i)?.matches(':target') ?? false, id);
}

async function checkListings(page: Page, listings: Locator, count: number): Promise<void> {
  await expect(listings).toHaveCount(count);
  // a closed disclosure's content is not laid out, so nothing in it could be selected
  await page.locator('details.listings').evaluateAll((ds) => ds.forEach((d) => { (d as HTMLDetailsElement).open = true; }));
  for (const figure of await listings.all()) {
    const file = (await figure.getAttribute('data-file'))!;
    const code = figure.locator('pre > code');
    const text = (await code.evaluate((el) => el.textContent))!;
    expect(text, file).toBe(await fileText(page, file));
    // one element per line, numbered by CSS: the numbers are neither text nor selectable
    const lines = code.locator(':scope > span[id]');
    expect(await lines.count(), file).toBe(text.replace(/\n$/, '').split('\n').length);
    expect(await lines.first().evaluate((el) => getComputedStyle(el, '::before').userSelect)).toBe('none');
    const selected = await code.evaluate((el) => {
      const range = document.createRange();
      range.selectNodeContents(el);
      const selection = getSelection()!;
      selection.removeAllRanges();
      selection.addRange(range);
      const s = selection.toString();
      selection.removeAllRanges();
      return s;
    });
    const squeeze = (s: string) => s.replace(/\n+/g, '\n').trim();
    expect(squeeze(selected), `${file}: what a reader copies`).toBe(squeeze(text));
    // the caption's link serves the very same file
    if (file.startsWith('public/')) {
      const href = await figure.locator('figcaption a:not(.listing-nr)').evaluate((a) => (a as HTMLAnchorElement).href);
      expect(await (await page.request.get(href)).text()).toBe(text);
    }
  }
}

test('kapitel/1.html: the shaders of 1.8.1 and 1.9 are their files, with the explained lines marked', async ({ page }) => {
  await openPage(page, 'kapitel/1.html');
  await checkListings(page, page.locator('figure.listing'), 6);
  // a marked line stands out from its neighbours
  const marked = page.locator('#listing-fshader1-31');
  await expect(marked).toHaveClass('mark');
  const background = (l: Locator) => l.evaluate((el) => getComputedStyle(el).backgroundColor);
  expect(await background(marked)).not.toBe(await background(page.locator('#listing-fshader1-30')));
});

test('kapitel/8.html: the fog and texture shaders are the files the demos compile', async ({ page }) => {
  await openPage(page, 'kapitel/8.html');
  await checkListings(page, page.locator('figure.listing'), 3);
});

test('quelltext.html: every helper class in full, and reachable from the navigation', async ({ page }) => {
  await openPage(page, 'quelltext.html');
  await expect(page.locator('h1')).toHaveText('Quelltext');
  await checkListings(page, page.locator('figure.listing'), 7);
  await expect(page.getByRole('navigation', { name: 'Hauptnavigation' }).getByRole('link', { name: 'Quelltext' })).toHaveAttribute('href', 'quelltext.html');
  // every entry of a file's member index leads to an anchor in its listing
  for (const href of await page.locator('.source-members a').evaluateAll((as) => as.map((a) => a.getAttribute('href')!))) {
    await expect(page.locator(`figure.listing ${href}`), href).toHaveCount(1);
  }
  // printed on a narrow page, the long lines wrap instead of running off it
  await page.setViewportSize({ width: 600, height: 900 });
  await page.emulateMedia({ media: 'print' });
  const overflowing = await page.locator('figure.listing pre').evaluateAll((pres) =>
    pres.filter((p) => p.scrollWidth > p.clientWidth + 1).map((p) => p.closest('figure')!.getAttribute('data-file')));
  expect(overflowing).toEqual([]);
});

test('a link from the text to a line scrolls that line into view; into the closed Gouraud disclosure too', async ({ page }) => {
  await openPage(page, 'kapitel/1.html');
  for (const id of ['listing-fshader1-31', 'listing-fshader1-36', 'listing-vshader1-22']) {
    await page.locator(`main p a[href="#${id}"], main li a[href="#${id}"]`).first().click();
    await expect.poll(() => isTarget(page, id), id).toBe(true);
    await expect(page.locator(`#${id}`)).toBeInViewport();
  }
  const gouraud = page.locator('details.listings');
  await expect(gouraud).not.toHaveAttribute('open');
  await page.locator('main p a[href="#listing-vshader2-36"]').click();
  await expect(gouraud).toHaveAttribute('open');
  await expect.poll(() => isTarget(page, 'listing-vshader2-36')).toBe(true);
  await expect(page.locator('#listing-vshader2-36')).toBeInViewport();
});

test('an address with a line of a listing opens the page at that line', async ({ page }) => {
  await openPage(page, 'kapitel/1.html#listing-fshader1-36');
  expect(await isTarget(page, 'listing-fshader1-36')).toBe(true);
  await expect(page.locator('#listing-fshader1-36')).toBeInViewport();
  await openPage(page, 'kapitel/8.html');
  await page.locator('main p a[href="#listing-fshaderfog-36"]').click();
  await expect.poll(() => isTarget(page, 'listing-fshaderfog-36')).toBe(true);
  await expect(page.locator('#listing-fshaderfog-36')).toBeInViewport();
});

test('the links of 1.8.x lead to the methods on the Quelltext page', async ({ page }) => {
  for (const id of ['quelltext-transform-pushM', 'quelltext-mat4-lookAt', 'quelltext-shaders-initShaders']) {
    await openPage(page, 'kapitel/1.html');
    await page.locator(`main a[href="../quelltext.html#${id}"]`).first().click();
    await page.waitForURL(`**/quelltext.html#${id}`);
    await expect.poll(() => isTarget(page, id), id).toBe(true);
    // the anchor is an empty element at the start of its line: the line is in view
    await expect(page.locator(`figure.listing pre > code > span:has(> #${id})`)).toBeInViewport();
  }
});
