// The print edition: buch.html holds the whole book in one document (the start text, the eight
// chapters, glossary and literature), so that `npm run pdf` (scripts/pdf.mts) prints it as one
// PDF whose section numbers, equation numbers and cross-references are links inside the PDF;
// after the chapters, the glossary, the literature and the corrections of the notes.
// Links between the pages of the site become links to the same ids in this one page; an id that a
// later part repeats gets that part's prefix (uniqueIds), and a link to an id the book lacks fails the build.
import { posix } from 'node:path';
import { escapeHtml, parseAttributes, SiteBuildError } from './html.ts';
import type { TocEntry } from './chapter.ts';
import { resolveLinks, type Site } from './site.ts';

/** The file of the print edition at the site root, and the PDF printed from it. */
export const bookPage = 'buch.html';
export const bookPdf = 'mathe-3d-grafik.pdf';

/** The parts the page shell renders (shell.ts), each with links as on its own page at the root. */
export interface BookParts {
  /** Title and lead of the start page. */
  readonly intro: string;
  /** The glossary's content, as on glossar.html. */
  readonly glossary: string;
  /** The literature's content, as on literatur.html. */
  readonly literature: string;
  /** The corrections of the notes, as on korrekturen.html. */
  readonly corrections: string;
}

/** Where each page of the site stands in the book: its id there. */
function partIds(site: Site): Map<string, string> {
  const ids = new Map<string, string>([['index.html', 'buch-start'], ['glossar.html', 'glossar'], ['literatur.html', 'literatur'], ['korrekturen.html', 'korrekturen']]);
  for (const ch of site.chapters) ids.set(ch.info.file, `kapitel-${ch.info.number}`);
  return ids;
}

/** A page of the site as a part of the book: its content, with links as on that page. */
interface Part {
  /** The page it comes from, e.g. 'kapitel/2.html'. */
  readonly from: string;
  readonly html: string;
}

/** The content of buch.html's <main>. */
export function bookMain(site: Site, parts: BookParts): string {
  const ids = partIds(site);
  const pieces: Part[] = [];
  pieces.push({ from: 'index.html', html: `<section class="book-part book-front" id="buch-start">
${parts.intro}
<p class="book-note">Dies ist die Druckausgabe der interaktiven Ausgabe. Jede Abbildung zeigt ihr Bild im Anfangszustand mit den Werten, die daneben angezeigt werden; Abschnitts-, Gleichungs- und Abbildungsnummern und die Verweise im Text sind Links innerhalb dieses Dokuments. In der Web-Ausgabe lassen sich alle Abbildungen bewegen und verändern.</p>
<h2 id="buch-inhalt">Inhalt</h2>
${bookToc(site)}
</section>` });
  for (const ch of site.chapters) {
    const content = resolveLinks(ch.result.html, ch.info.file, ch.result.labels, site, ch.text.name);
    pieces.push({ from: ch.info.file, html: `<section class="book-part book-chapter" id="kapitel-${ch.info.number}">
<header class="chapter-head"><h1><span class="chapter-nr">Kapitel ${ch.info.number}</span> ${escapeHtml(ch.info.title)}</h1></header>
<article class="chapter-text">
${content}
</article>
</section>` });
  }
  pieces.push({ from: 'glossar.html', html: `<section class="book-part page-glossary" id="glossar">\n${parts.glossary}\n</section>` });
  pieces.push({ from: 'literatur.html', html: `<section class="book-part page-references" id="literatur">\n${parts.literature}\n</section>` });
  pieces.push({ from: 'korrekturen.html', html: `<section class="book-part page-corrections" id="korrekturen">\n${parts.corrections}\n</section>` });
  const renames = uniqueIds(pieces, ids);
  const html = pieces.map((p) => bookLinks(renameIds(p.html, renames.get(p.from)), p.from, ids, renames)).join('\n')
    // a listing closed on its page prints open, so the links to its lines have their target
    .replace(/<details class="listings"(?![^>]*\sopen)/g, '<details class="listings" open');
  checkIds(html);
  return html;
}

/** The ids of one part's HTML, in order. */
function idsOf(html: string): string[] {
  return [...html.matchAll(/<[a-zA-Z][^>]*?\sid="([^"]*)"/g)].map((m) => m[1]!);
}

/**
 * Ids are unique on each page, not across the book: a glossary term marked again in a later
 * chapter has the same id there (`term-viewport`), and so may a figure or an exercise shown in
 * two chapters. The first part keeps such an id; each later part gets it with its own prefix
 * (`kapitel-6-term-viewport`), and the links to it are rewritten with it.
 */
function uniqueIds(parts: readonly Part[], partIds: ReadonlyMap<string, string>): Map<string, Map<string, string>> {
  const taken = new Set<string>(['inhalt']);      // <main id="inhalt"> of the page shell
  const renames = new Map<string, Map<string, string>>();
  for (const part of parts) {
    const own = new Map<string, string>();
    for (const id of new Set(idsOf(part.html))) {
      if (!taken.has(id)) continue;
      let renamed = `${partIds.get(part.from)}-${id}`;
      for (let k = 2; taken.has(renamed); k++) renamed = `${partIds.get(part.from)}-${id}-${k}`;
      own.set(id, renamed);
    }
    for (const id of idsOf(part.html)) taken.add(own.get(id) ?? id);
    for (const id of own.values()) taken.add(id);
    renames.set(part.from, own);
  }
  return renames;
}

/** The part's ids, and the attributes naming ids of the same part (aria-labelledby, for, …), renamed. */
function renameIds(html: string, renames: ReadonlyMap<string, string> | undefined): string {
  if (!renames || renames.size === 0) return html;
  return html.replace(/(<[a-zA-Z][^>]*?\s(id|for|headers|aria-labelledby|aria-describedby|aria-controls|aria-owns)=")([^"]*)"/g,
    (_whole, head: string, name: string, value: string) => {
      const renamed = name === 'id' ? (renames.get(value) ?? value) : value.split(/\s+/).map((v) => renames.get(v) ?? v).join(' ');
      return `${head}${renamed}"`;
    });
}

/** The table of contents of the book: chapters and their sections, each a link inside the document. */
function bookToc(site: Site): string {
  const list = (entries: readonly TocEntry[]): string => entries.length === 0 ? '' : `<ol>${entries
    .map((e) => `<li><a href="#${e.id}"><span class="secnr">${e.nr}</span> ${e.titleHtml.replace(/<\/?(a|dfn)\b[^>]*>/g, '')}</a></li>`)
    .join('')}</ol>`;
  const chapters = site.chapters.map((ch) => `<li><a class="book-toc-chapter" href="#kapitel-${ch.info.number}"><span class="nr">${ch.info.number}</span> ${escapeHtml(ch.info.title)}</a>${list(ch.result.toc)}</li>`);
  return `<ol class="book-toc">
${chapters.join('\n')}
<li><a class="book-toc-chapter" href="#glossar">Glossar</a></li>
<li><a class="book-toc-chapter" href="#literatur">Literatur</a></li>
<li><a class="book-toc-chapter" href="#korrekturen">Korrekturen zum Skript</a></li>
</ol>`;
}

/**
 * The links of a part, written for the page `from` (e.g. 'kapitel/2.html'), as links of the
 * book: a link into a page of the book goes to its id here (`2.html#eq-2-6` -> `#eq-2-6`,
 * `../glossar.html` -> `#glossar`), renamed where that part's id was (uniqueIds); a link to a
 * page that is not in the book (Quelltext, gallery, shader files) keeps its text and loses its
 * address, since in the PDF it would point at the server the PDF was printed from. External links stay.
 */
export function bookLinks(html: string, from: string, partIds: ReadonlyMap<string, string>,
  renames: ReadonlyMap<string, ReadonlyMap<string, string>> = new Map()): string {
  const dir = posix.dirname(from);
  return html.replace(/<a\b((?:[^>"']|"[^"]*"|'[^']*')*)>([\s\S]*?)<\/a>/g, (whole, attrText: string, inner: string) => {
    const href = parseAttributes(attrText).get('href');
    if (href === undefined || /^(https?:|mailto:)/.test(href)) return whole;
    const [path = '', hash] = href.split('#', 2) as [string, string | undefined];
    const target = path === '' ? from : posix.normalize(posix.join(dir, path.split('?')[0]!));
    const part = partIds.get(target);
    if (part === undefined) return `<span class="book-offsite">${inner}</span>`;
    const id = hash === undefined ? part : (renames.get(target)?.get(hash) ?? hash);
    return `<a${attrText.replace(/\bhref="[^"]*"/, `href="#${escapeHtml(id)}"`)}>${inner}</a>`;
  });
}

/** Every id of the book once, and every link inside it to an id that exists; else the build fails. */
export function checkIds(html: string): void {
  const seen = new Set<string>(['inhalt']);      // <main id="inhalt"> of the page shell
  const twice = new Set<string>();
  for (const m of html.matchAll(/<[a-zA-Z][^>]*?\sid="([^"]*)"/g)) {
    const id = m[1]!;
    if (seen.has(id)) twice.add(id);
    seen.add(id);
  }
  if (twice.size > 0) throw new SiteBuildError(bookPage, undefined, `ids used more than once in the book: ${[...twice].join(', ')}`);
  const missing = new Set<string>();
  for (const m of html.matchAll(/<a\b[^>]*?\shref="#([^"]*)"/g)) if (!seen.has(m[1]!)) missing.add(m[1]!);
  if (missing.size > 0) throw new SiteBuildError(bookPage, undefined, `links to ids the book does not have: ${[...missing].join(', ')}`);
}
