// Chapter 7 "Quaternionen": every demo's picture (strict baselines in test mode), the notes'
// worked examples reproduced by the demos, and the page as a whole.
import { type Locator, type Page } from '@playwright/test';
import { canvasOf, canvasPixels, expect, openDemoWithoutLabels, openPage, parseGerman, picture, readMatrix, readout, redrawn, setSlider, sliderOf, step, test } from './fixtures';

/** '(−11; 14; 24; 5)' -> [-11, 14, 24, 5]. */
function tuple(text: string): number[] {
  const inner = /\(([^)]*)\)/.exec(text)?.[1] ?? '';
  return inner.split(';').map(parseGerman);
}

function expectClose(actual: number[], expected: number[], eps: number): void {
  expect(actual).toHaveLength(expected.length);
  actual.forEach((a, i) => expect(Math.abs(a - expected[i]!)).toBeLessThanOrEqual(eps));
}

test.describe('7.1-7.3 quaternion calculator', () => {
  test('baseline and the notes\' examples (7.2), (7.8)', { tag: '@every-path' }, async ({ page }) => {
    const figure = await openDemoWithoutLabels(page, 'ch7/quaternion-calculator');
    await expect(canvasOf(figure)).toHaveScreenshot('quaternion-calculator.png');
    // Preset of 7.2: a = (3, 1, 4, 5), b = (2, 3, 1, 2).
    await expect(readout(figure, 'a·b')).toHaveText('(−11; 14; 24; 5)');
    // b·a differs: not commutative; the scalar parts agree, the vector parts differ by 2 a×b.
    const ba = tuple(await readout(figure, 'b·a').innerText());
    expect(ba[0]).toBe(-11);
    expect(ba).not.toEqual([-11, 14, 24, 5]);
    await expect(readout(figure, 'a·b − b·a = (0; 2 a⃗×b⃗)')).toHaveText('(0; 6; 26; −22)');
    // Preset of 7.3: (3, 5, 2, 1)^-1 = (3, -5, -2, -1) / 39.
    await redrawn(figure, () => figure.getByRole('button', { name: /Beispiel 7\.3/ }).click());
    await expect(readout(figure, 'a⁻¹')).toHaveText(/^\(3; −5; −2; −1\) \/ 39 = /);
    expectClose(tuple((await readout(figure, 'a⁻¹').innerText()).split('=')[1]!), [3 / 39, -5 / 39, -2 / 39, -1 / 39], 1e-4);
    await expect(readout(figure, '|a|')).toHaveText('6,245');
  });

  test('a slider changes the product and the picture; a = 0 has no inverse', async ({ page }) => {
    const figure = await openDemoWithoutLabels(page, 'ch7/quaternion-calculator');
    const before = await picture(figure);
    await setSlider(figure, 'b₁', '−4');
    expect((await picture(figure)).equals(before)).toBe(false);
    await expect(readout(figure, 'a·b')).toHaveText('(−4; −7; −11; 33)');   // by hand with (7.2)
    for (const label of ['a₀', 'a₁', 'a₂', 'a₃']) await setSlider(figure, label, '0');
    await expect(readout(figure, 'a⁻¹')).toHaveText('a = 0 hat kein Inverses');
  });

  test('the largest entries keep every arrow in the picture: the view and its depth grow with them', async ({ page }) => {
    const figure = await openDemoWithoutLabels(page, 'ch7/quaternion-calculator');
    for (const label of ['a₀', 'a₁', 'a₂', 'a₃']) await setSlider(figure, label, '10');
    await expect(readout(figure, 'a·b')).toHaveText('(−40; 60; 40; 20)');   // by hand with (7.2)
    // Once the camera stood so far off that near and far clipped the whole scene: a black canvas.
    expect((await canvasPixels(canvasOf(figure))).bright).toBeGreaterThan(1000);
  });
});

/** Checks the radio `name` of the group `group` and waits for the redraw. */
async function choose(figure: Locator, group: string, name: string): Promise<void> {
  await redrawn(figure, () => figure.getByRole('group', { name: group }).getByRole('radio', { name, exact: true }).check());
}

test.describe('7.2 the circle i → j → k → i', () => {
  test('baseline; j·k = i along the arrows, with the cross product e₂ × e₃ = e₁', { tag: '@every-path' }, async ({ page }) => {
    const figure = await openDemoWithoutLabels(page, 'ch7/einheiten-zyklus');
    await expect(canvasOf(figure)).toHaveScreenshot('einheiten-zyklus.png');
    await expect(readout(figure, 'Quaternionenprodukt (7.1)')).toHaveText('j · k = i');
    await expect(readout(figure, 'Weg auf dem Kreis')).toHaveText('j → k: in Pfeilrichtung');
    await expect(readout(figure, 'Vektorprodukt')).toHaveText('e₂ × e₃ = e₁');
    await expect(readout(figure, 'Probe mit (7.2)')).toHaveText('(0; 1; 0; 0)');
  });

  test('a unit with itself is −1; swapped factors give the negative, and the picture changes', async ({ page }) => {
    const figure = await openDemoWithoutLabels(page, 'ch7/einheiten-zyklus');
    const jk = await picture(figure);
    await choose(figure, 'Zweiter Faktor', 'j');
    await expect(readout(figure, 'Quaternionenprodukt (7.1)')).toHaveText('j · j = −1');
    await expect(readout(figure, 'Vektorprodukt')).toHaveText('e₂ × e₂ = 0');
    await expect(readout(figure, 'Probe mit (7.2)')).toHaveText('(−1; 0; 0; 0)');
    await choose(figure, 'Erster Faktor', 'k');
    await expect(readout(figure, 'Quaternionenprodukt (7.1)')).toHaveText('k · j = −i');
    await expect(readout(figure, 'Weg auf dem Kreis')).toHaveText('k → j: gegen die Pfeilrichtung');
    await expect(readout(figure, 'Vektorprodukt')).toHaveText('e₃ × e₂ = −e₁');
    await expect(readout(figure, 'Probe mit (7.2)')).toHaveText('(0; −1; 0; 0)');
    expect((await picture(figure)).equals(jk)).toBe(false);
  });
});

test.describe('7.4 axis and angle', () => {
  test('baseline; q and -q give the same matrix and the same picture', { tag: '@every-path' }, async ({ page }) => {
    const figure = await openDemoWithoutLabels(page, 'ch7/axis-angle');
    await expect(canvasOf(figure)).toHaveScreenshot('axis-angle.png');
    // Example 1 of 7.4: 60 degrees about the x1-axis is (sqrt(3)/2, 1/2, 0, 0).
    expectClose(tuple(await readout(figure, 'Quaternion (q bzw. −q)').innerText()), [Math.sqrt(3) / 2, 0.5, 0, 0], 1e-4);
    const R = await readMatrix(figure, 'R (7.16)');
    const before = await picture(figure);
    await redrawn(figure, () => figure.getByLabel('−q statt q verwenden').check());
    expectClose(tuple(await readout(figure, 'Quaternion (q bzw. −q)').innerText()), [-Math.sqrt(3) / 2, -0.5, 0, 0], 1e-4);
    expect(await readMatrix(figure, 'R (7.16)')).toEqual(R);
    expect((await picture(figure)).equals(before)).toBe(true);
  });

  test('the angle slider turns the body; a zero axis is reported, not NaN', async ({ page }) => {
    const figure = await openDemoWithoutLabels(page, 'ch7/axis-angle');
    const before = await picture(figure);
    await setSlider(figure, 'Drehwinkel φ', '150');
    expect((await picture(figure)).equals(before)).toBe(false);
    await setSlider(figure, 'Achse n₁', '0');
    await expect(readout(figure, 'n⃗ = Achse / |Achse|')).toContainText('keine Richtung');
    await expect(figure.locator('.demo-readouts')).not.toContainText('NaN');
  });
});

test.describe('7.4 rotation by q·x·q̄ and by the matrix', () => {
  test('baseline; example 3 gives 311.29 degrees about (0.4851, 0.4851, 0.7276)', { tag: '@every-path' }, async ({ page }) => {
    const figure = await openDemoWithoutLabels(page, 'ch7/rotate-vector');
    await expect(canvasOf(figure)).toHaveScreenshot('rotate-vector.png');
    await redrawn(figure, () => figure.getByRole('button', { name: /Beispiel 3/ }).click());
    const angle = parseGerman((await readout(figure, 'φ = 2·arccos(q₀)').innerText()).replace('°', ''));
    expect(Math.abs(angle - 311.29)).toBeLessThan(0.011);   // the printed q is rounded: 311.298 after normalising
    expectClose(tuple(await readout(figure, 'n⃗ = q⃗ / |q⃗|').innerText()), [0.4851, 0.4851, 0.7276], 1e-4);
    await expect(canvasOf(figure)).toHaveScreenshot('rotate-vector-example-3.png');
  });

  test('the three ways give the same vector, for any typed quaternion', async ({ page }) => {
    const figure = await openDemoWithoutLabels(page, 'ch7/rotate-vector');
    for (const [label, value] of [['q₀', '0,3'], ['q₁', '−0,5'], ['q₂', '0,7'], ['q₃', '0,2'], ['x₁', '1,3'], ['x₃', '−0,4']] as const) {
      await setSlider(figure, label, value);
    }
    const byProduct = await readout(figure, 'q·x·q̄ (7.12)').innerText();
    await expect(readout(figure, 'R·x (7.16)')).toHaveText(byProduct);
    await expect(readout(figure, 'Rodrigues (7.14)')).toHaveText(byProduct);
    expect(parseGerman(await readout(figure, 'grösste Abweichung').innerText())).toBeLessThan(1e-12);
    for (const label of ['q₀', 'q₁', 'q₂', 'q₃']) await setSlider(figure, label, '0');
    await expect(readout(figure, '|q|')).toHaveText('q = 0 stellt keine Drehung dar');
  });
});

test.describe('7.4 composition', () => {
  test('baseline; x 60 then z 45 is 73.72 degrees about (0.7701, 0.3190, 0.5525)', { tag: '@every-path' }, async ({ page }) => {
    const figure = await openDemoWithoutLabels(page, 'ch7/composition');
    await expect(canvasOf(figure)).toHaveScreenshot('composition.png');
    await expect(readout(figure, 'q = q₂·q₁')).toHaveText('(0,8001; 0,4619; 0,1913; 0,3314)');
    await expect(readout(figure, 'φ = 2·arccos(q₀)')).toHaveText('73,72°');
    await expect(readout(figure, 'n⃗')).toHaveText('(0,7701; 0,319; 0,5525)');
    // The other order is another rotation.
    await expect(readout(figure, 'q₁·q₂ (umgekehrte Reihenfolge)')).toHaveText('(0,8001; 0,4619; −0,1913; 0,3314)');
  });

  test('the share slider turns the body about the resulting axis only', async ({ page }) => {
    const figure = await openDemoWithoutLabels(page, 'ch7/composition');
    const full = await picture(figure);
    await setSlider(figure, 'Anteil der Drehung um n⃗', '40');
    expect((await picture(figure)).equals(full)).toBe(false);
    await setSlider(figure, 'Anteil der Drehung um n⃗', '100');
    expect((await picture(figure)).equals(full)).toBe(true);
  });
});

test.describe('7.5 SLERP', () => {
  test('baseline; at t = 0 and t = 1 SLERP hits the keys and stays unit length', { tag: '@every-path' }, async ({ page }) => {
    const figure = await openDemoWithoutLabels(page, 'ch7/slerp');
    await expect(canvasOf(figure)).toHaveScreenshot('slerp.png');
    await expect(figure.locator('.gl-label:not([hidden])')).toContainText(['x', 'y', 'z', 'q₀', 'q₁', 'φ']);
    const q0 = tuple(await readout(figure, 'q₀').innerText());
    const q1 = tuple(await readout(figure, 'q₁').innerText());
    await setSlider(figure, 't', '0');
    expectClose(tuple(await readout(figure, 'q(t)').innerText()), q0, 1e-4);
    await setSlider(figure, 't', '1');
    expectClose(tuple(await readout(figure, 'q(t)').innerText()), q1, 1e-4);
    for (const t of ['0,2', '0,5', '0,85']) {
      await setSlider(figure, 't', t);
      const q = tuple(await readout(figure, 'q(t)').innerText());
      expect(Math.abs(Math.hypot(...q) - 1)).toBeLessThan(2e-4);
      // Constant speed: the angle turned is t times the whole angle.
      expect(await readout(figure, 'Drehwinkel seit Lage 0').innerText()).toMatch(new RegExp(`= ${t.replace(',', ',')}\\d* · `));
    }
  });

  test('naive interpolation: the matrix method distorts (det < 1), NLERP is uneven', { tag: '@every-path' }, async ({ page }) => {
    const figure = await openDemoWithoutLabels(page, 'ch7/slerp');
    await setSlider(figure, 't', '0,5');
    const slerp = await picture(figure);
    await redrawn(figure, () => figure.getByRole('radio', { name: 'Matrix linear' }).check());
    expect(parseGerman(await readout(figure, 'det R(t)').innerText())).toBeLessThan(0.9);
    await expect(readout(figure, 'q(t)')).toHaveText('keine Drehung, kein Quaternion');
    await expect(canvasOf(figure)).toHaveScreenshot('slerp-matrix.png');
    expect((await picture(figure)).equals(slerp)).toBe(false);
    await redrawn(figure, () => figure.getByRole('radio', { name: 'NLERP' }).check());
    await setSlider(figure, 't', '0,25');
    const share = parseGerman(/= ([\d,]+) · /.exec(await readout(figure, 'Drehwinkel seit Lage 0').innerText())![1]!);
    expect(share).toBeLessThan(0.24);   // slower than SLERP near the ends
  });

  test('the animation moves t; collinear keys are the special case R(t) = R0', async ({ page }) => {
    const figure = await openDemoWithoutLabels(page, 'ch7/slerp');
    const t0 = await sliderOf(figure, 't').number.inputValue();
    await figure.getByRole('button', { name: /Abspielen/ }).click();
    await step(page, 60);
    await expect.poll(() => sliderOf(figure, 't').number.inputValue()).not.toBe(t0);
    await figure.getByRole('button', { name: /Anhalten/ }).click();
    await setSlider(figure, 'Lage 1: um x', '0');
    await setSlider(figure, 'Lage 1: um z', '0');
    await expect(readout(figure, 'φ = arccos(q₀·q₁)')).toContainText('kollinear');
    await expect(figure.locator('.demo-readouts')).not.toContainText('NaN');
  });
});

async function checkPage(page: Page, path: string, figures: number): Promise<void> {
  await openPage(page, path);
  await expect(page.locator('main merror')).toHaveCount(0);
  expect(await page.locator('main math').count()).toBeGreaterThan(20);
  const all = page.locator('figure.demo');
  await expect(all).toHaveCount(figures);
  for (let i = 0; i < figures; i++) {
    const figure = all.nth(i);
    await figure.scrollIntoViewIfNeeded();
    await expect(figure).toHaveAttribute('data-frames', /^[1-9]\d*$/);
    await expect(figure).not.toHaveAttribute('data-error', /.*/);
  }
}

test('chapter 7 page: formulas typeset, all six figures mounted, no errors or foreign requests', async ({ page }) => {
  await checkPage(page, 'kapitel/7.html', 6);
  await expect(page.locator('#eq-7-17')).toBeVisible();
  await expect(page.locator('#eq-7-16')).toBeVisible();
});

