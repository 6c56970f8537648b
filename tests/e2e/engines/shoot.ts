// A figure's picture and labels, in Chromium and over WebDriver alike: figureShown brings it into
// view drawn and tells its labels, canvasPng reads its canvas (both in-page.ts).
import { type Page } from '@playwright/test';
import { canvasPng, type FigureShown, figureShown } from './in-page';

/** Runs an in-page function with its one JSON argument: page.evaluate in Chromium, Engine.run in Firefox and WebKit. */
export type RunInPage = <T, A>(fn: (arg: A) => T | Promise<T>, arg: A) => Promise<T>;

/** RunInPage by Playwright, in Chromium. */
export function inPlaywright(page: Page): RunInPage {
  return <T, A>(fn: (arg: A) => T | Promise<T>, arg: A) => page.evaluate(fn as never, arg) as Promise<T>;
}

export interface FigureShot extends FigureShown {
  /** The canvas as a PNG data URL. */
  png: string;
}

/** Scrolls figure `index` into view, waits for a frame beyond `after` and returns its picture and labels. */
export async function shootFigure(run: RunInPage, index: number, after: number): Promise<FigureShot> {
  const shown = await run(figureShown, { index, after });
  const { png } = await run(canvasPng, shown.canvas);
  return { ...shown, png };
}
