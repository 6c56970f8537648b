// The picture's place kept free before a demo mounts: its aspect, read from the demo's source.
import { resolve } from 'node:path';
import { describe, expect, it } from 'vitest';
import { demoAspect, numericConstant } from '../../../src/site/build/aspect.ts';
import { loadSite } from '../../../src/site/build/site.ts';

const none = () => undefined;

describe('demoAspect', () => {
  it('reads numbers, quotients and products', () => {
    expect(demoAspect('new Demo(figure, { aspect: 2 });', none)).toBe(2);
    expect(demoAspect('new Demo(figure, { aspect: 16 / 9 });', none)).toBeCloseTo(16 / 9, 12);
    expect(demoAspect('new Demo(figure, { label: "x", aspect: 3 * 2 / 4, animated: true });', none)).toBe(1.5);
    expect(demoAspect('new Demo(figure, { aspect: 1.25 })', none)).toBe(1.25);
  });

  it('takes the default of Demo when the source gives none', () => {
    expect(demoAspect('const demo = new Demo(figure);', none)).toBeCloseTo(4 / 3, 12);
  });

  it('resolves constants through the lookup', () => {
    const source = 'const WIN_W = 400, WIN_H = 300;\nnew Demo(figure, { aspect: WIN_W / WIN_H });';
    expect(demoAspect(source, (n) => numericConstant(source, n))).toBeCloseTo(4 / 3, 12);
    expect(numericConstant('export const ROWS = 8;', 'ROWS')).toBe(8);
    expect(numericConstant('const ROWSX = 8;', 'ROWS')).toBeUndefined();
  });

  it('reserves nothing for what it cannot read: an unknown name, an expression, several demos, zero', () => {
    expect(demoAspect('new Demo(figure, { aspect: UNKNOWN });', none)).toBeUndefined();
    expect(demoAspect('new Demo(figure, { aspect: wide ? 2 : 1 });', none)).toBeUndefined();
    expect(demoAspect('new Demo(a, { aspect: 2 }); new Demo(b, { aspect: 1 });', none)).toBeUndefined();
    expect(demoAspect('new Demo(figure, { aspect: 0 });', none)).toBeUndefined();
    expect(demoAspect('export const x = 1;', none)).toBeUndefined();
  });
});

describe('the book', () => {
  it('keeps the place of every figure\'s picture', () => {
    const site = loadSite({ root: resolve(__dirname, '../../..'), missingDemo: 'error', warn: () => {} });
    for (const { result } of site.chapters) {
      const figures = result.html.match(/<figure\b[^>]*class="demo"[^>]*>/g) ?? [];
      const kept = result.html.match(/<div class="demo-body demo-placeholder" aria-hidden="true"><div class="demo-stage"><div class="demo-canvas" style="aspect-ratio: [\d.]+">/g) ?? [];
      expect(kept.length, result.figures.map((f) => f.demo).join()).toBe(figures.length);
      expect(figures.length).toBe(result.figures.length);
    }
  }, 60_000);     // typesets every chapter
});
