// The modules under src/ and what each imports, for the layer and structure tests: every import
// and export-from, also `import type` (a dependency a reader has to follow all the same) and
// `import()`, found by TypeScript's own scanner (comments and strings are not imports).
import { existsSync, readdirSync, statSync } from 'node:fs';
import { dirname, join, relative, resolve } from 'node:path';
import ts from 'typescript';

export const ROOT = resolve(import.meta.dirname, '../../..');
export const SRC = join(ROOT, 'src');

/** Every file under `dir` (absolute paths), sorted. */
export function filesUnder(dir: string): string[] {
  return readdirSync(dir, { withFileTypes: true })
    .flatMap((e) => (e.isDirectory() ? filesUnder(join(dir, e.name)) : [join(dir, e.name)]))
    .sort();
}

/** The script modules under `dir`: .ts, .mts, .js, .mjs. */
export function sourceFiles(dir: string): string[] {
  return filesUnder(dir).filter((f) => /\.(ts|mts|js|mjs)$/.test(f));
}

/** The module specifiers a file's text imports, in order. */
export function specifiers(text: string): string[] {
  return ts.preProcessFile(text, true, true).importedFiles.map((f) => f.fileName);
}

/** A path from the repository root, with forward slashes. */
export function fromRoot(file: string): string {
  return relative(ROOT, file).replace(/\\/g, '/');
}

const isFile = (path: string) => existsSync(path) && statSync(path).isFile();

/**
 * The file a relative specifier of `file` names, as the bundler finds it: the path itself, with
 * a script extension added ('./host' -> host.ts), a '.js' written for a '.ts', or the folder's
 * index ('./host' -> host/index.ts, '../../gl' -> gl/index.ts). A query ('?raw') is dropped.
 * @returns the absolute path, or null when no such file exists
 */
export function resolveImport(file: string, spec: string): string | null {
  const base = resolve(dirname(file), spec.replace(/\?.*$/, ''));
  const candidates = [
    base,
    ...['.ts', '.mts', '.js', '.mjs'].map((ext) => base + ext),
    ...(base.endsWith('.js') ? [base.replace(/\.js$/, '.ts')] : []),
    ...['index.ts', 'index.js'].map((index) => join(base, index)),
  ];
  return candidates.find(isFile) ?? null;
}

/** One relative import: the importing file and the file it names (both from the root; `to` null when none exists). */
export interface Import {
  from: string;
  spec: string;
  to: string | null;
}

/** The relative imports of `files` (packages such as 'gl-matrix' or 'node:fs' left out). */
export function importsOf(files: readonly string[], read: (file: string) => string): Import[] {
  return files.flatMap((file) => specifiers(read(file))
    .filter((spec) => spec.startsWith('.'))
    .map((spec) => {
      const to = resolveImport(file, spec);
      return { from: fromRoot(file), spec, to: to && fromRoot(to) };
    }));
}

/** Each module and the modules it imports. */
export type Graph = ReadonlyMap<string, readonly string[]>;

export function graphOf(imports: readonly Import[]): Graph {
  const graph = new Map<string, string[]>();
  for (const { from, to } of imports) {
    if (!graph.has(from)) graph.set(from, []);
    if (to !== null && !graph.get(from)!.includes(to)) graph.get(from)!.push(to);
  }
  return graph;
}

/**
 * The import cycles of `graph`: one for every tangle of modules that import each other (a
 * strongly connected component, Tarjan's algorithm), as the shortest path from its first module
 * (by name) back to itself, e.g. ['a', 'b', 'a']. A module importing itself is ['a', 'a'].
 */
export function findCycles(graph: Graph): string[][] {
  const next = (node: string) => graph.get(node) ?? [];
  const index = new Map<string, number>();
  const low = new Map<string, number>();
  const stack: string[] = [];
  const onStack = new Set<string>();
  const components: string[][] = [];
  const visit = (node: string) => {
    index.set(node, index.size);
    low.set(node, index.get(node)!);
    stack.push(node);
    onStack.add(node);
    for (const to of next(node)) {
      if (!index.has(to)) {
        visit(to);
        low.set(node, Math.min(low.get(node)!, low.get(to)!));
      } else if (onStack.has(to)) {
        low.set(node, Math.min(low.get(node)!, index.get(to)!));
      }
    }
    if (low.get(node) === index.get(node)) {
      const component: string[] = [];
      let member: string;
      do {
        member = stack.pop()!;
        onStack.delete(member);
        component.push(member);
      } while (member !== node);
      components.push(component);
    }
  };
  for (const node of [...graph.keys()].sort()) if (!index.has(node)) visit(node);

  const cycles: string[][] = [];
  for (const component of components) {
    const members = new Set(component);
    const start = [...component].sort()[0]!;
    if (component.length === 1 && !next(start).includes(start)) continue;
    // Breadth first from `start` within the tangle until an edge leads back to it.
    const cameFrom = new Map<string, string>();
    const queue = [start];
    let last: string | undefined;
    for (let i = 0; i < queue.length && last === undefined; i++) {
      const node = queue[i]!;
      for (const to of [...next(node)].sort()) {
        if (to === start) {
          last = node;
          break;
        }
        if (members.has(to) && !cameFrom.has(to)) {
          cameFrom.set(to, node);
          queue.push(to);
        }
      }
    }
    const path = [start];
    for (let node = last!; node !== start; node = cameFrom.get(node)!) path.splice(1, 0, node);
    cycles.push([...path, start]);
  }
  return cycles.sort((a, b) => a[0]!.localeCompare(b[0]!));
}
