// A small build-time highlighter for the TypeScript of a figure's Code disclosure and the listings
// (GLSL shaders, TypeScript sources). It only marks comments, strings, numbers and keywords (and
// GLSL's directives and types as keywords); everything else is escaped text.
import { escapeHtml } from './html.ts';

export type Language = 'ts' | 'glsl';

const tsKeywords = new Set([
  'as', 'async', 'await', 'break', 'case', 'catch', 'class', 'const', 'continue', 'default', 'do',
  'else', 'export', 'extends', 'false', 'finally', 'for', 'from', 'function', 'if', 'implements',
  'import', 'in', 'instanceof', 'interface', 'let', 'new', 'null', 'of', 'private', 'public',
  'readonly', 'return', 'static', 'switch', 'this', 'throw', 'true', 'try', 'type', 'typeof',
  'undefined', 'void', 'while',
]);

// GLSL ES 3.00: qualifiers, control flow and the types (which are keywords of the language).
const glslKeywords = new Set([
  'attribute', 'break', 'case', 'centroid', 'const', 'continue', 'default', 'discard', 'do', 'else',
  'false', 'flat', 'for', 'highp', 'if', 'in', 'inout', 'invariant', 'layout', 'lowp', 'mediump', 'out',
  'precision', 'return', 'smooth', 'struct', 'switch', 'true', 'uniform', 'varying', 'while',
  'void', 'bool', 'int', 'uint', 'float', 'vec2', 'vec3', 'vec4', 'bvec2', 'bvec3', 'bvec4', 'ivec2',
  'ivec3', 'ivec4', 'uvec2', 'uvec3', 'uvec4', 'mat2', 'mat3', 'mat4', 'mat2x2', 'mat2x3', 'mat2x4',
  'mat3x2', 'mat3x3', 'mat3x4', 'mat4x2', 'mat4x3', 'mat4x4', 'sampler2D', 'sampler3D', 'samplerCube',
  'sampler2DShadow', 'sampler2DArray', 'isampler2D', 'usampler2D',
]);

// One named group per kind: c comment, s string, n number, w word (a keyword or not), d GLSL directive.
const tsRe = /(?<c>\/\/[^\n]*|\/\*[\s\S]*?\*\/)|(?<s>'(?:\\.|[^'\\\n])*'|"(?:\\.|[^"\\\n])*"|`(?:\\.|[^`\\])*`)|\b(?<n>\d+(?:\.\d+)?(?:e[+-]?\d+)?)\b|(?<w>[A-Za-z_$][\w$]*)/g;
const glslRe = /(?<c>\/\/[^\n]*|\/\*[\s\S]*?\*\/)|(?<n>(?:\d+\.\d*|\.\d+|\d+)(?:[eE][+-]?\d+)?[uUfF]?)(?![\w.])|(?<w>[A-Za-z_]\w*)|(?<d>#[ \t]*[a-z]+)/g;

/** A piece of the source: its text and, for a marked token, the class suffix (`tok-c`, …). */
interface Token {
  readonly text: string;
  readonly kind?: 'c' | 's' | 'n' | 'k';
}

function* tokens(source: string, language: Language): Generator<Token> {
  const re = language === 'ts' ? tsRe : glslRe;
  const keywords = language === 'ts' ? tsKeywords : glslKeywords;
  let last = 0;
  for (const m of source.matchAll(re)) {
    if (m.index > last) yield { text: source.slice(last, m.index) };
    const text = m[0];
    const g = m.groups!;
    if (g.c !== undefined) yield { text, kind: 'c' };
    else if (g.s !== undefined) yield { text, kind: 's' };
    else if (g.n !== undefined) yield { text, kind: 'n' };
    else if (g.d !== undefined || (g.w !== undefined && keywords.has(g.w))) yield { text, kind: 'k' };
    else yield { text };
    last = m.index + text.length;
  }
  if (last < source.length) yield { text: source.slice(last) };
}

const piece = (text: string, kind: Token['kind']): string =>
  kind === undefined || text === '' ? escapeHtml(text) : `<span class="tok-${kind}">${escapeHtml(text)}</span>`;

/** HTML for a TypeScript source with `<span class="tok-…">` around comments, strings, numbers, keywords. */
export function highlightTs(source: string): string {
  return highlight(source, 'ts');
}

/** The same for GLSL: comments, numbers, keywords and types, `#version` and other directives. */
export function highlightGlsl(source: string): string {
  return highlight(source, 'glsl');
}

export function highlight(source: string, language: Language): string {
  let out = '';
  for (const t of tokens(source, language)) out += piece(t.text, t.kind);
  return out;
}

/**
 * The highlighted source line by line (without the line breaks): a token that spans lines (a
 * block comment, a template string) is closed at the end of each line and opened again on the
 * next, so every line is well-formed HTML of its own. A final line break ends the last line;
 * it does not start an empty one.
 */
export function highlightLines(source: string, language: Language): string[] {
  const lines: Token[][] = [[]];
  for (const t of tokens(source, language)) {
    t.text.split('\n').forEach((part, i) => {
      if (i > 0) lines.push([]);
      if (part !== '') lines[lines.length - 1]!.push({ text: part, kind: t.kind });
    });
  }
  if (lines.length > 1 && lines[lines.length - 1]!.length === 0) lines.pop();
  return lines.map((line) => merged(line).map((t) => piece(t.text, t.kind)).join(''));
}

/** Neighbours of one kind with only spaces between them share one span: `precision highp float`. */
function merged(line: readonly Token[]): Token[] {
  const out: Token[] = [];
  for (const t of line) {
    const prev = out[out.length - 1];
    const gap = out[out.length - 2];
    if (t.kind !== undefined && prev !== undefined && prev.kind === t.kind) {
      out[out.length - 1] = { text: prev.text + t.text, kind: t.kind };
    } else if (t.kind !== undefined && gap?.kind === t.kind && prev?.kind === undefined && /^[ \t]+$/.test(prev!.text)) {
      out.splice(out.length - 2, 2, { text: gap.text + prev!.text + t.text, kind: t.kind });
    } else {
      out.push(t);
    }
  }
  return out;
}

/** The language of a source file by its name: `.ts` TypeScript, `.vert`/`.frag`/`.glsl` GLSL. */
export function languageOf(path: string): Language | undefined {
  if (/\.ts$/.test(path)) return 'ts';
  if (/\.(vert|frag|glsl)$/.test(path)) return 'glsl';
  return undefined;
}
