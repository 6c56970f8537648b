// The module graph of the layer and structure tests (module-graph.ts): the import lines it
// finds, the files they name, and the cycle finder on small made-up graphs.
import { mkdirSync, mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { afterAll, describe, expect, it } from 'vitest';
import { findCycles, type Graph, resolveImport, specifiers } from './module-graph';

const graph = (edges: Record<string, string[]>): Graph => new Map(Object.entries(edges));

describe('specifiers', () => {
  it('finds every kind of import, also over several lines, and none in comments or strings', () => {
    const text = [
      "import { a } from '../../gl';",
      "import type { B } from './b';",
      "import { type C, d } from './c.ts';",
      "export * from './shapes';",
      "export type { E } from './e';",
      "import './x.css';",
      "import {\n  f,\n} from '../../math';",
      "const g = await import('./g');",
      "type H = typeof import('./h');",
      "// import { no } from './comment';",
      "const s = \"import { no } from './string'\";",
      "import vertex from '../../../public/shaders/v.vert?raw';",
    ].join('\n');
    expect(specifiers(text)).toEqual(['../../gl', './b', './c.ts', './shapes', './e', './x.css', '../../math', './g', './h', '../../../public/shaders/v.vert?raw']);
  });
});

describe('resolveImport', () => {
  const dir = mkdtempSync(join(tmpdir(), 'module-graph-'));
  afterAll(() => rmSync(dir, { recursive: true, force: true }));
  mkdirSync(join(dir, 'gl/host'), { recursive: true });
  for (const f of ['gl/index.ts', 'gl/demo.ts', 'gl/host/index.ts', 'gl/host/frames.ts', 'gl/style.css']) writeFileSync(join(dir, f), '');
  const from = join(dir, 'gl/demo.ts');

  it('finds a module with or without its extension, a folder by its index, a file with a query', () => {
    expect(resolveImport(from, './host')).toBe(join(dir, 'gl/host/index.ts'));
    expect(resolveImport(from, './host/frames')).toBe(join(dir, 'gl/host/frames.ts'));
    expect(resolveImport(from, './host/frames.ts')).toBe(join(dir, 'gl/host/frames.ts'));
    expect(resolveImport(from, './host/frames.js')).toBe(join(dir, 'gl/host/frames.ts'));
    expect(resolveImport(join(dir, 'gl/host/frames.ts'), '..')).toBe(join(dir, 'gl/index.ts'));
    expect(resolveImport(from, './style.css?inline')).toBe(join(dir, 'gl/style.css'));
  });

  it('prefers the file to the folder, as the bundler does, and names nothing that is not there', () => {
    writeFileSync(join(dir, 'gl/host.ts'), '');
    expect(resolveImport(from, './host')).toBe(join(dir, 'gl/host.ts'));
    expect(resolveImport(from, './gone')).toBeNull();
  });
});

describe('findCycles', () => {
  it('finds none where the imports only point one way (a diamond is no cycle)', () => {
    expect(findCycles(graph({ a: ['b', 'c'], b: ['d'], c: ['d'], d: [] }))).toEqual([]);
    expect(findCycles(graph({}))).toEqual([]);
  });

  it('shows a cycle as the path from its first module back to it', () => {
    expect(findCycles(graph({ b: ['a'], a: ['b'] }))).toEqual([['a', 'b', 'a']]);
    expect(findCycles(graph({ x: ['y'], y: ['z'], z: ['x'], w: ['x'] }))).toEqual([['x', 'y', 'z', 'x']]);
    expect(findCycles(graph({ a: ['a'] }))).toEqual([['a', 'a']]);
  });

  it('names each tangle once, by its shortest cycle, and every separate tangle', () => {
    // a -> b -> c -> a and a -> c -> a: one tangle; its shortest way back from a is through c.
    expect(findCycles(graph({ a: ['b', 'c'], b: ['c'], c: ['a'] }))).toEqual([['a', 'c', 'a']]);
    expect(findCycles(graph({ p: ['q'], q: ['p', 'r'], r: ['s'], s: ['r'], t: ['p'] }))).toEqual([['p', 'q', 'p'], ['r', 's', 'r']]);
  });

  it('follows edges to modules that import nothing (not in the graph as keys)', () => {
    expect(findCycles(graph({ a: ['b', 'leaf'], b: ['a'] }))).toEqual([['a', 'b', 'a']]);
  });
});
