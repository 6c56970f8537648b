// Chapter 5 "Koordinatentransformationen": a strict baseline of every demo's canvas in test mode
// (the HTML labels over it hidden, so fonts stay out of the pictures), behaviour tests of the main
// controls, and the chapter page as a whole.
import { type Locator } from '@playwright/test';
import { Mat4 } from '../../src/math';
import { canvasOf, everyFigureAgainstItsBaseline, expect, expectEveryFigureMounted, openDemo, openPage, pictureWithoutLabels, readMatrix, readout, readoutStartingWith, redrawn, setSlider, test } from './fixtures';

const DEMOS = ['drehung-ebene', 'ortsbasis', 'erde', 'absolut-relativ', 'view-matrix', 'flugzeug', 'kamera', 'fernrohr'];

async function click(figure: Locator, name: string): Promise<void> {
  await redrawn(figure, () => figure.getByRole('button', { name, exact: true }).click());
}

/** Rows of a Mat4, rounded to the readout's two decimals. */
function rows(m: Mat4): number[][] {
  return [0, 1, 2, 3].map((r) => [0, 1, 2, 3].map((c) => Number(m.get(r, c).toFixed(2)) + 0));
}

everyFigureAgainstItsBaseline('ch5', DEMOS, { labels: 'hidden' });

test('absolut-relativ: the switch gives M = S2·S1 or M = S1·S2 for the same steps, and the picture changes', async ({ page }) => {
  const figure = await openDemo(page, 'ch5/absolut-relativ');
  const R3 = Mat4.rotateZ(90), T = Mat4.translate(2, 0, 0), R1 = Mat4.rotateX(90);
  await expect(readoutStartingWith(figure, 'Schritte')).toHaveText('1. R₃(90°)   2. T(2; 0; 0)');
  // Absolute: every step from the left (5.2): M = T · R3, the origin at (2, 0, 0).
  expect(await readMatrix(figure, 'M')).toEqual(rows(T.postMultiply(R3)));
  expect(await readMatrix(figure, 'M (Geist)')).toEqual(rows(R3.postMultiply(T)));
  const absolute = await pictureWithoutLabels(figure);

  // Relative: every step from the right (5.3): M = R3 · T, the origin at (0, 2, 0).
  await redrawn(figure, () => figure.getByRole('radio', { name: /^relativ/ }).check());
  expect(await readMatrix(figure, 'M')).toEqual(rows(R3.postMultiply(T)));
  expect(await readMatrix(figure, 'M (Geist)')).toEqual(rows(T.postMultiply(R3)));
  await expect(readoutStartingWith(figure, 'Lage-Matrix')).toHaveText('M = R₃(90°) · T(2; 0; 0)');
  expect((await pictureWithoutLabels(figure)).equals(absolute)).toBe(false);

  // A third step: relative M = R3 · T · R1, absolute (the ghost) R1 · T · R3.
  await click(figure, 'Drehung um x');
  expect(await readMatrix(figure, 'M')).toEqual(rows(R3.postMultiply(T).postMultiply(R1)));
  expect(await readMatrix(figure, 'M (Geist)')).toEqual(rows(R1.postMultiply(T).postMultiply(R3)));
  expect(await readMatrix(figure, 'M')).not.toEqual(await readMatrix(figure, 'M (Geist)'));

  // Undo takes it back; clearing gives M = I.
  await click(figure, '↶ Rückgängig');
  expect(await readMatrix(figure, 'M')).toEqual(rows(R3.postMultiply(T)));
  await click(figure, 'Alle Schritte löschen');
  expect(await readMatrix(figure, 'M')).toEqual(rows(Mat4.identity()));
  await expect(readoutStartingWith(figure, 'Schritte')).toHaveText('keine');
});

test('erde: Zürich and Astra give elevation 34.55° and azimuth 14.34° (not 14.24°); moving the place changes them', async ({ page }) => {
  const figure = await openDemo(page, 'ch5/erde');
  await expect(readoutStartingWith(figure, 'Astra lokal')).toHaveText('(7771; 21613; 30410) km');
  await expect(readoutStartingWith(figure, 'Azimut φ')).toHaveText('14,34°');
  await expect(readoutStartingWith(figure, 'Elevation θ')).toHaveText('34,55°');
  const zurich = await pictureWithoutLabels(figure);
  await setSlider(figure, 'Breite β von P (Nord)', '-60');
  await expect(readoutStartingWith(figure, 'Elevation θ')).not.toHaveText('34,55°');
  expect((await pictureWithoutLabels(figure)).equals(zurich)).toBe(false);
});

test('view-matrix: the notes\' lookAt example A(1,1,1), B(5,4,1), up = e3 gives their M and V', async ({ page }) => {
  const figure = await openDemo(page, 'ch5/view-matrix');
  expect(await readMatrix(figure, 'M (Lage der Kamera)')).toEqual([[0.6, 0, -0.8, 1], [-0.8, 0, -0.6, 1], [0, 1, 0, 1], [0, 0, 0, 1]]);
  expect(await readMatrix(figure, 'V = M⁻¹')).toEqual([[0.6, -0.8, 0, 0.2], [0, 0, 1, -1], [-0.8, -0.6, 0, 1.4], [0, 0, 0, 1]]);
  const before = await pictureWithoutLabels(figure);
  // up parallel to AB: a clear message, no NaN.
  await setSlider(figure, 'B: x', '1');
  await setSlider(figure, 'B: y', '1');
  await setSlider(figure, 'B: z', '5');
  await expect(readoutStartingWith(figure, 'Hinweis')).toContainText('parallel');
  await redrawn(figure, () => figure.getByRole('radio', { name: 'Azimut und Elevation' }).check());
  expect(await readMatrix(figure, 'V = M⁻¹')).toEqual(rows(Mat4.lookAt2(8, 30, 25)));
  expect((await pictureWithoutLabels(figure)).equals(before)).toBe(false);
});

test('flugzeug: the same two turns give different M as relative and as absolute rotations', async ({ page }) => {
  const figure = await openDemo(page, 'ch5/flugzeug');
  await click(figure, 'Nicken (Nase hoch)');
  await click(figure, 'Rollen links');
  const relative = await readMatrix(figure, 'M');
  expect(relative).toEqual(rows(Mat4.rotateX(15).postMultiply(Mat4.rotateZ(15))));
  await redrawn(figure, () => figure.getByRole('button', { name: 'Zurücksetzen' }).click());
  await redrawn(figure, () => figure.getByRole('radio', { name: /^absolut/ }).check());
  await canvasOf(figure).click();
  await redrawn(figure, () => page.keyboard.press('w'));
  await redrawn(figure, () => page.keyboard.press('q'));
  expect(await readMatrix(figure, 'M')).toEqual(rows(Mat4.rotateZ(15).postMultiply(Mat4.rotateX(15))));
  expect(await readMatrix(figure, 'M')).not.toEqual(relative);
});

test('kamera: a relative turn multiplies V from the left, an absolute one from the right', async ({ page }) => {
  const figure = await openDemo(page, 'ch5/kamera');
  const V0 = Mat4.lookAt2(9, 20, 15);
  const R = Mat4.rotateY(10);
  const before = await pictureWithoutLabels(figure);
  await click(figure, 'Drehen +10°');
  expect(await readMatrix(figure, 'V')).toEqual(rows(R.inverse().postMultiply(V0)));
  expect((await pictureWithoutLabels(figure)).equals(before)).toBe(false);
  await redrawn(figure, () => figure.getByRole('button', { name: 'Zurücksetzen' }).click());
  await redrawn(figure, () => figure.getByRole('radio', { name: /^absolut/ }).check());
  await click(figure, 'Drehen +10°');
  expect(await readMatrix(figure, 'V')).toEqual(rows(V0.postMultiply(R.inverse())));
});

test('fernrohr: panning about the stand keeps the telescope on it, panning about O does not', async ({ page }) => {
  const figure = await openDemo(page, 'ch5/fernrohr');
  const before = await pictureWithoutLabels(figure);
  await click(figure, 'Anheben +10°');
  await click(figure, 'Schwenken links +15°');
  await expect(readoutStartingWith(figure, 'Fernrohr auf dem Stativ')).toHaveText('ja');
  expect((await pictureWithoutLabels(figure)).equals(before)).toBe(false);
  await click(figure, 'Schwenken um O +15°');
  await expect(readoutStartingWith(figure, 'Fernrohr auf dem Stativ')).toHaveText(/^nein/);
});

test('drehung-ebene: x′ = R(−φ)·x follows the angle while P stays; a point turned with S′ keeps its coordinates', async ({ page }) => {
  const figure = await openDemo(page, 'ch5/drehung-ebene');
  // φ = 30°, P = (3, 1): x′ = (3 cos 30° + sin 30°, −3 sin 30° + cos 30°) = (3.098, −0.634), by hand.
  await expect(readout(figure, 'x (in S)')).toHaveText('(3,00; 1,00)');
  await expect(readout(figure, 'x′ = R(−φ)·x (in S′)')).toHaveText('(3,10; −0,63)');
  expect(await readMatrix(figure, 'R(−φ)')).toEqual([[0.866, 0.5], [-0.5, 0.866]]);
  const before = await pictureWithoutLabels(figure);
  // A quarter turn: the x′-axis is the y-axis, so x′ = y = 1 and y′ = −x = −3.
  await setSlider(figure, 'Drehwinkel φ von S′', '90');
  await expect(readout(figure, 'x′ = R(−φ)·x (in S′)')).toHaveText('(1,00; −3,00)');
  await expect(readout(figure, 'x (in S)')).toHaveText('(3,00; 1,00)');
  expect(await readMatrix(figure, 'R(−φ)')).toEqual([[0, 1], [-1, 0]]);
  expect((await pictureWithoutLabels(figure)).equals(before)).toBe(false);
  // Q = R(90°)·(3, 1) = (−1, 3) went round with S′: in S′ it has P's coordinates in S.
  const fixed = await pictureWithoutLabels(figure);
  await redrawn(figure, () => figure.getByLabel('Punkt mitdrehen').check());
  await expect(readout(figure, 'Q = R(φ)·x (in S)')).toHaveText('(−1,00; 3,00)');
  await expect(readout(figure, 'Q in S′')).toHaveText('(3,00; 1,00)');
  expect((await pictureWithoutLabels(figure)).equals(fixed)).toBe(false);
});

test('ortsbasis: x\' = M⁻¹ x and the check M x\' = x follow the sliders', async ({ page }) => {
  const figure = await openDemo(page, 'ch5/ortsbasis');
  await expect(readoutStartingWith(figure, 'Probe')).toHaveText('(1,00; 2,00; 1,50; 1,00)');
  const before = await readoutStartingWith(figure, 'x′ = M⁻¹').textContent();
  await setSlider(figure, 'A: a₁', '-1');
  await expect(readoutStartingWith(figure, 'x′ = M⁻¹')).not.toHaveText(before ?? '');
  await expect(readoutStartingWith(figure, 'Probe')).toHaveText('(1,00; 2,00; 1,50; 1,00)');
});

test('the chapter page: formulas typeset, every figure mounted, no console errors or foreign requests', async ({ page }) => {
  await openPage(page, 'kapitel/5.html');
  const formulas = page.locator('main math');
  expect(await formulas.count()).toBeGreaterThan(40);
  await expect(page.locator('main merror')).toHaveCount(0);
  for (const n of [1, 2, 3, 4]) await expect(page.locator(`#eq-5-${n} .eq-tag`)).toHaveText(`(5.${n})`);
  await expectEveryFigureMounted(page, DEMOS.length);
  for (const name of DEMOS) await expect(page.locator(`figure[data-demo="ch5/${name}"]`)).toHaveCount(1);
  await expect(page.locator('aside.erratum', { hasText: '14,34' })).toHaveCount(1);
});
