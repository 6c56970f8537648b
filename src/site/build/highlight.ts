// A small build-time highlighter for the TypeScript shown in a figure's Code disclosure.
// It only marks comments, strings, numbers and keywords; everything else is escaped text.
import { escapeHtml } from './html.ts';

const keywords = new Set([
  'as', 'async', 'await', 'break', 'case', 'catch', 'class', 'const', 'continue', 'default', 'do',
  'else', 'export', 'extends', 'false', 'finally', 'for', 'from', 'function', 'if', 'implements',
  'import', 'in', 'instanceof', 'interface', 'let', 'new', 'null', 'of', 'private', 'public',
  'readonly', 'return', 'static', 'switch', 'this', 'throw', 'true', 'try', 'type', 'typeof',
  'undefined', 'void', 'while',
]);

const tokenRe = /(\/\/[^\n]*|\/\*[\s\S]*?\*\/)|('(?:\\.|[^'\\\n])*'|"(?:\\.|[^"\\\n])*"|`(?:\\.|[^`\\])*`)|\b(\d+(?:\.\d+)?(?:e[+-]?\d+)?)\b|([A-Za-z_$][\w$]*)/g;

/** HTML for a TypeScript source with `<span class="tok-…">` around comments, strings, numbers, keywords. */
export function highlightTs(source: string): string {
  let out = '';
  let last = 0;
  for (const m of source.matchAll(tokenRe)) {
    out += escapeHtml(source.slice(last, m.index));
    const [text, comment, string, number, word] = m;
    if (comment !== undefined) out += `<span class="tok-c">${escapeHtml(comment)}</span>`;
    else if (string !== undefined) out += `<span class="tok-s">${escapeHtml(string)}</span>`;
    else if (number !== undefined) out += `<span class="tok-n">${number}</span>`;
    else if (word !== undefined && keywords.has(word)) out += `<span class="tok-k">${word}</span>`;
    else out += escapeHtml(text);
    last = m.index + text.length;
  }
  return out + escapeHtml(source.slice(last));
}
