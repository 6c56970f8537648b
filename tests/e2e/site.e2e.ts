// The page shell on the built site (dist/ served under /lehrbuch/): navigation, table of contents,
// formulas typeset at build time, glossary links, theme, phone layout, print, and hygiene (no
// console errors, no request leaving the site).
import { readFileSync, existsSync } from 'node:fs';
import { expect, test, type Page } from '@playwright/test';
import AxeBuilder from '@axe-core/playwright';
import { readChapterText } from '../../src/site/build/chapter-text';
import { readingPages } from './site-pages';
import { countPixels, decodePng, settled, twoFrames, waitReady } from './fixtures';

const pages = ['index.html', 'kapitel/1.html', 'glossar.html'];

/** Collect console errors, page errors and requests that leave /lehrbuch/ on this origin. */
function guard(page: Page, baseURL: string | undefined): { problems: string[] } {
  const problems: string[] = [];
  const site = new URL(baseURL ?? 'http://127.0.0.1/lehrbuch/');
  page.on('console', (m) => { if (m.type() === 'error') problems.push(`console: ${m.text()}`); });
  page.on('pageerror', (e) => problems.push(`pageerror: ${e.message}`));
  page.on('request', (r) => {
    const url = new URL(r.url());
    const ok = (url.protocol === 'data:' || url.protocol === 'blob:')
      || (url.host === site.host && url.pathname.startsWith(site.pathname));
    if (!ok) problems.push(`request outside the site: ${r.url()}`);
  });
  page.on('requestfailed', (r) => problems.push(`failed: ${r.url()}`));
  page.on('response', (r) => { if (r.status() >= 400) problems.push(`HTTP ${r.status()}: ${r.url()}`); });
  return { problems };
}

/** The ch1 figures the build must contain: those in the text whose demo module exists. */
function expectedFigures(chapter: string): string[] {
  const text = readChapterText(process.cwd(), chapter)!.source;
  return [...text.matchAll(/<figure class="demo" id="([^"]+)" data-demo="([^"]+)"/g)]
    .filter((m) => existsSync(`src/chapters/${m[2]}.demo.ts`))
    .map((m) => m[1]!);
}

test('start page lists all 8 chapters; only written ones are links', async ({ page }) => {
  await page.goto('index.html');
  const items = page.locator('.chapter-list > li');
  await expect(items).toHaveCount(8);
  await expect(items.nth(0).locator('a')).toHaveAttribute('href', 'kapitel/1.html');
  await expect(items.nth(0)).toContainText('Grundlagen von OpenGL');
  for (let n = 2; n <= 8; n++) {
    const written = readChapterText(process.cwd(), `ch${n}`) !== undefined;
    const item = items.nth(n - 1);
    if (written) await expect(item.locator('a')).toHaveAttribute('href', `kapitel/${n}.html`);
    else {
      await expect(item.locator('a')).toHaveCount(0);
      await expect(item).toContainText('in Vorbereitung');
    }
  }
  await expect(page.locator('.interactive-note')).toContainText('Jede Abbildung');
  const nav = page.getByRole('navigation', { name: 'Hauptnavigation' }).getByRole('link');
  await expect(nav).toHaveText(['Kapitel', 'Glossar', 'Literatur', 'Quelltext']);
  // every link of the start page leads to an existing page
  for (const href of await page.locator('main a:not([download]), header a').evaluateAll((as) => as.map((a) => (a as HTMLAnchorElement).href))) {
    expect((await page.request.get(href)).status(), href).toBe(200);
  }
});

test('chapter 1: TOC numbers match the sections of the notes and every entry links to its section', async ({ page }) => {
  await page.goto('kapitel/1.html');
  const tocNrs = await page.locator('.toc .secnr').allTextContents();
  const expected = ['1.1', '1.2', '1.3', '1.4', '1.5', '1.6', '1.7', '1.8', '1.8.1', '1.8.2', '1.8.3', '1.8.4', '1.8.5', '1.8.6', '1.8.7', '1.9', '1.10', '1.11'];
  expect(tocNrs).toEqual(expected);
  for (const nr of expected) {
    const id = `s-${nr.replace(/\./g, '-')}`;
    await expect(page.locator(`.toc a[href="#${id}"]`)).toHaveCount(1);
    await expect(page.locator(`section#${id} > :is(h2, h3) > a.secnr`)).toHaveText(nr);
  }
  // deep link: the section is scrolled into view
  await page.goto('kapitel/1.html#s-1-7');
  await expect(page.locator('#s-1-7 > h2')).toBeInViewport();
  // the TOC marks the section being read
  await expect(page.locator('.toc a[aria-current="location"]')).toHaveAttribute('href', '#s-1-7');
  // breadcrumbs and prev/next
  await expect(page.locator('.breadcrumbs li')).toHaveText(['Start', 'Kapitel 1']);
  await expect(page.locator('.prevnext a[rel="prev"]')).toHaveAttribute('href', '../index.html');
  const next = readChapterText(process.cwd(), 'ch2') ? 'kapitel/2.html' : 'glossar.html';
  const nextHref = await page.locator('.prevnext a[rel="next"]').evaluate((a) => (a as HTMLAnchorElement).href);
  expect(nextHref).toBe(new URL(next, page.url().replace(/kapitel\/1\.html.*$/, '')).href);
});

test('chapter 1: formulas are typeset at build time with MathML, numbered (1.1), (1.2) and linkable', async ({ page }) => {
  await page.route('**/*.js', (route) => route.abort()); // no script: the math must already be in the HTML
  await page.goto('kapitel/1.html');
  expect(await page.locator('main math').count()).toBeGreaterThan(100);
  await expect(page.locator('main merror')).toHaveCount(0);
  await expect(page.locator('#eq-1-1 .eq-tag')).toHaveText('(1.1)');
  await expect(page.locator('#eq-1-2 .eq-tag')).toHaveText('(1.2)');
  // laid out as MathML (not as unknown inline elements): a fraction stacks its numerator over its denominator
  const stacked = await page.locator('main mfrac').first().evaluate((f) => {
    const [num, den] = [f.children[0]!.getBoundingClientRect(), f.children[1]!.getBoundingClientRect()];
    return num.bottom <= den.top + 1;
  });
  expect(stacked).toBe(true);
  await expect(page.locator('a[href="#eq-1-1"]').first()).toHaveText('(1.1)');
  // no formula left untypeset: no "$" in the visible text outside code
  const leftover = await page.locator('main').evaluate((main) => {
    const clone = main.cloneNode(true) as HTMLElement;
    clone.querySelectorAll('code, pre, math').forEach((n) => n.remove());
    return clone.textContent?.match(/.{0,30}\$.{0,30}/g) ?? [];
  });
  expect(leftover).toEqual([]);
});

test('chapter 1: figures are numbered, deep-linkable and carry their Code', async ({ page }) => {
  await page.goto('kapitel/1.html');
  const ids = expectedFigures('ch1');
  const figures = page.locator('figure.demo');
  await expect(figures).toHaveCount(ids.length);
  for (const [i, id] of ids.entries()) {
    const fig = page.locator(`figure#${id}`);
    await expect(fig.locator('figcaption a.fig-nr')).toHaveText(`Abbildung 1.${i + 1}`);
    await expect(fig.locator('figcaption a.fig-nr')).toHaveAttribute('href', `#${id}`);
    await expect(fig.locator('details.code > summary')).toHaveText('Code');
    const demo = await fig.getAttribute('data-demo');
    const source = readFileSync(`src/chapters/${demo}.demo.ts`, 'utf8');
    expect(await fig.locator('details.code code').textContent()).toBe(source.trimEnd());
  }
  // a deep link to a figure brings its top edge into view and keeps it there while the demos
  // above it mount and grow (a figure in the middle and the last one, which ends the page)
  for (const id of [ids[Math.floor(ids.length / 2)]!, ids[ids.length - 1]!]) {
    await page.goto(`kapitel/1.html#${id}`);
    await expect(page.locator(`figure#${id} canvas`).first()).toBeAttached();
    await expect.poll(() => page.locator(`figure#${id}`).evaluate((f) => {
      const top = f.getBoundingClientRect().top;
      return top >= 0 && top < window.innerHeight;
    }), `figure#${id} top edge in view`).toBe(true);
  }
  // no figure without its demo: every data-demo on the page exists as a module
  for (const demo of await figures.evaluateAll((fs) => fs.map((f) => f.getAttribute('data-demo')))) {
    expect(existsSync(`src/chapters/${demo}.demo.ts`), String(demo)).toBe(true);
  }
});

test.describe('built without script', () => {
  // the glossary and its anchors are made at build time; without scripts no demo slows the ~20 page loads
  test.use({ javaScriptEnabled: false });
  test('glossary: every chapter term is listed alphabetically and every link resolves to its dfn', async ({ page, baseURL }) => {
    // one visit per chapter page: its terms and the ids of its <dfn>s
    const chapterTerms: string[] = [];
    const dfnIds = new Map<string, Set<string>>();
    for (const path of readingPages().filter((p) => p.startsWith('kapitel/'))) {
      await page.goto(path);
      const dfns = await page.locator('main dfn[id]').evaluateAll((ds) => ds.map((d) => [d.getAttribute('data-term')!, d.id] as const));
      if (path === 'kapitel/1.html') {
        expect(dfns.length).toBeGreaterThan(30);
        for (const term of ['Viewport', 'Fragment', 'PPP', 'FFP', 'Vertex', 'Model-Matrix', 'View-Matrix', 'Projektionsmatrix', 'Shader', 'Clipping']) {
          expect(dfns.map(([t]) => t)).toContain(term);
        }
      }
      chapterTerms.push(...dfns.map(([t]) => t));
      dfnIds.set(new URL(path, baseURL).pathname, new Set(dfns.map(([, id]) => id)));
    }
    await page.goto('glossar.html');
    const listed = await page.locator('dl dt').allTextContents();
    expect(new Set(listed)).toEqual(new Set(chapterTerms));
    expect(listed).toEqual([...listed].sort(new Intl.Collator('de', { sensitivity: 'base', numeric: true }).compare));
    const links = await page.locator('dd .refs a').evaluateAll((as) => as.map((a) => (a as HTMLAnchorElement).href));
    expect(links.length).toBeGreaterThanOrEqual(listed.length);
    const unresolved = links.filter((href) => {
      const url = new URL(href);
      return !dfnIds.get(url.pathname)?.has(url.hash.slice(1));
    });
    expect(unresolved).toEqual([]);
    // following one link lands on the term
    await page.goto('glossar.html');
    await page.locator('dt#g-viewport + dd .refs a').first().click();
    await expect(page).toHaveURL(/kapitel\/1\.html#term-viewport$/);
    await expect(page.locator('dfn#term-viewport')).toBeInViewport();
  });
});

test('theme toggle cycles auto -> hell -> dunkel and is remembered; prefers-color-scheme is honoured', async ({ page }) => {
  await page.goto('kapitel/1.html');
  const toggle = page.locator('.theme-toggle');
  const bg = (): Promise<string> => page.evaluate(() => getComputedStyle(document.body).backgroundColor);
  await expect(toggle).toHaveAccessibleName('Farbschema: Auto');
  await expect(toggle).toHaveText('◐ Auto'); // the visible word is in the accessible name (WCAG 2.5.3)
  const light = await bg();
  await toggle.click();
  await expect(toggle).toHaveAccessibleName('Farbschema: Hell');
  await toggle.click();
  await expect(toggle).toHaveAccessibleName('Farbschema: Dunkel');
  await expect(page.locator('html')).toHaveAttribute('data-theme', 'dark');
  const dark = await bg();
  expect(dark).not.toBe(light);
  await page.reload();
  await expect(toggle).toHaveAccessibleName('Farbschema: Dunkel');
  expect(await bg()).toBe(dark);
  await toggle.click();
  await expect(toggle).toHaveAccessibleName('Farbschema: Auto');
  await page.emulateMedia({ colorScheme: 'dark' });
  expect(await bg()).toBe(dark);
});

test('"Weiterlesen" on the start page after reading chapter 5 leads back to the section; "Alles vergessen" forgets it and the theme', async ({ page, baseURL }) => {
  const { problems } = guard(page, baseURL);
  await page.goto('index.html');
  await expect(page.locator('.continue-reading')).toBeHidden();       // a first visit: nothing stored, nothing offered
  await expect(page.locator('.remembered')).toBeHidden();
  await page.goto('kapitel/5.html');
  await page.locator('.theme-toggle').click();                           // hell
  await page.locator('#s-5-3 > h2').evaluate((h) => h.scrollIntoView({ block: 'start' }));
  await expect(page.locator('.toc a[aria-current="location"]')).toHaveAttribute('href', '#s-5-3');
  await page.goto('index.html');
  const offer = page.locator('.continue-reading a');
  await expect(offer).toHaveText('Weiterlesen: Kapitel 5, 5.3 Bewegungen eines Koordinatensystems');
  await offer.click();
  await expect(page).toHaveURL(/\/kapitel\/5\.html#s-5-3$/);
  await expect(page.locator('.toc a[aria-current="location"]')).toHaveAttribute('href', '#s-5-3');

  await page.goto('index.html');
  await expect(page.locator('html')).toHaveAttribute('data-theme', 'light');
  const remembered = page.getByRole('region', { name: 'Auf diesem Gerät gespeichert' });
  const axe = await new AxeBuilder({ page }).include('main').analyze();     // the offer and the region shown
  expect(axe.violations.map((v) => v.id)).toEqual([]);
  await remembered.getByRole('button', { name: 'Alles vergessen' }).click();
  await expect(remembered.getByRole('status')).toHaveText(/^Gelöscht/);
  await expect(page.locator('.continue-reading')).toBeHidden();
  await expect(page.locator('html')).not.toHaveAttribute('data-theme', /./);
  await expect(page.locator('.theme-toggle')).toHaveAccessibleName('Farbschema: Auto');
  expect(await page.evaluate(() => Object.keys(localStorage))).toEqual([]);
  await page.reload();
  await expect(page.locator('.continue-reading')).toBeHidden();
  // leaving a chapter page while it loads cancels its requests: those do not count here
  expect(problems.filter((p) => !p.startsWith('failed:'))).toEqual([]);
});

test('a stored place is data: tampered with or of an unknown chapter, nothing is offered; markup in it stays text', async ({ page }) => {
  await page.goto('index.html');
  const offered = async (value: string): Promise<string | null> => {
    await page.evaluate((v) => localStorage.setItem('lehrbuch-leseposition', v), value);
    await page.reload();
    const offer = page.locator('.continue-reading');
    return (await offer.isVisible()) ? offer.innerText() : null;
  };
  expect(await offered('{kaputt')).toBeNull();
  expect(await offered(JSON.stringify({ chapter: 42, section: null }))).toBeNull();
  expect(await offered(JSON.stringify({ chapter: 2, section: { nr: '2.1', title: 'x', id: '"><img src=x onerror=alert(1)>' } }))).toBeNull();
  expect(await offered(JSON.stringify({ chapter: 2, section: { nr: '2.1', title: '<img src=x onerror=alert(1)>', id: 's-2-1' } })))
    .toBe('Weiterlesen: Kapitel 2, 2.1 <img src=x onerror=alert(1)>');
  expect(await page.locator('.continue-reading img').count()).toBe(0);
  expect(await offered(JSON.stringify({ chapter: 3, section: null }))).toBe('Weiterlesen: Kapitel 3');
  await expect(page.locator('.continue-reading a')).toHaveAttribute('href', 'kapitel/3.html');
});

test('keyboard focus is visible: the skip link appears and moves focus to the text', async ({ page }) => {
  await page.goto('kapitel/1.html');
  await page.keyboard.press('Tab');
  const skip = page.locator('.skip-link');
  await expect(skip).toBeFocused();
  await expect(skip).toBeInViewport();
  const outline = await skip.evaluate((a) => getComputedStyle(a).outlineStyle);
  expect(outline).not.toBe('none');
  await page.keyboard.press('Enter');
  await expect(page).toHaveURL(/#inhalt$/);
  await page.keyboard.press('Tab');
  const focused = await page.evaluate(() => document.activeElement?.closest('main') !== null);
  expect(focused).toBe(true);
});

test('phone layout: no horizontal scrolling, TOC above the text, wide formulas scroll in place', async ({ page }) => {
  await page.setViewportSize({ width: 375, height: 740 });
  for (const path of pages) {
    await page.goto(path);
    const overflow = await page.evaluate(() => document.documentElement.scrollWidth - document.documentElement.clientWidth);
    expect(overflow, path).toBeLessThanOrEqual(0);
  }
  await page.goto('kapitel/1.html');
  const toc = await page.locator('.toc').boundingBox();
  const text = await page.locator('.chapter-text').boundingBox();
  expect(toc!.y + toc!.height).toBeLessThanOrEqual(text!.y);
  // a formula wider than the phone scrolls in its own box, reachable by keyboard; once the
  // screen is wide enough it fits and leaves the tab order again
  await page.goto('kapitel/7.html');
  const wide = page.locator('#eq-7-15');
  await expect(wide).toHaveAttribute('tabindex', '0');
  expect(await wide.evaluate((e) => e.scrollWidth > e.clientWidth)).toBe(true);
  await expect(page.locator('#eq-7-2')).not.toHaveAttribute('tabindex');
  await page.setViewportSize({ width: 1200, height: 900 });
  await expect(wide).not.toHaveAttribute('tabindex');
});

test('phone: prose and display formulas far from the screen are laid out only when the reader comes near; a wide formula there is reachable by keyboard before', async ({ browser }) => {
  const context = await browser.newContext({ viewport: { width: 412, height: 823 }, deviceScaleFactor: 1.75, isMobile: true, hasTouch: true, serviceWorkers: 'block' });
  const page = await context.newPage();
  await page.goto('kapitel/2.html');
  // whether the element's content is laid out (a block far away is skipped: content-visibility)
  const laidOut = (selector: string) => page.locator(selector).first().evaluate((e) => e.checkVisibility({ contentVisibilityAuto: true }));
  const opening = '.chapter-text > section:first-of-type > p:nth-child(-n+12) math';
  const farText = '#s-2-4-3 p math';
  const wide = page.locator('#s-2-4-3 > .equation');
  // once the page has settled (its fonts, two frames): measured by then are the formulas laid out
  await page.evaluate(() => document.fonts.ready.then(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)))));
  expect(await laidOut(opening), 'the opening, on the first screen').toBe(true);
  expect(await laidOut(farText), 'a paragraph three screens down').toBe(false);
  await expect(wide, 'a formula wider than the phone, far down: in the tab order').toHaveAttribute('tabindex', '0');
  expect(await laidOut('#s-2-4-3 > .equation > math'), 'and still not drawn').toBe(false);
  await wide.scrollIntoViewIfNeeded();
  await expect.poll(() => laidOut(farText)).toBe(true);
  expect(await laidOut('#s-2-4-3 > .equation > math')).toBe(true);
  expect(await wide.evaluate((e) => e.scrollWidth > e.clientWidth)).toBe(true);
  await context.close();
});

test('a link at the edge of a paragraph laid out late shows its whole focus ring', async ({ page }) => {
  await page.setViewportSize({ width: 1280, height: 900 });
  await page.goto('kapitel/1.html?test');
  await waitReady(page);   // every figure mounted: the text moves no more
  // a link in a paragraph with content-visibility whose first line starts with it
  const index = await page.locator('.chapter-text p a').evaluateAll((links) => links.findIndex((a) => {
    const p = a.closest('p')!;
    return getComputedStyle(p).contentVisibility === 'auto' && Math.abs(a.getClientRects()[0]!.left - p.getBoundingClientRect().left) < 1;
  }));
  expect(index).toBeGreaterThanOrEqual(0);
  const link = page.locator('.chapter-text p a').nth(index);
  await link.scrollIntoViewIfNeeded();
  await page.keyboard.press('Shift');   // the keyboard was used: focus() shows the ring
  await link.focus();
  expect(await link.evaluate((a) => a.matches(':focus-visible'))).toBe(true);
  await twoFrames(page);
  const { ring, x, y, height } = await link.evaluate((a) => {
    const r = a.getClientRects()[0]!;
    return { ring: getComputedStyle(a).outlineColor, x: r.left, y: r.top, height: r.height };
  });
  // the strip 2 to 5 px left of the paragraph, where the ring (3 px, 2 px away) is drawn
  const strip = decodePng(await page.screenshot({ clip: { x: x - 5, y: y + 2, width: 3, height: height - 4 } }));
  const [r, g, b] = ring.match(/\d+/g)!.map(Number);
  const ringPixels = countPixels(strip, ([sr, sg, sb]) => Math.abs(sr - r!) + Math.abs(sg - g!) + Math.abs(sb - b!) < 40);
  expect(ringPixels, `pixels of the ring ${ring} left of the paragraph`).toBeGreaterThan((strip.width * strip.height) / 2);
});


test('phone: nothing on the page shifts while it loads (the header buttons keep their place, the TOC starts collapsed)', async ({ browser }) => {
  const context = await browser.newContext({ viewport: { width: 412, height: 823 }, deviceScaleFactor: 1.75, isMobile: true, hasTouch: true, serviceWorkers: 'block' });
  const page = await context.newPage();
  await page.addInitScript(() => {
    const w = window as unknown as { __shifts: () => string[] };
    const shifts: string[] = [];
    const record = (entries: PerformanceEntryList): void => {
      for (const e of entries as (PerformanceEntry & { value: number; sources?: { node?: Node | null }[] })[]) {
        shifts.push(`${e.value.toFixed(4)} ${(e.sources ?? []).map((s) => (s.node as Element | null)?.className ?? s.node?.nodeName).join(', ')}`);
      }
    };
    const observer = new PerformanceObserver((list) => record(list.getEntries()));
    observer.observe({ type: 'layout-shift', buffered: true });
    // with the shifts of the last frames, which the observer may not have been told of yet
    w.__shifts = () => (record(observer.takeRecords()), [...shifts]);
  });
  for (const path of ['kapitel/2.html', 'kapitel/5.html', 'glossar.html']) {
    await page.goto(`${path}?test`);
    await waitReady(page);
    // the fonts are in, and what the page still had to do (idle work, frames and their readouts) is done
    await page.evaluate(() => document.fonts.ready);
    await settled(page);
    expect(await page.evaluate(() => (window as unknown as { __shifts: () => string[] }).__shifts()), path).toEqual([]);
    await expect(page.locator('.search-open')).toBeVisible();
    if (path.startsWith('kapitel/')) await expect(page.locator('.toc-details')).not.toHaveAttribute('open');
  }
  await context.close();
});

test('every font a page loads was asked for in its head, and every font it asks for is used', async ({ page }) => {
  for (const path of ['kapitel/2.html', 'kapitel/8.html', 'glossar.html', 'index.html']) {
    await page.goto(`${path}?test`);
    await waitReady(page);
    await page.evaluate(() => document.fonts.ready);
    const { loaded, preloaded } = await page.evaluate(() => ({
      loaded: performance.getEntriesByType('resource').map((r) => r.name).filter((u) => u.endsWith('.woff2')).sort(),
      preloaded: [...document.querySelectorAll<HTMLLinkElement>('link[rel="preload"][as="font"]')].map((l) => l.href).sort(),
    }));
    expect(preloaded, path).toEqual(loaded);
  }
});
/** Outside test mode: waits until every figure's module has loaded (in idle time, for printing). */
async function waitFigureModules(page: Page): Promise<void> {
  await expect.poll(() => page.locator('figure.demo').evaluateAll((fs) => {
    const loaded = performance.getEntriesByType('resource').map((r) => r.name);
    return fs.filter((f) => !loaded.some((url) => url.includes(`/${f.getAttribute('data-demo')!.split('/')[1]}.demo-`))).length;
  }), { message: 'figures whose module has not loaded', timeout: 20_000 }).toBe(0);
}

/**
 * Outside test mode: waits until every figure within a screen of the screen (where figures mount,
 * mount.ts) has mounted, then two more frames, in which a figure the mount took for near as well
 * would have mounted next (one per task, nearest first).
 */
async function nearFiguresMounted(page: Page): Promise<void> {
  await twoFrames(page);   // the page's IntersectionObservers have reported where the figures are now
  await expect.poll(() => page.locator('figure.demo').evaluateAll((fs) => fs.filter((f) => {
    const box = f.getBoundingClientRect();
    return box.bottom > -innerHeight && box.top < 2 * innerHeight && f.querySelector(':scope > .demo-placeholder');
  }).map((f) => f.id)), { message: 'figures near the screen not mounted yet', timeout: 20_000 }).toEqual([]);
  await twoFrames(page);
}

/** The ids of the figures whose demo has mounted (the place kept for it is gone). */
function mountedFigures(page: Page): Promise<string[]> {
  return page.locator('figure.demo').evaluateAll((fs) => fs.filter((f) => !f.querySelector(':scope > .demo-placeholder')).map((f) => f.id));
}

test('outside test mode a figure far from the screen mounts when the reader comes near it', async ({ page }) => {
  const n = expectedFigures('ch1').length;
  await page.goto('kapitel/1.html');
  await waitFigureModules(page);
  const first = await mountedFigures(page);
  expect(first.length, `mounted at the top of the page: ${first.join(', ')}`).toBeLessThan(n / 2);
  const last = page.locator('figure.demo').last();
  expect(first).not.toContain(await last.getAttribute('id'));
  await expect(last.locator('.demo-placeholder')).toHaveCount(1);   // its place is kept: nothing moves when it mounts
  await last.scrollIntoViewIfNeeded();
  await expect(last.locator('.demo-placeholder')).toHaveCount(0);
  await expect.poll(() => last.getAttribute('data-frames')).not.toBe('0');
});

test('without scroll anchoring (Safari) the text in view stays in place when a figure above it mounts', async ({ page }) => {
  // Chromium made to look like an engine without it: the feature test says no, and it is off
  await page.addInitScript(() => {
    const supports = CSS.supports.bind(CSS) as (...args: string[]) => boolean;
    CSS.supports = ((...args: string[]) => (String(args[0]).includes('overflow-anchor') ? false : supports(...args))) as typeof CSS.supports;
  });
  await page.goto('kapitel/1.html');
  await page.addStyleTag({ content: '* { overflow-anchor: none !important; }' });
  await waitFigureModules(page);
  const figure = page.locator('#fig-modelview');
  const h = await page.evaluate(() => innerHeight);
  // the figure's lower edge 1.4 screens above the screen's top edge, beyond where figures mount
  await page.evaluate((h) => scrollTo(0, document.getElementById('fig-modelview')!.getBoundingClientRect().bottom + scrollY + 1.4 * h), h);
  // the figures within a screen of where the reader went have mounted: had the figure been
  // counted as near, it would have been among them
  await nearFiguresMounted(page);
  await expect(figure.locator('.demo-placeholder')).toHaveCount(1);
  const unmounted = await figure.evaluate((f) => f.getBoundingClientRect().height);
  // the first paragraph whose top is in the lower half of the screen: in view after the scroll
  const text = page.locator('main p');
  const index = await text.evaluateAll((ps) => ps.findIndex((p) => p.getBoundingClientRect().top > innerHeight / 2));
  const paragraph = text.nth(index);
  const top = await paragraph.evaluate((p) => p.getBoundingClientRect().top);
  // scrolled up by half a screen: the figure is within a screen above the top edge now, and mounts
  await page.evaluate((h) => scrollBy({ top: -h / 2, behavior: 'instant' }), h);
  await expect(figure.locator('.demo-placeholder')).toHaveCount(0);
  // and every other figure the scroll brought near, each of which may move the text as well
  await nearFiguresMounted(page);
  expect(await figure.evaluate((f) => f.getBoundingClientRect().bottom)).toBeLessThan(0);
  expect(await figure.evaluate((f) => f.getBoundingClientRect().height)).toBeGreaterThan(unmounted + 50);
  expect(Math.abs(await paragraph.evaluate((p) => p.getBoundingClientRect().top) - (top + h / 2))).toBeLessThanOrEqual(1);
});

test('outside test mode printing mounts and draws the figures not mounted yet', async ({ page }) => {
  test.setTimeout(120_000);
  const n = expectedFigures('ch1').length;
  await page.goto('kapitel/1.html');
  await waitFigureModules(page);
  // at the top of chapter 1 no figure is within a screen's height: none mounted, no GL context yet
  expect(await mountedFigures(page)).toEqual([]);
  await page.evaluate(() => window.dispatchEvent(new Event('beforeprint')));
  expect(await mountedFigures(page)).toHaveLength(n);
  const shots = page.locator('figure.demo.has-snapshot img.print-snapshot');
  await expect(shots).toHaveCount(n);
  // each a drawn picture: opaque (a canvas never drawn is transparent), not black all over
  const blank = await shots.evaluateAll((imgs) => Promise.all(imgs.map(async (img) => {
    const i = img as HTMLImageElement;
    await i.decode();
    const ctx = document.createElement('canvas').getContext('2d', { willReadFrequently: true })!;
    ctx.drawImage(i, 0, 0, 32, 32);
    const px = ctx.getImageData(0, 0, 32, 32).data;
    const colours = new Set<number>();
    let opaque = true;
    for (let k = 0; k < px.length; k += 4) {
      colours.add((px[k]! << 16) | (px[k + 1]! << 8) | px[k + 2]!);
      if (px[k + 3] !== 255) opaque = false;
    }
    // (the first program only clears the window, to a colour of its sliders: one, but not black)
    return opaque && (colours.size > 1 || !colours.has(0)) ? '' : `${i.closest('figure')?.id}: ${opaque ? 'all black' : 'not opaque'}`;
  })));
  expect(blank.filter(Boolean)).toEqual([]);
  await page.evaluate(() => window.dispatchEvent(new Event('afterprint')));
});

test('print stylesheet hides navigation and code, keeps text, formulas and each figure as its picture', async ({ page }) => {
  test.setTimeout(120_000);
  await page.goto('kapitel/1.html?test');
  await waitReady(page);
  const figures = page.locator('figure.demo');
  const n = expectedFigures('ch1').length;
  await expect(figures).toHaveCount(n);
  // Most figures were never on screen, so never drawn: printing draws them first, then every
  // canvas is copied into an image, its current picture (a drawn frame is opaque).
  expect(await page.locator('figure.demo[data-frames="0"]').count()).toBeGreaterThan(n / 2);
  await page.evaluate(() => window.dispatchEvent(new Event('beforeprint')));
  const shots = page.locator('figure.demo.has-snapshot img.print-snapshot');
  await expect(shots).toHaveCount(n);
  const pictures = await shots.evaluateAll((imgs) => Promise.all(imgs.map(async (img) => {
    const i = img as HTMLImageElement;
    await i.decode();
    const ctx = document.createElement('canvas').getContext('2d')!;
    ctx.drawImage(i, 0, 0, 1, 1, 0, 0, 1, 1);
    const demo = i.closest('figure')?.getAttribute('data-demo');
    return `${demo}: ${i.src.startsWith('data:image/png;base64,') ? 'png' : i.src.slice(0, 20)} alpha ${ctx.getImageData(0, 0, 1, 1).data[3]}`;
  })));
  expect(pictures.filter((p) => !p.endsWith('png alpha 255'))).toEqual([]);
  await page.emulateMedia({ media: 'print' });
  for (const sel of ['.site-header', '.toc', '.prevnext', '.breadcrumbs']) await expect(page.locator(sel)).toBeHidden();
  const codes = page.locator('details.code');
  expect(await codes.count()).toBe(expectedFigures('ch1').length);
  for (const code of await codes.all()) await expect(code).toBeHidden();
  await expect(page.locator('#eq-1-1')).toBeVisible();
  await expect(page.locator('#s-1-11 > h2')).toBeVisible();
  for (const fig of await figures.all()) {
    await expect(fig.locator('img.print-snapshot')).toBeVisible();
    await expect(fig.locator('canvas')).toBeHidden();
  }
  // Each picture fills its stage as the canvas did, so the HTML labels over it (placed in %) stay on their points.
  const misfit = await page.locator('figure.demo .demo-stage').evaluateAll((stages) => stages.flatMap((stage) => {
    const img = stage.querySelector('img.print-snapshot')!;
    return Math.abs(img.getBoundingClientRect().width - stage.clientWidth) > 1 ? [stage.closest('figure')!.id] : [];
  }));
  expect(misfit).toEqual([]);
  await page.evaluate(() => window.dispatchEvent(new Event('afterprint')));
  await expect(page.locator('img.print-snapshot')).toHaveCount(0);
});
