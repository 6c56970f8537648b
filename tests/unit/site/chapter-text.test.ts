// A chapter's text in one file or in one file per section (chapter-text.ts): the parts joined in
// name order, every message of the build naming the part and its own line, and the two forms
// never at once.
import { mkdirSync, mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { afterEach, describe, expect, it } from 'vitest';
import { joinParts, readChapterText, type TextPart } from '../../../src/site/build/chapter-text.ts';
import { processChapter, type ChapterOptions } from '../../../src/site/build/chapter.ts';
import { loadSite } from '../../../src/site/build/site.ts';
import { chapters } from '../../../src/site/pages.ts';

const root = resolve(__dirname, '../../..');

const parts: TextPart[] = [
  { file: 'text/00-einleitung.html', source: '<p class="lead">Vorweg.</p>\n\n' },
  { file: 'text/01-a.html', source: '<section id="s-1-1" data-nr="1.1">\n<h2>A</h2>\n<p>$a$</p>\n</section>\n\n' },
  // no newline at its end: the next part still starts on a line of its own
  { file: 'text/02-b.html', source: '<section id="s-1-2" data-nr="1.2">\n<h2>B</h2>\n<p>b</p>\n</section>' },
  { file: 'text/03-c.html', source: '<section id="s-1-3" data-nr="1.3">\n<h2>C</h2>\n<p>c</p>\n</section>\n' },
];

describe('joinParts', () => {
  const text = joinParts('text/', parts);

  it('joins the parts in order, each from a line of its own', () => {
    expect(text.source).toBe(`${parts[0]!.source}${parts[1]!.source}${parts[2]!.source}\n${parts[3]!.source}`);
    expect(text.source.split('\n')[11]).toBe('<section id="s-1-3" data-nr="1.3">');
  });

  it('maps a line of the joined text to its part and the line there', () => {
    expect(text.locate(1)).toEqual({ file: 'text/00-einleitung.html', line: 1 });
    expect(text.locate(2)).toEqual({ file: 'text/00-einleitung.html', line: 2 });
    expect(text.locate(3)).toEqual({ file: 'text/01-a.html', line: 1 });
    expect(text.locate(7)).toEqual({ file: 'text/01-a.html', line: 5 });
    expect(text.locate(8)).toEqual({ file: 'text/02-b.html', line: 1 });
    expect(text.locate(11)).toEqual({ file: 'text/02-b.html', line: 4 });
    expect(text.locate(12)).toEqual({ file: 'text/03-c.html', line: 1 });
    expect(text.locate(15)).toEqual({ file: 'text/03-c.html', line: 4 });
  });

  it('of one file is that file', () => {
    const one = joinParts('text.html', [{ file: 'text.html', source: 'a\nb\n' }]);
    expect(one.source).toBe('a\nb\n');
    expect(one.locate(2)).toEqual({ file: 'text.html', line: 2 });
  });
});

describe('a chapter joined from parts: the build names the part and its line', () => {
  const warnings: string[] = [];
  const build = (replace: [number, string, string], over: Partial<ChapterOptions> = {}) => {
    const edited = parts.map((p, i) => (i === replace[0] ? { ...p, source: p.source.replace(replace[1], replace[2]) } : p));
    const text = joinParts('text/', edited);
    return () => processChapter(text.source, {
      file: text.name, locate: text.locate, chapterNumber: 1, demoSource: () => undefined, missingDemo: 'omit', warn: (m) => warnings.push(m), ...over,
    });
  };

  it('builds the parts as one text', () => {
    const r = build([0, '', ''])();
    expect(r.toc.map((e) => e.nr)).toEqual(['1.1', '1.2', '1.3']);
    expect(r.html).toContain('<a class="secnr" href="#s-1-3">1.3</a> C');
  });

  it('a structure error', () => {
    expect(build([3, '<h2>C</h2>', '<h3>C</h3>'])).toThrow(/^text\/03-c\.html:1: section 1\.3 at depth 1 must open with <h2>/);
    expect(build([2, '</section>', ''])).toThrow(/^text\/03-c\.html:1: section 1\.3 at depth 2 must open with <h3>, not <h2>/);
  });

  it('a formula that cannot be typeset (math.ts names the line of the joined text)', () => {
    expect(build([3, '<p>c</p>', '<p>$\\frac{1}$</p>'])).toThrow(/^text\/03-c\.html:3: cannot typeset \$\\frac\{1\}\$/);
    expect(build([1, '<p>$a$</p>', '<p>$a</p>'])).toThrow(/^text\/01-a\.html:3: formula opened with \$ is not closed/);
  });

  it('a figure without its demo, as error and as warning', () => {
    const figure = '<p>b</p>\n<figure class="demo" id="fig-x" data-demo="ch1/x"><figcaption>x</figcaption></figure>';
    expect(build([2, '<p>b</p>', figure], { missingDemo: 'error' })).toThrow(/^text\/02-b\.html:4: figure fig-x: src\/chapters\/ch1\/x\.demo\.ts does not exist/);
    build([2, '<p>b</p>', figure])();
    expect(warnings.at(-1)).toMatch(/^text\/02-b\.html:4: figure fig-x left out of the build/);
  });

  it('where a glossary term is written', () => {
    const r = build([3, '<p>c</p>', '<p>Der <dfn data-term="Viewport">Viewport</dfn></p>'])();
    expect(r.terms.map((t) => t.written)).toEqual(['text/03-c.html:3']);
  });
});

describe('readChapterText', () => {
  let dir = '';
  const project = (files: Record<string, string>): string => {
    dir = mkdtempSync(join(tmpdir(), 'chapter-text-'));
    for (const [path, source] of Object.entries(files)) {
      mkdirSync(join(dir, path, '..'), { recursive: true });
      writeFileSync(join(dir, path), source);
    }
    return dir;
  };
  afterEach(() => rmSync(dir, { recursive: true, force: true }));

  it('reads text.html', () => {
    const text = readChapterText(project({ 'src/chapters/ch3/text.html': '<p>x</p>\n' }), 'ch3')!;
    expect(text.name).toBe('src/chapters/ch3/text.html');
    expect(text.source).toBe('<p>x</p>\n');
    expect(text.locate(1)).toEqual({ file: 'src/chapters/ch3/text.html', line: 1 });
  });

  it('reads the parts of text/ in name order (10 after 09), an editor\'s hidden files left alone', () => {
    const text = readChapterText(project({
      'src/chapters/ch1/text/10-j.html': 'j\n', 'src/chapters/ch1/text/00-einleitung.html': 'o\n',
      'src/chapters/ch1/text/09-i.html': 'i\n', 'src/chapters/ch1/text/.09-i.html.swp': 'x',
    }), 'ch1')!;
    expect(text.name).toBe('src/chapters/ch1/text/');
    expect(text.parts.map((p) => p.file)).toEqual(['src/chapters/ch1/text/00-einleitung.html', 'src/chapters/ch1/text/09-i.html', 'src/chapters/ch1/text/10-j.html']);
    expect(text.source).toBe('o\ni\nj\n');
    expect(text.locate(3)).toEqual({ file: 'src/chapters/ch1/text/10-j.html', line: 1 });
  });

  it('is undefined for a chapter not written yet', () => {
    expect(readChapterText(project({ 'src/chapters/ch1/text.html': 'x\n' }), 'ch2')).toBeUndefined();
  });

  it('fails for a chapter with both text.html and text/, naming both', () => {
    const both = project({ 'src/chapters/ch1/text.html': 'x\n', 'src/chapters/ch1/text/01-a.html': 'y\n' });
    expect(() => readChapterText(both, 'ch1')).toThrow(/^src\/chapters\/ch1\/text\.html: chapter ch1 has its text twice: here and in src\/chapters\/ch1\/text\/; keep one/);
  });

  it('fails for a part not named NN-title.html, and for an empty folder', () => {
    expect(() => readChapterText(project({ 'src/chapters/ch1/text/1-a.html': 'x\n' }), 'ch1')).toThrow(/^src\/chapters\/ch1\/text\/1-a\.html: a part of a chapter text is named NN-section-title\.html/);
    rmSync(dir, { recursive: true, force: true });
    expect(() => readChapterText(project({ 'src/chapters/ch1/text/notes.txt': 'x\n' }), 'ch1')).toThrow(/text\/notes\.txt: a part of a chapter text/);
    rmSync(dir, { recursive: true, force: true });
    const empty = project({});
    mkdirSync(join(empty, 'src/chapters/ch1/text'), { recursive: true });
    expect(() => readChapterText(empty, 'ch1')).toThrow(/^src\/chapters\/ch1\/text\/: the text folder is empty/);
  });
});

describe('loadSite of a chapter in parts', () => {
  let dir = '';
  afterEach(() => rmSync(dir, { recursive: true, force: true }));
  const site = (files: Record<string, string>) => () => {
    dir = mkdtempSync(join(tmpdir(), 'chapter-site-'));
    for (const [path, source] of Object.entries({ 'kapitel/1.html': '<!doctype html>\n', ...files })) {
      mkdirSync(join(dir, path, '..'), { recursive: true });
      writeFileSync(join(dir, path), source);
    }
    return loadSite({ root: dir, missingDemo: 'error', warn: () => {}, demoAspects: new Map() });
  };
  const opening = { 'src/chapters/ch1/text/00-einleitung.html': '<p>Vorweg.</p>\n\n' };
  const section = (body: string) => ({ 'src/chapters/ch1/text/01-a.html': `<section id="s-1-1" data-nr="1.1">\n<h2>A</h2>\n${body}\n</section>\n` });

  it('names the part and its line of a build error', () => {
    expect(site({ ...opening, ...section('<p>$\\frac{1}$</p>') })).toThrow(/^src\/chapters\/ch1\/text\/01-a\.html:3: cannot typeset/);
  });

  it('names the part and line of a glossary term that has no definition anywhere', () => {
    expect(site({ ...opening, ...section('<p><dfn>Pixel</dfn></p>') })).toThrow(/^src\/chapters\/ch1\/text\/01-a\.html:3: glossary term "Pixel" has no data-def anywhere/);
  });

  it('fails for a chapter with both forms', () => {
    expect(site({ ...opening, ...section('<p>a</p>'), 'src/chapters/ch1/text.html': '<p>a</p>\n' })).toThrow(/^src\/chapters\/ch1\/text\.html: chapter ch1 has its text twice: here and in src\/chapters\/ch1\/text\//);
  });

  it('fails for a shell without its text, naming both forms', () => {
    expect(site({})).toThrow(/^kapitel\/1\.html: the chapter text \(src\/chapters\/ch1\/text\.html, or src\/chapters\/ch1\/text\/ one file per section\) does not exist/);
  });
});

describe('the chapters written in parts', () => {
  const split = chapters.map((info) => ({ info, text: readChapterText(root, info.id) })).filter((c) => c.text && c.text.parts.length > 1);

  it('are the long ones, 1 and 2', () => {
    expect(split.map((c) => c.info.id)).toEqual(expect.arrayContaining(['ch1', 'ch2']));
  });

  it.each(split.map((c) => [c.info.id, c] as const))('%s: part NN holds section N.NN and nothing else, 00 the opening', (_, { info, text }) => {
    for (const part of text!.parts) {
      const nn = Number(/\/(\d\d)-[^/]+$/.exec(part.file)![1]);
      const topLevel = [...part.source.matchAll(/<section id="s-(\d+)-(\d+)" data-nr="[\d.]+">/g)].map((m) => `${m[1]}.${m[2]}`);
      if (nn === 0) {
        expect(part.source, part.file).not.toContain('<section');
        continue;
      }
      expect(part.source.startsWith(`<section id="s-${info.number}-${nn}" `), part.file).toBe(true);
      expect(new Set(topLevel), part.file).toEqual(new Set([`${info.number}.${nn}`]));
      // its section closes at its end: what follows the last </section> is blank
      expect(part.source.slice(part.source.lastIndexOf('</section>') + '</section>'.length).trim(), part.file).toBe('');
    }
  });
});
