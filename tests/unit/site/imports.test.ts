// The layers of docs/architecture.md, read from the import lines: src/chapters -> src/gl -> src/math.
// A chapter folder imports only its own files and the barrels '../../gl' and '../../math';
// src/gl knows nothing of the chapters and the site; src/math knows nothing of the rest.
import { readdirSync, readFileSync } from 'node:fs';
import { dirname, join, relative, resolve } from 'node:path';
import { describe, expect, it } from 'vitest';

const ROOT = resolve(__dirname, '../../..');
const SRC = join(ROOT, 'src');

/** Imports that break a rule and are known, each with the reason (none left). */
const KNOWN: Record<string, string> = {};

function sources(dir: string): string[] {
  return readdirSync(dir, { withFileTypes: true }).flatMap((e) => {
    const path = join(dir, e.name);
    if (e.isDirectory()) return sources(path);
    return /\.(ts|mts|js|mjs)$/.test(e.name) ? [path] : [];
  });
}

/** The module specifiers of a file's import and export-from statements (static and dynamic). */
export function specifiers(text: string): string[] {
  const found: string[] = [];
  const patterns = [
    /^\s*(?:import|export)\s[^;]*?\sfrom\s*['"]([^'"]+)['"]/gm,   // import { a } from 'x'; export * from 'x'
    /^\s*import\s*['"]([^'"]+)['"]/gm,                            // import 'x.css'
    /\bimport\(\s*['"]([^'"]+)['"]\s*\)/g,                         // import('x')
  ];
  for (const p of patterns) for (const m of text.matchAll(p)) found.push(m[1]!);
  return found;
}

/** A relative specifier as a path from the repository root, without query and extension. */
function target(file: string, spec: string): string | null {
  if (!spec.startsWith('.')) return null;   // a package ('gl-matrix', 'node:fs')
  return relative(ROOT, resolve(dirname(file), spec.replace(/\?.*$/, ''))).replace(/\\/g, '/').replace(/\.(ts|js)$/, '');
}

interface Edge { from: string; to: string }

function edges(dir: string): Edge[] {
  return sources(join(SRC, dir)).flatMap((file) => {
    const from = relative(ROOT, file).replace(/\\/g, '/');
    return specifiers(readFileSync(file, 'utf8')).flatMap((spec) => {
      const to = target(file, spec);
      return to ? [{ from, to }] : [];
    });
  });
}

const show = (e: Edge) => `${e.from} -> ${e.to}`;

describe('import layers', () => {
  it('finds the import lines it checks', () => {
    expect(specifiers("import { a } from '../../gl';\nimport './x.css';\nexport * from './shapes';\nimport {\n  b,\n} from '../../math';"))
      .toEqual(['../../gl', './shapes', '../../math', './x.css']);
    expect(edges('chapters').length).toBeGreaterThan(100);
  });

  it('a chapter imports only its own folder and the src/gl and src/math barrels', () => {
    const bad = edges('chapters').filter((e) => {
      const chapter = /^src\/chapters\/([^/]+)\//.exec(e.from)?.[1];
      if (e.to === 'src/gl' || e.to === 'src/math' || e.to.startsWith('public/shaders/')) return false;
      if (chapter && e.to.startsWith(`src/chapters/${chapter}/`)) return false;
      return !(show(e) in KNOWN);
    });
    expect(bad.map(show)).toEqual([]);
  });

  it('the known exceptions are still needed (remove them from KNOWN when they go)', () => {
    const all = new Set(edges('chapters').map(show));
    expect(Object.keys(KNOWN).filter((k) => !all.has(k))).toEqual([]);
  });

  it('src/gl imports nothing of src/chapters or src/site', () => {
    expect(edges('gl').filter((e) => /^src\/(chapters|site)(\/|$)/.test(e.to)).map(show)).toEqual([]);
  });

  it('src/math imports nothing of src/gl, src/chapters or src/site', () => {
    expect(edges('math').filter((e) => /^src\/(gl|chapters|site)(\/|$)/.test(e.to)).map(show)).toEqual([]);
  });
});
