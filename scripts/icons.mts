// Draws the web app manifest's icons from public/favicon.svg with headless Chromium (Playwright):
//   public/icon-192.png, public/icon-512.png   the favicon as it is (rounded corners, transparent)
//   public/icon-maskable-512.png               full-bleed background, the axes inside the safe
//                                               zone (the central circle of 80 % diameter), for
//                                               launchers that cut the icon to their own shape
// Run it after changing the favicon, and commit the PNGs:  npx tsx scripts/icons.mts
import { readFileSync, writeFileSync } from 'node:fs';
import { chromium } from '@playwright/test';

const svg = readFileSync('public/favicon.svg', 'utf8');
// The favicon's background square (rx=12) becomes a full square; the drawing on it is scaled
// about the centre so its farthest point (the tip of the z arrow, 37 units from the centre at
// scale 1) lies within the safe zone's radius of 25.6 units (0.4 of 64), with a little margin.
const background = /<rect\b[^>]*fill="([^"]+)"[^>]*\/>/.exec(svg);
if (!background) throw new Error('public/favicon.svg: no background <rect … fill="…"/> found');
const drawing = svg.replace(background[0], '').replace(/^[\s\S]*?<svg\b[^>]*>/, '').replace(/<\/svg>\s*$/, '');
const maskable = `<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 64 64"><rect width="64" height="64" fill="${background[1]}"/><g transform="translate(32 32) scale(0.64) translate(-32 -31)">${drawing}</g></svg>`;

const icons: { file: string; size: number; svg: string }[] = [
  { file: 'public/icon-192.png', size: 192, svg },
  { file: 'public/icon-512.png', size: 512, svg },
  { file: 'public/icon-maskable-512.png', size: 512, svg: maskable },
];

const browser = await chromium.launch({ executablePath: process.env.CHROMIUM_PATH ?? '/usr/bin/chromium', args: ['--no-sandbox'] });
try {
  for (const icon of icons) {
    const page = await browser.newPage({ viewport: { width: icon.size, height: icon.size }, deviceScaleFactor: 1 });
    const sized = icon.svg.replace('<svg ', `<svg width="${icon.size}" height="${icon.size}" `);
    await page.setContent(`<!doctype html><style>html,body{margin:0;background:transparent}svg{display:block}</style>${sized}`);
    writeFileSync(icon.file, await page.screenshot({ omitBackground: true, clip: { x: 0, y: 0, width: icon.size, height: icon.size } }));
    await page.close();
    console.log(`${icon.file}: ${icon.size}×${icon.size}`);
  }
} finally {
  await browser.close();
}
