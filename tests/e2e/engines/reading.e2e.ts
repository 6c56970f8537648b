// Reading a long chapter in Firefox and WebKit. Where the engine keeps the text in place while
// sizes above it change (scroll anchoring: Firefox), prose far from the screen is laid out only
// when the reader comes near it (content-visibility, site.css); where it does not (WebKit, like
// Safari), everything is laid out at once. Either way the paragraph in view stays where it is
// while the reader scrolls up into text not laid out before.
import { engineTest, ENGINES } from './bench';
import { isReady, pageErrors } from './in-page';
import { expect, test } from '../fixtures';

/** What the engine supports and does with the opening paragraph and one far below. */
const proseLayout = () => {
  const math = document.querySelector('#s-2-4-3 p math')!;
  return {
    anchoring: CSS.supports('overflow-anchor', 'auto'),
    opening: getComputedStyle(document.querySelector('.chapter-text > p')!).contentVisibility,
    far: getComputedStyle(document.querySelector('#s-2-4-3 p')!).contentVisibility,
    farSkipped: typeof math.checkVisibility === 'function' && !math.checkVisibility({ contentVisibilityAuto: true }),
  };
};

/**
 * From the last section up, half a screen at a time: how far the block in the middle of the
 * screen moved beyond the scroll, each step (a figure drawn for the first time grows by its
 * readouts and moves the text below it: that happens with or without late layout). Each step
 * is measured once the page has laid out what came near and the runtime has drawn the figures
 * that came into view (test mode's __gl.settled, as in-page.ts settled: the driver sends this
 * function's source alone).
 */
const scrollUp = async () => {
  const settled = async () => {
    await new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));
    await window.__gl!.settled(20_000);
  };
  document.querySelector('.chapter-text > section:last-of-type p')!.scrollIntoView({ block: 'start' });
  await settled();
  const moves: number[] = [];
  for (let step = 0; step < 8; step++) {
    const hit = document.elementFromPoint(innerWidth / 2, innerHeight / 2)!;
    const block = hit.closest('p, .equation, figure, h2, h3, li, pre, table, aside') ?? hit;
    const before = block.getBoundingClientRect().top;
    scrollBy({ top: -innerHeight / 2, behavior: 'instant' });
    await settled();
    moves.push(Math.round(block.getBoundingClientRect().top - before - innerHeight / 2) + 0);   // + 0: no -0, which toEqual tells from 0
  }
  return moves;
};

/** Every block laid out at once, as without content-visibility. */
const layOutEverything = () => {
  const style = document.createElement('style');
  style.textContent = '* { content-visibility: visible !important; }';
  document.head.append(style);
};

engineTest('a long chapter in Firefox and WebKit: far prose laid out late only with scroll anchoring, the text in view as still while the reader scrolls up as with everything laid out', async ({ bench }) => {
  test.setTimeout(180_000);
  for (const name of ENGINES) {
    const engine = bench.engines[name];
    await engine.open(`${bench.base}kapitel/2.html?test`);
    await engine.waitFor(isReady);
    const layout = await engine.run(proseLayout);
    expect(layout.anchoring, `${name}: scroll anchoring`).toBe(name === 'firefox');
    expect(layout.opening, `${name}: the opening`).toBe('visible');
    expect(layout.far, `${name}: a paragraph far below`).toBe(layout.anchoring ? 'auto' : 'visible');
    expect(layout.farSkipped, `${name}: not laid out yet`).toBe(layout.anchoring);
    const late = await engine.run(scrollUp);
    await engine.open(`${bench.base}kapitel/2.html?test`);
    await engine.run(layOutEverything);
    await engine.waitFor(isReady);
    expect(late, `${name}: moves of the text in view, scrolling up`).toEqual(await engine.run(scrollUp));
    expect.soft(await engine.run(pageErrors), `${name}: errors the page recorded`).toEqual([]);
    expect.soft(engine.consoleProblems(), `${name}: console errors and warnings`).toEqual([]);
  }
  expect(bench.server.failures, 'requests the server could not answer').toEqual([]);
});
