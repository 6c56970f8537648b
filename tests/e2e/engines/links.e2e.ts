// Figure links across engines: a link copied in Chromium opens in Firefox and WebKit with the
// same controls, the same text and a picture in Chromium's layout, and "Link kopieren" there (a
// real click) copies the same link, or shows it in a field where the clipboard is refused.
// Figures of every kind of state: sliders, a radio group and the step list (5.3), dragged points
// and a swap (2.3), a matrix editor (3.8), an animation's play state (1.7), radio groups and
// many sliders (8.2).
import { engineTest, ENGINES } from './bench';
import { changeFigure, figureState, isReady, lastCopied, linkLine, pageErrors, recordClipboard } from './in-page';
import { decodeDataUrl, drawsLike, layoutDifference, layoutProblems } from './layout';
import { inPlaywright, shootFigure } from './shoot';
import { expect, test, waitReady } from '../fixtures';

/** The demos, and buttons pressed after every control was changed (a step list ending in a rotation shows its axis). */
const DEMOS: [string, string[]][] = [
  ['ch5/absolut-relativ', ['Drehung um x', 'Translation in y', 'Drehung um z']],
  ['ch2/cross-product', []], ['ch3/planes', []], ['ch1/rotating-triangle', []], ['ch8/texture', []],
];

/** The link's address within the site (the servers differ by port). */
const withinSite = (link: string) => {
  const url = new URL(link);
  return `${url.pathname.replace(/^.*\/lehrbuch\//, '')}${url.search}${url.hash}`;
};

for (const [demo, press] of DEMOS) {
  engineTest(`${demo}: a link copied in Chromium restores the figure in Firefox and WebKit, and copies the same link there`, async ({ page, bench }) => {
    test.setTimeout(240_000);
    const id = `fig-${demo.replace(/\W+/g, '-')}`;
    await page.goto(`demos.html?demo=${demo}&test`);
    await waitReady(page);
    await page.evaluate(recordClipboard);
    expect(await page.evaluate(changeFigure, { id })).toBeGreaterThan(0);
    for (const name of press) await page.locator(`#${id}`).getByRole('button', { name, exact: true }).click();
    await page.locator(`#${id} .demo-copy-link`).click();
    const link = withinSite((await page.evaluate(lastCopied))!);
    expect(link).toMatch(new RegExp(`^demos\\.html\\?demo=[^&]+&test(&${id}\\.[\\w-]+=[^&#]+)+#${id}$`));

    // Chromium's own picture of the link: the reference.
    await page.goto(link);
    await waitReady(page);
    const reference = await shootFigure(inPlaywright(page), 0, 0);
    const state = await page.evaluate(figureState, { id });

    for (const name of ENGINES) {
      const engine = bench.engines[name];
      await engine.open(`${bench.base}${link}`);
      await engine.waitFor(isReady);
      const shot = await shootFigure((fn, arg) => engine.run(fn, arg), 0, 0);
      // The text once the figure has drawn (a texture's size is known when its image is in);
      // engines break the text of labels over a canvas into lines differently: its letters must agree.
      const letters = (text: string) => text.replace(/\s+/g, '');
      let shown = await engine.run(figureState, { id });
      for (let i = 0; i < 50 && letters(shown.text) !== letters(state.text); i++) {
        await new Promise((r) => setTimeout(r, 100));
        shown = await engine.run(figureState, { id });
      }
      expect.soft(shown.values, `${name}: the controls' values`).toEqual(state.values);
      expect.soft(letters(shown.text), `${name}: the figure's text`).toBe(letters(state.text));
      expect.soft(await engine.run(linkLine, { id }), `${name}: all of the link was taken`).toEqual({ text: null, field: null });
      expect.soft(shot.error, `${name}: the figure failed`).toBeNull();
      const picture = decodeDataUrl(shot.png);
      expect.soft(drawsLike(decodeDataUrl(reference.png), picture), `${name}: draws like Chromium`).toBe(true);
      expect.soft(layoutProblems(layoutDifference(decodeDataUrl(reference.png), picture)), `${name}: in Chromium's layout`).toEqual([]);

      // The engine's own clipboard, by a real click: copied, or the link shown to copy by hand.
      await engine.click(`#${id} .demo-copy-link`);
      let line = await engine.run(linkLine, { id });
      for (let i = 0; i < 50 && line.text === null && line.field === null; i++) {
        await new Promise((r) => setTimeout(r, 100));
        line = await engine.run(linkLine, { id });
      }
      test.info().annotations.push({ type: name, description: line.field !== null ? 'clipboard refused: link shown in a field' : 'copied to the clipboard' });
      if (line.field !== null) expect.soft(withinSite(line.field), `${name}: the link in the field`).toBe(link);
      else expect.soft(line.text, `${name}: the confirmation`).toBe('Link kopiert.');
      // What it copies: the same link.
      await engine.run(recordClipboard);
      await engine.click(`#${id} .demo-copy-link`);
      const copied = await engine.run(lastCopied);
      expect.soft(copied && withinSite(copied), `${name}: the copied link`).toBe(link);
      expect.soft(await engine.run(pageErrors), `${name}: errors the page recorded`).toEqual([]);
      expect.soft(engine.consoleProblems(), `${name}: console errors and warnings`).toEqual([]);
    }
  });
}
