// Chapter 2 "Vektoren": every figure's picture in test mode (strict baselines), the main control
// of each demo, the Cheops exercise with its figure, and the page as a whole.
import type { Locator, Page } from '@playwright/test';
import { canvasOf, everyFigureAgainstItsBaseline, expect, expectEveryFigureMounted, openDemo, openPage, parseGerman, picture, redrawn, setSlider, test } from './fixtures';

const DEMOS = [
  'ortsvektor', 'vector-algebra', 'segment-points', 'trace-points', 'translation', 'standardbasis', 'dot-angle', 'cheops',
  'orthogonal-decomposition', 'kreuzprodukt-index', 'cross-product', 'triangle-normal', 'lookat', 'lambert', 'specular',
  'total-brightness',
] as const;

/** The text of the readout `label` of a demo. */
async function readout(figure: Locator, label: string): Promise<string> {
  const escaped = label.replace(/[.*+?^${}()|[\]\\]/g, '\\$&');
  const out = figure.locator('.demo-text').filter({ hasText: new RegExp(`^${escaped}: `) }).locator('output');
  return (await out.textContent()) ?? '';
}

/** The canvas position (CSS pixels, relative to the page) of a canvas-relative point. */
async function at(figure: Locator, x: number, y: number): Promise<{ x: number; y: number }> {
  const box = (await canvasOf(figure).boundingBox())!;
  return { x: box.x + x, y: box.y + y };
}

/** Drags with the mouse from one canvas point to another, in small steps. */
async function drag(page: Page, figure: Locator, from: { x: number; y: number }, to: { x: number; y: number }): Promise<void> {
  const p = await at(figure, from.x, from.y);
  const q = await at(figure, to.x, to.y);
  await page.mouse.move(p.x, p.y);
  await page.mouse.down();
  await page.mouse.move(q.x, q.y, { steps: 8 });
  await page.mouse.up();
}

/** Where a demo's text label stands: the canvas point (CSS pixels) of the world point it marks. */
async function labelAt(figure: Locator, text: string): Promise<{ x: number; y: number }> {
  const label = figure.locator('.gl-label:not([hidden])').filter({ hasText: new RegExp(`^${text}$`) }).first();
  const { left, top } = await label.evaluate((e) => ({ left: parseFloat((e as HTMLElement).style.left), top: parseFloat((e as HTMLElement).style.top) }));
  const box = (await canvasOf(figure).boundingBox())!;
  return { x: (left / 100) * box.width, y: (top / 100) * box.height };
}

/** A 2D figure (extent 5): the canvas point of the world point (x, y). */
async function at2d(figure: Locator, x: number, y: number, extent = 5): Promise<{ x: number; y: number }> {
  const box = (await canvasOf(figure).boundingBox())!;
  const unit = (2 * extent) / box.width;
  return { x: box.width / 2 + x / unit, y: box.height / 2 - y / unit };
}

test.describe('chapter 2 demos in test mode', () => {
  everyFigureAgainstItsBaseline('ch2', DEMOS);
});

test.describe('chapter 2 demos: behaviour', () => {
  test('ortsvektor: d = 5 and |x| = √29 for P = (3, 2, 4); a typed x₂ changes only |x|; the construction can be hidden', async ({ page }) => {
    const figure = await openDemo(page, 'ch2/ortsvektor');
    // By hand: d² = 3² + 4² = 25, |x|² = 25 + 2² = 29, √29 = 5.385.
    expect(await readout(figure, 'P₀')).toBe('(3,0; 0,0; 4,0)');
    expect(await readout(figure, 'd = √(x₁² + x₃²)')).toBe('√(3² + 4²) = √25 = 5,000');
    expect(await readout(figure, '|x| = √(d² + x₂²)')).toBe('√(25 + 2²) = √29 = 5,385');
    const before = await picture(figure);
    await figure.getByText('Punkte als Zahlen eingeben').click();
    const x2 = figure.getByLabel('P: x₂');
    await expect(x2).toHaveValue('2,0');
    await redrawn(figure, async () => {
      await x2.fill('-1');
      await x2.press('Enter');
    });
    expect(await readout(figure, 'P')).toBe('(3,0; −1,0; 4,0)');
    expect(await readout(figure, 'P₀')).toBe('(3,0; 0,0; 4,0)');
    expect(await readout(figure, 'd = √(x₁² + x₃²)')).toBe('√(3² + 4²) = √25 = 5,000');
    expect(await readout(figure, '|x| = √(d² + x₂²)')).toBe('√(25 + (−1)²) = √26 = 5,099');   // √26 = 5.0990
    const moved = await picture(figure);
    expect(Buffer.compare(before, moved)).not.toBe(0);
    await redrawn(figure, () => figure.getByLabel('Konstruktion nach Pythagoras').uncheck());
    await expect(figure.locator('.gl-label:not([hidden])').filter({ hasText: /^P₀$/ })).toHaveCount(0);
    expect(Buffer.compare(moved, await picture(figure))).not.toBe(0);
  });

  test('translation: dragging v moves the image of the house; x′ = x + v for the ridge X', async ({ page }) => {
    const figure = await openDemo(page, 'ch2/translation');
    expect(await readout(figure, 'x′ = x + v')).toBe('(−3,2; −1,5) + (4,5; 1,5) = (1,3; 0,0)');
    const before = await picture(figure);
    await drag(page, figure, await at2d(figure, 4.5, 1.5), await at2d(figure, 2, -1));
    await expect.poll(() => readout(figure, 'v')).toBe('(2,0; −1,0), Länge 2,24');
    expect(await readout(figure, 'x')).toBe('(−3,2; −1,5)');
    expect(await readout(figure, 'x′ = x + v')).toBe('(−3,2; −1,5) + (2,0; −1,0) = (−1,2; −2,5)');
    expect(Buffer.compare(before, await picture(figure))).not.toBe(0);
  });

  test('standardbasis: the notes\' x = 2 e₁ − 5 e₂ + 3 e₃, and the linear combination follows the sliders', async ({ page }) => {
    const figure = await openDemo(page, 'ch2/standardbasis');
    expect(await readout(figure, 'x')).toBe('(2; −5; 3)');
    expect(await readout(figure, 'x₁e₁ + x₂e₂ + x₃e₃')).toBe('x = 2 e₁ − 5 e₂ + 3 e₃');
    const before = await picture(figure);
    await setSlider(figure, 'x₂', '1,5');
    expect(await readout(figure, 'x₁e₁ + x₂e₂ + x₃e₃')).toBe('x = 2 e₁ + 1,5 e₂ + 3 e₃');
    expect(Buffer.compare(before, await picture(figure))).not.toBe(0);
    await setSlider(figure, 'x₁', '-4');
    expect(await readout(figure, 'x')).toBe('(−4; 1,5; 3)');
    expect(await readout(figure, 'x₁e₁ + x₂e₂ + x₃e₃')).toBe('x = −4 e₁ + 1,5 e₂ + 3 e₃');
  });

  test('kreuzprodukt-index: each line of the notes\' example with its numbers; the readout follows a and b', async ({ page }) => {
    const figure = await openDemo(page, 'ch2/kreuzprodukt-index');
    expect(await readout(figure, 'Rechnung')).toBe('c₁ = a₂b₃ − a₃b₂ = (−2)·4 − 3·(−2) = −2');
    expect(await readout(figure, 'c = a × b')).toBe('(−2; 5; 4)');
    const c1 = await picture(figure);
    await redrawn(figure, () => figure.getByLabel('c₂', { exact: true }).check());
    expect(await readout(figure, 'Rechnung')).toBe('c₂ = a₃b₁ − a₁b₃ = 3·3 − 1·4 = 5');
    expect(Buffer.compare(c1, await picture(figure))).not.toBe(0);
    await redrawn(figure, () => figure.getByLabel('c₃', { exact: true }).check());
    expect(await readout(figure, 'Rechnung')).toBe('c₃ = a₁b₂ − a₂b₁ = 1·(−2) − (−2)·3 = 4');
    // a = (1, 1, 3), b = (3, −2, 4): a × b = (1·4 − 3·(−2), 3·3 − 1·4, 1·(−2) − 1·3) = (10, 5, −5), by hand.
    await setSlider(figure, 'a₂', '1');
    expect(await readout(figure, 'Rechnung')).toBe('c₃ = a₁b₂ − a₂b₁ = 1·(−2) − 1·3 = −5');
    expect(await readout(figure, 'c = a × b')).toBe('(10; 5; −5)');
  });

  test('vector-algebra: dragging b and choosing b − a change result and picture', async ({ page }) => {
    const figure = await openDemo(page, 'ch2/vector-algebra');
    expect(await readout(figure, 'Ergebnis')).toBe('a + b = (4,00; 3,50), Länge 5,32');
    const before = await picture(figure);
    await drag(page, figure, await at2d(figure, 1, 2.5), await at2d(figure, -2, 1));
    await expect.poll(() => readout(figure, 'b')).toBe('(−2,0; 1,0)');
    expect(await readout(figure, 'Ergebnis')).toBe('a + b = (1,00; 2,00), Länge 2,24');
    expect(Buffer.compare(before, await picture(figure))).not.toBe(0);
    await redrawn(figure, () => figure.getByLabel('b − a').check());
    expect(await readout(figure, 'Ergebnis')).toBe('b − a = (−5,00; 0,00), Länge 5,00');
    await redrawn(figure, () => figure.getByLabel('t · a').check());
    await setSlider(figure, 'Faktor t', '-1');
    expect(await readout(figure, 'Ergebnis')).toBe('t · a = (−3,00; −1,00), Länge 3,16');
  });

  test('segment-points: the notes\' midpoint and distance; t moves X', async ({ page }) => {
    const figure = await openDemo(page, 'ch2/segment-points');
    expect(await readout(figure, 'M = (a + b) / 2')).toBe('(3,50; 0,50; 2,00)');
    expect(await readout(figure, 'd(A, B) = |AB|')).toBe('√54,00 = 7,348');
    const before = await picture(figure);
    await setSlider(figure, 'Parameter t', '0,5');
    expect(await readout(figure, 'X = a + t (b − a)')).toBe('(3,50; 0,50; 2,00)');
    expect(Buffer.compare(before, await picture(figure))).not.toBe(0);
    // The points can be typed in too; text that is no number is refused.
    await figure.getByText('Punkte als Zahlen eingeben').click();
    const a1 = figure.getByLabel('A: x₁');
    await expect(a1).toHaveValue('2,0');
    await a1.fill('zwei');
    await a1.press('Enter');
    await expect(a1).toHaveAttribute('aria-invalid', 'true');
    await redrawn(figure, async () => {
      await a1.fill('-1');
      await a1.press('Enter');
    });
    expect(await readout(figure, 'A')).toBe('(−1,0; −1,0; 5,0)');
    expect(await readout(figure, 'M = (a + b) / 2')).toBe('(2,00; 0,50; 2,00)');
  });

  test('trace-points: S = (26/3, −5/3, 0) of the notes; a line parallel to a plane has no trace point there', async ({ page }) => {
    const figure = await openDemo(page, 'ch2/trace-points');
    expect(await readout(figure, 'Spurpunkt x₁x₂-Ebene (x₃ = 0)')).toBe('t = 1,667, S = (8,67; −1,67; 0,00)');
    expect(await readout(figure, 'Spurpunkt x₂x₃-Ebene (x₁ = 0)')).toBe('t = −0,500, S = (0,00; 7,00; 13,00)');
    expect(await readout(figure, 'Spurpunkt x₁x₃-Ebene (x₂ = 0)')).toBe('t = 1,250, S = (7,00; 0,00; 2,50)');
    const before = await picture(figure);
    await setSlider(figure, 'B: x₃', '10');
    expect(await readout(figure, 'Spurpunkt x₁x₂-Ebene (x₃ = 0)')).toBe('keiner, die Gerade ist parallel zur Ebene');
    expect(Buffer.compare(before, await picture(figure))).not.toBe(0);
  });

  test('dot-angle: the sign of a · b flips past 90° and is 0 at the right angle', async ({ page }) => {
    const figure = await openDemo(page, 'ch2/dot-angle');
    expect(await readout(figure, 'φ')).toMatch(/spitzer Winkel$/);
    const acute = await picture(figure);
    await drag(page, figure, await at2d(figure, 1, 2.5), await at2d(figure, -1, 3));
    await expect.poll(() => readout(figure, 'φ')).toBe('90,00°, rechter Winkel, a ⊥ b');
    expect(await readout(figure, 'a · b = a₁b₁ + a₂b₂')).toBe('3,0 · −1,0 + 1,0 · 3,0 = 0,00');
    await drag(page, figure, await at2d(figure, -1, 3), await at2d(figure, -2, 1));
    await expect.poll(() => readout(figure, 'φ')).toMatch(/^135,00°, stumpfer Winkel$/);
    expect(await readout(figure, 'a · b = a₁b₁ + a₂b₂')).toMatch(/= −5,00$/);
    expect(Buffer.compare(acute, await picture(figure))).not.toBe(0);
  });

  test('cheops: the exercise refuses a wrong angle with its hint, takes 63,5, and the figure then shows the construction', async ({ page }) => {
    await openPage(page, 'kapitel/2.html#aufgabe-cheops');
    const aside = page.locator('#aufgabe-cheops');
    const input = aside.getByLabel('φ =');
    const feedback = aside.locator('.exercise-feedback');
    const check = aside.getByRole('button', { name: 'Prüfen' });
    const figure = page.locator('#fig-cheops');
    await input.fill('116,5');
    await check.click();
    await expect(feedback).toHaveAttribute('data-status', 'wrong');
    await expect(feedback).toContainText('Nebenwinkel');
    await input.fill('sechzig');
    await check.click();
    await expect(feedback).toHaveAttribute('data-status', 'invalid');
    await expect(input).toHaveAttribute('aria-invalid', 'true');
    await figure.scrollIntoViewIfNeeded();
    await expect(figure).toHaveAttribute('data-frames', /^[1-9]\d*$/);
    expect(await readout(figure, 'SA, SB')).toBe('erscheint nach der richtigen Antwort');
    const unsolved = await picture(figure);
    await input.fill('63,5');
    await redrawn(figure, () => input.press('Enter'));
    await expect(feedback).toHaveAttribute('data-status', 'right');
    await expect(aside.locator('.exercise-solution')).toContainText('φ = 63,5°');
    expect(await readout(figure, 'SA, SB')).toBe('(115; −146; 115), (115; −146; −115)');
    expect(await readout(figure, 'φ = arccos(SA·SB / (|SA| |SB|))')).toBe('arccos(21316 / 47766) = 63,50°');
    expect(Buffer.compare(unsolved, await picture(figure))).not.toBe(0);
  });

  test('orthogonal-decomposition: t = 10/14 of the notes; dragging a keeps a₂ ⊥ b', async ({ page }) => {
    const figure = await openDemo(page, 'ch2/orthogonal-decomposition');
    expect(await readout(figure, 't = a·b / b·b')).toBe('10,00 / 14,00 = 0,7143');
    expect(await readout(figure, 'a₂ = a − a₁')).toBe('(3,571; −1,143; −3,714)');   // 2/14 (25, −8, −26)
    const before = await picture(figure);
    const tip = await labelAt(figure, 'a');
    await drag(page, figure, tip, { x: tip.x - 60, y: tip.y - 40 });
    await expect.poll(() => readout(figure, 'a')).not.toBe('(5,0; 1,0; −3,0)');
    expect(parseGerman(await readout(figure, 'Kontrolle a₂ · b'))).toBe(0);
    expect(Buffer.compare(before, await picture(figure))).not.toBe(0);
  });

  test('cross-product: (1, −2, 3) × (3, −2, 4) = (−2, 5, 4); swapping the factors negates c', async ({ page }) => {
    const figure = await openDemo(page, 'ch2/cross-product');
    expect(await readout(figure, 'c')).toBe('a × b = (−2,00; 5,00; 4,00)');
    expect(await readout(figure, 'c · a, c · b')).toBe('0,0000, 0,0000');
    const before = await picture(figure);
    await redrawn(figure, () => figure.getByRole('button', { name: 'Faktoren tauschen' }).click());
    expect(await readout(figure, 'c')).toBe('b × a = (2,00; −5,00; −4,00)');
    expect(Buffer.compare(before, await picture(figure))).not.toBe(0);
    await redrawn(figure, () => figure.getByRole('button', { name: 'Zurücksetzen' }).click());
    expect(await readout(figure, 'c')).toBe('a × b = (−2,00; 5,00; 4,00)');
  });

  test('triangle-normal: n = AB × AC by hand; dragging a corner turns normal and shading', async ({ page }) => {
    const figure = await openDemo(page, 'ch2/triangle-normal');
    // AB = (3, 0.5, −0.5), AC = (0.5, 2.5, −2): AB × AC = (0.25, 5.75, 7.25), by hand.
    expect(await readout(figure, 'n = AB × AC')).toBe('(0,250; 5,750; 7,250)');
    const before = await picture(figure);
    const c = await labelAt(figure, 'C');
    await drag(page, figure, c, { x: c.x + 80, y: c.y + 60 });
    await expect.poll(() => readout(figure, 'n = AB × AC')).not.toBe('(0,250; 5,750; 7,250)');
    expect(Buffer.compare(before, await picture(figure))).not.toBe(0);
  });

  test('lookat: the basis follows up, and up parallel to the view direction is reported', async ({ page }) => {
    const figure = await openDemo(page, 'ch2/lookat');
    const before = await picture(figure);
    await setSlider(figure, 'up: x₁', '0,5');
    // up = (0.5, 1, 0), −AB = (3, 2.5, 5): up × (−AB) = (5, −2.5, −1.75), normalised by hand.
    expect(await readout(figure, 'e₁′ = up × e₃′ (normiert)')).toBe('(0,854; −0,427; −0,299)');
    expect(Buffer.compare(before, await picture(figure))).not.toBe(0);
    // AB = (−3, −2.5, −5) = −5 (0.6, 0.5, 1): this up is parallel to the view direction.
    await setSlider(figure, 'up: x₁', '0,6');
    await setSlider(figure, 'up: x₂', '0,5');
    await setSlider(figure, 'up: x₃', '1');
    expect(await readout(figure, 'e₁′ = up × e₃′ (normiert)')).toBe('up ist parallel zur Blickrichtung: die x′-Achse ist nicht bestimmt');
    await expect(figure.getByText(/Bild der Kamera: up ist parallel/)).toBeVisible();
  });

  test('lambert: I = a cos α, strip 1 / cos α, and no light beyond 90°', async ({ page }) => {
    const figure = await openDemo(page, 'ch2/lambert');
    await setSlider(figure, 'Einfallswinkel α', '60');
    expect(await readout(figure, 'I = a cos α')).toBe('0,500');
    expect(await readout(figure, 'beleuchtete Breite 1 / cos α')).toBe('2,000');
    const lit = await picture(figure);
    await setSlider(figure, 'Einfallswinkel α', '120');
    expect(await readout(figure, 'I = a cos α')).toBe('0 (α > 90°: das Licht kommt von hinten)');
    expect(Buffer.compare(lit, await picture(figure))).not.toBe(0);
  });

  test('specular: the exponent narrows the lobe; the eye below the surface violates (2.18)', async ({ page }) => {
    const figure = await openDemo(page, 'ch2/specular');
    expect(await readout(figure, '(ℓ·n)(e·n)')).toMatch(/≥ 0/);
    const before = await picture(figure);
    const i20 = parseGerman((await readout(figure, 'I = b (n·h)^p, b = 0,4')).split('= ').pop()!);
    await setSlider(figure, 'Exponent p', '100');
    const i100 = parseGerman((await readout(figure, 'I = b (n·h)^p, b = 0,4')).split('= ').pop()!);
    expect(i100).toBeLessThan(i20);
    expect(Buffer.compare(before, await picture(figure))).not.toBe(0);
    await setSlider(figure, 'Auge: Winkel zur Normalen', '120');
    expect(await readout(figure, '(ℓ·n)(e·n)')).toMatch(/< 0: Bedingung \(2\.18\) verletzt$/);
    expect(await readout(figure, 'I = b (n·h)^p, b = 0,4')).toBe('0 (Bedingung verletzt)');
  });

  test('total-brightness: switching the specular part off, and the parts at the pointer', async ({ page }) => {
    const figure = await openDemo(page, 'ch2/total-brightness');
    const parts = () => readout(figure, 'Am Zeiger');
    expect(await parts()).toMatch(/spiegelnd 0,[0-9]*[1-9][0-9]*/);
    const before = await picture(figure);
    await redrawn(figure, () => figure.getByLabel('spiegelnd', { exact: true }).uncheck());
    expect(await parts()).toMatch(/spiegelnd 0,000 =/);
    expect(Buffer.compare(before, await picture(figure))).not.toBe(0);
    const first = await parts();
    const box = (await canvasOf(figure).boundingBox())!;
    await redrawn(figure, () => page.mouse.move(box.x + box.width * 0.62, box.y + box.height * 0.6));
    expect(await parts()).not.toBe(first);
    expect(await parts()).toMatch(/^ambient 0,200 \+ diffus 0,\d{3} \+ spiegelnd 0,000 = /);
  });
});

test('chapter 2 page: every figure mounted, formulas typeset, no errors', async ({ page }) => {
  await openPage(page, 'kapitel/2.html');
  await expectEveryFigureMounted(page, DEMOS.length);
  for (const name of DEMOS) await expect(page.locator(`figure[data-demo="ch2/${name}"] details.code`)).toHaveCount(1);
  for (let n = 1; n <= 18; n++) await expect(page.locator(`#eq-2-${n}`)).toHaveCount(1);
  expect(await page.locator('main math').count()).toBeGreaterThan(200);
  await expect(page.locator('main merror')).toHaveCount(0);
  await expect(page.locator('aside.erratum')).toContainText('Richtig ist');
});
