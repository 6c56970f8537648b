// The layers of docs/architecture.md, read from the import lines: src/chapters and src/site -> src/gl ->
// src/math. A chapter folder imports only its own files and the barrels '../../gl' and
// '../../math'; the site only its own folder and the barrels '../gl' and '../math' (its build,
// which runs in Node, the figure header's check in src/gl/figure.ts: the gl barrel imports CSS);
// src/gl knows nothing of the chapters and the site; src/math knows nothing of the rest.
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { type Import, importsOf, sourceFiles, SRC } from './module-graph';

const GL = 'src/gl/index.ts';
const MATH = 'src/math/index.ts';
/** What the build (Node) may take from src/gl: modules that import nothing of the browser. */
const NODE_SAFE_GL = ['src/gl/figure.ts'];

const importsUnder = (dir: string): Import[] => importsOf(sourceFiles(join(SRC, dir)), (file) => readFileSync(file, 'utf8'));
const show = (i: Import) => `${i.from} -> ${i.to ?? `${i.spec} (no such file)`}`;

describe('import layers', () => {
  it('every relative import under src/ names a file that exists', () => {
    const imports = importsOf(sourceFiles(SRC), (file) => readFileSync(file, 'utf8'));
    expect(imports.length).toBeGreaterThan(300);
    expect(imports.filter((i) => i.to === null).map(show)).toEqual([]);
  });

  it('a chapter imports only its own folder, the src/gl and src/math barrels and shaders', () => {
    const imports = importsUnder('chapters');
    expect(imports.length).toBeGreaterThan(100);
    const bad = imports.filter((i) => {
      const chapter = /^src\/chapters\/([^/]+)\//.exec(i.from)?.[1];
      if (i.to === GL || i.to === MATH || i.to?.startsWith('public/shaders/')) return false;
      return !(chapter && i.to?.startsWith(`src/chapters/${chapter}/`));
    });
    expect(bad.map(show)).toEqual([]);
  });

  it('the site imports only its own folder and the src/gl and src/math barrels', () => {
    const imports = importsUnder('site');
    expect(imports.length).toBeGreaterThan(30);
    const allowed = (i: Import) => i.to === GL || i.to === MATH || i.to?.startsWith('src/site/')
      || (i.from.startsWith('src/site/build/') && NODE_SAFE_GL.includes(i.to ?? ''));
    const bad = imports.filter((i) => !allowed(i));
    expect(bad.map(show)).toEqual([]);
  });

  it('src/gl imports nothing of src/chapters or src/site', () => {
    expect(importsUnder('gl').filter((i) => /^src\/(chapters|site)(\/|$)/.test(i.to ?? '')).map(show)).toEqual([]);
  });

  it('src/math imports nothing of src/gl, src/chapters or src/site', () => {
    expect(importsUnder('math').filter((i) => /^src\/(gl|chapters|site)(\/|$)/.test(i.to ?? '')).map(show)).toEqual([]);
  });
});
