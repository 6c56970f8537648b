// Cuts Latin Modern Math down to the characters the book's formulas use and writes it as
// src/site/fonts/latinmodern-math.woff2 (from 733 kB OTF to about 65 kB). Run it after adding a
// formula with a new character (tests/unit/site/math-font.test.ts says when):
//   apt-get install fonts-lmodern fonttools python3-brotli
//   npx tsx scripts/math-font.mts
// pyftsubset keeps the font's MATH table and, for each kept glyph, its size variants and
// assembly parts, so stretched brackets, arrows and braces still draw.
import { execFileSync } from 'node:child_process';
import { readFileSync, statSync, writeFileSync, mkdtempSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { siteMathCodePoints } from '../src/site/build/math-font.ts';
import { loadSite } from '../src/site/build/site.ts';

const source = process.env.LM_MATH_OTF ?? '/usr/share/texmf/fonts/opentype/public/lm-math/latinmodern-math.otf';
const target = 'src/site/fonts/latinmodern-math.woff2';

// Only the formulas count here: no figure's place is needed, so no demo module is loaded.
const site = loadSite({ root: process.cwd(), missingDemo: 'omit', warn: () => {}, demoAspects: new Map() });
const points = siteMathCodePoints(site, readFileSync('src/chapters/literatur.html', 'utf8'));
for (let cp = 0x20; cp < 0x7f; cp++) points.add(cp); // ASCII always: a new formula rarely needs a new cut
const list = join(mkdtempSync(join(tmpdir(), 'math-font-')), 'unicodes.txt');
writeFileSync(list, [...points].sort((a, b) => a - b).map((cp) => `U+${cp.toString(16).padStart(4, '0')}`).join('\n'));
execFileSync('pyftsubset', [source, `--unicodes-file=${list}`, '--layout-features=*', '--flavor=woff2', `--output-file=${target}`, '--drop-tables+=FFTM'], { stdio: 'inherit' });
console.log(`${target}: ${points.size} characters, ${(statSync(target).size / 1024).toFixed(1)} kB`);
