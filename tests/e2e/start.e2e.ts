// `npm start` as a reader runs it on a fresh clone: `npm run build && npm run serve`. The build is
// the suite's own (test:e2e builds the site first; printing the PDF again is pdf.e2e.ts's job),
// and these tests start the second half, `npm run serve`, on it, as the start command does, then
// read the book through it: the start page, the PDF's offer, a mistyped address, a chapter opened
// from a figure link. A copy of the build gets a PDF beside it (a stand-in file) and the step
// scripts/pdf.mts takes after printing, so the link a printed build offers is checked too.
import { type ChildProcess, spawn } from 'node:child_process';
import { cpSync, existsSync, readdirSync, readFileSync, writeFileSync } from 'node:fs';
import { join, resolve } from 'node:path';
import { createInterface } from 'node:readline';
import type { Browser } from '@playwright/test';
import { linkPdf } from '../../scripts/pdf.mts';
import { freePort } from '../../scripts/serve-site.mts';
import { chapters } from '../../src/site/pages';
import { expect, guardPage, test } from './fixtures';

const dist = resolve(process.env.E2E_DIST ?? 'dist');
const pdfName = 'mathe-3d-grafik.pdf';
const note = 'Eine PDF-Ausgabe liegt dieser Fassung des Buchs nicht bei.';
const scripts = (JSON.parse(readFileSync('package.json', 'utf8')) as { scripts: Record<string, string> }).scripts;

interface Server { base: string; stop: () => void }

/**
 * `npm run serve` on `dir`, on a free port instead of the README's 4173 (a reader's own
 * `npm start` may hold it); resolves with the address it prints once it listens.
 */
async function npmRunServe(dir: string): Promise<Server> {
  const port = await freePort();
  // its own process group: npm runs the server in a shell of its own, and both are stopped together
  const child: ChildProcess = spawn('npm', ['run', 'serve', '--', `--port=${port}`, `--dir=${dir}`], { detached: true, stdio: ['ignore', 'pipe', 'pipe'] });
  const stop = (): void => { try { process.kill(-child.pid!, 'SIGTERM'); } catch { /* gone already */ } };
  let stderr = '';
  child.stderr!.on('data', (d: Buffer) => { stderr += d.toString(); });
  const base = await new Promise<string>((done, fail) => {
    createInterface({ input: child.stdout! }).on('line', (line) => {
      const address = /^serving .* at (http:\/\/\S+)$/.exec(line)?.[1];
      if (address) done(address);
    });
    child.once('exit', (code) => fail(new Error(`npm run serve ended (${code}) before it listened: ${stderr}`)));
  }).catch((e: unknown) => { stop(); throw e; });
  return { base, stop };
}

/** A browser context reading the book from `base`: no service worker, console errors and requests elsewhere fail the test. */
async function reader(browser: Browser, base: string) {
  const context = await browser.newContext({ baseURL: base, serviceWorkers: 'block', locale: 'de-DE', acceptDownloads: true });
  const page = await context.newPage();
  return { context, page, check: guardPage(page, base) };
}

test('npm start builds the site and serves it with npm run serve, at the address the README names', () => {
  expect(scripts.start).toBe('npm run build && npm run serve');
  const port = /--port=(\d+)/.exec(scripts.serve ?? '')?.[1];
  expect(scripts.serve).toMatch(/^node scripts\/serve\.mjs .*--base=\/ .*--dir=dist$/);
  const quickStart = readFileSync('README.md', 'utf8').split('\n').find((l) => l.startsWith('npm ci && npm start'));
  expect(quickStart).toContain(`http://localhost:${port}/`);
});

test('npm run serve: the start page, the PDF offer as built, 404 for a mistyped address, a chapter from a figure link', async ({ browser }) => {
  const server = await npmRunServe(dist);
  const { context, page, check } = await reader(browser, server.base);
  try {
    const start = await fetch(server.base);
    expect(start.status).toBe(200);
    expect(start.headers.get('content-type')).toMatch(/^text\/html/);

    // the address of a page or file that is not there: 404, not the start page in its place
    for (const missing of ['nonexistent-page.html', 'kapitel/9.html', 'kapitel/1.htm', 'kapitel/']) {
      const answer = await fetch(server.base + missing);
      expect(answer.status, missing).toBe(404);
      expect(answer.headers.get('content-type'), missing).not.toMatch(/html/);
    }

    await page.goto('');
    await expect(page.locator('h1')).toHaveText('Mathematische Grundlagen der 3D-Grafik');
    const offer = page.locator('main .pdf-download');
    const pdf = await fetch(server.base + pdfName, { method: 'HEAD' });
    if (existsSync(join(dist, pdfName))) {
      // a build that printed the PDF (npm run build) links it
      await expect(offer.getByRole('link', { name: 'Als PDF herunterladen' })).toHaveAttribute('href', pdfName);
      expect(pdf.status).toBe(200);
      expect(pdf.headers.get('content-type')).toBe('application/pdf');
    } else {
      // the suite's build (vite build) printed none: the page says so and links nothing
      await expect(offer).toHaveText(note);
      await expect(offer.locator('a')).toHaveCount(0);
      expect(pdf.status).toBe(404);
    }

    // a figure link as "Link kopieren" writes it: the chapter opens with the figure in that state
    const id = 'fig-my-first-2d';
    const chapter = await page.goto(`kapitel/1.html?${id}.seitenlaenge-s=1.5#${id}`);
    expect(chapter?.status()).toBe(200);
    const figure = page.locator(`#${id}`);
    await expect(figure).toHaveAttribute('data-frames', /^[1-9]/, { timeout: 20_000 });   // a busy machine
    await expect(figure).not.toHaveAttribute('data-error', /.*/);
    await expect(figure.locator('.demo-slider input.demo-number').first()).toHaveValue('1,50');
    await expect(page.locator('.chapter-head .pdf-download')).toHaveCount(1);
    check();
  } finally {
    await context.close();
    server.stop();
  }
});

test('npm run serve on a build with its PDF printed: every page links it, and it downloads as application/pdf', async ({ browser }, testInfo) => {
  const dir = testInfo.outputPath('dist');
  cpSync(dist, dir, { recursive: true });
  // A stand-in for the printed PDF: what is checked here is the link the print leaves and how the
  // server sends the file, not the print (pdf.e2e.ts).
  const standIn = Buffer.from('%PDF-1.7\n% stand-in for the printed book\n%%EOF\n', 'latin1');
  writeFileSync(join(dir, pdfName), standIn);
  // the pages that say there is no PDF: the start page and each chapter, unless the build printed it
  const offering = readdirSync(dist, { recursive: true, encoding: 'utf8' })
    .filter((f) => f.endsWith('.html') && readFileSync(join(dist, f), 'utf8').includes('class="pdf-download" data-pdf='));
  expect(offering.length).toBe(existsSync(join(dist, pdfName)) ? 0 : 1 + chapters.length);
  const linked = await linkPdf(dir);
  expect(linked, 'pages that turned their note into the link').toBe(offering.length);
  expect(readFileSync(join(dir, 'sw.js'), 'utf8') === readFileSync(join(dist, 'sw.js'), 'utf8'), 'the service worker generated again over the changed pages').toBe(linked === 0);

  const server = await npmRunServe(dir);
  const { context, page, check } = await reader(browser, server.base);
  try {
    const head = await fetch(server.base + pdfName, { method: 'HEAD' });
    expect(head.status).toBe(200);
    expect(head.headers.get('content-type')).toBe('application/pdf');

    await page.goto('');
    await expect(page.getByText(note)).toHaveCount(0);
    const link = page.locator('main .pdf-download').getByRole('link', { name: 'Als PDF herunterladen' });
    const [download] = await Promise.all([page.waitForEvent('download'), link.click()]);
    expect(download.suggestedFilename()).toBe(pdfName);
    expect(readFileSync(await download.path())).toEqual(standIn);

    // a chapter's link opens the PDF at the chapter
    await page.goto('kapitel/3.html');
    await expect(page.locator('.chapter-head .pdf-download').getByRole('link', { name: 'Als PDF herunterladen' }))
      .toHaveAttribute('href', `../${pdfName}#nameddest=kapitel-3`);
    check();
  } finally {
    await context.close();
    server.stop();
  }
});
