// Chapter 4 "Lineare Abbildungen": every demo's picture in test mode, its main control with
// the numbers it must show, and the page as a whole.
import { type Locator } from '@playwright/test';
import { canvasOf, everyFigureAgainstItsBaseline, expect, expectEveryFigureMounted, openDemo, openPage, readMatrix, redrawn, setSlider, sliderOf, test } from './fixtures';

const DEMOS = ['basis-images', 'rotation-2d', 'axis-rotations', 'cross-projection', 'composition', 'inverse', 'rodrigues', 'row-column', 'euler', 'affine'];

/** Runs `action`, then expects a different picture. */
async function changesPicture(figure: Locator, action: () => Promise<unknown>): Promise<void> {
  const before = await canvasOf(figure).screenshot();
  await redrawn(figure, action);
  expect((await canvasOf(figure).screenshot()).equals(before), 'the picture changed').toBe(false);
}

function text(figure: Locator, label: string): Locator {
  return figure.locator('.demo-text').filter({ hasText: label }).locator('output');
}

function close(actual: number[][], expected: number[][], digits = 2): void {
  expect(actual.length).toBe(expected.length);
  actual.forEach((row, i) => row.forEach((x, j) => expect(x).toBeCloseTo(expected[i]![j]!, digits)));
}

everyFigureAgainstItsBaseline('ch4', DEMOS, { prefix: 'ch4-' });

test('basis images: the columns of A are T(e1), T(e2); dragging a tip moves a column; X\' stays a division point', async ({ page }) => {
  const figure = await openDemo(page, 'ch4/basis-images');
  expect(await readMatrix(figure, 'A')).toEqual([[2, -1], [1, 1]]);   // the example of 4.2
  await changesPicture(figure, () => setSlider(figure, 'T(e₁) x', '0,5'));
  expect(await readMatrix(figure, 'A')).toEqual([[0.5, -1], [1, 1]]);
  await expect(text(figure, "X' = A·X")).toHaveText(await text(figure, "(1−t)·A' + t·B'").textContent() ?? '');
  // Drag the tip of T(e2) = (-1, 1) to about (-2, 0.5): the second column follows.
  const box = (await canvasOf(figure).boundingBox())!;
  const unit = box.height / 6.4;                       // the plane shows [-3.2, 3.2] vertically
  const at = (x: number, y: number) => [box.x + box.width / 2 + x * unit, box.y + box.height / 2 - y * unit] as const;
  await redrawn(figure, async () => {
    await page.mouse.move(...at(-1, 1));
    await page.mouse.down();
    await page.mouse.move(...at(-1.5, 0.8), { steps: 3 });
    await page.mouse.move(...at(-2, 0.5), { steps: 3 });
    await page.mouse.up();
  });
  const A = await readMatrix(figure, 'A');
  expect(A[0]![1]).toBeCloseTo(-2, 0);
  expect(A[1]![1]).toBeCloseTo(0.5, 0);
  expect(A[0]![0]).toBe(0.5);                          // the other column stays
});

test('rotation 2D: R(phi) has the rotated basis vectors as columns (4.5)', async ({ page }) => {
  const figure = await openDemo(page, 'ch4/rotation-2d');
  await changesPicture(figure, () => setSlider(figure, 'Drehwinkel φ', '90'));
  close(await readMatrix(figure, 'R(φ)'), [[0, -1], [1, 0]], 4);
  await expect(text(figure, "e₁' = 1. Spalte")).toHaveText('(0,0000; 1,0000)');
  await redrawn(figure, async () => {
    await canvasOf(figure).click();
    await page.keyboard.press('ArrowRight');
  });
  close(await readMatrix(figure, 'R(φ)'), [[Math.cos((91 * Math.PI) / 180), -Math.sin((91 * Math.PI) / 180)], [Math.sin((91 * Math.PI) / 180), Math.cos((91 * Math.PI) / 180)]], 2);
});

test('axis rotations: R1, R2, R3 with the notes\' signs', async ({ page }) => {
  const figure = await openDemo(page, 'ch4/axis-rotations');
  await setSlider(figure, 'Drehwinkel φ', '90');
  close(await readMatrix(figure, 'R'), [[0, 0, 1], [0, 1, 0], [-1, 0, 0]], 3);   // R2(90°)
  await changesPicture(figure, () => figure.getByLabel('x₁-Achse (R₁)').check());
  close(await readMatrix(figure, 'R'), [[1, 0, 0], [0, 0, -1], [0, 1, 0]], 3);
  await changesPicture(figure, () => figure.getByLabel('x₃-Achse (R₃)').check());
  close(await readMatrix(figure, 'R'), [[0, -1, 0], [1, 0, 0], [0, 0, 1]], 3);
});

test('cross product and projection: matrix and formula agree', async ({ page }) => {
  const figure = await openDemo(page, 'ch4/cross-projection');
  const byMatrix = text(figure, 'mit der Matrix');
  const byFormula = text(figure, 'mit der Formel');
  const same = async () => expect((await byFormula.textContent())!.split('= ')[1]).toBe(await byMatrix.textContent());
  await same();
  const A = await readMatrix(figure, 'A');
  close(A, A.map((r, i) => r.map((_, j) => -A[j]![i]!)), 3);   // antisymmetric
  await changesPicture(figure, () => figure.getByLabel('Projektion (x · a) a').check());
  await same();
  const B = await readMatrix(figure, 'A');
  close(B, B.map((r, i) => r.map((_, j) => B[j]![i]!)), 3);    // b b^T is symmetric
  await changesPicture(figure, () => setSlider(figure, 'x₂', '-1,5'));
  await same();
});

test('composition: first A then B is B·A, and it differs from A·B', async ({ page }) => {
  const figure = await openDemo(page, 'ch4/composition');
  const A = await readMatrix(figure, 'A');
  const B = await readMatrix(figure, 'B');
  const product = (P: number[][], Q: number[][]) => P.map((r, i) => Q[0]!.map((_, j) => r.reduce((s, x, k) => s + x * Q[k]![j]!, 0)));
  close(await readMatrix(figure, 'B·A'), product(B, A), 1);
  close(await readMatrix(figure, 'A·B'), product(A, B), 1);
  await expect(figure.locator('.ch-note')).toContainText('B·A ≠ A·B');
  await changesPicture(figure, () => figure.getByLabel('Abbildung B').selectOption('drehung'));
  await expect(figure.locator('.ch-note')).toContainText('beide gleich');   // two rotations commute
});

test('inverse: R^-1 = R^T for a rotation; a scaling by 0 has no inverse', async ({ page }) => {
  const figure = await openDemo(page, 'ch4/inverse');
  expect(await readMatrix(figure, 'A⁻¹')).toEqual(await readMatrix(figure, 'Aᵀ'));
  await expect(figure.locator('.ch-note')).toContainText('stimmt, Zahl für Zahl');
  await changesPicture(figure, () => figure.getByLabel('Streckung in x').check());
  await expect(sliderOf(figure, 'Drehwinkel φ').range).toBeHidden();
  close(await readMatrix(figure, 'A⁻¹'), [[1 / 1.5, 0], [0, 1]], 3);
  await setSlider(figure, 'Faktor', '0');
  await expect(figure.locator('[data-matrix="A⁻¹"]')).toContainText('existiert nicht');
  await expect(figure.locator('.ch-note.ch-error')).toContainText('keine Umkehrabbildung');
});

test('Rodrigues: the notes\' example and the angle from the trace (4.12)', async ({ page }) => {
  const figure = await openDemo(page, 'ch4/rodrigues');
  // a = (1,1,1)/sqrt 3 has azimuth 45° (the default) and elevation asin(1/sqrt 3) = 35.26°; phi = 30°.
  await setSlider(figure, 'Achse: Elevation', '35,26');
  await changesPicture(figure, () => setSlider(figure, 'Drehwinkel φ', '30'));
  close(await readMatrix(figure, 'R(φ, a)'), [[0.9107, -0.244, 0.3333], [0.3333, 0.9107, -0.244], [-0.244, 0.3333, 0.9107]], 3);
  await expect(text(figure, 'Spur')).toContainText('also |φ| = 30,0°');
  await expect(text(figure, "x' nach (4.9)")).toHaveText(await text(figure, "x' = R · x").textContent() ?? '');
  await setSlider(figure, 'Drehwinkel φ', '-120');
  await expect(text(figure, 'Spur')).toContainText('also |φ| = 120,0°');
});

test('row vs column vectors: the same y; the Float32Array is column-major', async ({ page }) => {
  const figure = await openDemo(page, 'ch4/row-column');
  const y = (await readMatrix(figure, 'y = A·x')).map((r) => r[0]);
  expect((await readMatrix(figure, 'yᵀ = xᵀ·Aᵀ'))[0]).toEqual(y);
  const A = await readMatrix(figure, 'A');
  const cells = figure.locator('table.ch-float32 td');
  await expect(cells).toHaveCount(16);
  for (let k = 0; k < 16; k++) await expect(cells.nth(k)).toHaveText(await figure.locator('[data-matrix="A"] tr').nth(k % 4).locator('td').nth(Math.floor(k / 4)).innerText());
  expect(A[1]![0]).not.toBe(A[0]![1]);
  await cells.nth(4).hover();
  await expect(figure.locator('.ch-note').last()).toContainText('Element [4] ist a12: Zeile 1, Spalte 2 von A');
  await changesPicture(figure, () => setSlider(figure, 'Drehwinkel φ (z-Achse)', '-60'));
  expect((await readMatrix(figure, 'yᵀ = xᵀ·Aᵀ'))[0]).toEqual((await readMatrix(figure, 'y = A·x')).map((r) => r[0]));
});

test('Euler angles: step 3 is R2(γ)R3(β)R2(α); the undo in reverse order ends in the identity', async ({ page }) => {
  const figure = await openDemo(page, 'ch4/euler');
  expect(await readMatrix(figure, 'R (Schritt)')).toEqual(await readMatrix(figure, 'R₂(γ)R₃(β)R₂(α)'));
  await changesPicture(figure, () => setSlider(figure, 'Schritt', '6'));
  close(await readMatrix(figure, 'R (Schritt)'), [[1, 0, 0], [0, 1, 0], [0, 0, 1]], 3);
  await setSlider(figure, 'Schritt', '4');
  await setSlider(figure, 'Schritt', '2');
  const two = await readMatrix(figure, 'R (Schritt)');
  await setSlider(figure, 'Schritt', '4');
  expect(await readMatrix(figure, 'R (Schritt)')).toEqual(two);   // undoing gamma returns to step 2
  await expect(figure.locator('.ch-note')).toContainText('Rückdrehung 1: um die y-Achse mit −γ');
});

test('affine: a point moves, a normal does not; the rotation about an axis through p in steps', async ({ page }) => {
  const figure = await openDemo(page, 'ch4/affine');
  await expect(figure.locator('.ch-note')).toContainText('A·(x, 1) = (0,40; 1,20; −0,10; 1,00)');
  await expect(figure.locator('.ch-note')).toContainText('A·(n, 0) = (0,00; 0,80; 0,60; 0,00)');
  await changesPicture(figure, () => setSlider(figure, 'v₁', '-1'));
  expect((await readMatrix(figure, 'A'))[0]![3]).toBe(-1);
  await changesPicture(figure, () => figure.getByLabel('Drehung um eine Achse durch p').check());
  expect(await readMatrix(figure, 'A')).toEqual(await readMatrix(figure, 'T(p)·R·T(−p)'));
  await changesPicture(figure, () => setSlider(figure, 'Schritt', '1'));
  expect(await readMatrix(figure, 'A')).toEqual([[1, 0, 0, -1.2], [0, 1, 0, 0], [0, 0, 1, -0.6], [0, 0, 0, 1]]);
  await expect(figure.locator('.ch-note')).toContainText('T(−p): die Achse geht durch den Nullpunkt');
});

test('page: chapter 4 has all figures mounted, formulas typeset, no errors', async ({ page }) => {
  await openPage(page, 'kapitel/4.html');
  await expectEveryFigureMounted(page, DEMOS.length);
  expect(await page.locator('main math').count()).toBeGreaterThan(60);
  await expect(page.locator('main merror')).toHaveCount(0);
  for (let n = 1; n <= 16; n++) await expect(page.locator(`#eq-4-${n}`)).toHaveCount(1);
});
