// The page "Korrekturen zum Skript" (korrekturen.html): every place where the book deliberately
// differs from the lecture notes, chapter by chapter, taken from the marks in the chapter texts
// (correction-marks.ts): the section, what the notes have, what is right and why, and a link to
// the place. A lecturer corrects a printed copy of the notes with it.
import { posix } from 'node:path';
import type { CorrectionMark } from './correction-marks.ts';
import type { TocEntry } from './chapter.ts';
import { escapeHtml } from './html.ts';
import { renderMath } from './math.ts';
import { resolveLinks, type Site, type SiteChapter } from './site.ts';

/** The page's file at the site root. */
export const correctionsPage = 'korrekturen.html';

/** One line of the page: a mark with the chapter it stands in. */
export interface CorrectionEntry {
  readonly chapter: SiteChapter;
  readonly mark: CorrectionMark;
  /** The entry's anchor on the page: 'k-' and the mark's id. */
  readonly anchor: string;
  /** The link to the place, relative to the site root: 'kapitel/1.html#erratum-glviewport'. */
  readonly href: string;
}

/** Every correction of the book, in the order of the chapters and, within a chapter, of the text. */
export function correctionEntries(site: Site): CorrectionEntry[] {
  return site.chapters.flatMap((chapter) => chapter.result.corrections.map((mark) => ({
    chapter, mark, anchor: `k-${mark.id}`, href: `${chapter.info.file}#${mark.id}`,
  })));
}

/** The content of korrekturen.html's <main>. */
export function correctionsMain(site: Site): string {
  const entries = correctionEntries(site);
  const boxes = entries.filter((e) => e.mark.kind === 'erratum').length;
  const chapters = site.chapters.filter((ch) => ch.result.corrections.length > 0);
  const jump = chapters.map((ch) => `<a href="#korrekturen-kapitel-${ch.info.number}">Kapitel ${ch.info.number}</a>`).join(' ');
  const sections = chapters.map((ch) => {
    const items = entries.filter((e) => e.chapter === ch).map((e) => entryHtml(e));
    const id = `korrekturen-kapitel-${ch.info.number}`;
    return `<section class="corrections-chapter" aria-labelledby="${id}"><h2 id="${id}">Kapitel ${ch.info.number}: ${escapeHtml(ch.info.title)}</h2>
<ol class="corrections">
${items.join('\n')}
</ol></section>`;
  });
  const html = `<h1>Korrekturen zum Skript</h1>
<p class="lead">Dieses Buch folgt den Vorlesungsnotizen „Mathematische Grundlagen der 3D Graphik“ von E.&nbsp;Gutknecht. Wo es bewusst von ihnen abweicht, weil dort ein Fehler steht, ist die Stelle hier verzeichnet: was im Skript steht, was richtig ist und warum, mit einem Verweis auf die Stelle im Buch. So lässt sich ein gedrucktes Skript von Hand berichtigen.</p>
<p>${entries.length} Stellen, ${boxes} davon im Text als Kasten „Erratum“ erklärt; die übrigen, Druckfehler und kleinere Abweichungen, stehen nur hier.</p>
<nav class="letters" aria-label="Kapitel">${jump}</nav>
${sections.join('\n')}`;
  return resolveLinks(html, correctionsPage, new Map(chapters.map((ch) => [`korrekturen-kapitel-${ch.info.number}`, ''])), site, 'src/site/build/corrections.ts');
}

function entryHtml(e: CorrectionEntry): string {
  const { mark, chapter } = e;
  const title = mark.sectionNr === undefined
    ? 'Einleitung des Kapitels'
    : `Abschnitt ${mark.sectionNr} ${sectionTitle(chapter.result.toc, mark.sectionNr)}`;
  // plain text with `$…$` formulas and `…` code, as in the data attributes
  const math = (text: string): string => renderMath(escapeHtml(text).replace(/`([^`]+)`/g, '<code>$1</code>'), `${mark.id} in ${chapter.text.name}`).html;
  const why = mark.kind === 'erratum' ? boxText(chapter, mark.id) : `<p>${math(mark.why ?? '')}</p>`;
  return `<li id="${e.anchor}" class="correction correction-${mark.kind}">
<p class="correction-where"><a href="${e.href}">${title}</a>${mark.kind === 'erratum' ? ' <span class="correction-kind">Erratum</span>' : ''}</p>
<dl class="correction-compare"><dt>Im Skript</dt><dd>${math(mark.notes)}</dd><dt>Richtig</dt><dd>${math(mark.fix)}</dd></dl>
<div class="correction-why">${why}</div>
</li>`;
}

/** The title of section `nr` in a chapter's TOC, as plain HTML without links. */
function sectionTitle(toc: readonly TocEntry[], nr: string): string {
  for (const entry of toc) {
    if (entry.nr === nr) return entry.titleHtml.replace(/<\/?(a|dfn)\b[^>]*>/g, '');
    const inner = sectionTitle(entry.children, nr);
    if (inner !== '') return inner;
  }
  return '';
}

/**
 * The text of the Erratum box `id` as the chapter page shows it, its links rewritten for a page at
 * the root (`#eq-2-17` -> `kapitel/2.html#eq-2-17`, `../literatur.html` -> `literatur.html`) and
 * without ids, which belong to the chapter page.
 */
function boxText(chapter: SiteChapter, id: string): string {
  const box = new RegExp(`<aside\\b[^>]*\\sid="${id}"[^>]*>([\\s\\S]*?)</aside>`).exec(chapter.result.html);
  if (!box) throw new Error(`${chapter.text.name}: the Erratum box ${id} is recorded but not in the page`);
  const dir = posix.dirname(chapter.info.file);
  return box[1]!.trim()
    .replace(/\sid="[^"]*"/g, '')
    .replace(/(<a\b[^>]*?\shref=")([^"]*)"/g, (whole, head: string, href: string) => {
      if (/^(https?:|mailto:)/.test(href)) return whole;
      const target = href.startsWith('#') ? `${chapter.info.file}${href}` : posix.normalize(posix.join(dir, href));
      return `${head}${target}"`;
    });
}
