// The page shell around every page's content: head, header, breadcrumbs, table of contents,
// previous/next links, footer. Links are relative, so dist/ works under any sub-path.
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { chapterById, chapters, extraPages, siteTitle, type ChapterInfo } from '../pages.ts';
import type { ExerciseInfo, TocEntry } from './chapter.ts';
import { bookMain } from './book.ts';
import { correctionsMain } from './corrections.ts';
import { escapeHtml, parseAttributes, SiteBuildError } from './html.ts';
import { renderMath } from './math.ts';
import { pdfOffer } from './pdf-link.ts';
import { letterOf, resolveLinks, type Site } from './site.ts';

/** What the tiny shell file (index.html, kapitel/1.html, …) says about its page. */
export interface Shell {
  readonly pageId: string;
  /** `src` of the one module script, as written in the shell. */
  readonly script: string;
}

export function readShell(html: string, file: string): Shell {
  const body = /<body\b([^>]*)>/.exec(html);
  const pageId = body ? parseAttributes(body[1]!).get('data-page') : undefined;
  if (!pageId) throw new SiteBuildError(file, undefined, 'the page shell needs <body data-page="…">');
  const script = /<script\b[^>]*\btype="module"[^>]*\bsrc="([^"]+)"[^>]*><\/script>/.exec(html)?.[1];
  if (!script) throw new SiteBuildError(file, undefined, 'the page shell needs <script type="module" src="…/src/main.ts">');
  return { pageId, script };
}

/** The complete HTML document of the page at `page` (path relative to the root, e.g. 'kapitel/1.html'). */
export function renderPage(shell: Shell, page: string, site: Site): string {
  const up = page.includes('/') ? '../'.repeat(page.split('/').length - 1) : '';
  const href = (target: string): string => up + target;
  const chapter = chapterById(shell.pageId);
  if (chapter) {
    if (chapter.file !== page) throw new SiteBuildError(page, undefined, `data-page="${chapter.id}" belongs to ${chapter.file}`);
    return chapterPage(chapter, shell, page, site, href);
  }
  const extra = extraPages.find((p) => p.id === shell.pageId);
  if (!extra) throw new SiteBuildError(page, undefined, `unknown data-page="${shell.pageId}" (see src/site/pages.ts)`);
  if (extra.file !== page) throw new SiteBuildError(page, undefined, `data-page="${extra.id}" belongs to ${extra.file}`);
  if (extra.id === 'start') return document({ title: siteTitle, description: startDescription, bodyClass: 'page-start', pageId: 'start', shell, href, main: startMain(site, href) });
  if (extra.id === 'glossar') {
    return document({
      title: `Glossar – ${siteTitle}`, description: 'Die Fachbegriffe aller Kapitel mit kurzer Erklärung und Verweis auf die Textstelle.',
      bodyClass: 'page-glossary', pageId: 'glossar', shell, href,
      crumbs: [{ text: 'Start', href: href('index.html') }, { text: 'Glossar' }],
      main: glossaryMain(site, href),
    });
  }
  if (extra.id === 'korrekturen') {
    return document({
      title: `Korrekturen zum Skript – ${siteTitle}`, description: 'Jede Stelle, an der das Buch bewusst von den Vorlesungsnotizen abweicht: was im Skript steht, was richtig ist und warum.',
      bodyClass: 'page-corrections', pageId: 'korrekturen', shell, href,
      crumbs: [{ text: 'Start', href: href('index.html') }, { text: 'Korrekturen zum Skript' }],
      main: correctionsMain(site),
    });
  }
  if (extra.id === 'demos') {
    // The gallery (src/gallery.ts) fills #gallery at run time: one demo by name, or the list of all.
    return document({
      title: `Demo-Galerie – ${siteTitle}`, description: 'Jede Abbildung des Lehrbuchs einzeln, zum Testen und Einbetten.',
      bodyClass: 'page-gallery', pageId: 'demos', shell, href,
      crumbs: [{ text: 'Start', href: href('index.html') }, { text: 'Demo-Galerie' }],
      main: '<div id="gallery"><h1>Demo-Galerie</h1><p>Jede Abbildung einzeln, z.&nbsp;B. <code>demos.html?demo=ch1/my-first-3d</code>; mit <code>&amp;test</code> im Testmodus.</p></div>',
    });
  }
  if (extra.id === 'literatur') {
    return document({
      title: `Literatur – ${siteTitle}`, description: 'Die Literatur der Vorlesungsnotizen und die Quellen der Ergänzungen dieser Ausgabe.',
      bodyClass: 'page-references', pageId: 'literatur', shell, href,
      crumbs: [{ text: 'Start', href: href('index.html') }, { text: 'Literatur' }],
      main: fragmentMain('src/chapters/literatur.html', page, site),
    });
  }
  if (extra.id === 'buch') {
    // The print edition (book.ts): not linked from the navigation; scripts/pdf.mts prints it.
    return document({
      title: `${siteTitle} – Druckausgabe`, description: 'Das ganze Buch in einem Dokument, zum Drucken und als PDF.',
      bodyClass: 'page-book', pageId: 'buch', shell, href,
      main: bookMain(site, {
        intro: `${startIntro}\n${foreword(href)}`,
        glossary: glossaryMain(site, href),
        corrections: correctionsMain(site),
        literature: fragmentMain('src/chapters/literatur.html', 'literatur.html', site),
      }),
    });
  }
  if (extra.id === 'quelltext') {
    const quelltext = site.quelltext ?? { html: '', labels: new Map<string, string>() };
    return document({
      title: `Quelltext – ${siteTitle}`, description: 'Die Hilfsklassen initShaders, VertexArray, Transform, Vec3, Vec4, Mat3 und Mat4 im vollständigen Quelltext.',
      bodyClass: 'page-source', pageId: 'quelltext', shell, href,
      crumbs: [{ text: 'Start', href: href('index.html') }, { text: 'Quelltext' }],
      main: resolveLinks(quelltext.html, page, quelltext.labels, site, 'src/site/build/quelltext.ts'),
    });
  }
  throw new SiteBuildError(page, undefined, `page "${extra.id}" has no content yet`);
}

/**
 * A page whose content is an HTML fragment under src/ (e.g. the references): its formulas are
 * typeset and its links checked and labelled like a chapter text's; no sections, figures or glossary terms.
 */
function fragmentMain(file: string, page: string, site: Site): string {
  const path = resolve(site.root, file);
  let source: string;
  try {
    source = readFileSync(path, 'utf8');
  } catch {
    throw new SiteBuildError(page, undefined, `its content ${file} does not exist`);
  }
  return resolveLinks(renderMath(source, file).html, page, new Map(), site, file);
}

const startDescription = 'Interaktive Ausgabe der Vorlesung „Mathematische Grundlagen der 3D Graphik“: jede Abbildung ist ein lebendes WebGL-Bild.';

/**
 * Declared in every page, so the policy holds on any static server: scripts only from the site
 * itself (no inline script, no eval); inline styles stay allowed for the style attributes in
 * Temml's MathML.
 */
export const contentSecurityPolicy = [
  "default-src 'self'", "script-src 'self'", "style-src 'self' 'unsafe-inline'", "img-src 'self' data: blob:",
  "font-src 'self' data:", "connect-src 'self'", "worker-src 'self' blob:", "object-src 'none'", "base-uri 'self'", "form-action 'self'",
].join('; ');

interface DocumentParts {
  readonly title: string;
  readonly description: string;
  readonly bodyClass: string;
  readonly pageId: string;
  readonly shell: Shell;
  readonly href: (target: string) => string;
  readonly crumbs?: { text: string; href?: string }[];
  readonly toc?: string;
  readonly main: string;
  readonly after?: string;
}

/**
 * A page with formulas asks for their fonts at once, beside its stylesheet. Found only through the
 * stylesheet, each font arrived after the first layout, and its arrival laid out every formula
 * again: a second style and layout pass of a whole chapter page (traced: bench/RESULTS.md).
 * Vite turns the source paths into the built font files, the ones the stylesheets load. Temml's
 * small font (its primes and script capitals, Temml-Local.css) only where a page has those, so
 * that no preload goes unused.
 */
function mathFontPreloads(main: string): string {
  const preload = (href: string): string => `<link rel="preload" href="${href}" as="font" type="font/woff2" crossorigin>\n`;
  return (main.includes('<math') ? preload('/src/site/fonts/latinmodern-math.woff2') : '')
    + (/\b(tml-prime|mathscr)\b/.test(main) ? preload('/node_modules/temml/dist/Temml.woff2') : '');
}

function document(p: DocumentParts): string {
  const crumbs = p.crumbs
    ? `<nav class="breadcrumbs" aria-label="Brotkrumen"><ol>${p.crumbs
      .map((c) => (c.href ? `<li><a href="${c.href}">${escapeHtml(c.text)}</a></li>` : `<li aria-current="page">${escapeHtml(c.text)}</li>`))
      .join('')}</ol></nav>`
    : '';
  return `<!doctype html>
<html lang="de">
<head>
<meta charset="utf-8">
<meta name="viewport" content="width=device-width, initial-scale=1">
<meta name="color-scheme" content="light dark">
<meta http-equiv="Content-Security-Policy" content="${contentSecurityPolicy}">
<meta name="description" content="${escapeHtml(p.description)}">
<title>${escapeHtml(p.title)}</title>
<link rel="icon" href="${p.href('favicon.svg')}" type="image/svg+xml">
<link rel="icon" href="${p.href('favicon-32.png')}" sizes="32x32" type="image/png">
<link rel="apple-touch-icon" href="${p.href('apple-touch-icon.png')}">
<link rel="manifest" href="${p.href('manifest.webmanifest')}">
${mathFontPreloads(p.main)}<meta name="theme-color" content="#fdfdfb" media="(prefers-color-scheme: light)">
<meta name="theme-color" content="#16181c" media="(prefers-color-scheme: dark)">
</head>
<body data-page="${p.pageId}" class="${p.bodyClass}">
<a class="skip-link" href="#inhalt">Zum Inhalt springen</a>
<header class="site-header">
<a class="site-title" href="${p.href('index.html')}">${escapeHtml(siteTitle)}</a>
<nav class="site-nav" aria-label="Hauptnavigation"><a href="${p.href('index.html')}">Kapitel</a> <a href="${p.href('glossar.html')}">Glossar</a> <a href="${p.href('literatur.html')}">Literatur</a> <a href="${p.href('quelltext.html')}">Quelltext</a></nav>
<button type="button" class="search-open awaits-script" aria-keyshortcuts="/" title="Im ganzen Buch suchen (Taste /)">Suchen</button>
<button type="button" class="theme-toggle awaits-script"><span aria-hidden="true">◐ </span>Auto</button>
</header>
<div class="page${p.toc ? ' has-toc' : ''}">
${crumbs}
${p.toc ?? ''}
<main id="inhalt" tabindex="-1">
${p.main}
</main>
${p.after ?? ''}
</div>
<footer class="site-footer">
<p>Interaktive Ausgabe nach den Vorlesungsnotizen „Mathematische Grundlagen der 3D Graphik“ von E.&nbsp;Gutknecht. Text und Programme dieser Ausgabe sind neu geschrieben; Formeln, Zahlen und Begriffe folgen den Notizen. Wo das Buch von ihnen abweicht, steht unter <a href="${p.href('korrekturen.html')}">Korrekturen zum Skript</a>.</p>
</footer>
<script type="module" src="${p.shell.script}"></script>
</body>
</html>
`;
}

function chapterPage(info: ChapterInfo, shell: Shell, page: string, site: Site, href: (t: string) => string): string {
  const ch = site.chapters.find((c) => c.info.id === info.id);
  if (!ch) throw new SiteBuildError(page, undefined, `the chapter text (src/chapters/${info.id}/text.html, or its folder text/) does not exist`);
  const content = resolveLinks(ch.result.html, page, ch.result.labels, site, ch.text.name);
  const index = site.chapters.indexOf(ch);
  const prev = site.chapters[index - 1];
  const next = site.chapters[index + 1];
  const prevLink = prev
    ? `<a class="prev" rel="prev" href="${href(prev.info.file)}"><span class="dir">Zurück</span> ${prev.info.number} ${escapeHtml(prev.info.title)}</a>`
    : `<a class="prev" rel="prev" href="${href('index.html')}"><span class="dir">Zurück</span> Startseite</a>`;
  const nextLink = next
    ? `<a class="next" rel="next" href="${href(next.info.file)}"><span class="dir">Weiter</span> ${next.info.number} ${escapeHtml(next.info.title)}</a>`
    : `<a class="next" rel="next" href="${href('glossar.html')}"><span class="dir">Weiter</span> Glossar</a>`;
  const toc = `<nav class="toc" aria-labelledby="toc-title"><details class="toc-details"><summary id="toc-title">Inhalt</summary>${tocList(ch.result.toc, ch.result.exercises)}</details></nav>`;
  return document({
    title: `${info.number} ${info.title} – ${siteTitle}`,
    description: info.summary,
    bodyClass: 'page-chapter',
    pageId: info.id,
    shell,
    href,
    crumbs: [{ text: 'Start', href: href('index.html') }, { text: `Kapitel ${info.number}` }],
    toc,
    main: `<header class="chapter-head"><p class="chapter-nr">Kapitel ${info.number}</p><h1>${escapeHtml(info.title)}</h1>${pdfOffer(href, `kapitel-${info.number}`)}</header>
<article class="chapter-text">
${content}
</article>
<nav class="prevnext" aria-label="Kapitel blättern">${prevLink}${nextLink}</nav>`,
  });
}

/** The TOC; a section's link names the exercises in it (data-exercises), which progress.ts marks once solved. */
function tocList(entries: TocEntry[], exercises: readonly ExerciseInfo[]): string {
  if (entries.length === 0) return '';
  return `<ol>${entries
    .map((e) => {
      const names = exercises.filter((x) => x.sectionNr === e.nr).map((x) => x.name);
      const data = names.length > 0 ? ` data-exercises="${names.join(' ')}"` : '';
      return `<li><a href="#${e.id}"${data}><span class="secnr">${e.nr}</span> ${stripLinks(e.titleHtml)}</a>${tocList(e.children, exercises)}</li>`;
    })
    .join('')}</ol>`;
}

/** Headings may contain links or dfns; inside the TOC link they become plain text. */
function stripLinks(html: string): string {
  return html.replace(/<\/?(a|dfn)\b[^>]*>/g, '');
}

/** Title and lead of the start page; the print edition (book.ts) opens with them too. */
const startIntro = `<h1>${escapeHtml(siteTitle)}</h1>
<p class="lead">Wie wird aus ein paar Zahlen ein räumliches Bild auf dem Bildschirm? Dieses Buch erklärt die Mathematik dahinter – Koordinatensysteme, Vektoren, Matrizen, Projektionen und Quaternionen – und zeigt sie an der Arbeit, so wie OpenGL und WebGL sie verwenden.</p>`;

/** Where the book comes from and how it writes: on the start page, and at the front of the print edition. */
function foreword(href: (t: string) => string): string {
  return `<section class="foreword" aria-labelledby="h-vorwort">
<h2 id="h-vorwort">Zu diesem Buch</h2>
<p>Das Buch folgt den Vorlesungsnotizen „Mathematische Grundlagen der 3D Graphik“ von E.&nbsp;Gutknecht: ihren Kapiteln und Abschnitten, ihren Begriffen, Formeln, Zahlen und Gleichungsnummern. Sein Text ist neu geschrieben, und seine Programme sind TypeScript mit WebGL2 statt Java mit JOGL. Wo die Notizen einen Fehler enthalten, sagt es an der Stelle ein Kasten „Erratum“; alle Abweichungen zusammen stehen unter <a href="${href('korrekturen.html')}">Korrekturen zum Skript</a>.</p>
<p>Zahlen schreibt das Buch, wie im Deutschen üblich, mit Dezimalkomma: 3,5. Stehen Zahlen in einer Klammer nebeneinander, etwa die Koordinaten eines Punktes, trennt sie deshalb ein Semikolon: (3,5; 0,5; 2) und (2; −1; 5); zwischen Buchstaben bleibt das Komma, (x₁, x₂, x₃). So schreiben auch die Abbildungen, die Aufgaben und ihre Lösungen. In die Eingabefelder darf man ebenso <kbd>3.5</kbd> tippen, und der Programmcode schreibt <code>3.5</code>, wie es die Programmiersprachen verlangen.</p>
</section>`;
}

function startMain(site: Site, href: (t: string) => string): string {
  const items = chapters.map((info) => {
    const chapter = site.chapters.find((c) => c.info.id === info.id);
    const head = `<span class="nr">${info.number}</span> <span class="title">${escapeHtml(info.title)}</span>`;
    const exercises = chapter?.result.exercises ?? [];
    // the count of exercises; progress.ts adds how many of them the reader has solved
    const progress = exercises.length === 0 ? ''
      : ` <span class="chapter-progress" data-exercises="${exercises.map((x) => x.name).join(' ')}">${exercises.length} Aufgaben</span>`;
    return chapter
      ? `<li><a href="${href(info.file)}">${head}</a>${progress}<p>${escapeHtml(info.summary)}</p></li>`
      : `<li class="pending"><span class="pending-head">${head} <span class="badge">in Vorbereitung</span></span><p>${escapeHtml(info.summary)}</p></li>`;
  });
  return `${startIntro}
<p class="interactive-note"><strong>Zum Anfassen:</strong> Jede Abbildung ist ein lebendes WebGL-Bild. Schieberegler, Schalter, Pfeiltasten und Ziehen mit Maus oder Finger verändern die Szene, und die Matrizen und Zahlen daneben rechnen sofort mit. Unter jeder Abbildung steht der kurze TypeScript-Code, der sie zeichnet. Mit „Link kopieren“ geben Sie eine Abbildung genau so weiter, wie Sie sie eingestellt haben.</p>
<p class="continue-reading" hidden></p>
<p>Vorausgesetzt wird Schulmathematik; alles Weitere wird im Text entwickelt. Zum Lesen genügt ein aktueller Browser mit WebGL2.</p>
${pdfOffer(href)}
${foreword(href)}
<h2>Kapitel</h2>
<ol class="chapter-list">
${items.join('\n')}
</ol>
<p>Die Fachbegriffe aller Kapitel stehen mit kurzer Erklärung im <a href="${href('glossar.html')}">Glossar</a>, die Quellen unter <a href="${href('literatur.html')}">Literatur</a> und die Hilfsklassen der Programme unter <a href="${href('quelltext.html')}">Quelltext</a>.</p>
<section class="remembered" aria-labelledby="h-remembered" hidden>
<h2 id="h-remembered">Auf diesem Gerät gespeichert</h2>
<p>Ihr Browser merkt sich das gewählte Farbschema, die Stelle, an der Sie zuletzt gelesen haben, und welche Aufgaben Sie gelöst haben. Nichts davon verlässt dieses Gerät.</p>
<p><button type="button" class="demo-button forget-all">Alles vergessen</button> <button type="button" class="demo-button reset-exercises" hidden>Nur die gelösten Aufgaben zurücksetzen</button> <span role="status"></span></p>
</section>`;
}

function glossaryMain(site: Site, href: (t: string) => string): string {
  if (site.glossary.length === 0) return '<h1>Glossar</h1>\n<p>Noch keine Begriffe.</p>';
  const letters = [...new Set(site.glossary.map((g) => letterOf(g.term)))];
  const groups = letters.map((letter) => {
    const items = site.glossary.filter((g) => letterOf(g.term) === letter).map((g) => {
      const refs = g.refs.map((r) => {
        const where = r.sectionNr ? `Abschnitt ${r.sectionNr}` : `Kapitel ${r.chapter.number}`;
        return `<a href="${href(r.chapter.file)}#${r.id}">${where}</a>`;
      });
      const definition = renderMath(escapeHtml(g.definition), `glossary entry "${g.term}"`).html;
      return `<dt id="${g.id}">${escapeHtml(g.term)}</dt>\n<dd><p>${definition}</p><p class="refs">Erklärt in ${refs.join(', ')}</p></dd>`;
    });
    return `<section class="letter" id="buchstabe-${letter === '#' ? 'ziffern' : letter.toLowerCase()}" aria-labelledby="h-${letter === '#' ? 'ziffern' : letter.toLowerCase()}"><h2 id="h-${letter === '#' ? 'ziffern' : letter.toLowerCase()}">${letter}</h2>\n<dl>\n${items.join('\n')}\n</dl></section>`;
  });
  const jump = letters.map((l) => `<a href="#buchstabe-${l === '#' ? 'ziffern' : l.toLowerCase()}">${l}</a>`).join(' ');
  return `<h1>Glossar</h1>
<p class="lead">Die Fachbegriffe des Buches, jeder mit einer kurzen Erklärung. Jeder Verweis führt an die Stelle im Text, an der der Begriff eingeführt wird.</p>
<nav class="letters" aria-label="Buchstaben">${jump}</nav>
${groups.join('\n')}`;
}
