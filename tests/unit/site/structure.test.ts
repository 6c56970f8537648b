// The shape of the code under src/ (README, code rules): no file over 400 lines, a file doing
// several jobs is split by job; and no import cycle, so every module can be read after the
// modules it needs. The module graph: module-graph.ts (its cycle finder is tested there).
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { filesUnder, findCycles, fromRoot, graphOf, importsOf, sourceFiles, SRC } from './module-graph';

const MAX_LINES = 400;

/** The text of a file, or null for a binary one (a font, a picture): a NUL byte or no UTF-8. */
function textOf(file: string): string | null {
  const bytes = readFileSync(file);
  if (bytes.includes(0)) return null;
  try {
    return new TextDecoder('utf-8', { fatal: true }).decode(bytes);
  } catch {
    return null;
  }
}

/** Lines as an editor numbers them: a last line without its newline counts too. */
function lineCount(text: string): number {
  if (text === '') return 0;
  return text.split('\n').length - (text.endsWith('\n') ? 1 : 0);
}

describe('the files under src/', () => {
  it(`no text file (.ts, .css, .html, .md, shaders, ...) is over ${MAX_LINES} lines`, () => {
    const texts = filesUnder(SRC).flatMap((file) => {
      const text = textOf(file);
      return text === null ? [] : [{ file: fromRoot(file), lines: lineCount(text) }];
    });
    expect(texts.length).toBeGreaterThan(100);
    expect(texts.filter((t) => /\.(css|html|md)$/.test(t.file)).length).toBeGreaterThan(10);
    const long = texts.filter((t) => t.lines > MAX_LINES).map((t) => `${t.file}: ${t.lines} lines`);
    expect(long, `files over ${MAX_LINES} lines`).toEqual([]);
  });

  it('no import cycle among the modules (import type counts too)', () => {
    const imports = importsOf(sourceFiles(SRC), (file) => readFileSync(file, 'utf8'));
    const graph = graphOf(imports);
    expect(graph.size).toBeGreaterThan(100);
    const cycles = findCycles(graph).map((cycle) => cycle.join(' -> '));
    expect(cycles, 'import cycles').toEqual([]);
  });
});
