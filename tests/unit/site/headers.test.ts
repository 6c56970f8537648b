// The figures' headers as the build reads them (headers.ts): each demo module loaded as a module,
// its aspect the place each page keeps for the picture before the demo mounts.
import { mkdirSync, mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { afterAll, describe, expect, it } from 'vitest';
import type { DemoModule } from '../../../src/gl/figure.ts';
import { demoModules, loadDemoAspects } from '../../../src/site/build/headers.ts';
import { loadSite } from '../../../src/site/build/site.ts';

const root = resolve(__dirname, '../../..');

/** A root of its own with these demo modules (path under src/chapters -> source). */
function tree(files: Record<string, string>): string {
  const dir = mkdtempSync(join(tmpdir(), 'headers-'));
  made.push(dir);
  for (const [path, text] of Object.entries(files)) {
    mkdirSync(join(dir, 'src/chapters', path, '..'), { recursive: true });
    writeFileSync(join(dir, 'src/chapters', path), text);
  }
  return dir;
}
const made: string[] = [];
afterAll(() => made.forEach((d) => rmSync(d, { recursive: true, force: true })));

describe('loadDemoAspects', () => {
  it('reads the aspect from the module\'s header, evaluated as a module', async () => {
    const dir = tree({
      'ch1/wide.demo.ts': 'const W = 16, H = 9;\nexport const header = { aspect: W / H, shaders: {} };\nexport function mount() { return () => {}; }\n',
      'ch1/square.demo.ts': 'export const header = { aspect: 1, shaders: { own: ["v", "f"] } } as const;\n',
    });
    expect(await loadDemoAspects(dir)).toEqual(new Map([['ch1/square', 1], ['ch1/wide', 16 / 9]]));
  }, 30_000);

  it('fails naming the file of a module without a valid header, or one that does not load', async () => {
    const cases: [string, RegExp][] = [
      ['export function mount() { return () => {}; }', /^src\/chapters\/ch2\/x\.demo\.ts: exports no header/],
      ['export const header = { aspect: 0, shaders: {} };', /^src\/chapters\/ch2\/x\.demo\.ts: its header is not valid: aspect .* got 0/],
      ['export const header = { aspect: 2, shaders: [["v", "f"]] };', /^src\/chapters\/ch2\/x\.demo\.ts: its header is not valid: shaders must be an object/],
      ['export const header = { aspect: 2, shaders: { a: ["v"] } };', /^src\/chapters\/ch2\/x\.demo\.ts: its header is not valid: shaders\.a must be a pair/],
      ['import { nothing } from "./missing";\nexport const header = { aspect: nothing, shaders: {} };', /^src\/chapters\/ch2\/x\.demo\.ts: the module does not load/],
    ];
    for (const [source, message] of cases) {
      await expect(loadDemoAspects(tree({ 'ch2/x.demo.ts': source }))).rejects.toThrow(message);
    }
  }, 60_000);

  it('in dev reports such a module and reads the others', async () => {
    const dir = tree({ 'ch1/good.demo.ts': 'export const header = { aspect: 2, shaders: {} };', 'ch1/bad.demo.ts': 'export const x = 1;' });
    const errors: string[] = [];
    expect(await loadDemoAspects(dir, { onError: (e) => errors.push(e.message) })).toEqual(new Map([['ch1/good', 2]]));
    expect(errors).toEqual([expect.stringMatching(/^src\/chapters\/ch1\/bad\.demo\.ts: exports no header/)]);
  }, 30_000);
});

describe('the book', async () => {
  const aspects = await loadDemoAspects(root);
  // The modules as vitest loads them, beside the build's own module runner.
  const modules = import.meta.glob<DemoModule>('../../../src/chapters/*/*.demo.ts', { eager: true });
  const headerOf = (demo: string) => modules[`../../../src/chapters/${demo}.demo.ts`]!.header;

  it('reads every demo module\'s header', () => {
    expect(demoModules(root).length).toBe(Object.keys(modules).length);
    expect(aspects.size).toBe(Object.keys(modules).length);
    for (const [demo, aspect] of aspects) expect(aspect, demo).toBe(headerOf(demo).aspect);
  });

  it('keeps the place of every figure\'s picture, at its header\'s aspect', () => {
    const site = loadSite({ root, missingDemo: 'error', warn: () => {}, demoAspects: aspects });
    let figures = 0;
    for (const { result } of site.chapters) {
      for (const { id, demo } of result.figures) {
        const figure = new RegExp(`<figure\\b[^>]*\\bid="${id}"[^>]*>([\\s\\S]*?)</figure>`).exec(result.html)?.[1] ?? '';
        const kept = /^\s*<div class="demo-body demo-placeholder" aria-hidden="true"><div class="demo-stage"><div class="demo-canvas" style="aspect-ratio: ([\d.]+)">/.exec(figure);
        expect(kept, `${id}: its place kept`).not.toBeNull();
        expect(Number(kept![1]), id).toBeCloseTo(headerOf(demo).aspect, 6);
        figures++;
      }
    }
    expect(figures).toBeGreaterThan(60);
  }, 60_000);     // typesets every chapter
});
