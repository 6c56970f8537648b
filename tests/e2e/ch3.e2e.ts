// Chapter 3 "Matrix-Algebra": every demo's picture in test mode, its main control, the Falk
// scheme's refusal of incompatible sizes, and the page as a whole.
import { type Locator } from '@playwright/test';
import { canvasOf, everyFigureAgainstItsBaseline, expect, expectEveryFigureMounted, openDemo, openPage, readMatrix, redrawn, redrawnBelow, setSlider, test } from './fixtures';

const DEMOS = ['bitmap', 'falk', 'laws', 'planes'];

/** Types `value` into cell (row, col) (1-based) of the matrix editor `name`. */
async function setCell(figure: Locator, name: string, row: number, col: number, value: string): Promise<void> {
  const cell = figure.getByLabel(`${name} Zeile ${row}, Spalte ${col}`, { exact: true });
  await redrawnBelow(figure, async () => {
    await cell.fill(value);
    await cell.press('Enter');
  });
}

everyFigureAgainstItsBaseline('ch3', DEMOS, { prefix: 'ch3-' });

test('bitmap: hovering a number marks its pixel and names a_ij; another picture redraws', async ({ page }) => {
  const figure = await openDemo(page, 'ch3/bitmap');
  const readout = figure.locator('.demo-text').filter({ hasText: 'Markiert' });
  await expect(readout).toContainText('a₂₄ = 255 (Zeile 2, Spalte 4)');
  const before = await canvasOf(figure).screenshot();
  await redrawnBelow(figure, () => figure.locator('table.ch-bitmap tr').nth(4).locator('td').nth(0).hover());
  await expect(readout).toContainText('a₅₁ = 0 (Zeile 5, Spalte 1)');
  expect((await canvasOf(figure).screenshot()).equals(before)).toBe(false);
  await redrawn(figure, () => figure.getByLabel('Verlauf').check());
  // The gradient: a_ij depends on the column only, 0 in column 1 and 255 in column 10.
  await expect(figure.locator('table.ch-bitmap tr').first().locator('td').last()).toHaveText('255');
  await expect(figure.locator('table.ch-bitmap tr').last().locator('td').first()).toHaveText('0');
});

test('falk: the notes\' example, hovering a product cell writes out its sum', async ({ page }) => {
  const figure = await openDemo(page, 'ch3/falk');
  const C = figure.locator('[data-matrix="C"] tr');
  await expect(C).toHaveCount(2);
  await expect(C.nth(0)).toHaveText('710−7');
  await expect(C.nth(1)).toHaveText('2−108');
  await C.nth(0).locator('td').nth(0).hover();
  await expect(figure.locator('.ch-note')).toHaveText('c11 = Zeile 1 von A · Spalte 1 von B = (−2)·4 + 3·5 = 7');
  await expect(figure.getByLabel('A Zeile 1, Spalte 2', { exact: true })).toHaveClass(/ch-hot/);
  await expect(figure.getByLabel('B Zeile 2, Spalte 1', { exact: true })).toHaveClass(/ch-hot/);
  await expect(figure.getByLabel('A Zeile 2, Spalte 1', { exact: true })).not.toHaveClass(/ch-hot/);
  // Editing an entry changes the product: a11 = 1 gives c11 = 1·4 + 3·5 = 19.
  await setCell(figure, 'A', 1, 1, '1');
  await expect(C.nth(0).locator('td').nth(0)).toHaveText('19');
});

test('falk: incompatible sizes are refused with a clear message', { tag: '@every-path' }, async ({ page }) => {
  const figure = await openDemo(page, 'ch3/falk');
  const before = await canvasOf(figure).screenshot();
  await setSlider(figure, 'Spalten von A', '3');
  await expect(figure.locator('.ch-note.ch-error')).toContainText('Das Produkt A · B ist nicht definiert: A hat 3 Spalten, B aber 2 Zeilen.');
  await expect(figure.locator('[data-matrix="C"] td')).toHaveCount(0);
  await expect(figure.locator('.demo-text')).toContainText('2×3 · 2×3 → nicht definiert');
  expect((await canvasOf(figure).screenshot()).equals(before)).toBe(false);
  await expect(canvasOf(figure)).toHaveScreenshot('ch3-falk-refused.png');
  // Making B 3 x 3 fits again: a 2 x 3 product.
  await setSlider(figure, 'Zeilen von B', '3');
  await expect(figure.locator('[data-matrix="C"] tr')).toHaveCount(2);
  await expect(figure.locator('[data-matrix="C"] tr').first().locator('td')).toHaveCount(3);
  await expect(figure.locator('.ch-note.ch-error')).toHaveCount(0);
});

test('laws: AB differs from BA, (AB)^T = B^T A^T, powers; B = I makes them commute', async ({ page }) => {
  const figure = await openDemo(page, 'ch3/laws');
  expect(await readMatrix(figure, 'A·B')).toEqual([[1, -1], [1, 0]]);
  expect(await readMatrix(figure, 'B·A')).toEqual([[0, -1], [1, 1]]);
  expect(await readMatrix(figure, '(A·B)ᵀ')).toEqual(await readMatrix(figure, 'Bᵀ·Aᵀ'));
  expect(await readMatrix(figure, 'Aⁿ')).toEqual([[1, 2], [0, 1]]);
  await setSlider(figure, 'Exponent n', '5');
  expect(await readMatrix(figure, 'Aⁿ')).toEqual([[1, 5], [0, 1]]);
  const before = await canvasOf(figure).screenshot();
  await setCell(figure, 'B', 1, 2, '0');
  await setCell(figure, 'B', 2, 1, '0');
  await setCell(figure, 'B', 1, 1, '1');
  await setCell(figure, 'B', 2, 2, '1');
  await expect(figure.locator('.ch-note')).toContainText('A·B = B·A (ein Ausnahmefall)');
  expect((await canvasOf(figure).screenshot()).equals(before)).toBe(false);
});

test('planes: x = A^-1 b for the example, singular A says "singulär"', { tag: '@every-path' }, async ({ page }) => {
  const figure = await openDemo(page, 'ch3/planes');
  await expect(figure.locator('.ch-note')).toHaveText('Lösung x = A⁻¹ b = (1,000; 2,000; −1,000)');
  // Changing b moves the solution: b = (6, 9, 12) gives x = (0.375, 1.6875, 1.5) (checked by hand: A x = b).
  await setCell(figure, 'b', 3, 1, '12');
  await expect(figure.locator('.ch-note')).toHaveText('Lösung x = A⁻¹ b = (0,375; 1,688; 1,500)');
  const before = await canvasOf(figure).screenshot();
  await redrawnBelow(figure, () => figure.getByRole('button', { name: 'singuläres Beispiel' }).click());
  await expect(figure.locator('.ch-note.ch-error')).toContainText('A ist singulär');
  await expect(figure.locator('[data-matrix="A⁻¹"]')).toContainText('existiert nicht');
  await expect(figure.locator('.demo-status')).toContainText('singulär');
  expect((await canvasOf(figure).screenshot()).equals(before)).toBe(false);
  await expect(canvasOf(figure)).toHaveScreenshot('ch3-planes-singular.png');
  await figure.getByRole('button', { name: 'Zurücksetzen' }).click();
  await expect(figure.locator('.ch-note')).toHaveText('Lösung x = A⁻¹ b = (1,000; 2,000; −1,000)');
});

test('page: chapter 3 has all figures mounted, formulas typeset, no errors', async ({ page }) => {
  await openPage(page, 'kapitel/3.html');
  await expectEveryFigureMounted(page, DEMOS.length);
  expect(await page.locator('main math').count()).toBeGreaterThan(40);
  await expect(page.locator('main merror')).toHaveCount(0);
  for (const tag of ['3.1', '3.2', '3.3', '3.4', '3.5', '3.6', '3.7', '3.8']) {
    await expect(page.locator(`#eq-${tag.replace('.', '-')}`)).toHaveCount(1);
  }
});
