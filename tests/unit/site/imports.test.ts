// The layers of DESIGN.md, read from the import lines: src/chapters and src/site -> src/gl ->
// src/math. A chapter folder imports only its own files and the barrels '../../gl' and
// '../../math'; the site only its own folder and the barrels '../gl' and '../math'; src/gl
// knows nothing of the chapters and the site; src/math knows nothing of the rest.
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { type Import, importsOf, sourceFiles, SRC } from './module-graph';

const GL = 'src/gl/index.ts';
const MATH = 'src/math/index.ts';

/**
 * Imports past a barrel that are known, each with its reason. The test below checks that each
 * is still made: an entry goes when its import does.
 */
const KNOWN: Record<string, string> = {
  // whenIdle and beforeSnapshotEvent are not exported by src/gl/index.ts yet (a line each there,
  // then these imports take '../gl' and the entries go).
  'src/site/offline.ts -> src/gl/idle.ts': 'whenIdle is not in the gl barrel',
  'src/site/ui.ts -> src/gl/idle.ts': 'whenIdle is not in the gl barrel',
  'src/site/ui.ts -> src/gl/print.ts': 'beforeSnapshotEvent is not in the gl barrel',
};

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
    const bad = imports.filter((i) => !(i.to === GL || i.to === MATH || i.to?.startsWith('src/site/')) && !(show(i) in KNOWN));
    expect(bad.map(show)).toEqual([]);
  });

  it('the known exceptions are still made (remove an entry from KNOWN when its import goes)', () => {
    const made = new Set([...importsUnder('chapters'), ...importsUnder('site')].map(show));
    expect(Object.keys(KNOWN).filter((k) => !made.has(k))).toEqual([]);
  });

  it('src/gl imports nothing of src/chapters or src/site', () => {
    expect(importsUnder('gl').filter((i) => /^src\/(chapters|site)(\/|$)/.test(i.to ?? '')).map(show)).toEqual([]);
  });

  it('src/math imports nothing of src/gl, src/chapters or src/site', () => {
    expect(importsUnder('math').filter((i) => /^src\/(gl|chapters|site)(\/|$)/.test(i.to ?? '')).map(show)).toEqual([]);
  });
});
