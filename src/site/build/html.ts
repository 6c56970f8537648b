// Small helpers for the build-time HTML assembly. The chapter texts are our own, well-formed HTML,
// so a few precise regular expressions suffice; anything they do not understand is an error.

/** Escape text for use in HTML content and in double-quoted attribute values. */
export function escapeHtml(text: string): string {
  return text.replace(/&/g, '&amp;').replace(/</g, '&lt;').replace(/>/g, '&gt;').replace(/"/g, '&quot;');
}

/** Decode the few entities that may appear in formulas and attribute values. */
export function decodeEntities(text: string): string {
  return text
    .replace(/&lt;/g, '<').replace(/&gt;/g, '>').replace(/&quot;/g, '"').replace(/&#39;/g, "'")
    .replace(/&nbsp;/g, '\u00a0').replace(/&amp;/g, '&');
}

/** The attributes of one start tag's attribute text, e.g. ` id="a" class='b c' hidden`. */
export function parseAttributes(text: string): Map<string, string> {
  const attrs = new Map<string, string>();
  const re = /([^\s=/"'>]+)(?:\s*=\s*(?:"([^"]*)"|'([^']*)'|([^\s"'>]+)))?/g;
  for (const m of text.matchAll(re)) {
    attrs.set(m[1]!.toLowerCase(), decodeEntities(m[2] ?? m[3] ?? m[4] ?? ''));
  }
  return attrs;
}

/** Attribute text for a start tag, with a leading space per attribute. */
export function formatAttributes(attrs: Map<string, string>): string {
  let out = '';
  for (const [name, value] of attrs) out += value === '' && name === 'hidden' ? ` ${name}` : ` ${name}="${escapeHtml(value)}"`;
  return out;
}

/** Remove tags, leaving text (for TOC titles in attributes, glossary sorting, ...). */
export function stripTags(html: string): string {
  return decodeEntities(html.replace(/<[^>]*>/g, '')).replace(/\s+/g, ' ').trim();
}

/** A URL- and id-safe slug: 'Model-Matrix' -> 'model-matrix', 'Würfel' -> 'wuerfel'. */
export function slugify(text: string): string {
  return text
    .toLowerCase()
    .replace(/ä/g, 'ae').replace(/ö/g, 'oe').replace(/ü/g, 'ue').replace(/ß/g, 'ss')
    .normalize('NFKD').replace(/[\u0300-\u036f]/g, '')
    .replace(/[^a-z0-9]+/g, '-').replace(/^-+|-+$/g, '');
}

/** 1-based line number of an offset in a text. */
export function lineOf(text: string, offset: number): number {
  let line = 1;
  for (let i = 0; i < offset && i < text.length; i++) if (text.charCodeAt(i) === 10) line++;
  return line;
}

/** An error of a page source, naming the file and line. */
export class SiteBuildError extends Error {
  readonly file: string;
  readonly line: number | undefined;
  /** The message without its place. */
  readonly reason: string;
  constructor(file: string, line: number | undefined, reason: string) {
    super(`${file}${line === undefined ? '' : `:${line}`}: ${reason}`);
    this.name = 'SiteBuildError';
    this.file = file;
    this.line = line;
    this.reason = reason;
  }
}
