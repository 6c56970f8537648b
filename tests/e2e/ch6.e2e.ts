// Chapter 6 "Die Projektionsmatrix": a strict baseline of every demo's canvas in test mode (labels
// hidden), behaviour tests of the main controls, and the chapter page as a whole.
import { Mat4 } from '../../src/math';
import { canvasOf, everyFigureAgainstItsBaseline, expect, expectEveryFigureMounted, openDemo, openPage, parseGerman, pictureWithoutLabels, readMatrix, readoutStartingWith, redrawn, setSlider, test } from './fixtures';

const DEMOS = ['fenstermodell', 'perspektive-division', 'frustum-clipping', 'tiefe', 'ortho-perspektive', 'viewport', 'stereo'];

function rows(m: Mat4, decimals = 3): number[][] {
  return [0, 1, 2, 3].map((r) => [0, 1, 2, 3].map((c) => Number(m.get(r, c).toFixed(decimals)) + 0));
}

everyFigureAgainstItsBaseline('ch6', DEMOS, { labels: 'hidden' });

test('frustum-clipping: moving near or right changes which bodies are cut, and the pictures change', async ({ page }) => {
  const figure = await openDemo(page, 'ch6/frustum-clipping');
  const bodies = readoutStartingWith(figure, 'Körper');
  expect(await readMatrix(figure, 'P')).toEqual(rows(Mat4.perspective(-1, 1, -0.75, 0.75, 2, 10)));
  await expect(bodies).toContainText('oranger Würfel: wird geschnitten');
  await expect(bodies).toContainText('blauer Würfel: ganz im Sichtbereich');
  await expect(bodies).toContainText('grauer Würfel: ausserhalb');
  await expect(bodies).toContainText('grüner Quader: wird geschnitten');
  const before = await pictureWithoutLabels(figure);

  // near = 1: the orange cube, cut by the near plane before, now lies wholly inside.
  await setSlider(figure, 'near', '1');
  await expect(bodies).toContainText('oranger Würfel: ganz im Sichtbereich');
  expect(await readMatrix(figure, 'P')).toEqual(rows(Mat4.perspective(-1, 1, -0.75, 0.75, 1, 10)));
  const nearer = await pictureWithoutLabels(figure);
  expect(nearer.equals(before)).toBe(false);

  // right = 0.3: the green box, cut by the right face before, now lies beside the frustum.
  await setSlider(figure, 'right', '0.3');
  await expect(bodies).toContainText('grüner Quader: ausserhalb');
  expect((await pictureWithoutLabels(figure)).equals(nearer)).toBe(false);
});

test('stereo: the parallax changes sign when P crosses the screen, and the verdict follows', async ({ page }) => {
  const figure = await openDemo(page, 'ch6/stereo');
  const verdict = readoutStartingWith(figure, 'P liegt');
  const dx = readoutStartingWith(figure, 'Parallaxe');
  // Behind the screen (z = -7, d = 4): Δx = 2e(1 - d/7) = 0.8 · 3/7 > 0.
  await expect(verdict).toHaveText('hinter der Leinwand (Δx > 0)');
  expect(parseGerman((await dx.textContent()) ?? '')).toBeCloseTo(0.8 * (3 / 7), 3);
  const behind = await pictureWithoutLabels(figure);
  await setSlider(figure, 'P: z', '-4');
  await expect(verdict).toHaveText('auf der Leinwand (Δx = 0)');
  await setSlider(figure, 'P: z', '-2');
  await expect(verdict).toHaveText('vor der Leinwand (Δx < 0)');
  expect(parseGerman((await dx.textContent()) ?? '')).toBeLessThan(0);
  expect((await pictureWithoutLabels(figure)).equals(behind)).toBe(false);
  // The asymmetric bounds (n/d)(-w/2 - e), (n/d)(w/2 - e) of the right camera.
  await expect(readoutStartingWith(figure, 'rechte Kamera')).toHaveText('−0,600 / 0,400');
  await expect(readoutStartingWith(figure, 'linke Kamera')).toHaveText('−0,400 / 0,600');
});

test('stereo: dragging P in the top view moves it', async ({ page }) => {
  const figure = await openDemo(page, 'ch6/stereo');
  const canvas = canvasOf(figure);
  const box = (await canvas.boundingBox())!;
  // A point in the left half (the top view), near the cameras: in front of the screen.
  await redrawn(figure, async () => {
    await page.mouse.move(box.x + box.width * 0.25, box.y + box.height * 0.85);
    await page.mouse.down();
    await page.mouse.up();
  });
  await expect(readoutStartingWith(figure, 'P liegt')).toHaveText('vor der Leinwand (Δx < 0)');
});

test('perspektive-division: clip coordinates, the test -w\' <= x\', y\', z\' <= w\' and NDC', async ({ page }) => {
  const figure = await openDemo(page, 'ch6/perspektive-division');
  // P(0.8, 0.5, -5) with n = 2, f = 10: x' = 2n/(r-l) x = 1.6, z' = -(f+n)/(f-n) z - 2fn/(f-n) = 2.5, w' = -z = 5.
  await expect(readoutStartingWith(figure, '2. Clip-Koordinaten')).toHaveText('(1,600; 1,333; 2,500; 5,000)');
  await expect(readoutStartingWith(figure, '3. Im Sichtbereich')).toHaveText(/^ja/);
  await expect(readoutStartingWith(figure, '4. Normierte')).toHaveText('(0,320; 0,267; 0,500)');
  const before = await pictureWithoutLabels(figure);
  await setSlider(figure, 'P: z', '-1');
  await expect(readoutStartingWith(figure, '3. Im Sichtbereich')).toContainText('vor near');
  expect((await pictureWithoutLabels(figure)).equals(before)).toBe(false);
});

test('tiefe: a smaller near crowds z_n towards the camera', async ({ page }) => {
  const figure = await openDemo(page, 'ch6/tiefe');
  const half = readoutStartingWith(figure, 'zₙ = 0');
  await expect(half).toHaveText(`2fn/(f+n) = ${(100 / 51).toFixed(2).replace('.', ',')}`);
  const before = await pictureWithoutLabels(figure);
  await setSlider(figure, 'near', '5');
  await expect(half).toHaveText(`2fn/(f+n) = ${(500 / 55).toFixed(2).replace('.', ',')}`);
  expect((await pictureWithoutLabels(figure)).equals(before)).toBe(false);
});

test('ortho-perspektive: the switch changes P from the frustum matrix to the box matrix', async ({ page }) => {
  const figure = await openDemo(page, 'ch6/ortho-perspektive');
  expect(await readMatrix(figure, 'P')).toEqual(rows(Mat4.perspective(-0.8, 0.8, -0.6, 0.6, 2, 16)));
  const before = await pictureWithoutLabels(figure);
  await redrawn(figure, () => figure.getByRole('radio', { name: /^Normalprojektion/ }).check());
  expect(await readMatrix(figure, 'P')).toEqual(rows(Mat4.ortho(-3.2, 3.2, -2.4, 2.4, 2, 16)));
  expect((await pictureWithoutLabels(figure)).equals(before)).toBe(false);
});

test('viewport: x_w = x0 + w/2 (x_n + 1), y_w = y0 + h/2 (y_n + 1) follow the viewport', async ({ page }) => {
  const figure = await openDemo(page, 'ch6/viewport');
  // A(-0.8, -0.7) in the viewport (60, 40, 240, 180): x_w = 60 + 120 · 0.2 = 84, y_w = 40 + 90 · 0.3 = 67.
  await expect(readoutStartingWith(figure, 'A:')).toHaveText('(−0,8; −0,7) → (84,0; 67,0)');
  const before = await pictureWithoutLabels(figure);
  await setSlider(figure, 'Breite w', '100');
  await expect(readoutStartingWith(figure, 'A:')).toHaveText('(−0,8; −0,7) → (70,0; 67,0)');
  expect((await pictureWithoutLabels(figure)).equals(before)).toBe(false);
});

test('fenstermodell: turning the cube moves its vanishing points; edges parallel to the window have none', async ({ page }) => {
  const figure = await openDemo(page, 'ch6/fenstermodell');
  const points = readoutStartingWith(figure, 'Fluchtpunkte');
  await expect(points).toContainText('keiner');   // the vertical edges, while the cube is not tilted
  const before = await points.textContent();
  const picture0 = await pictureWithoutLabels(figure);
  await setSlider(figure, 'Kippen um x', '20');
  await expect(points).not.toHaveText(before ?? '');
  await expect(points).not.toContainText('keiner');
  expect((await pictureWithoutLabels(figure)).equals(picture0)).toBe(false);
});

test('the chapter page: formulas typeset, every figure mounted, no console errors or foreign requests', async ({ page }) => {
  await openPage(page, 'kapitel/6.html');
  expect(await page.locator('main math').count()).toBeGreaterThan(40);
  await expect(page.locator('main merror')).toHaveCount(0);
  for (const n of [1, 2]) await expect(page.locator(`#eq-6-${n} .eq-tag`)).toHaveText(`(6.${n})`);
  await expectEveryFigureMounted(page, DEMOS.length);
  for (const name of DEMOS) await expect(page.locator(`figure[data-demo="ch6/${name}"]`)).toHaveCount(1);
});
