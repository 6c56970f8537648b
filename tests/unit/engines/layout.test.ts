// The cross-engine suite's layout comparison (tests/e2e/engines/layout.ts) on Chromium's own
// baselines: a picture matches itself, and the same picture moved by 20 pixels, or squashed into
// the lower half of the canvas (what Firefox showed before the runtime's fix), fails.
import { readdirSync, readFileSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { decodePng, layoutDifference, layoutProblems, type Picture, shifted } from '../../e2e/engines/layout';

const root = join(import.meta.dirname, '../../e2e/__screenshots__');
const baselines = readdirSync(root).flatMap((dir) => readdirSync(join(root, dir)).map((file) => join(dir, file)));
const picture = (file: string) => decodePng(readFileSync(join(root, file)));

/** The picture scaled to half its height into its lower half, the upper half filled with `fill`. */
function squashed(p: Picture, fill: [number, number, number]): Picture {
  const data = new Uint8Array(p.data.length);
  const half = Math.floor(p.height / 2);
  for (let y = 0; y < p.height; y++) {
    for (let x = 0; x < p.width; x++) {
      const o = (y * p.width + x) * 4;
      if (y < p.height - half) data.set([...fill, 255], o);
      else {
        const sy = Math.min(p.height - 1, (y - (p.height - half)) * 2);
        data.set(p.data.subarray((sy * p.width + x) * 4, (sy * p.width + x) * 4 + 4), o);
      }
    }
  }
  return { width: p.width, height: p.height, data };
}

describe('layout comparison across engines', () => {
  it('has baselines to work on', () => {
    expect(baselines.length).toBeGreaterThan(50);
  });

  it.each(baselines)('%s matches itself', (file) => {
    const p = picture(file);
    expect(layoutDifference(p, p)).toEqual({ coverage: 0, bounds: 0 });
  });

  // A uniformly cleared canvas (1.8.1) looks the same wherever it is moved; every other picture
  // must fail when moved by 20 pixels in any direction.
  // (every third baseline: each comparison reads the whole picture five times)
  it.each(baselines.filter((f, i) => i % 3 === 0 && !f.endsWith('my-first-gl.png')))('%s moved by 20 px fails', (file) => {
    const p = picture(file);
    for (const [dx, dy] of [[20, 0], [-20, 0], [0, 20], [0, -20]] as const) {
      expect(layoutProblems(layoutDifference(p, shifted(p, dx, dy))), `moved by (${dx}, ${dy})`).not.toEqual([]);
    }
  });

  it('a picture squashed into the lower half under a grey band fails', () => {
    const p = picture('ch1.e2e.ts/transform-order.png');
    expect(layoutProblems(layoutDifference(p, squashed(p, [76, 76, 84])))).not.toEqual([]);
  });

  it('refuses pictures of different sizes', () => {
    const a = picture('ch1.e2e.ts/transform-order.png');
    const b = picture('ch1.e2e.ts/homogeneous.png');
    expect(() => layoutDifference(a, b)).toThrow(/sizes differ/);
  });
});
