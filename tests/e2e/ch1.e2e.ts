// Chapter 1: the figures of sections 1.1-1.11 (the four programs of 1.8 are in programs.e2e.ts).
// Every demo: a strict screenshot of its canvas in test mode (the HTML labels over the canvas are
// hidden there, so fonts do not enter the baselines), and behaviour tests of its main controls.
import { type Locator, type Page } from '@playwright/test';
import { canvasPicture } from './pixels';
import { canvasOf, countPixels, decodePng, everyFigureAgainstItsBaseline, expect, expectEveryFigureMounted, hideLabels, openDemo, openPage, parseGerman, pictureWithoutLabels, pixel, readMatrix, readout, redrawn, setSlider, sliderOf, test } from './fixtures';

const DEMOS = [
  'coordinate-systems', 'modelview', 'ortho-volume', 'default-config', 'azimuth-elevation', 'lighting', 'primitives', 'pipeline', 'transform-order', 'phong-gouraud', 'normal-matrix', 'homogeneous',
];

/** The visible 3D labels over the canvas. */
async function labelTexts(figure: Locator): Promise<string[]> {
  return figure.locator('.gl-label:not([hidden])').allTextContents();
}

everyFigureAgainstItsBaseline('ch1', DEMOS, { labels: 'hidden' });

test('coordinate-systems: sliders move the Objekt-System (M) and the camera (V); the view switch shows the camera', async ({ page }) => {
  const figure = await openDemo(page, 'ch1/coordinate-systems');
  expect(await labelTexts(figure)).toEqual(expect.arrayContaining(['X', 'Y', 'Z', 'x', 'y', 'z', "x'", "y'", "z'"]));
  const observer = await pictureWithoutLabels(figure);

  // M = T(1.5, 0, 0.5) · Ry(30°): the last column is the origin of the Objekt-System.
  expect((await readMatrix(figure, 'M')).map((r) => r[3])).toEqual([1.5, 0, 0.5, 1]);
  await setSlider(figure, 'Objekt: Verschiebung x', '-2');
  expect((await readMatrix(figure, 'M')).map((r) => r[3])).toEqual([-2, 0, 0.5, 1]);
  const moved = await pictureWithoutLabels(figure);
  expect(moved.equals(observer)).toBe(false);

  // Arrow keys turn the camera: V changes, and so does the picture of the camera from outside.
  const V = await readMatrix(figure, 'V');
  await canvasOf(figure).click();
  await redrawn(figure, () => page.keyboard.press('ArrowRight'));
  await expect(sliderOf(figure, 'Kamera: Azimut').number).toHaveValue('31');
  expect(await readMatrix(figure, 'V')).not.toEqual(V);
  expect((await pictureWithoutLabels(figure)).equals(moved)).toBe(false);

  // Through the camera: its own axes and volume are not in the picture.
  await redrawn(figure, () => figure.getByLabel('Blick der Kamera').check());
  expect(await labelTexts(figure)).not.toContain("x'");
  expect((await pictureWithoutLabels(figure)).equals(moved)).toBe(false);
});

test('modelview: x, X = M·x and x\' = V·X follow the point, the object and the camera', async ({ page }) => {
  const figure = await openDemo(page, 'ch1/modelview');
  // By hand: Ry(30°)·(1, 0.8, 1) = (cos30 + sin30, 0.8, cos30 − sin30), then + (1.5, 0, 0).
  await expect(readout(figure, 'x (Objekt-System)')).toHaveText('(1,00; 0,80; 1,00; 1,00)');
  await expect(readout(figure, 'X = M · x (Welt-System)')).toHaveText('(2,87; 0,80; 0,37; 1,00)');
  const before = await pictureWithoutLabels(figure);
  await setSlider(figure, 'P: x', '0');
  await expect(readout(figure, 'X = M · x (Welt-System)')).toHaveText('(2,00; 0,80; 0,87; 1,00)');
  expect((await pictureWithoutLabels(figure)).equals(before)).toBe(false);
  // Camera on the z-axis (azimuth = elevation = 0, distance 6): x' = X − (0, 0, 6).
  await setSlider(figure, 'Kamera: Azimut', '0');
  await setSlider(figure, 'Kamera: Elevation', '0');
  await expect(readout(figure, "x' = V · X (Kamera-System)")).toHaveText('(2,00; 0,80; −5,13; 1,00)');
  expect(await labelTexts(figure)).toContain('P');
});

test('ortho-volume: the bounds set P (6.2) and clip the camera picture; znear >= zfar is refused with a message', async ({ page }) => {
  const figure = await openDemo(page, 'ch1/ortho-volume');
  const P = await readMatrix(figure, 'P');
  // 2/(xright − xleft) = 0.5, −2/(zfar − znear) = −0.33, −(zfar + znear)/(zfar − znear) = −2.
  expect([P[0]![0], P[1]![1], P[2]![2], P[2]![3]]).toEqual([0.5, 0.5, -0.33, -2]);
  const before = await pictureWithoutLabels(figure);
  await setSlider(figure, 'zfar', '6');            // the far box falls out of the volume
  expect((await readMatrix(figure, 'P'))[2]![2]).toBe(-0.67);
  const nearer = await pictureWithoutLabels(figure);
  expect(nearer.equals(before)).toBe(false);
  await setSlider(figure, 'xright', '4');
  expect((await readMatrix(figure, 'P'))[0]![0]).toBe(0.33);
  await setSlider(figure, 'znear', '7');
  await expect(readout(figure, 'Sichtbereich')).toHaveText('leer: znear muss kleiner als zfar sein');
  expect((await pictureWithoutLabels(figure)).equals(nearer)).toBe(false);
});

/** PNG of the left or right half of a canvas (two viewports side by side). */
async function half(page: Page, figure: Locator, side: 'left' | 'right'): Promise<Buffer> {
  await hideLabels(page);
  const box = (await canvasOf(figure).boundingBox())!;
  const w = Math.floor(box.width / 2);
  return page.screenshot({ clip: { x: box.x + (side === 'left' ? 0 : w + 2), y: box.y, width: w - 2, height: box.height } });
}

test('default-config: inside the cube [-1, 1]^3 z does not change the picture; outside, the figure is clipped', async ({ page }) => {
  const figure = await openDemo(page, 'ch1/default-config');
  for (const m of ['M', 'V', 'P']) expect(await readMatrix(figure, m)).toEqual([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]);
  const right = await half(page, figure, 'right');
  const left = await half(page, figure, 'left');
  await setSlider(figure, 'z der Figur', '0,8');
  expect((await half(page, figure, 'right')).equals(right)).toBe(true);    // orthogonal onto the xy-plane
  expect((await half(page, figure, 'left')).equals(left)).toBe(false);     // from outside it moved
  await setSlider(figure, 'z der Figur', '1,2');
  await expect(readout(figure, 'Figur')).toContainText('abgeschnitten');
  expect((await half(page, figure, 'right')).equals(right)).toBe(false);
});

test('azimuth-elevation: the camera position is r·(cos el sin az, sin el, cos el cos az); keys and drag turn it', async ({ page }) => {
  const figure = await openDemo(page, 'ch1/azimuth-elevation');
  // r = 4, azimuth 40°, elevation 30°: (4·cos30·sin40, 4·sin30, 4·cos30·cos40).
  await expect(readout(figure, 'Kamera-Position')).toHaveText('(2,23; 2,00; 2,65)');
  expect(await labelTexts(figure)).toEqual(expect.arrayContaining(['Azimut', 'Elevation']));
  const before = await pictureWithoutLabels(figure);
  await canvasOf(figure).click();
  await redrawn(figure, () => page.keyboard.press('ArrowLeft'));
  await redrawn(figure, () => page.keyboard.press('ArrowUp'));
  await expect(sliderOf(figure, 'Azimut').number).toHaveValue('39');
  await expect(sliderOf(figure, 'Elevation').number).toHaveValue('31');
  expect((await pictureWithoutLabels(figure)).equals(before)).toBe(false);
  await setSlider(figure, 'Azimut', '90');
  await setSlider(figure, 'Elevation', '0');
  await expect(readout(figure, 'Kamera-Position')).toHaveText('(4,00; 0,00; 0,00)');
  // Dragging to the left increases the azimuth (the scene follows the hand).
  const box = (await canvasOf(figure).boundingBox())!;
  await redrawn(figure, async () => {
    await page.mouse.move(box.x + 200, box.y + 150);
    await page.mouse.down();
    await page.mouse.move(box.x + 180, box.y + 150, { steps: 2 });
    await page.mouse.up();
  });
  await expect(sliderOf(figure, 'Azimut').number).toHaveValue('100');
});

test('lighting: each parameter, the light position (keys, drag) and the on/off switch change the picture', async ({ page }) => {
  const figure = await openDemo(page, 'ch1/lighting');
  // Azimuth 40°, elevation 35° on the sphere of radius 4: 4·(cos35 sin40, sin35, cos35 cos40).
  await expect(readout(figure, 'Lichtquelle (Welt-System)')).toHaveText('(2,11; 2,29; 2,51)');
  const seen = [await pictureWithoutLabels(figure)];
  const changed = async () => {
    const now = await pictureWithoutLabels(figure);
    for (const before of seen) expect(now.equals(before)).toBe(false);
    seen.push(now);
  };
  for (const [label, value] of [['ambient', '0,6'], ['diffuse', '0,9'], ['specExp', '3'], ['specular', '0']] as const) {
    await setSlider(figure, label, value);
    await changed();
  }
  await canvasOf(figure).click();
  await redrawn(figure, () => page.keyboard.press('ArrowRight'));
  await expect(sliderOf(figure, 'Licht: Azimut').number).toHaveValue('41');
  await changed();
  const box = (await canvasOf(figure).boundingBox())!;
  await redrawn(figure, async () => {
    await page.mouse.move(box.x + 300, box.y + 200);
    await page.mouse.down();
    await page.mouse.move(box.x + 300, box.y + 240, { steps: 2 });
    await page.mouse.up();
  });
  await expect(sliderOf(figure, 'Licht: Elevation').number).toHaveValue('55');
  await changed();
  await redrawn(figure, () => figure.getByLabel('Beleuchtung').uncheck());
  await changed();
  await expect(figure.locator('.demo-status')).toContainText('ohne Beleuchtung');
});

test('primitives: the seven primitive types draw seven different pictures; the table holds the interleaved floats', async ({ page }) => {
  const figure = await openDemo(page, 'ch1/primitives');
  expect(await labelTexts(figure)).toEqual(['0', '1', '2', '3', '4', '5']);
  // 12 floats per vertex: position, colour, normal, texture coordinates; vertex 1 at (−0.75, 0.6, 0).
  const row1 = await figure.locator('.vertex-table tbody tr').nth(1).locator('td').allTextContents();
  expect(row1.slice(0, 12).map(parseGerman)).toEqual([-0.75, 0.6, 0, 1, 0.65, 0.1, 1, 0, 0, 1, 0, 0]);
  expect(row1[12]).toBe('12–23');
  const pictures: Buffer[] = [];
  const expected: Record<string, string> = {
    POINTS: '0, 1, 2, 3, 4, 5', LINES: '0-1, 2-3, 4-5', LINE_STRIP: '0-1, 1-2, 2-3, 3-4, 4-5', LINE_LOOP: '0-1, 1-2, 2-3, 3-4, 4-5, 5-0',
    TRIANGLES: '0-1-2, 3-4-5', TRIANGLE_STRIP: '0-1-2, 2-1-3, 2-3-4, 4-3-5', TRIANGLE_FAN: '0-1-2, 0-2-3, 0-3-4, 0-4-5',
  };
  for (const [mode, groups] of Object.entries(expected)) {
    const select = figure.locator('select');
    if ((await select.inputValue()) !== mode) await redrawn(figure, () => select.selectOption(mode));
    await expect(readout(figure, 'Grundfiguren')).toHaveText(groups);
    const now = await pictureWithoutLabels(figure);
    for (const before of pictures) expect(now.equals(before), mode).toBe(false);
    pictures.push(now);
  }
});

test('pipeline: the steps reveal the stages; the computed pixel is where the GPU drew the vertex; viewport and clipping', async ({ page }) => {
  const figure = await openDemo(page, 'ch1/pipeline');
  const stage = (n: number) => figure.locator('.demo-text').nth(n - 1).locator('output');
  await expect(stage(1)).toHaveText('(1,000; 1,200; 0,500; 1,000)');
  await expect(stage(3)).toHaveText('…');
  const first = await pictureWithoutLabels(figure);
  await redrawn(figure, () => figure.getByRole('button', { name: 'Nächster Schritt ▶' }).click());
  await expect(stage(2)).not.toHaveText('…');
  await expect(stage(3)).toHaveText('…');
  await redrawn(figure, () => figure.getByRole('button', { name: 'Alle Schritte' }).click());
  await expect(stage(7)).toHaveText(/^Pixel \(col \d+, line \d+\) von unten links$/);
  const all = await pictureWithoutLabels(figure);
  expect(all.equals(first)).toBe(false);                   // the crosshair of step 6 appeared

  // NDC x, y in [-1, 1] and the viewport formula x_w = x0 + w/2 (x_n + 1), checked from the readouts.
  const ndc = (await stage(5).textContent())!.slice(1, -1).split('; ').map(parseGerman);
  const [, x0, y0, w, h] = /\((\d+); (\d+)\), (\d+) × (\d+)/.exec((await stage(6).textContent())!)!.map(Number);
  const [col, line] = /col (\d+), line (\d+)/.exec((await stage(7).textContent())!)!.slice(1).map(Number);
  expect(Math.abs(col! - (x0! + (w! / 2) * (ndc[0]! + 1)))).toBeLessThan(1.01);
  expect(Math.abs(line! - (y0! + (h! / 2) * (ndc[1]! + 1)))).toBeLessThan(1.01);
  // The GPU drew the pink marker of A exactly there (the screenshot's lines count from the top).
  const shown = decodePng(all);
  const [r, g, b] = pixel(shown, col!, shown.height - 1 - line!);
  expect(r).toBeGreaterThan(180);
  expect(g).toBeLessThan(140);
  expect(b).toBeGreaterThan(120);

  await setSlider(figure, 'Viewport-Breite', '50');
  await expect(stage(6)).toContainText('× ');
  expect((await pictureWithoutLabels(figure)).equals(all)).toBe(false);
  expect(await stage(6).textContent()).not.toContain(`${w} ×`);
  await setSlider(figure, 'A: y', '3');
  await setSlider(figure, 'A: x', '3');
  await expect(stage(4)).toHaveText('ausserhalb, A wird abgeschnitten');
  await expect(stage(7)).toHaveText('entfällt: A liegt ausserhalb des Sichtbereichs');
});

test('transform-order: left M = R·T, right M = T·R (1.8.4); phi and d change both pictures', async ({ page }) => {
  const figure = await openDemo(page, 'ch1/transform-order');
  const c = Math.cos((40 * Math.PI) / 180), s = Math.sin((40 * Math.PI) / 180);
  // R·T moves the origin to R·(d, 0) = (d cos φ, d sin φ); T·R keeps it at A = (d, 0).
  const left = await readMatrix(figure, 'links: M = R · T');
  expect([left[0]![3], left[1]![3]]).toEqual([Number((1.2 * c).toFixed(2)), Number((1.2 * s).toFixed(2))]);
  const right = await readMatrix(figure, 'rechts: M = T · R');
  expect([right[0]![3], right[1]![3]]).toEqual([1.2, 0]);
  expect(right[0]![0]).toBe(Number(c.toFixed(2)));
  expect(await labelTexts(figure)).toContain('A');
  const before = await half(page, figure, 'left');
  const beforeRight = await half(page, figure, 'right');
  await setSlider(figure, 'Drehwinkel φ', '0');                // without rotation the order does not matter
  expect(await readMatrix(figure, 'links: M = R · T')).toEqual(await readMatrix(figure, 'rechts: M = T · R'));
  expect((await half(page, figure, 'left')).equals(before)).toBe(false);
  expect((await half(page, figure, 'right')).equals(beforeRight)).toBe(false);
  await setSlider(figure, 'Verschiebung d', '-1');
  await setSlider(figure, 'Drehwinkel φ', '90');
  expect((await readMatrix(figure, 'links: M = R · T')).map((r) => r[3])).toEqual([0, -1, 0, 1]);
  expect((await readMatrix(figure, 'rechts: M = T · R')).map((r) => r[3])).toEqual([-1, 0, 0, 1]);
});

/**
 * Pixels of the white specular highlight on the blue sphere in a screenshot: red > 100 (the lit
 * blue alone stays below 50), 4 px from the edges (not the frame's border).
 */
function brightPixels(png: Buffer): number {
  return countPixels(decodePng(png), ([r]) => r > 100, 4);
}

/** Are the two views of a figure drawn side by side (sideBySide: equally wide, 4 px apart) the same, pixel for pixel? */
async function viewsAlike(figure: Locator): Promise<boolean> {
  const p = await canvasPicture(canvasOf(figure));
  const w = Math.floor((p.width - 4) / 2);
  if (p.width - 4 - w !== w) throw new Error(`a canvas ${p.width} px wide has views of different widths`);
  for (let y = 0; y < p.height; y++) {
    for (let x = 0; x < w; x++) {
      const i = (y * p.width + x) * 4;
      const j = i + (w + 4) * 4;
      for (let k = 0; k < 4; k++) if (p.data[i + k] !== p.data[j + k]) return false;
    }
  }
  return true;
}

test('normal-matrix: under a stretch M·n leaves the perpendicular and shades wrong, (M₀⁻¹)ᵀ·n stays normal; at s = 1 both pictures agree', async ({ page }) => {
  const figure = await openDemo(page, 'ch1/normal-matrix');
  const withM = readout(figure, 'Winkel Normale – Fläche bei 45°, mit M');
  const withN = readout(figure, 'Winkel Normale – Fläche bei 45°, mit (M₀⁻¹)ᵀ');
  // s = 2: the tangent at 45° goes to (−1, 2, 0)/√2, M·n to (1, 2, 0)/√2: cos = (−1 + 4)/5 = 0.6, 53.1°
  expect(await readMatrix(figure, 'M₀')).toEqual([[1, 0, 0], [0, 2, 0], [0, 0, 1]]);
  expect(await readMatrix(figure, '(M₀⁻¹)ᵀ')).toEqual([[1, 0, 0], [0, 0.5, 0], [0, 0, 1]]);
  await expect(withM).toHaveText('53,1°');
  await expect(withN).toHaveText('90,0°');
  expect(await viewsAlike(figure)).toBe(false);
  // without the strokes the shading alone still differs: the normals reach the lighting
  await redrawn(figure, () => figure.getByLabel('Normalen zeigen').uncheck());
  expect(await viewsAlike(figure)).toBe(false);
  // s = 1: M = I, both normal matrices are I and the two pictures are the same pixels
  await setSlider(figure, 'Streckung s in y-Richtung', '1');
  await expect(withM).toHaveText('90,0°');
  expect(await viewsAlike(figure)).toBe(true);
  // flattened, s = 0.5: cos = (0.25 − 1)/1.25 = −0.6, 126.9°; the inverse scales y by 2
  await setSlider(figure, 'Streckung s in y-Richtung', '0,5');
  await expect(withM).toHaveText('126,9°');
  await expect(withN).toHaveText('90,0°');
  expect((await readMatrix(figure, '(M₀⁻¹)ᵀ'))[1]).toEqual([0, 2, 0]);
  expect(await viewsAlike(figure)).toBe(false);
});

test('phong-gouraud: the highlight between the vertices shows with Phong and is lost with Gouraud, until the mesh is fine', async ({ page }) => {
  const figure = await openDemo(page, 'ch1/phong-gouraud');
  await expect(readout(figure, 'Vertices pro Kugel')).toHaveText('420');   // 6 · 10 · 7
  expect(brightPixels(await half(page, figure, 'left'))).toBeGreaterThan(20);
  expect(brightPixels(await half(page, figure, 'right'))).toBe(0);
  await setSlider(figure, 'Unterteilung (Sektoren)', '48');
  await expect(readout(figure, 'Vertices pro Kugel')).toHaveText('9216');   // 6 · 48 · 32
  expect(brightPixels(await half(page, figure, 'right'))).toBeGreaterThan(0);
  const before = await pictureWithoutLabels(figure);
  await canvasOf(figure).click();
  await redrawn(figure, () => page.keyboard.press('ArrowLeft'));
  expect((await pictureWithoutLabels(figure)).equals(before)).toBe(false);
});

test('homogeneous: the translation moves the point (w = 1) and leaves the normal (w = 0) as it is; with w = 1 it would move it', async ({ page }) => {
  const figure = await openDemo(page, 'ch1/homogeneous');
  expect((await readMatrix(figure, 'T')).map((r) => r[3])).toEqual([2, 1, -1, 1]);
  await expect(readout(figure, 'Punkt')).toHaveText('T · (−1,0; 0,5; 1,0; 1,0) = (−1,0 + 1,0·2,0; 0,5 + 1,0·1,0; 1,0 + 1,0·(−1,0); 1,0) = (1,0; 1,5; 0,0; 1,0)');
  await expect(readout(figure, 'Normale')).toHaveText('T · (0,6; 0,8; 0,0; 0,0) = (0,6 + 0,0·2,0; 0,8 + 0,0·1,0; 0,0 + 0,0·(−1,0); 0,0) = (0,6; 0,8; 0,0; 0,0)');
  expect(await labelTexts(figure)).toEqual(expect.arrayContaining(['P', "P'", 'n', "n'"]));
  const before = await pictureWithoutLabels(figure);
  await setSlider(figure, 'a₃', '2');
  await expect(readout(figure, 'Punkt')).toContainText('= (1,0; 1,5; 3,0; 1,0)');
  await expect(readout(figure, 'Normale')).toContainText('= (0,6; 0,8; 0,0; 0,0)');
  const moved = await pictureWithoutLabels(figure);
  expect(moved.equals(before)).toBe(false);
  await redrawn(figure, () => figure.getByLabel('Normale fälschlich mit w = 1').check());
  await expect(readout(figure, 'Normale')).toContainText('= (2,6; 1,8; 2,0; 1,0)');
  expect((await pictureWithoutLabels(figure)).equals(moved)).toBe(false);
});

test('labels sit at their projected points, also when a taller demo has grown the shared drawing buffer', async ({ page }) => {
  await openPage(page, 'demos.html?demo=ch1/lighting,ch1/primitives');   // 4:3 first, then 16:9
  const figure = page.locator('figure[data-demo="ch1/primitives"]');
  await figure.scrollIntoViewIfNeeded();
  await expect(figure).toHaveAttribute('data-frames', /^[1-9]\d*$/);
  const canvas = (await canvasOf(figure).boundingBox())!;
  const label = (await figure.locator('.gl-label', { hasText: /^0$/ }).boundingBox())!;
  // Vertex 0 at (−1.25, −0.6), its label 0.14 below, in ortho(−a, a, −1, 1) with a = 16/9.
  const a = 16 / 9;
  const x = canvas.x + ((-1.25 / a + 1) / 2) * canvas.width;
  const y = canvas.y + (1 - (-0.74 + 1) / 2) * canvas.height;
  expect(Math.abs(label.x + label.width / 2 - x)).toBeLessThan(2);
  expect(Math.abs(label.y + label.height / 2 - y)).toBeLessThan(2);
});

// ------------------------------------------------------------------ the chapter page

test('kapitel/1.html: all 16 figures mount in place, formulas are typeset, no console errors or foreign requests', async ({ page }) => {
  await openPage(page, 'kapitel/1.html');
  const figures = page.locator('figure.demo[data-demo]');
  const names = await figures.evaluateAll((fs) => fs.map((f) => (f as HTMLElement).dataset.demo));
  expect(names).toEqual([
    'ch1/coordinate-systems', 'ch1/modelview', 'ch1/ortho-volume', 'ch1/default-config', 'ch1/azimuth-elevation', 'ch1/lighting',
    'ch1/primitives', 'ch1/pipeline', 'ch1/my-first-gl', 'ch1/my-first-2d', 'ch1/transform-order', 'ch1/rotating-triangle',
    'ch1/my-first-3d', 'ch1/normal-matrix', 'ch1/phong-gouraud', 'ch1/homogeneous',
  ]);
  await expectEveryFigureMounted(page, names.length);
  // KaTeX at build time: the equations (1.1) and (1.2) with their anchors, and no typesetting errors.
  expect(await page.locator('main math').count()).toBeGreaterThan(20);
  await expect(page.locator('main merror')).toHaveCount(0);
  await expect(page.locator('#eq-1-1')).toContainText('(1.1)');
  await expect(page.locator('#eq-1-2')).toContainText('(1.2)');
  // One shared context for all figures: the first and the last drawn, still one.
  for (const figure of [figures.first(), figures.last()]) {
    await figure.scrollIntoViewIfNeeded();
    await expect(figure).toHaveAttribute('data-frames', /^[1-9]/);
  }
  expect(await page.evaluate(() => window.__gl!.contexts)).toBe(1);
});

test('kapitel/1.html: every glossary term links back to its <dfn> and every <dfn> of the chapter is in the glossary', async ({ page }) => {
  await page.goto('glossar.html');
  const targets = await page.locator('a[href^="kapitel/1.html#term-"]').evaluateAll((as) => as.map((a) => a.getAttribute('href')!.split('#')[1]!));
  expect(targets.length).toBeGreaterThan(20);
  await page.goto('kapitel/1.html');
  const dfns = await page.locator('dfn[id^="term-"]').evaluateAll((ds) => ds.map((d) => d.id));
  expect([...new Set(targets)].sort()).toEqual([...dfns].sort());
  // A glossary link lands on its term.
  await page.goto('glossar.html');
  const first = page.locator('a[href^="kapitel/1.html#term-"]').first();
  const id = (await first.getAttribute('href'))!.split('#')[1]!;
  await first.click();
  await expect(page).toHaveURL(new RegExp(`kapitel/1\\.html#${id}$`));
  await expect(page.locator(`dfn#${id}`)).toBeInViewport();
});
