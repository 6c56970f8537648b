// One chapter text (src/chapters/<id>/text.html, or its parts text/*.html joined by
// chapter-text.ts) becomes page content: numbered section headings, a table of contents, glossary
// terms with ids, numbered figures with their Code disclosure, and typeset formulas. The format is
// documented in src/site/README.md.
import type { Place } from './chapter-text.ts';
import { correctionMarkerPattern, readCorrectionMark, type CorrectionMark } from './correction-marks.ts';
import { highlightTs, languageOf } from './highlight.ts';
import { decodeEntities, escapeHtml, formatAttributes, lineOf, parseAttributes, SiteBuildError, slugify, stripTags } from './html.ts';
import { lineCount, listingCode, parseMarks, servedPath } from './listing.ts';
import { renderMath, type Equation, type MathResult } from './math.ts';

export interface TocEntry {
  readonly nr: string;
  readonly id: string;
  /** Heading content as HTML (may contain typeset math). */
  readonly titleHtml: string;
  readonly children: TocEntry[];
}

export interface TermUse {
  /** The term as it appears in the glossary, e.g. 'Viewport'. */
  readonly term: string;
  /** Short definition (may contain `$…$`), or undefined if this use gives none. */
  readonly definition: string | undefined;
  /** Anchor id in the chapter page, e.g. 'term-viewport'. */
  readonly id: string;
  /** Number of the section the term is explained in, e.g. '1.7'. */
  readonly sectionNr: string | undefined;
  /** Where the `<dfn>` is written, e.g. 'src/chapters/ch1/text/07-die-rendering-pipeline.html:12'. */
  readonly written: string;
}

export interface FigureInfo {
  readonly id: string;
  readonly demo: string;
  /** 'Abbildung 1.3'. */
  readonly label: string;
}

export interface ExerciseInfo {
  /** The aside's id, e.g. 'aufgabe-cheops'. */
  readonly id: string;
  /** Its exercise, e.g. 'ch2/cheops' (src/chapters/ch2/exercises.ts). */
  readonly name: string;
  /** 'Aufgabe 2.1'. */
  readonly label: string;
  /** The innermost section it stands in, e.g. '2.2.2'. */
  readonly sectionNr: string | undefined;
}

export interface ListingInfo {
  /** The figure's id, e.g. 'listing-fshader1'; line n is `<id>-n`. */
  readonly id: string;
  /** The file shown, e.g. 'public/shaders/fShader1.frag'. */
  readonly file: string;
  /** 'Listing 1.3'. */
  readonly label: string;
  /** The marked lines, ascending. */
  readonly marks: number[];
  readonly lines: number;
}

export interface SignatureMark {
  /** The member it names, e.g. 'Transform.rotateM', 'Vec3.constructor', 'Vec3.x', 'initShaders'. */
  readonly name: string;
  /** 'signature': the text writes the member's parameters (`rotateM(gl, angleDeg, x, y, z)`); 'call': a call of it (`rotateM(gl, phi, 0, 0, 1)`). */
  readonly kind: 'signature' | 'call';
  /** The code as the reader sees it (entities decoded). */
  readonly text: string;
  /** Where it is written, e.g. 'src/chapters/ch1/text/08-jogl-programme.html:79'. */
  readonly written: string;
}

export interface ChapterResult {
  readonly html: string;
  readonly toc: TocEntry[];
  readonly terms: TermUse[];
  readonly figures: FigureInfo[];
  readonly exercises: ExerciseInfo[];
  readonly listings: ListingInfo[];
  /** The signatures and calls of our classes the text marks (`<code data-signature="…">`). */
  readonly signatures: SignatureMark[];
  readonly equations: Equation[];
  /** The Erratum boxes and misprint markers, in order (correction-marks.ts). */
  readonly corrections: CorrectionMark[];
  /** Figures left out because their demo module does not exist yet (production build). */
  readonly omitted: { id: string; demo: string }[];
  /** Every id in the page content, with the text an empty link to it is given. */
  readonly labels: Map<string, string>;
}

export interface ChapterOptions {
  /** Path of the text for messages, e.g. 'src/chapters/ch1/text.html' (or its folder 'src/chapters/ch1/text/'). */
  readonly file: string;
  /** Where line `line` of the source is written, when it is joined from part files (chapter-text.ts); by default that line of `file`. */
  readonly locate?: (line: number) => Place;
  readonly chapterNumber: number;
  /** Source of a demo module by name ('ch1/my-first-3d'), or undefined if the file does not exist. */
  readonly demoSource: (demo: string) => string | undefined;
  /** Width : height of the demo's picture, from its module's header (headers.ts); its place is kept free until it mounts. */
  readonly demoAspect?: (demo: string) => number | undefined;
  /** Text of a file of the project by its path from the root ('public/shaders/fShader1.frag'), or undefined if it does not exist. */
  readonly listingSource?: (path: string) => string | undefined;
  /** The Quelltext page's anchor of a member by its mark's name ('Transform.rotateM'), or undefined if it has none. */
  readonly sourceAnchor?: (name: string) => string | undefined;
  /** A figure whose demo does not exist: leave it out (build), show a warning (dev), or fail (strict build). */
  readonly missingDemo: 'omit' | 'placeholder' | 'error';
  readonly warn: (message: string) => void;
}

const attrs = `((?:[^>"']|"[^"]*"|'[^']*')*)`;
const tokenRe = new RegExp(
  [
    `<!--[\\s\\S]*?-->`,
    `<(pre|code)\\b[\\s\\S]*?<\\/\\1\\s*>`,
    `<section\\b${attrs}>(\\s*)<(h[1-6])\\b${attrs}>([\\s\\S]*?)<\\/\\4\\s*>`,
    `<section\\b(?:[^>"']|"[^"]*"|'[^']*')*>`,
    `<\\/section\\s*>`,
    `<dfn\\b${attrs}>([\\s\\S]*?)<\\/dfn\\s*>`,
    `<figure\\b${attrs}>([\\s\\S]*?)<\\/figure\\s*>`,
    `<h1\\b`,
    `<aside\\b${attrs}>`,
    correctionMarkerPattern,
  ].join('|'),
  'g',
);

interface OpenSection {
  readonly nr: string;
  readonly entry: TocEntry;
}

/** Assemble the content of one chapter page. Throws SiteBuildError naming file and line. */
export function processChapter(source: string, opts: ChapterOptions): ChapterResult {
  const { file, chapterNumber: n } = opts;
  const locate = opts.locate ?? ((line: number): Place => ({ file, line }));
  const placeOf = (offset: number): Place => locate(lineOf(source, offset));
  const where = (offset: number): string => {
    const place = placeOf(offset);
    return `${place.file}:${place.line}`;
  };
  const fail = (offset: number, message: string): never => {
    const place = placeOf(offset);
    throw new SiteBuildError(place.file, place.line, message);
  };
  const toc: TocEntry[] = [];
  const terms: TermUse[] = [];
  const figures: FigureInfo[] = [];
  const exercises: ExerciseInfo[] = [];
  const listings: ListingInfo[] = [];
  const signatures: SignatureMark[] = [];
  const corrections: CorrectionMark[] = [];
  const omitted: { id: string; demo: string }[] = [];
  const codeBlocks: string[] = [];
  const labels = new Map<string, string>();
  const stack: OpenSection[] = [];
  const termCount = new Map<string, number>();

  let out = '';
  let last = 0;
  for (const m of source.matchAll(tokenRe)) {
    const at = m.index;
    const text = m[0];
    out += source.slice(last, at);
    last = at + text.length;

    if (m[1] === 'pre' && /^<pre\b[^>]*\sclass="(?:[^"]*\s)?listing(?:\s[^"]*)?"/.test(text)) {
      out += listing(at, text);
    } else if (m[1] === 'code' && /^<code\b[^>]*\sdata-(?:signature|call)=/.test(text)) {
      out += signature(at, text);
    } else if (text.startsWith('<!--') || m[1] !== undefined) {
      out += text;
    } else if (m[2] !== undefined) {
      // <section …> immediately followed by its heading
      const sAttrs = parseAttributes(m[2]);
      const level = Number(m[4]!.slice(1));
      const nr = sAttrs.get('data-nr') ?? fail(at, '<section> without data-nr');
      const id = sAttrs.get('id') ?? fail(at, `<section data-nr="${nr}"> without id`);
      const depth = stack.length + 1;
      if (level !== depth + 1) fail(at, `section ${nr} at depth ${depth} must open with <h${depth + 1}>, not <h${level}>`);
      const parts = nr.split('.');
      if (parts.length !== depth + 1 || !parts.every((p) => /^\d+$/.test(p)) || parts[0] !== String(n)) {
        fail(at, `data-nr="${nr}" is not a section number of chapter ${n} at depth ${depth} (e.g. ${depth === 1 ? `${n}.3` : `${n}.8.3`})`);
      }
      const parent = stack[stack.length - 1];
      if (parent && !nr.startsWith(`${parent.nr}.`)) fail(at, `section ${nr} lies inside section ${parent.nr}`);
      const expectedId = `s-${parts.join('-')}`;
      if (id !== expectedId) fail(at, `section ${nr} must have id="${expectedId}", not "${id}"`);
      if (labels.has(id)) fail(at, `id "${id}" used twice`);
      const titleHtml = m[6]!.trim();
      if (titleHtml === '') fail(at, `section ${nr} has an empty heading`);
      const entry: TocEntry = { nr, id, titleHtml, children: [] };
      (parent ? parent.entry.children : toc).push(entry);
      stack.push({ nr, entry });
      labels.set(id, `Abschnitt ${nr}`);
      out += `<section${formatAttributes(sAttrs)}>${m[3]}<${m[4]}${m[5]}><a class="secnr" href="#${id}">${nr}</a> ${m[6]}</${m[4]}>`;
    } else if (text.startsWith('<section')) {
      fail(at, '<section> must be followed directly by its heading (<h2> for n.m, <h3> for n.m.k)');
    } else if (text.startsWith('</section')) {
      if (!stack.pop()) fail(at, '</section> without an open <section>');
      out += text;
    } else if (m[8] !== undefined || text.startsWith('<dfn')) {
      out += term(at, parseAttributes(m[7] ?? ''), m[8] ?? '');
    } else if (text.startsWith('<figure')) {
      out += figure(at, m[9] ?? '', m[10] ?? '');
    } else if (m[11] !== undefined) {
      const a = parseAttributes(m[11]);
      out += (a.get('class') ?? '').split(/\s+/).includes('erratum') ? correction(at, 'erratum', a) : exercise(at, m[11]);
    } else if (m[12] !== undefined) {
      out += correction(at, 'list', parseAttributes(m[12]));
    } else {
      fail(at, '<h1> is reserved for the chapter title (pages.ts); sections start with <h2>');
    }
  }
  out += source.slice(last);
  if (stack.length > 0) fail(source.length, `section ${stack[stack.length - 1]!.nr} is not closed`);

  function term(at: number, a: Map<string, string>, inner: string): string {
    const name = (a.get('data-term') ?? stripTags(inner)).trim();
    if (name === '') fail(at, '<dfn> without a term');
    const slug = slugify(name);
    const count = (termCount.get(slug) ?? 0) + 1;
    termCount.set(slug, count);
    const id = count === 1 ? `term-${slug}` : `term-${slug}-${count}`;
    const definition = a.get('data-def')?.trim() || undefined;
    terms.push({ term: name, definition, id, sectionNr: stack[stack.length - 1]?.nr, written: where(at) });
    labels.set(id, name);
    a.delete('data-def');
    a.set('id', id);
    a.set('data-term', name);
    return `<dfn${formatAttributes(a)}>${inner}</dfn>`;
  }

  /** An Erratum box or a misprint marker: recorded for the corrections page, shown without its data. */
  function correction(at: number, kind: CorrectionMark['kind'], a: Map<string, string>): string {
    const read = readCorrectionMark(kind, a, stack[stack.length - 1]?.nr);
    if ('error' in read) return fail(at, read.error);
    if (labels.has(read.mark.id)) fail(at, `id "${read.mark.id}" used twice`);
    corrections.push(read.mark);
    labels.set(read.mark.id, kind === 'erratum' ? 'Erratum' : 'Korrektur');
    return read.tag;
  }

  /** An exercise's aside gets its number as a heading line linking to it ("Aufgabe 2.1"). */
  function exercise(at: number, attrText: string): string {
    const a = parseAttributes(attrText);
    const name = a.get('data-exercise');
    if (name === undefined) return `<aside${attrText}>`;
    const id = a.get('id') ?? fail(at, `exercise ${name} without id`);
    if (!(a.get('class') ?? '').split(/\s+/).includes('aufgabe')) fail(at, `exercise ${name} must be an <aside class="aufgabe">`);
    if (!new RegExp(`^ch${n}/[a-z0-9-]+$`).test(name)) fail(at, `data-exercise="${name}" must look like ch${n}/diagonal-inverse`);
    if (!/^aufgabe-[a-z0-9-]+$/.test(id)) fail(at, `exercise id "${id}" must look like aufgabe-diagonal-inverse`);
    if (labels.has(id)) fail(at, `id "${id}" used twice`);
    if (exercises.some((e) => e.name === name)) fail(at, `exercise ${name} placed twice`);
    const label = `Aufgabe ${n}.${exercises.length + 1}`;
    exercises.push({ id, name, label, sectionNr: stack[stack.length - 1]?.nr });
    labels.set(id, label);
    return `<aside${formatAttributes(a)}><p class="aufgabe-head"><a class="aufgabe-nr" href="#${id}">${label}</a></p>`;
  }

  /**
   * `<pre class="listing" data-listing="public/shaders/fShader1.frag" data-mark="31 36" id="listing-fshader1"></pre>`
   * becomes a numbered figure with the file's lines, read now, so the page shows what the demos compile.
   */
  function listing(at: number, text: string): string {
    const parts = /^<pre\b((?:[^>"']|"[^"]*"|'[^']*')*)>([\s\S]*?)<\/pre\s*>$/.exec(text) ?? fail(at, 'malformed <pre class="listing">');
    const a = parseAttributes(parts[1]!);
    const id = a.get('id') ?? fail(at, '<pre class="listing"> without id');
    if (!/^listing-[a-z0-9-]+$/.test(id)) fail(at, `listing id "${id}" must look like listing-fshader1`);
    if (labels.has(id)) fail(at, `id "${id}" used twice`);
    const path = a.get('data-listing') ?? fail(at, `listing ${id} without data-listing (the file to show)`);
    if (!/^[\w.-]+(\/[\w.-]+)*$/.test(path) || path.split('/').includes('..')) fail(at, `listing ${id}: data-listing="${path}" must be a path from the project root`);
    const language = languageOf(path) ?? fail(at, `listing ${id}: no highlighter for ${path} (.ts, .vert, .frag, .glsl)`);
    if (parts[2]!.trim() !== '') fail(at, `listing ${id}: leave the <pre> empty, its lines come from ${path}`);
    const source = opts.listingSource?.(path) ?? fail(at, `listing ${id}: ${path} does not exist`);
    const lines = lineCount(source);
    const marked = parseMarks(a.get('data-mark') ?? '', lines);
    if ('error' in marked) fail(at, `listing ${id} (${path}): ${marked.error}`);
    const marks = 'lines' in marked ? marked.lines : new Set<number>();
    const label = `Listing ${n}.${listings.length + 1}`;
    listings.push({ id, file: path, label, marks: [...marks].sort((x, y) => x - y), lines });
    labels.set(id, label);
    for (let line = 1; line <= lines; line++) labels.set(`${id}-${line}`, `Zeile ${line}`);
    const served = servedPath(path);
    // chapter pages live in kapitel/: a served file is one level up
    const fileName = served === undefined
      ? `<code>${escapeHtml(path)}</code>`
      : `<a href="../${escapeHtml(served)}"><code>${escapeHtml(path)}</code></a>`;
    const caption = a.get('data-caption');
    codeBlocks.push(listingCode(source, language, id, marks));
    return `<figure class="listing" id="${id}" data-file="${escapeHtml(path)}"><figcaption><a class="listing-nr" href="#${id}">${label}</a> ${fileName}${caption ? ` ${escapeHtml(caption)}` : ''}</figcaption>\u0000code${codeBlocks.length - 1}\u0000</figure>${'\n'.repeat(lineOf(text, text.length) - 1)}`;
  }

  /**
   * `<code data-signature="Transform.rotateM">rotateM(gl, angleDeg, x, y, z)</code>`, or
   * `data-call` for a call, becomes a link to the member on the Quelltext page; the mark is kept
   * for the unit test that holds it against the member's declaration (tests/unit/site/signatures.test.ts).
   */
  function signature(at: number, text: string): string {
    const parts = /^<code\b((?:[^>"']|"[^"]*"|'[^']*')*)>([\s\S]*?)<\/code\s*>$/.exec(text) ?? fail(at, 'malformed <code data-signature>');
    const a = parseAttributes(parts[1]!);
    if (a.has('data-signature') && a.has('data-call')) fail(at, '<code> with both data-signature and data-call');
    const kind = a.has('data-signature') ? 'signature' : 'call';
    const name = a.get(`data-${kind}`)!;
    if (!/^(?:[A-Z][\w$]*\.)?[A-Za-z_$][\w$]*$/.test(name)) fail(at, `data-${kind}="${name}" must name a member (Transform.rotateM, Vec3.constructor) or a function (initShaders)`);
    const inner = parts[2]!;
    if (inner.includes('<')) fail(at, `data-${kind}="${name}": the code is plain text, no tags`);
    const anchor = opts.sourceAnchor?.(name) ?? fail(at, `data-${kind}="${name}": the Quelltext page has no public ${name}`);
    signatures.push({ name, kind, text: decodeEntities(inner), written: where(at) });
    a.delete(`data-${kind}`);
    return `<a href="../quelltext.html#${anchor}"><code${formatAttributes(a)}>${inner}</code></a>`;
  }

  function figure(at: number, attrText: string, inner: string): string {
    const a = parseAttributes(attrText);
    const classes = (a.get('class') ?? '').split(/\s+/);
    if (!classes.includes('demo')) return `<figure${attrText}>${inner}</figure>`;
    const id = a.get('id') ?? fail(at, '<figure class="demo"> without id');
    if (!/^fig-[a-z0-9-]+$/.test(id)) fail(at, `figure id "${id}" must look like fig-my-first-3d`);
    if (labels.has(id)) fail(at, `id "${id}" used twice`);
    const demo = a.get('data-demo') ?? fail(at, `figure ${id} without data-demo`);
    if (!/^ch\d+\/[a-z0-9-]+$/.test(demo)) fail(at, `figure ${id}: data-demo="${demo}" must look like ch1/my-first-3d`);
    const captions = inner.match(/<figcaption\b/g)?.length ?? 0;
    if (captions !== 1) fail(at, `figure ${id} needs exactly one <figcaption>, has ${captions}`);
    const code = opts.demoSource(demo);
    const demoFile = `src/chapters/${demo}.demo.ts`;
    if (code === undefined) {
      if (opts.missingDemo === 'error') fail(at, `figure ${id}: ${demoFile} does not exist`);
      if (opts.missingDemo === 'omit') {
        opts.warn(`${where(at)}: figure ${id} left out of the build: ${demoFile} does not exist yet`);
        omitted.push({ id, demo });
        return '\n'.repeat(lineOf(inner, inner.length) - 1);
      }
      opts.warn(`${where(at)}: figure ${id}: ${demoFile} does not exist (shown only in dev)`);
    }
    const label = `Abbildung ${n}.${figures.length + 1}`;
    figures.push({ id, demo, label });
    labels.set(id, label);
    const aspect = code === undefined ? undefined : opts.demoAspect?.(demo);
    // The picture's place, black as the demo's stage, until the demo replaces it (demo.ts).
    const placeholder = aspect === undefined ? ''
      : `<div class="demo-body demo-placeholder" aria-hidden="true"><div class="demo-stage"><div class="demo-canvas" style="aspect-ratio: ${+aspect.toFixed(6)}"></div></div></div>`;
    const body = inner.replace(/<figcaption\b([^>]*)>/, (_, capAttrs: string) =>
      `${placeholder}<figcaption${capAttrs}><a class="fig-nr" href="#${id}">${label}</a> `);
    codeBlocks.push(code === undefined
      ? `<p class="dev-warning" role="alert">Entwicklungshinweis: ${demoFile} fehlt noch. Diese Abbildung erscheint nicht im Build.</p>`
      : `<details class="code"><summary>Code</summary><p class="code-file">${demoFile}</p><pre><code class="language-ts">${highlightTs(code.trimEnd())}</code></pre></details>`);
    return `<figure${formatAttributes(a)}>${body}\u0000code${codeBlocks.length - 1}\u0000</figure>`;
  }

  const math = typesetText(out, file, locate);
  for (const eq of math.equations) {
    if (labels.has(eq.id)) throw new SiteBuildError(file, undefined, `id "${eq.id}" used twice`);
    labels.set(eq.id, `(${eq.tag})`);
  }
  const html = headingLevels(math.html.replace(/\u0000code(\d+)\u0000/g, (_, i: string) => codeBlocks[Number(i)]!));
  // ids written by hand in the text (tables, boxes) may be linked as well
  for (const idm of html.matchAll(/<[a-z][^>]*?\sid="([^"]+)"/g)) {
    const id = idm[1]!;
    if (!labels.has(id) && !/^(eq|fig|s|term)-/.test(id)) labels.set(id, '');
  }
  const tocHtml = (entries: TocEntry[]): TocEntry[] =>
    entries.map((e) => ({ ...e, titleHtml: renderMath(e.titleHtml, file).html, children: tocHtml(e.children) }));
  return { html, toc: tocHtml(toc), terms, figures, exercises, listings, signatures, equations: math.equations, corrections, omitted, labels };
}

/** renderMath of the whole text; its error names a line of the joined text, rethrown naming that line's part. */
function typesetText(html: string, file: string, locate: (line: number) => Place): MathResult {
  try {
    return renderMath(html, file);
  } catch (error) {
    if (!(error instanceof SiteBuildError) || error.file !== file || error.line === undefined) throw error;
    const place = locate(error.line);
    throw new SiteBuildError(place.file, place.line, error.reason);
  }
}

/**
 * A free subheading (<h4>) directly in an n.m section, with no n.m.k heading before it, is an
 * <h3> for the outline (headings go down one level at a time, WCAG 1.3.1) and keeps the look of
 * an <h4> (class "sub").
 */
export function headingLevels(html: string): string {
  let section = 2;
  return html.replace(/<(\/?)h([2-4])\b([^>]*)>/g, (tag, close: string, level: string, rest: string) => {
    const n = Number(level);
    if (n < 4) {
      if (!close) section = n;
      return tag;
    }
    if (section !== 2) return tag;
    return close ? '</h3>' : `<h3 class="sub"${rest}>`;
  });
}
