// The search in Firefox and WebKit: the key / opens it (its module and index load then), German
// word forms are found and marked, a hit leads to its place on another page, Escape closes it.
import { engineTest, ENGINES } from './bench';
import { followLink, isReady, pageErrors, searchFor, searchOpened, searchState } from './in-page';
import { expect, test } from '../fixtures';

engineTest('the search finds "Matrizen", marks it, goes to the hit and closes with Escape in Firefox and WebKit', async ({ bench }) => {
  test.setTimeout(120_000);
  for (const engineName of ENGINES) {
    const engine = bench.engines[engineName];
    await engine.open(`${bench.base}glossar.html?test`);
    await engine.waitFor(isReady);
    await engine.press('main', '/');
    expect(await engine.run(searchOpened), `${engineName}: opened with the focus in the field`).toEqual({ open: true, focus: 'search-input' });
    const found = await engine.run(searchFor, { query: 'Matrizen' });
    expect(found.status, `${engineName}: status`).toMatch(/^\d+ Treffer für «Matrizen»/);
    expect(found.where[0], `${engineName}: first hit`).toMatch(/^Kapitel [34] · \d\.\d/);
    const marks = new Set(found.marks.map((m) => m.toLowerCase()));
    expect(marks.has('matrix') && marks.has('matrizen'), `${engineName}: marks ${[...marks].join(', ')}`).toBe(true);

    await engine.press('#search-input', 'Escape');
    expect(await engine.run(searchState), `${engineName}: closed, focus back on the page`).toMatchObject({ open: false });

    expect.soft(await engine.run(pageErrors), `${engineName}: errors the page recorded`).toEqual([]);
    await engine.click('.search-open');
    expect((await engine.run(searchOpened)).open, `${engineName}: opened by the button`).toBe(true);
    const gateau = await engine.run(searchFor, { query: 'Gateau' });
    const href = gateau.hrefs.find((h) => h.endsWith('kapitel/6.html#s-6-4'));
    expect(href, `${engineName}: the stereo section among ${gateau.hrefs.join(' ')}`).toBeDefined();
    expect(await engine.run(followLink, { selector: `.search-results a[href="${href}"]` })).toBe(true);
    // the page changes under the driver: ask again until the new one answers
    const address = (): Promise<string> => Promise.race([
      engine.run(() => location.href).catch(() => ''),
      new Promise<string>((resolve) => setTimeout(() => resolve(''), 2_000)),
    ]);
    await expect.poll(address, { message: `${engineName}: went there`, timeout: 20_000 }).toBe(href);
    expect.soft(engine.consoleProblems(), `${engineName}: console errors and warnings`).toEqual([]);
  }
  expect(bench.server.failures, 'requests the server could not answer').toEqual([]);
});
