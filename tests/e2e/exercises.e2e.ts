// Every exercise of every chapter page answered through the page, wrong and then right, with what
// readers type (tests/exercises/chN.answers.ts); then the progress: kept over a reload, marked in
// the table of contents and counted on the start page, and reset there.
import type { Locator, Page } from '@playwright/test';
import { type ChapterAnswers, type ExerciseAnswers, type TypedInput } from '../exercises/answers';
import { expect, openPage, setSlider, test } from './fixtures';

async function answersOf(chapter: number): Promise<ChapterAnswers> {
  return ((await import(`../exercises/ch${chapter}.answers.ts`)) as { answers: ChapterAnswers }).answers;
}

/** Types (or chooses) `input` into the exercise's form; a figure answer opens the page with its link. */
async function enter(page: Page, chapter: number, aside: Locator, input: TypedInput): Promise<void> {
  if (typeof input === 'object' && 'figure' in input) {
    // the page with the figure's link; only this figure need be ready, not every figure in view
    await page.goto(`kapitel/${chapter}.html${input.figure === '' ? '?test' : `${input.figure}&test`}`);
    await expect(aside.locator('form')).toBeVisible();
    const figure = page.locator(`#${await aside.locator('.exercise-figure-note a').evaluate((a) => (a as HTMLAnchorElement).hash.slice(1))}`);
    await figure.scrollIntoViewIfNeeded();
    await expect(figure).toHaveAttribute('data-frames', /^[1-9]\d*$/, { timeout: 15_000 });
    await aside.scrollIntoViewIfNeeded();
    return;
  }
  const radios = aside.locator('input[type="radio"]');
  if (typeof input === 'string' && (await radios.count()) > 0) {
    await aside.locator(`input[type="radio"][value="${input}"]`).check();
    return;
  }
  const texts = typeof input === 'string' ? [input] : (input as readonly (string | readonly string[])[]).flat();
  const fields = aside.locator('input.exercise-field');
  await expect(fields).toHaveCount(texts.length);
  for (const [i, text] of texts.entries()) await fields.nth(i).fill(text);
}

async function answer(page: Page, chapter: number, aside: Locator, input: TypedInput): Promise<Locator> {
  await enter(page, chapter, aside, input);
  await aside.getByRole('button', { name: 'Prüfen' }).click();
  return aside.locator('.exercise-feedback');
}

const isFigure = (a: ExerciseAnswers): boolean => a.right.some((r) => typeof r === 'object' && 'figure' in r);

for (const chapter of [1, 2, 3, 4, 5, 6, 7, 8]) {
  test(`kapitel/${chapter}: every exercise refuses a typical mistake with its hint and takes a right answer; the progress stays`, async ({ page }) => {
    test.setTimeout(120_000);
    const answers = await answersOf(chapter);
    await openPage(page, `kapitel/${chapter}.html`);
    const asides = page.locator('aside[data-exercise]');
    const names = await asides.evaluateAll((list) => list.map((a) => (a as HTMLElement).dataset.exercise!));
    expect(names.length, 'at least four exercises').toBeGreaterThanOrEqual(4);
    await expect(page.locator('aside[data-exercise][data-exercise-ready]')).toHaveCount(names.length);
    // the typed kinds first, on the page as it is; then the figure kinds, each by its link
    const ordered = [...names].sort((a, b) => Number(isFigure(answers[a.split('/')[1]!]!)) - Number(isFigure(answers[b.split('/')[1]!]!)));
    for (const name of ordered) {
      const a = answers[name.split('/')[1]!];
      expect(a, `tests/exercises/ch${chapter}.answers.ts has ${name}`).toBeDefined();
      const aside = page.locator(`aside[data-exercise="${name}"]`);
      const solution = aside.locator('.exercise-solution');
      const wrong = a!.wrong[0]!;
      const feedback = await answer(page, chapter, aside, wrong.input);
      await expect(feedback, `${name}: ${JSON.stringify(wrong.input)}`).toHaveAttribute('data-status', 'wrong');
      await expect(feedback).toContainText(wrong.hint);
      await expect(solution).toBeHidden();
      await expect(aside.getByRole('button', { name: 'Lösung zeigen' })).toBeVisible();
      await aside.getByRole('button', { name: 'Tipp' }).click();
      await expect(aside.locator('.exercise-hints li')).toHaveCount(1);
      await answer(page, chapter, aside, a!.right[0]!);
      await expect(feedback, `${name}: ${JSON.stringify(a!.right[0])}`).toHaveAttribute('data-status', 'right');
      await expect(solution).toBeVisible();
      await expect(solution).not.toContainText(/NaN|undefined/);
      await expect(aside).toHaveAttribute('data-solved', 'true');
    }
    // kept over a reload, marked in the TOC and on the start page
    await openPage(page, `kapitel/${chapter}.html`);
    await expect(page.locator('aside[data-exercise] .exercise-feedback[data-status="solved-before"]')).toHaveCount(names.length);
    const marked = page.locator('.toc a[data-exercises] .toc-solved');
    await expect(marked).toHaveCount(await page.locator('.toc a[data-exercises]').count());
    await expect(marked.first()).toContainText('✓');
    await openPage(page, 'index.html');
    const count = page.locator(`.chapter-list li:nth-child(${chapter}) .chapter-progress`);
    await expect(count).toHaveText(`alle ${names.length} Aufgaben gelöst`);
    await page.getByRole('button', { name: 'Nur die gelösten Aufgaben zurücksetzen' }).click();
    await expect(count).toHaveText(`${names.length} Aufgaben`);
    await openPage(page, `kapitel/${chapter}.html`);
    await expect(page.locator('.toc .toc-solved')).toHaveCount(0);
    await expect(page.locator('aside[data-exercise][data-solved]')).toHaveCount(0);
  });
}

test('a half-solved chapter counts on the start page; a tampered store counts nothing and breaks nothing', async ({ page }) => {
  await openPage(page, 'kapitel/2.html');
  const aside = page.locator('#aufgabe-cheops');
  await aside.getByLabel('φ =').fill('63,5');
  await aside.getByRole('button', { name: 'Prüfen' }).click();
  await expect(aside.locator('.exercise-feedback')).toHaveAttribute('data-status', 'right');
  await openPage(page, 'index.html');
  const total = await page.locator('.chapter-list li:nth-child(2) .chapter-progress').getAttribute('data-exercises');
  await expect(page.locator('.chapter-list li:nth-child(2) .chapter-progress')).toHaveText(`1 von ${total!.split(' ').length} Aufgaben gelöst`);
  await page.evaluate(() => localStorage.setItem('lehrbuch-aufgaben', '["<img src=x onerror=alert(1)>", 42, "ch2/cheops"]'));
  await openPage(page, 'index.html');
  await expect(page.locator('.chapter-list li:nth-child(2) .chapter-progress')).toHaveText(/^1 von /);
  await page.evaluate(() => localStorage.setItem('lehrbuch-aufgaben', '{kaputt'));
  await openPage(page, 'kapitel/2.html');
  await expect(page.locator('.toc .toc-solved')).toHaveCount(0);
  await expect(page.locator('#aufgabe-cheops form')).toBeVisible();
});

test('a figure exercise is solved by the figure\'s own controls: 1.8.4, turn and shift the object system', async ({ page }) => {
  await openPage(page, 'kapitel/1.html');
  const aside = page.locator('aside[data-exercise="ch1/drehen-verschieben"]');
  const figure = page.locator('#fig-transform-order');
  await figure.scrollIntoViewIfNeeded();
  await expect(figure).toHaveAttribute('data-frames', /^[1-9]\d*$/);
  await setSlider(figure, 'Drehwinkel φ', '135');
  await aside.scrollIntoViewIfNeeded();
  await aside.getByRole('button', { name: 'Prüfen' }).click();
  await expect(aside.locator('.exercise-feedback')).toHaveAttribute('data-status', 'wrong');   // d is still 1,2
  await figure.scrollIntoViewIfNeeded();
  await figure.getByRole('slider', { name: 'Verschiebung d' }).focus();
  await page.keyboard.press('ArrowRight');
  await page.keyboard.press('ArrowRight');
  await aside.getByRole('button', { name: 'Prüfen' }).click();
  await expect(aside.locator('.exercise-feedback')).toHaveAttribute('data-status', 'right');
  await expect(page.locator('.toc a[data-exercises~="ch1/drehen-verschieben"] .toc-solved')).toBeAttached();
});

test('printed, an exercise is its task with space to work: no buttons, hints or solution', async ({ page }) => {
  await openPage(page, 'kapitel/3.html');
  const aside = page.locator('#aufgabe-diagonal-inverse');
  await aside.getByRole('button', { name: 'Tipp' }).click();
  await aside.getByRole('button', { name: 'Prüfen' }).click();
  await page.emulateMedia({ media: 'print' });
  await expect(aside.locator('.exercise-actions')).toBeHidden();
  await expect(aside.locator('.exercise-hints')).toBeHidden();
  await expect(aside.locator('.exercise-feedback')).toBeHidden();
  await expect(aside.locator('table.exercise-matrix')).toBeVisible();
  const room = await aside.evaluate((a) => parseFloat(getComputedStyle(a, '::after').height));
  expect(room).toBeGreaterThan(40);
});
