// The whole site as the build sees it: which chapters have a text, their processed content, the
// glossary collected from all of them, and the link check between pages.
import { existsSync, readFileSync } from 'node:fs';
import { posix, resolve } from 'node:path';
import { chapters, type ChapterInfo } from '../pages.ts';
import { chapterTextPaths, readChapterText, type ChapterText } from './chapter-text.ts';
import { processChapter, type ChapterResult } from './chapter.ts';
import type { DemoAspects } from './headers.ts';
import { escapeHtml, formatAttributes, parseAttributes, SiteBuildError, slugify } from './html.ts';
import { quelltextPage, type QuelltextPage } from './quelltext.ts';

export interface SiteChapter {
  readonly info: ChapterInfo;
  /** The text as written: `text.html`, or the parts of `text/` (chapter-text.ts). */
  readonly text: ChapterText;
  readonly result: ChapterResult;
}

export interface GlossaryRef {
  readonly chapter: ChapterInfo;
  readonly id: string;
  readonly sectionNr: string | undefined;
}

export interface GlossaryEntry {
  readonly term: string;
  /** Anchor on the glossary page, e.g. 'g-viewport'. */
  readonly id: string;
  /** Definition as written in data-def (may contain `$…$`). */
  readonly definition: string;
  readonly refs: GlossaryRef[];
}

export interface Site {
  readonly root: string;
  /** Chapters whose text exists, in order. */
  readonly chapters: SiteChapter[];
  readonly glossary: GlossaryEntry[];
  /** Does a file exist at this path relative to the site root? */
  readonly fileExists: (path: string) => boolean;
  /** The Quelltext page (quelltext.ts): its content and anchors, which chapter links are checked against. */
  readonly quelltext?: QuelltextPage;
}

export interface SiteOptions {
  readonly root: string;
  readonly missingDemo: 'omit' | 'placeholder' | 'error';
  readonly warn: (message: string) => void;
  /** The aspect of each demo's picture, from its module's header (headers.ts `loadDemoAspects`). */
  readonly demoAspects: DemoAspects;
}

/** Read and process every chapter text; collect the glossary. */
export function loadSite(opts: SiteOptions): Site {
  const { root } = opts;
  const fileExists = (path: string): boolean => existsSync(resolve(root, path));
  const projectFile = (path: string): string | undefined => {
    const full = resolve(root, path);
    return existsSync(full) ? readFileSync(full, 'utf8') : undefined;
  };
  // Built at the first signature mark of a chapter (its anchors are the marks' targets), or at the end.
  let quelltext: QuelltextPage | undefined;
  const quelltextOnce = (): QuelltextPage => (quelltext ??= quelltextPage(projectFile));
  const loaded: SiteChapter[] = [];
  for (const info of chapters) {
    const text = readChapterText(root, info.id);
    if (!text) {
      const { file, folder } = chapterTextPaths(info.id);
      if (fileExists(info.file)) throw new SiteBuildError(info.file, undefined, `the chapter text (${file}, or ${folder} one file per section) does not exist`);
      continue;
    }
    if (!fileExists(info.file)) throw new SiteBuildError(text.name, undefined, `the page shell ${info.file} does not exist`);
    const result = processChapter(text.source, {
      file: text.name,
      locate: text.locate,
      chapterNumber: info.number,
      missingDemo: opts.missingDemo,
      warn: opts.warn,
      demoSource: (demo) => demoFile(root, demo),
      listingSource: projectFile,
      demoAspect: (demo) => opts.demoAspects.get(demo),
      sourceAnchor: (name) => quelltextOnce().members.get(name),
    });
    loaded.push({ info, text, result });
  }
  return { root, chapters: loaded, glossary: collectGlossary(loaded), fileExists, quelltext: quelltextOnce() };
}

function demoFile(root: string, demo: string): string | undefined {
  const path = resolve(root, `src/chapters/${demo}.demo.ts`);
  return existsSync(path) ? readFileSync(path, 'utf8') : undefined;
}

const collator = new Intl.Collator('de', { sensitivity: 'base', numeric: true });

function collectGlossary(loaded: SiteChapter[]): GlossaryEntry[] {
  const byKey = new Map<string, { term: string; definition: string | undefined; refs: GlossaryRef[]; written: string[] }>();
  for (const ch of loaded) {
    for (const use of ch.result.terms) {
      const key = slugify(use.term);
      const entry = byKey.get(key) ?? { term: use.term, definition: undefined, refs: [], written: [] };
      entry.definition ??= use.definition;
      entry.refs.push({ chapter: ch.info, id: use.id, sectionNr: use.sectionNr });
      entry.written.push(use.written);
      byKey.set(key, entry);
    }
  }
  const entries: GlossaryEntry[] = [];
  for (const [key, e] of byKey) {
    if (e.definition === undefined) {
      throw new SiteBuildError(e.written.join(', '), undefined, `glossary term "${e.term}" has no data-def anywhere`);
    }
    entries.push({ term: e.term, id: `g-${key}`, definition: e.definition, refs: e.refs });
  }
  return entries.sort((a, b) => collator.compare(a.term, b.term));
}

/** First letter group of a glossary term: 'Ä…' -> 'A', digits -> '#'. */
export function letterOf(term: string): string {
  const ch = term.normalize('NFKD').charAt(0).toUpperCase();
  return /[A-Z]/.test(ch) ? ch : '#';
}

/**
 * Check every link of a page's content and give empty links their label:
 * `<a href="#eq-1-2"></a>` becomes `(1.2)`, `#fig-…` becomes `Abbildung 1.3`, `#s-1-3`
 * `Abschnitt 1.3`, a glossary link the term. A link to a missing id or page throws.
 */
export function resolveLinks(html: string, page: string, ownLabels: Map<string, string>, site: Site, file: string): string {
  const pageDir = posix.dirname(page);
  return html.replace(/<a\b((?:[^>"']|"[^"]*"|'[^']*')*)>([\s\S]*?)<\/a>/g, (whole, attrText: string, inner: string) => {
    const attrs = parseAttributes(attrText);
    const href = attrs.get('href');
    if (href === undefined) return whole;
    const label = linkLabel(href, pageDir, ownLabels, site, file);
    if (/^https?:\/\//.test(href)) {
      attrs.set('rel', 'noopener');
      return `<a${formatAttributes(attrs)}>${inner}</a>`;
    }
    if (inner.trim() !== '') return whole;
    if (label === '') throw new SiteBuildError(file, undefined, `the empty link to ${href} has no automatic label; write its text`);
    return `<a${attrText}>${escapeHtml(label)}</a>`;
  });
}

function linkLabel(href: string, pageDir: string, ownLabels: Map<string, string>, site: Site, file: string): string {
  if (/^(https?:|mailto:)/.test(href)) return '';
  const [pathPart = '', hash] = href.split('#', 2) as [string, string | undefined];
  if (pathPart === '') {
    const label = hash === undefined ? undefined : ownLabels.get(hash);
    if (label === undefined) throw new SiteBuildError(file, undefined, `link ${href}: no element with id "${hash}" on this page`);
    return label;
  }
  const target = posix.normalize(posix.join(pageDir, pathPart.split('?')[0]!));
  const chapter = site.chapters.find((c) => c.info.file === target);
  if (chapter) {
    if (hash === undefined) return `Kapitel ${chapter.info.number}`;
    const label = chapter.result.labels.get(hash);
    if (label === undefined) throw new SiteBuildError(file, undefined, `link ${href}: chapter ${chapter.info.number} has no id "${hash}"`);
    return label;
  }
  if (target === 'glossar.html') {
    if (hash === undefined) return 'Glossar';
    const entry = site.glossary.find((g) => g.id === hash);
    if (!entry) throw new SiteBuildError(file, undefined, `link ${href}: the glossary has no entry "${hash}"`);
    return entry.term;
  }
  if (target === 'quelltext.html' && site.quelltext) {
    if (hash === undefined) return 'Quelltext';
    const label = site.quelltext.labels.get(hash);
    if (label === undefined) throw new SiteBuildError(file, undefined, `link ${href}: the Quelltext page has no anchor "${hash}"`);
    return label;
  }
  // files of public/ are served at the root (public/shaders/x.frag as shaders/x.frag)
  if (target.startsWith('..') || !(site.fileExists(target) || site.fileExists(`public/${target}`))) {
    throw new SiteBuildError(file, undefined, `link ${href}: ${target} is not a page of the site (yet)`);
  }
  return '';
}
