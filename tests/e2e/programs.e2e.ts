// The notes' four programs (1.8): strict screenshots and their behaviour.
import { animationFrames, canvasOf, canvasPicture, everyFigureAgainstItsBaseline, expect, frames, openDemo, openPage, pixelAt, readMatrix, redrawn, samePixels, sliderOf, step, test } from './fixtures';

const PROGRAMS = ['my-first-gl', 'my-first-2d', 'rotating-triangle', 'my-first-3d'];

everyFigureAgainstItsBaseline('ch1', PROGRAMS);

test('my-first-gl shows the GL and GLSL versions and its clear colour', async ({ page }) => {
  const figure = await openDemo(page, 'ch1/my-first-gl');
  await expect(figure.locator('.demo-text').filter({ hasText: 'OpenGL-Version' })).toContainText('WebGL 2.0');
  await expect(figure.locator('.demo-text').filter({ hasText: 'Shading Language' })).toContainText('GLSL ES 3.00');
  const pixel = () => pixelAt(figure);
  expect(await pixel()).toEqual([0, 0, 255, 255]);        // glClearColor(0, 0, 1, 1)
  await redrawn(figure, async () => {
    await sliderOf(figure, 'Rot').number.fill('1');
    await sliderOf(figure, 'Rot').number.press('Enter');
  });
  expect(await pixel()).toEqual([255, 0, 255, 255]);
});

test('my-first-2d: the side length moves the corners', async ({ page }) => {
  const figure = await openDemo(page, 'ch1/my-first-2d');
  // s = 1.2, h = s·√3/2: A = (−s/2, −h/3)
  await expect(figure.locator('.demo-text').filter({ hasText: 'A:' })).toContainText('(−0,600; −0,346)');
  const before = await canvasOf(figure).screenshot();
  await redrawn(figure, async () => {
    await sliderOf(figure, 'Seitenlänge s').number.fill('0,6');
    await sliderOf(figure, 'Seitenlänge s').number.press('Enter');
  });
  await expect(figure.locator('.demo-text').filter({ hasText: 'A:' })).toContainText('(−0,300; −0,173)');
  expect((await canvasOf(figure).screenshot()).equals(before)).toBe(false);
});

/** Drehwinkel φ from the readout of M = Rz(φ): atan2(m10, m00), in degrees 0..360. */
async function rotationAngle(figure: Parameters<typeof readMatrix>[0]): Promise<number> {
  const m = await readMatrix(figure, 'M');
  return (Math.atan2(m[1]![0]!, m[0]![0]!) * 180 / Math.PI + 360) % 360;
}

test('rotating-triangle: play turns it by Δφ per frame, the speed slider and the keys change Δφ, pause stops it', async ({ page }) => {
  const figure = await openDemo(page, 'ch1/rotating-triangle');
  const play = figure.locator('.demo-play');
  await expect(play).toHaveText(/Abspielen/);        // test mode: no autoplay
  const phi = sliderOf(figure, 'Drehwinkel φ').number;
  await expect(phi).toHaveValue('0');

  await play.click();
  await step(page, 30);                               // 30 frames at Δφ = 1°
  await expect(phi).toHaveValue('30');
  expect(await rotationAngle(figure)).toBeCloseTo(30, 0);   // from a readout with 2 decimals
  const at30 = await canvasOf(figure).screenshot();

  const speed = sliderOf(figure, 'Zunahme Δφ').number;
  await speed.fill('2');
  await speed.press('Enter');
  await step(page, 30);                               // 30 frames at Δφ = 2°
  await expect(phi).toHaveValue('90');
  expect(await rotationAngle(figure)).toBeCloseTo(90, 0);
  expect((await canvasOf(figure).screenshot()).equals(at30)).toBe(false);

  await canvasOf(figure).focus();
  await page.keyboard.press('ArrowUp');               // Δφ += 0.05, as in the notes
  await page.keyboard.press('ArrowUp');
  await expect(speed).toHaveValue('2,10');
  await page.keyboard.press('ArrowDown');
  await expect(speed).toHaveValue('2,05');

  await redrawn(figure, () => play.click());         // pausing redraws once (the description)
  await expect(play).toHaveText(/Abspielen/);
  await page.evaluate(() => window.__gl!.nextPass());  // a frame still on its way to the canvas lands first
  const frames = await figure.getAttribute('data-frames');
  await step(page, 30);
  await expect(phi).toHaveValue('90');                // paused: no change, no frame
  expect(await figure.getAttribute('data-frames')).toBe(frames);
});

test('rotating-triangle plays by itself outside test mode and stops on pause', async ({ page }) => {
  await page.goto('demos.html?demo=ch1/rotating-triangle');
  const figure = page.locator('figure').first();
  const phi = sliderOf(figure, 'Drehwinkel φ').number;
  await expect(figure.locator('.demo-play')).toHaveText(/Anhalten/);
  await expect.poll(async () => Number((await phi.inputValue()).replace(',', '.'))).toBeGreaterThan(5);
  await figure.locator('.demo-play').click();
  // a frame drawn after the pause (the pause's own, or the still one after it) shows where it stopped
  const paused = await frames(figure);
  await expect.poll(() => frames(figure)).toBeGreaterThan(paused);
  const stopped = await phi.inputValue();
  // while it plays its readouts follow ten times a second (demo.ts): 20 frames take longer
  // than 100 ms below 200 frames a second
  await animationFrames(page, 20);
  expect(await phi.inputValue()).toBe(stopped);
});

test('rotating-triangle does not start by itself with prefers-reduced-motion', async ({ page }) => {
  await page.emulateMedia({ reducedMotion: 'reduce' });
  await page.goto('demos.html?demo=ch1/rotating-triangle');
  const figure = page.locator('figure').first();
  await expect(figure).toHaveAttribute('data-frames', /^[1-9]/);
  await expect(figure.locator('.demo-play')).toHaveText(/Abspielen/);
  // outside test mode, where nothing tells what is scheduled: in 20 frames a playing
  // animation would have shown its angle at least once (readouts ten times a second, demo.ts)
  await animationFrames(page, 20);
  expect(await sliderOf(figure, 'Drehwinkel φ').number.inputValue()).toBe('0');
});

test('my-first-3d: the arrow keys change the picture and V', async ({ page }) => {
  const figure = await openDemo(page, 'ch1/my-first-3d');
  const canvas = canvasOf(figure);
  const V0 = await readMatrix(figure, 'V');
  const picture0 = await canvas.screenshot();
  await canvas.focus();

  await redrawn(figure, () => page.keyboard.press('ArrowLeft'));     // azimut--
  await expect(sliderOf(figure, 'Azimut').number).toHaveValue('29');
  const V1 = await readMatrix(figure, 'V');
  expect(V1).not.toEqual(V0);
  // V = T(0,0,−8)·R1(elevation)·R2(−azimuth) (5.4.1): first row (cos φ, 0, −sin φ, 0) for φ = 29°.
  expect(V1[0]![0]).toBeCloseTo(Math.cos(29 * Math.PI / 180), 2);
  expect(V1[0]![2]).toBeCloseTo(-Math.sin(29 * Math.PI / 180), 2);
  const picture1 = await canvas.screenshot();
  expect(picture1.equals(picture0)).toBe(false);

  await redrawn(figure, () => page.keyboard.press('ArrowUp'));       // elevation++
  await expect(sliderOf(figure, 'Elevation').number).toHaveValue('11');
  expect(await readMatrix(figure, 'V')).not.toEqual(V1);
  expect((await canvas.screenshot()).equals(picture1)).toBe(false);

  // The keys did not scroll the page.
  expect(await page.evaluate(() => scrollY)).toBe(0);

  await redrawn(figure, () => figure.getByRole('button', { name: 'Zurücksetzen' }).click());
  expect(await readMatrix(figure, 'V')).toEqual(V0);
  expect((await canvas.screenshot()).equals(picture0)).toBe(true);
});

test('my-first-3d: dragging orbits the camera', async ({ page }) => {
  const figure = await openDemo(page, 'ch1/my-first-3d');
  const box = (await canvasOf(figure).boundingBox())!;
  await page.mouse.move(box.x + 200, box.y + 200);
  await page.mouse.down();
  await page.mouse.move(box.x + 240, box.y + 220, { steps: 4 });
  await page.mouse.up();
  await expect(sliderOf(figure, 'Azimut').number).toHaveValue('10');     // 30 − 40 · 0.5
  await expect(sliderOf(figure, 'Elevation').number).toHaveValue('20');  // 10 + 20 · 0.5
});

test('my-first-3d: the orthographic y-bounds follow the canvas aspect ratio', async ({ page }) => {
  const figure = await openDemo(page, 'ch1/my-first-3d');
  const box = (await canvasOf(figure).boundingBox())!;
  // P = ortho(−3, 3, −3a, 3a, ...) with a = height / width: P00 = 2/6, P11 = 2/(6a) = width / (3 height).
  const P = await readMatrix(figure, 'P');
  expect(P[0]![0]).toBeCloseTo(1 / 3, 2);
  expect(Math.abs(P[1]![1]! - box.width / (3 * box.height))).toBeLessThan(0.006);   // readout: 2 decimals
  // A narrower, taller-relative window: the canvas gets narrower and P follows.
  await redrawn(figure, () => page.setViewportSize({ width: 440, height: 900 }));
  await expect.poll(async () => {
    const b = (await canvasOf(figure).boundingBox())!;
    const P2 = await readMatrix(figure, 'P');
    return b.width < box.width && Math.abs(P2[1]![1]! - b.width / (3 * b.height)) < 0.006;
  }).toBe(true);
});

test('number fields: garbage is rejected and the field restored, numbers are clamped', async ({ page }) => {
  const figure = await openDemo(page, 'ch1/my-first-3d');
  const { number, range } = sliderOf(figure, 'Azimut');
  const V0 = await readMatrix(figure, 'V');
  const frames0 = await figure.getAttribute('data-frames');

  for (const garbage of ['abc', '', '1,2,3', '12°', 'NaN']) {
    await number.fill(garbage);
    await number.press('Enter');
    await expect(number).toHaveValue('30');
    await expect(number).toHaveAttribute('aria-invalid', 'true');
  }
  await expect(range).toHaveValue('30');
  expect(await readMatrix(figure, 'V')).toEqual(V0);
  expect(await figure.getAttribute('data-frames')).toBe(frames0);

  await redrawn(figure, async () => {
    await number.fill('500');
    await number.press('Enter');
  });
  await expect(number).toHaveValue('180');              // clamped to the maximum
  await expect(number).not.toHaveAttribute('aria-invalid', 'true');
  // Typed values are only clamped, not snapped to the step (1°): the range shows the nearest position.
  await redrawn(figure, async () => {
    await number.fill('−12,4');
    await number.press('Enter');
  });
  await expect(number).toHaveValue('−12,4');
  await expect(range).toHaveValue('-12');
  const typed = await readMatrix(figure, 'V');
  await redrawn(figure, async () => {                   // −12 is another value: the view turns by 0.4°
    await number.fill('−12');
    await number.press('Enter');
  });
  expect(await readMatrix(figure, 'V')).not.toEqual(typed);
  await number.fill('7.6');
  await number.press('Enter');
  await expect(number).toHaveValue('7,6');
  await expect(range).toHaveValue('8');
});

test('each canvas has an accessible name and a live description', async ({ page }) => {
  const figure = await openDemo(page, 'ch1/my-first-3d');
  const canvas = canvasOf(figure);
  await expect(canvas).toHaveAttribute('aria-label', 'ch1/my-first-3d');
  const status = page.locator(`#${await canvas.getAttribute('aria-describedby')}`);
  await expect(status).toHaveAttribute('aria-live', 'polite');
  await expect(status).toHaveText('Dreieck mit rotem Lichtstrahl, Azimut 30°, Elevation 10°');
  await canvas.focus();
  await page.keyboard.press('ArrowRight');
  await expect(status).toHaveText('Dreieck mit rotem Lichtstrahl, Azimut 31°, Elevation 10°');
});

test('two demos of one shader pair share its program, each with its own uniforms', { tag: '@every-path' }, async ({ page }) => {
  await page.setViewportSize({ width: 1200, height: 2400 });
  await openPage(page, 'demos.html?demo=ch1/rotating-triangle,ch1/my-first-3d');
  const triangle = page.locator('figure[data-demo="ch1/rotating-triangle"]');
  const cube = page.locator('figure[data-demo="ch1/my-first-3d"]');
  expect(await page.evaluate(() => window.__gl!.links)).toBe(1);
  const type = (figure: typeof cube, label: string, value: string) => redrawn(figure, async () => {
    const field = sliderOf(figure, label).number;
    await field.fill(value);
    await field.press('Enter');
  });
  const turnCamera = async () => {
    await type(cube, 'Azimut', '40');
    await type(cube, 'Azimut', '30');
    return canvasOf(cube).screenshot();
  };
  const before = await turnCamera();
  // The triangle sets M to a rotation by 90°; my-first-3d never sets M (it stays I from init).
  await type(triangle, 'Drehwinkel φ', '90');
  expect((await turnCamera()).equals(before)).toBe(true);
});

test('rotating-triangle: frames in motion are drawn without multisampling, the frame at rest with it, as before', { tag: '@every-path' }, async ({ page }) => {
  const figure = await openDemo(page, 'ch1/rotating-triangle');
  // Read in the same task as the frame landed, before the frame at rest can replace it.
  const picture = (steps: number) => canvasPicture(canvasOf(figure), { steps });
  const phi = sliderOf(figure, 'Drehwinkel φ').number;
  const setPhi = (value: string) => redrawn(figure, async () => {
    await phi.fill(value);
    await phi.press('Enter');
  });
  await setPhi('30');
  const still30 = await picture(0);
  expect(still30.moving).toBe(false);
  await setPhi('0');

  await page.evaluate(() => window.__gl!.motion(true));     // as outside test mode
  await figure.locator('.demo-play').click();
  const rough30 = await picture(30);
  expect(rough30.moving).toBe(true);
  expect(samePixels(rough30, still30)).toBe(false);        // the same triangle at 30°, its edges unsmoothed
  // At rest: drawn again, multisampled. Polled, as a click may start one more frame in motion
  // just after `moving` was read.
  const atRest = async () => { const p = await picture(0); return !p.moving && samePixels(p, still30); };
  await expect.poll(atRest).toBe(true);
  await figure.locator('.demo-play').click();              // paused
  await expect.poll(atRest).toBe(true);
});

test('my-first-3d: while dragged it draws in motion, at rest multisampled again', { tag: '@every-path' }, async ({ page }) => {
  const figure = await openDemo(page, 'ch1/my-first-3d');
  await page.evaluate(() => {
    window.__gl!.motion(true);
    const w = window as unknown as { sawMoving: boolean };
    w.sawMoving = false;
    const look = () => {
      w.sawMoving ||= window.__gl!.stats().demos[0]!.moving;
      requestAnimationFrame(look);
    };
    look();
  });
  const box = (await canvasOf(figure).boundingBox())!;
  await page.mouse.move(box.x + 200, box.y + 200);
  await page.mouse.down();
  for (let i = 1; i <= 10; i++) await page.mouse.move(box.x + 200 + 4 * i, box.y + 200 + 2 * i);
  await page.mouse.up();
  await expect(sliderOf(figure, 'Azimut').number).toHaveValue('10');
  expect(await page.evaluate(() => (window as unknown as { sawMoving: boolean }).sawMoving)).toBe(true);
  await expect.poll(() => page.evaluate(() => window.__gl!.stats().demos[0]!.moving)).toBe(false);
});
