// Every reading page in Gecko (Debian's Firefox) and in WebKit (WebKitGTK's MiniBrowser), each
// figure compared with Chromium's picture of the same page (Playwright, SwiftShader, strictly
// checked by the chapter suites):
// - no script error, console error or warning, CSP violation or failed request; valid MathML;
// - the runtime took the path the engine's features lead to (host/presenter.ts GlPath);
// - every figure draws (not one uniform colour) and matches Chromium's picture in layout
//   (layout.ts), its labels stand where Chromium's stand and by their points;
// - a slider moved by the keyboard redraws its figure (the page's first figure with a slider);
// - after a context loss (WEBGL_lose_context) and restore every figure draws again.
import { writeFileSync } from 'node:fs';
import { engineTest, ENGINES } from './bench';
import { type EngineName } from './drivers';
import { figureNames, firstSlider, frameCounts, glError, glPath, isReady, loseAndRestore, mathmlProblems, pageErrors } from './in-page';
import { decodeDataUrl, drawsLike, layoutDifference, layoutProblems } from './layout';
import { type FigureShot, inPlaywright, type RunInPage, shootFigure } from './shoot';
import { expect, test, waitReady } from '../fixtures';
import { readingPages } from '../site-pages';

/** The path each engine's features lead to today (Firefox 153: cropped bitmaps show uncropped; WebKitGTK: no WebGL2 on OffscreenCanvas). */
const EXPECTED_PATH: Record<EngineName, string> = { firefox: 'offscreen+2d', webkit: 'element+2d' };

/**
 * Figures whose pictures differ between the engines for a reason outside this book's code, each
 * with that reason. The suite checks that each still differs (the entry goes once it does not)
 * and that nothing else does.
 */
const KNOWN_DIFFERENCES: Record<string, string> = {
  // The right view looks along the floor grid from inside it: the grid lines running away from
  // the telescope cross its near plane. Mesa's llvmpipe (Firefox, WebKit) clips and draws them,
  // SwiftShader (Chromium's baseline) leaves them out.
  'ch5/fernrohr': 'SwiftShader drops the grid lines that cross the near plane',
};

function knownStillDiffers(reason: string, d: ReturnType<typeof layoutDifference>): string[] {
  return layoutProblems(d).length > 0 ? [] : [`matches Chromium now: remove its KNOWN_DIFFERENCES entry (${reason})`];
}

/** Labels missing in `shot` or more than 3 px from Chromium's, and labels more than 16 px from their own point. */
function labelProblems(reference: FigureShot, shot: FigureShot): string[] {
  const problems: string[] = [];
  const left = [...shot.labels];
  for (const r of reference.labels) {
    let best = -1, distance = Infinity;
    left.forEach((l, i) => {
      const d = Math.hypot(l.x - r.x, l.y - r.y);
      if (l.text === r.text && d < distance) [best, distance] = [i, d];
    });
    if (best < 0) problems.push(`label "${r.text}" missing`);
    else if (distance > 3) problems.push(`label "${r.text}" ${distance.toFixed(1)} px from Chromium's`);
    if (best >= 0) left.splice(best, 1);
  }
  for (const l of shot.labels) {
    const [x, y, w, h] = l.box;
    const gap = Math.hypot(Math.max(x - l.x, 0, l.x - (x + w)), Math.max(y - l.y, 0, l.y - (y + h)));
    if (gap > 16) problems.push(`label "${l.text}" drawn ${gap.toFixed(0)} px from its point`);
  }
  return problems;
}

for (const path of readingPages()) {
  engineTest(`${path}: in Firefox and WebKit clean, every figure drawn in Chromium's layout, keyboard, context loss`, async ({ page, bench }, testInfo) => {
    test.setTimeout(420_000);
    // Chromium's pictures of the same page: the reference.
    await page.goto(`${path}?test`);
    await waitReady(page);
    const inChromium = inPlaywright(page);
    const names = await page.evaluate(figureNames);
    expect(await page.evaluate(mathmlProblems), 'MathML in Chromium').toEqual([]);
    const reference: FigureShot[] = [];
    for (let index = 0; index < names.length; index++) reference.push(await shootFigure(inChromium, index, 0));

    for (const name of ENGINES) {
      const engine = bench.engines[name];
      bench.server.failures.length = 0;
      await engine.open(`${bench.base}${path}?test`);
      await engine.waitFor(isReady);
      const inEngine: RunInPage = (fn, arg) => engine.run(fn, arg);
      expect(await engine.run(figureNames)).toEqual(names);
      expect.soft(await engine.run(mathmlProblems), `${name}: MathML`).toEqual([]);

      const problems: string[] = [];
      for (let index = 0; index < names.length; index++) {
        const shot = await shootFigure(inEngine, index, 0);
        const ref = reference[index]!;
        if (shot.error !== null) {
          problems.push(`${shot.demo}: failed: ${shot.error}`);
          continue;
        }
        const picture = decodeDataUrl(shot.png);
        if (!drawsLike(decodeDataUrl(ref.png), picture)) problems.push(`${shot.demo}: draws nothing like Chromium`);
        if (shot.width !== ref.width || shot.height !== ref.height) {
          problems.push(`${shot.demo}: ${shot.width}x${shot.height}, Chromium ${ref.width}x${ref.height}`);
          continue;
        }
        const difference = layoutDifference(decodeDataUrl(ref.png), picture);
        const known = KNOWN_DIFFERENCES[shot.demo];
        const unlike = [...(known ? knownStillDiffers(known, difference) : layoutProblems(difference)), ...labelProblems(ref, shot)];
        if (process.env.ENGINES_REPORT) console.log(name, shot.demo, JSON.stringify(difference));
        if (unlike.length > 0) {
          // Both pictures beside the report, to look at.
          const file = shot.demo.replace('/', '-');
          writeFileSync(testInfo.outputPath(`${file}-chromium.png`), Buffer.from(ref.png.split(',')[1]!, 'base64'));
          writeFileSync(testInfo.outputPath(`${file}-${name}.png`), Buffer.from(shot.png.split(',')[1]!, 'base64'));
        }
        for (const p of unlike) problems.push(`${shot.demo}: ${p}`);
      }
      expect.soft(problems, `${name}: figures unlike Chromium`).toEqual([]);
      if (names.length > 0) expect.soft(await engine.run(glPath), `${name}: runtime path`).toBe(EXPECTED_PATH[name]);
      expect.soft(await engine.run(glError), `${name}: gl.getError() after every figure drew`).toBe(0);

      // The first figure with a slider: a key on the slider redraws the figure (every figure's
      // keys are the a11y suite's, in Chromium; here what counts is the engine's key handling).
      for (let index = 0; index < names.length; index++) {
        const slider = await engine.run(firstSlider, { index });
        if (!slider) continue;
        const before = (await engine.run(frameCounts))[index]!;
        await engine.press(slider.selector, slider.key);
        await expect.soft.poll(async () => (await engine.run(frameCounts))[index], { message: `${name}: ${names[index]}: a slider key redraws`, intervals: [50, 100, 250], timeout: 15_000 })
          .toBeGreaterThan(before);
        break;
      }

      if (names.length > 0) {
        // After the loss the figure in view draws again at once, the first one when it is scrolled back to.
        const before = await engine.run(frameCounts);
        const { losses, restores } = await engine.run(loseAndRestore);
        expect.soft([losses, restores], `${name}: context lost and restored`).toEqual([1, 1]);
        for (const index of new Set([names.length - 1, 0])) {
          const shot = await shootFigure(inEngine, index, before[index]!);
          expect.soft(shot.error, `${name}: ${shot.demo} after the context loss`).toBeNull();
          expect.soft(drawsLike(decodeDataUrl(reference[index]!.png), decodeDataUrl(shot.png)), `${name}: ${shot.demo} draws after the context loss`).toBe(true);
        }
      }

      expect.soft(await engine.run(pageErrors), `${name}: errors the page recorded`).toEqual([]);
      expect.soft(engine.consoleProblems(), `${name}: console errors and warnings`).toEqual([]);
      expect.soft([...bench.server.failures], `${name}: failed requests`).toEqual([]);
    }
  });
}
