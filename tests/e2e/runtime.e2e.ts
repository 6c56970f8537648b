// The GL runtime: one shared context for many demos, state isolation, context loss, shader
// errors, unknown demos, idle pages, disposal.
import { type Page } from '@playwright/test';
import { animationFrames, blank, canvasOf, canvasPicture, colours, expect, fingerprint, glPathParam, openDemo, openPage, pixelAt, redrawn, settled, test, twoFrames, waitReady } from './fixtures';
import { readingPages } from './site-pages';

const FOUR = 'ch1/my-first-gl,ch1/my-first-2d,ch1/rotating-triangle,ch1/my-first-3d';

/**
 * Per figure: its demo, a fingerprint of its canvas's pixels, the number of distinct colours (1 =
 * blank or uniform; counted up to 50) with the first three, and the canvas's size.
 */
async function pictures(page: Page): Promise<{ demo: string; picture: string; blank: boolean; colours: number; sample: number[]; size: string }[]> {
  const figures = page.locator('figure[data-demo]');
  const shown = await figures.evaluateAll((fs) => fs.map((f) => ({ demo: (f as HTMLElement).dataset.demo!, cssWidth: f.querySelector('canvas.demo-canvas')!.clientWidth })));
  const out = [];
  for (const [i, { demo, cssWidth }] of shown.entries()) {
    const p = await canvasPicture(canvasOf(figures.nth(i)));
    const seen = colours(p, 50);
    out.push({ demo, picture: fingerprint(p), blank: blank(p), colours: seen.length, sample: seen.slice(0, 3), size: `${p.width}x${p.height}, ${cssWidth} CSS px wide` });
  }
  return out;
}

test('40 demos on one page: one WebGL context, none blank, none lost, equal demos give equal pictures', async ({ page }) => {
  test.setTimeout(180_000);
  await openPage(page, `demos.html?demo=${FOUR}&repeat=10`);
  const figures = page.locator('figure[data-demo]');
  await expect(figures).toHaveCount(40);
  for (let i = 0; i < 40; i++) {
    const f = figures.nth(i);
    await f.scrollIntoViewIfNeeded();
    await expect(f).toHaveAttribute('data-frames', /^[1-9]/);
  }
  const shots = await pictures(page);
  expect(await page.evaluate(() => [window.__gl!.contexts, window.__gl!.lost])).toEqual([1, false]);
  for (const s of shots) {
    if (s.demo === 'ch1/my-first-gl') expect(s.colours, JSON.stringify(s)).toBe(1);      // the uniform clear colour...
    else expect(s.colours, s.demo).toBeGreaterThan(10);                        // ...the others draw
    expect(s.blank, `${s.demo} is not all zero`).toBe(false);
  }
  // No demo leaks GL state into the next: all ten copies of a demo look exactly alike.
  for (const name of FOUR.split(',')) {
    const copies = shots.filter((s) => s.demo === name);
    expect(new Set(copies.map((s) => s.picture)).size, JSON.stringify(copies)).toBe(1);
  }
  expect(await page.locator('[data-error]').count()).toBe(0);
});

test('context loss: every demo is re-created from CPU-side data and redraws the same picture', async ({ page }) => {
  await page.setViewportSize({ width: 1200, height: 3400 });   // all four demos visible
  await openPage(page, `demos.html?demo=${FOUR}`);
  const figures = page.locator('figure[data-demo]');
  // Change state first: it must survive the loss.
  await canvasOf(figures.nth(3)).focus();
  await page.keyboard.press('ArrowLeft');
  await expect(figures.nth(3).locator('.demo-slider input.demo-number').first()).toHaveValue('29');
  await page.evaluate(() => window.__gl!.nextPass());
  const before = await pictures(page);
  const resources = await page.evaluate(() => window.__gl!.resources());
  const frames = await figures.evaluateAll((fs) => fs.map((f) => Number((f as HTMLElement).dataset.frames)));

  await page.evaluate(() => window.__gl!.loseContext());
  expect(await page.evaluate(() => window.__gl!.lost)).toBe(true);
  await page.evaluate(() => window.__gl!.restoreContext());
  await expect.poll(() => figures.evaluateAll((fs, f0) => fs.every((f, i) => Number((f as HTMLElement).dataset.frames) > f0[i]!), frames)).toBe(true);

  expect(await pictures(page)).toEqual(before);
  expect(await page.evaluate(() => window.__gl!.resources())).toEqual(resources);
  expect(await page.evaluate(() => window.__gl!.contexts)).toBe(1);
  await expect(figures.nth(3).locator('.demo-slider input.demo-number').first()).toHaveValue('29');
});

test.describe('a shader that does not compile', () => {
  test.use({ allowConsoleErrors: [/ShaderError|Übersetzung fehlgeschlagen/] });
  test('shows the compiler message with the failing line in the demo frame', async ({ page }) => {
    await openPage(page, 'demos.html?demo=test/broken-shader');
    const figure = page.locator('figure[data-demo="test/broken-shader"]');
    const message = figure.locator('.demo-message');
    await expect(message).toBeVisible();
    await expect(message).toContainText('Shader-Fehler');
    await expect(message).toContainText('Vertex-Shader: Übersetzung fehlgeschlagen');
    await expect(message).toContainText("'undeclaredColour' : undeclared identifier");
    await expect(message.locator('pre')).toContainText('> 6 |   fColor = undeclaredColour;');
    await expect(figure).toHaveAttribute('data-error', /Vertex-Shader/);
    await expect(canvasOf(figure)).toBeHidden();
    // The failed program was deleted again.
    expect((await page.evaluate(() => window.__gl!.resources())).programs).toBe(0);
  });
});

test.describe('an unknown demo name', () => {
  test.use({ allowConsoleErrors: [/unknown demo/] });
  test('shows a visible error in its figure', async ({ page }) => {
    await openPage(page, 'demos.html?demo=ch9/gibt-es-nicht');
    await expect(page.locator('figure .demo-message')).toHaveText('Unbekannte Demo „ch9/gibt-es-nicht“.');
  });
});

test('an idle page does no GL work', async ({ page }) => {
  await openPage(page, `demos.html?demo=${FOUR}`);
  const count = () => page.evaluate(() => [window.__gl!.drawCalls, window.__gl!.frames]);
  const before = await count();
  // the figures on the screen have drawn: from here on nothing may draw, and the runtime comes to rest
  // (settled rejects while it keeps asking for frames)
  await settled(page);
  expect(await count()).toEqual(before);
});

test('an animation stops drawing off-screen and resumes on-screen', async ({ page }) => {
  await page.goto('demos.html?demo=ch1/rotating-triangle,ch1/my-first-gl,ch1/my-first-gl,ch1/my-first-gl');
  const triangle = page.locator('figure[data-demo="ch1/rotating-triangle"]');
  const frames = async () => Number(await triangle.getAttribute('data-frames'));
  await expect.poll(frames, { timeout: 30_000 }).toBeGreaterThan(3);   // playing
  await page.locator('figure').last().scrollIntoViewIfNeeded();
  // the browser reports the canvas off the screen (to the host's observer first, made earlier)
  await canvasOf(triangle).evaluate((canvas) => new Promise<void>((done) => {
    const observer = new IntersectionObserver(([entry]) => {
      if (entry!.isIntersecting) return;
      observer.disconnect();
      done();
    });
    observer.observe(canvas);
  }));
  await twoFrames(page);                                       // a frame drawn before may still land
  const off = await frames();
  // outside test mode (a playing animation is frozen in it): 30 frames in which a playing
  // animation on the screen would have drawn in each
  await animationFrames(page, 30);
  expect(await frames()).toBe(off);                            // off-screen: stands still
  await triangle.scrollIntoViewIfNeeded();
  await expect.poll(frames, { timeout: 30_000 }).toBeGreaterThan(off + 3);
});

// 30 rounds of mounting and disposing; the two shader pairs are linked once for the page.
test('disposing demos deletes their GL objects (30 mounts)', async ({ page }) => {
  test.setTimeout(180_000);
  await openPage(page, 'demos.html?demo=ch1/my-first-gl');
  const baseline = await page.evaluate(() => window.__gl!.resources());
  const after = await page.evaluate(async () => {
    for (let i = 0; i < 30; i++) {
      const dispose = await window.__mountDemo!(['ch1/my-first-2d', 'ch1/rotating-triangle', 'ch1/my-first-3d'][i % 3]!);
      const figure = document.querySelector<HTMLElement>('figure')!;     // __mountDemo prepends
      while (figure.dataset.frames === '0') await window.__gl!.nextPass();
      dispose();
    }
    return window.__gl!.resources();
  });
  // Compiled shaders and linked programs are the page's (one per distinct source and pair), everything else is gone.
  expect({ ...after, shaders: 0, programs: 0 }).toEqual({ ...baseline, shaders: 0, programs: 0 });
  expect(after.shaders).toBeLessThanOrEqual(4);
  expect(after.programs).toBe(2);
  expect(await page.evaluate(() => window.__gl!.links)).toBe(2);
  expect(await page.evaluate(() => window.__gl!.frames)).toBeGreaterThan(30);
});

test('figures are not remounted and the demos share one program per shader pair', async ({ page }) => {
  await page.setViewportSize({ width: 1200, height: 3400 });
  await openPage(page, `demos.html?demo=${FOUR}`);
  await waitReady(page);
  const r = await page.evaluate(() => window.__gl!.resources());
  // my-first-gl draws nothing; my-first-2d links pair 0, rotating-triangle and my-first-3d share pair 1.
  expect(r.programs).toBe(2);
  expect(await page.evaluate(() => window.__gl!.links)).toBe(2);
  expect(r.vertexArrays).toBe(3);
  expect(await page.locator('.demo-body').count()).toBe(4);
});

test('the standard shader pairs: pass-through, Phong and Gouraud on the same lit quad', async ({ page }) => {
  const figure = await openDemo(page, 'test/shader-pairs');
  const canvas = canvasOf(figure);
  const { width, height } = await canvas.evaluate((c: HTMLCanvasElement) => ({ width: c.width, height: c.height }));
  const third = Math.floor(width / 3);
  const centre = (i: number) => pixelAt(figure, i * third + (third >> 1), height >> 1);
  const [plain, phong, gouraud] = [await centre(0), await centre(1), await centre(2)];
  expect(plain).toEqual([51, 102, 230, 255]);                 // the vertex colour, unlit
  // Phong: the highlight in the middle of the quad, between the vertices: brighter than Gouraud.
  expect(phong[0]).toBeGreaterThan(gouraud[0] + 40);
  expect(phong[2]).toBeGreaterThan(200);
  await expect(canvas).toHaveScreenshot('shader-pairs.png');
});

test('toggle, select, radio group, button and reset drive a demo', async ({ page }) => {
  const figure = await openDemo(page, 'test/controls');
  const colour = () => pixelAt(figure);
  expect(await colour()).toEqual([0, 0, 255, 255]);
  await redrawn(figure, () => figure.getByLabel('Rot').check());
  expect(await colour()).toEqual([255, 0, 255, 255]);
  await redrawn(figure, () => figure.getByLabel('Grün').selectOption('half'));
  expect(await colour()).toEqual([255, 128, 255, 255]);
  await redrawn(figure, () => figure.getByRole('radio', { name: 'aus' }).check());
  expect(await colour()).toEqual([255, 128, 0, 255]);
  await redrawn(figure, () => figure.getByRole('button', { name: 'Weiss' }).click());
  expect(await colour()).toEqual([255, 255, 255, 255]);
  await expect(figure.getByRole('radio', { name: 'an' })).toBeChecked();
  await expect(figure.getByLabel('Grün')).toHaveValue('on');
  await redrawn(figure, () => figure.getByRole('button', { name: 'Zurücksetzen' }).click());
  expect(await colour()).toEqual([0, 0, 255, 255]);
  await expect(figure.getByLabel('Rot')).not.toBeChecked();
  await expect(figure.locator('.demo-text output')).toHaveText('0 0 1');
});

/** In the page from its start: when each figure was mounted (its demo sets data-frames) and when the page first painted. */
const recordMounts = () => {
  const w = window as unknown as { __mounts: { index: number; t: number; away: number }[]; __firstPaint: number };
  w.__mounts = [];
  w.__firstPaint = NaN;
  new PerformanceObserver((list) => {
    for (const e of list.getEntries()) if (Number.isNaN(w.__firstPaint)) w.__firstPaint = e.startTime;
  }).observe({ type: 'paint', buffered: true });
  new MutationObserver((records) => {
    const figures = [...document.querySelectorAll('figure[data-demo]')];
    for (const r of records) {
      if (r.oldValue !== null) continue;
      const box = (r.target as Element).getBoundingClientRect();
      const away = Math.max(0, box.top - innerHeight, -box.bottom); // px between the figure and the screen
      w.__mounts.push({ index: figures.indexOf(r.target as Element), t: performance.now(), away: away / innerHeight });
    }
  }).observe(document, { subtree: true, attributeFilter: ['data-frames'], attributeOldValue: true });
};

test('the page paints before any figure mounts; figures near the screen mount first, then every other one', async ({ page }) => {
  await page.addInitScript(recordMounts);
  await openPage(page, 'kapitel/2.html');
  const count = await page.locator('figure[data-demo]').count();
  const first = await page.evaluate(() => {
    const w = window as unknown as { __firstPaint: number; __mounts: { index: number; t: number }[] };
    return { firstPaint: w.__firstPaint, mounts: w.__mounts };
  });
  expect(first.mounts.map((m) => m.index).sort((a, b) => a - b)).toEqual([...Array(count).keys()]);
  expect(first.firstPaint).toBeLessThan(first.mounts[0]!.t);
  // opened at the last section: the first figures to mount are those within a screen of it
  const lastSection = await page.locator('.chapter-text > section').last().getAttribute('id');
  await page.goto('about:blank'); // else only the fragment changes, and nothing loads again
  await page.goto(`kapitel/2.html?test${glPathParam()}#${lastSection}`);
  await waitReady(page);
  const deep = await page.evaluate(() => (window as unknown as { __mounts: { index: number; away: number }[] }).__mounts);
  expect(deep).toHaveLength(count);
  expect(deep[0]!.index).toBeGreaterThan(0);
  expect(deep[0]!.away).toBeLessThanOrEqual(1);
  expect(deep.at(-1)!.away).toBeGreaterThan(1); // the far ones came last
});

test('a reader who leaves the first screen before its figures mount gets the figures where the reader went first', async ({ page }) => {
  await page.addInitScript(recordMounts);
  await page.addInitScript(() => {
    // as the first text shows, before the figures mount (they wait for it): to the last section
    new PerformanceObserver((list, observer) => {
      if (!list.getEntries().some((e) => e.name === 'first-contentful-paint')) return;
      observer.disconnect();
      document.querySelector('.chapter-text > section:last-of-type')!.scrollIntoView();
      // two frames later the page's IntersectionObservers have reported where the figures are now
      requestAnimationFrame(() => requestAnimationFrame(() => ((window as unknown as { __wentOn: boolean }).__wentOn = true)));
    }).observe({ type: 'paint', buffered: true });
  });
  // the worker that sets up the GPU link (mount.ts waits for it) comes late, as on a slow
  // machine: only once the reader has gone on
  let delayed = 0;
  await page.route(/warmup\.worker-[\w-]+\.js$/, async (route) => {
    delayed++;
    await page.waitForFunction(() => (window as unknown as { __wentOn?: boolean }).__wentOn === true);
    await route.continue();
  });
  await page.goto(`kapitel/2.html?test${glPathParam()}`);
  await waitReady(page);
  expect(delayed).toBe(1);
  const mounts = await page.evaluate(() => (window as unknown as { __mounts: { index: number; away: number }[] }).__mounts);
  expect(mounts[0]!.index, 'not a figure of the first screen').toBeGreaterThan(2);
  expect(mounts[0]!.away).toBeLessThanOrEqual(1);
});

/** A CSS aspect-ratio as the browser gives it back ("1.33333 / 1") as a number. */
const ratio = (css: string): number => css.split('/').map(Number).reduce((a, b) => a / b);

// The page keeps each picture's place (build: src/site/build/headers.ts reads each module's header) so the text does not jump
// when the demo mounts: the place kept is exactly as wide and high as the demo's picture.
test('every figure\'s picture has its place kept before the demo mounts, at the demo\'s aspect', async ({ page }) => {
  test.setTimeout(120_000);
  for (let n = 1; n <= 8; n++) {
    await openPage(page, `kapitel/${n}.html`);
    const kept = await page.evaluate(async () => {
      const html = await (await fetch(location.href)).text();
      const doc = new DOMParser().parseFromString(html, 'text/html');
      return [...doc.querySelectorAll<HTMLElement>('figure[data-demo]')].map((f) => ({
        id: f.id,
        aspect: f.querySelector<HTMLElement>(':scope > .demo-placeholder .demo-canvas')?.style.aspectRatio ?? '',
      }));
    });
    const live = await page.locator('figure[data-demo]').evaluateAll((fs) => fs.map((f) => ({
      id: f.id,
      aspect: f.querySelector<HTMLCanvasElement>('canvas.demo-canvas')!.style.aspectRatio,
      placeholders: f.querySelectorAll('.demo-placeholder').length,
    })));
    expect(kept.map((k) => k.id)).toEqual(live.map((l) => l.id));
    for (const [i, k] of kept.entries()) {
      expect(ratio(k.aspect), `kapitel/${n} ${k.id}`).toBeCloseTo(ratio(live[i]!.aspect), 5);
      expect(live[i]!.placeholders, `${k.id}: the place kept is given back`).toBe(0);
    }
  }
});

// warmup.ts: a worker creates the page's first WebGL context, so the page's own costs the main
// thread far less (bench/RESULTS.md, 2026-12-15). Where there is no worker, or it does not load,
// the figures mount without it.
test.describe('the GPU link set up in a worker', () => {
  const open = async (page: Page) => {
    await page.goto(`kapitel/1.html?test${glPathParam()}#fig-coordinate-systems`);
    await waitReady(page);
  };
  const drawn = (page: Page) => expect(page.locator('#fig-coordinate-systems')).toHaveAttribute('data-frames', /^[1-9]/);

  test('is asked for before the figures mount', async ({ page }) => {
    const workers: string[] = [];
    page.on('worker', (w) => workers.push(w.url()));
    await open(page);
    await drawn(page);
    expect(workers).toEqual([expect.stringMatching(/\/lehrbuch\/assets\/warmup\.worker-[\w-]+\.js$/)]);
    expect(await page.evaluate(() => window.__gl!.contexts)).toBe(1);
  });

  test('a browser without workers draws the figures all the same', async ({ page }) => {
    await page.addInitScript(() => { delete (window as { Worker?: unknown }).Worker; });
    await open(page);
    await drawn(page);
  });

  test('a worker that does not load holds nothing up', async ({ page }) => {
    await page.route(/warmup\.worker-[\w-]+\.js$/, (route) => route.abort());
    await open(page);
    await drawn(page);
  });

  // While the page loads, the GPU process is busy showing it, and every GL call that waits for
  // it waits behind that. The worker tells when it answers quickly again; only then does a
  // figure near the screen, but not on it, create the context and set up ahead of time.
  test('a figure near the screen sets up only once the worker finds the GPU process quiet, and before it is seen', async ({ page }) => {
    await page.setViewportSize({ width: 412, height: 823 });
    await page.route(/warmup\.worker-[\w-]+\.js$/, (route) => route.fulfill({
      contentType: 'text/javascript',
      body: `const gl = new OffscreenCanvas(1, 1).getContext('webgl2');
        postMessage({ kind: 'linked', created: gl !== null });
        setTimeout(() => postMessage({ kind: 'quiet' }), 2500);`,
    }));
    await page.addInitScript(() => {
      const seen = { quiet: 0, context: 0, link: 0 };
      (window as unknown as { __setUp: typeof seen }).__setUp = seen;
      const Original = window.Worker;
      window.Worker = class extends Original {
        constructor(url: string | URL, options?: WorkerOptions) {
          super(url, options);
          this.addEventListener('message', (e: MessageEvent<{ kind?: string }>) => {
            if (e.data?.kind === 'quiet') seen.quiet = performance.now();
          });
        }
      };
      const watch = (): void => {
        const gl = window.__gl;
        if (gl && !seen.context && gl.contexts > 0) seen.context = performance.now();
        if (gl && !seen.link && gl.links > 0) seen.link = performance.now();
        requestAnimationFrame(watch);
      };
      requestAnimationFrame(watch);
    });
    await page.goto(`kapitel/3.html?test${glPathParam()}`);
    await waitReady(page);
    const figure = page.locator('#fig-bitmap');
    const place = await figure.evaluate((f) => f.getBoundingClientRect().top - innerHeight);
    expect(place, 'below the first screen, within a screen of it').toBeGreaterThan(0);
    expect(place).toBeLessThan(823);
    await page.waitForFunction(() => (window as unknown as { __setUp: { link: number } }).__setUp.link > 0);
    const seen = await page.evaluate(() => (window as unknown as { __setUp: { quiet: number; context: number; link: number } }).__setUp);
    expect(seen.quiet).toBeGreaterThan(0);
    expect(seen.context, 'the context is created after the worker said quiet').toBeGreaterThanOrEqual(seen.quiet);
    expect(seen.link).toBeGreaterThanOrEqual(seen.quiet);
    expect(seen.link - seen.quiet, 'and soon after').toBeLessThan(2000);
    await expect(figure, 'not drawn: nobody sees it yet').toHaveAttribute('data-frames', '0');
    const links = await page.evaluate(() => window.__gl!.links);
    await figure.locator('canvas.demo-canvas').scrollIntoViewIfNeeded();
    await expect(figure).toHaveAttribute('data-frames', /^[1-9]/);
    expect(await page.evaluate(() => window.__gl!.links), 'set up ahead: its first frame links nothing').toBe(links);
  });
});

// Right after a scroll, every GL call that waits for the GPU process waits behind it showing the
// page: so a page links the shader pairs its demo modules name (their headers' shaders) ahead of time,
// once the GPU process is quiet. The pairs a module names must be those its demo links: none
// missing (its first frame would link), none extra (a link for nothing).
for (const path of readingPages().filter((p) => p.startsWith('kapitel/'))) {
  test(`${path}: the shader pairs linked ahead are those its figures draw with, and no first frame links`, async ({ page }) => {
    test.setTimeout(120_000);
    await openPage(page, path);
    await expect.poll(() => page.evaluate(() => window.__gl!.linkAhead().pending), { timeout: 20_000 }).toBe(0);
    const linked = await page.evaluate(() => window.__gl!.links);
    expect(linked).toBeGreaterThan(0);
    const figures = page.locator('figure[data-demo]');
    for (let i = 0; i < await figures.count(); i++) {
      await figures.nth(i).scrollIntoViewIfNeeded();
      await expect(figures.nth(i)).toHaveAttribute('data-frames', /^[1-9]/);
    }
    expect(await page.evaluate(() => window.__gl!.links), 'no figure linked in its first frame').toBe(linked);
    expect(await page.evaluate(() => window.__gl!.linkAhead())).toEqual({ pending: 0, unused: 0, unnamed: 0 });
  });
}
