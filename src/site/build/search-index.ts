// The search index, taken at build time from the built pages themselves: one entry per section
// of a chapter, per figure and exercise, per glossary term and per reference. The entry's text
// leaves out display formulas, the code of the figures and the listings; an inline formula stays
// readable in the snippet, as clean text (math-text.ts), but is not indexed (search-terms.ts drops
// it between its markers).
import { Window } from 'happy-dom';
import { formulaEnd, formulaStart, subEnd, subStart, supEnd, supStart } from '../search-terms.ts';
import { mathText } from './math-text.ts';

export interface SearchEntry {
  /** Link relative to the site root, e.g. 'kapitel/2.html#s-2-3'. */
  readonly url: string;
  /** Where it stands: 'Kapitel 2 · 2.3', 'Glossar', 'Literatur'. */
  readonly where: string;
  /** The section's (or term's) title, e.g. 'Das Vektorprodukt (Crossproduct)'. */
  readonly title: string;
  /** A figure's or exercise's own label, e.g. 'Abbildung 2.9', or ''. */
  readonly label: string;
  readonly text: string;
}

export interface BuiltPage {
  /** Path relative to the site root, e.g. 'kapitel/2.html'. */
  readonly file: string;
  readonly html: string;
}

/** Parts of a page that are not reading text. */
const skipped = 'details.code, pre, script, style, noscript, .demo-body, .fig-nr, .listing-nr, .aufgabe-nr, .secnr, .aufgabe-head, svg';

/** The reading text inside `root` without the parts in `skip` (nor `heading`); whitespace collapsed. */
function readingText(root: Element, skip: string, heading?: Element | null): string {
  let out = '';
  const walk = (node: Node): void => {
    if (node.nodeType === 3) {
      out += node.textContent ?? '';
      return;
    }
    if (node.nodeType !== 1) return;
    const el = node as Element;
    if (el === heading || el.matches(skip)) return;
    if (el.localName === 'math') {
      if (el.getAttribute('display') !== 'block') out += formulaStart + mathText(el).trim() + formulaEnd;
      else out += ' ';
      return;
    }
    const block = /^(p|li|h[1-6]|figcaption|aside|dt|dd|div|section|tr|ol|ul|table|blockquote)$/.test(el.localName);
    if (block) out += ' ';
    for (const child of el.childNodes) walk(child);
    if (block) out += ' ';
  };
  for (const child of root.childNodes) walk(child);
  return out.replace(/\s+/g, ' ').trim();
}

/** The heading's text without its number link. */
function headingText(heading: Element | null): string {
  return heading ? readingText(heading, `${skipped}, .secnr`).replace(new RegExp(`[${formulaStart}${formulaEnd}${supStart}${supEnd}${subStart}${subEnd}]`, 'g'), '') : '';
}

function chapterEntries(doc: Document, file: string, chapterNumber: string): SearchEntry[] {
  const entries: SearchEntry[] = [];
  for (const section of doc.querySelectorAll('section[id][data-nr]')) {
    const nr = section.getAttribute('data-nr')!;
    const where = `Kapitel ${chapterNumber} · ${nr}`;
    const heading = section.querySelector(':scope > h2, :scope > h3, :scope > h4');
    const title = headingText(heading);
    const url = `${file}#${section.id}`;
    // the section's own text: its nested sections, figures and exercises are entries of their own
    const text = readingText(section, `${skipped}, section, figure, aside.aufgabe`, heading);
    if (text) entries.push({ url, where, title, label: '', text });
    for (const figure of section.querySelectorAll('figure[id]')) {
      if (figure.closest('section') !== section) continue;
      const caption = figure.querySelector('figcaption');
      if (!caption) continue;
      const label = (caption.querySelector('.fig-nr, .listing-nr')?.textContent ?? '').trim();
      entries.push({ url: `${file}#${figure.id}`, where, title, label, text: readingText(caption, skipped) });
    }
    for (const aside of section.querySelectorAll('aside.aufgabe[id]')) {
      if (aside.closest('section') !== section) continue;
      const label = (aside.querySelector('.aufgabe-nr')?.textContent ?? 'Aufgabe').trim();
      // only the task: the form and its solution are built in the page, not here
      entries.push({ url: `${file}#${aside.id}`, where, title, label, text: readingText(aside, skipped) });
    }
  }
  return entries;
}

function glossaryEntries(doc: Document, file: string): SearchEntry[] {
  return [...doc.querySelectorAll('dt[id]')].map((dt) => {
    const dd = dt.nextElementSibling;
    return { url: `${file}#${dt.id}`, where: 'Glossar', title: headingText(dt), label: '', text: dd ? readingText(dd, `${skipped}, .refs`) : '' };
  });
}

function referenceEntries(doc: Document, file: string): SearchEntry[] {
  return [...doc.querySelectorAll('li[id]')].map((li) => {
    const heading = li.closest('section')?.querySelector('h2');
    return { url: `${file}#${li.id}`, where: 'Literatur', title: headingText(heading ?? null), label: '', text: readingText(li, skipped) };
  });
}

/** Every entry of the built pages: chapters (kapitel/N.html), glossar.html and literatur.html. */
export function searchEntries(pages: readonly BuiltPage[]): SearchEntry[] {
  const window = new Window();
  const entries: SearchEntry[] = [];
  try {
    for (const page of pages) {
      const doc = new window.DOMParser().parseFromString(page.html, 'text/html') as unknown as Document;
      const chapter = /^kapitel\/(\d+)\.html$/.exec(page.file);
      if (chapter) entries.push(...chapterEntries(doc, page.file, chapter[1]!));
      else if (page.file === 'glossar.html') entries.push(...glossaryEntries(doc, page.file));
      else if (page.file === 'literatur.html') entries.push(...referenceEntries(doc, page.file));
    }
  } finally {
    void window.happyDOM.close();
  }
  return entries;
}
