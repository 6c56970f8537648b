import { test, expect, openPage, waitReady } from './fixtures';
test('probe loss', async ({ page }) => {
  await openPage(page, 'demos.html?demo=ch1/my-first-2d,ch1/my-first-3d');
  const before = await page.evaluate(() => ({ r: window.__gl!.resources(), f: window.__gl!.frames, c: window.__gl!.contexts }));
  console.log('before', JSON.stringify(before));
  await page.evaluate(() => window.__gl!.loseContext());
  console.log('lost', await page.evaluate(() => window.__gl!.lost));
  await page.evaluate(() => window.__gl!.restoreContext());
  const after = await page.evaluate(() => ({ r: window.__gl!.resources(), f: window.__gl!.frames, s: window.__gl!.stats() }));
  console.log('after', JSON.stringify(after));
});
test('probe stress', async ({ page }) => {
  await openPage(page, 'demos.html?demo=ch1/my-first-gl,ch1/my-first-2d,ch1/rotating-triangle,ch1/my-first-3d&repeat=10');
  const n = await page.locator('figure').count();
  for (let i = 0; i < n; i++) await page.locator('figure').nth(i).scrollIntoViewIfNeeded();
  await page.waitForTimeout(500);
  const s = await page.evaluate(() => window.__gl!.stats());
  console.log(JSON.stringify(s.demos.map(d => [d.frames, d.firstFrameMs && +d.firstFrameMs.toFixed(1)])), 'frameMs', JSON.stringify(s.frameMs.map(x=>[x.total,x.init,x.display].map(v=>+v.toFixed(1)))));
  console.log('contexts', await page.evaluate(() => window.__gl!.contexts));
});
