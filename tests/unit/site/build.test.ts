// The build-time page assembly: math, sections/TOC, glossary terms, figures, links.
import { describe, expect, it } from 'vitest';
import { processChapter, type ChapterOptions } from '../../../src/site/build/chapter.ts';
import { joinParts } from '../../../src/site/build/chapter-text.ts';
import { highlightTs } from '../../../src/site/build/highlight.ts';
import { slugify } from '../../../src/site/build/html.ts';
import { renderMath } from '../../../src/site/build/math.ts';
import { resolveLinks, type Site } from '../../../src/site/build/site.ts';
import { chapters } from '../../../src/site/pages.ts';

const demos: Record<string, string> = { 'ch1/my-first-3d': 'export function mount() { return () => {}; } // (1.1)\n' };
const warnings: string[] = [];
const opts = (over: Partial<ChapterOptions> = {}): ChapterOptions => ({
  file: 'text.html',
  chapterNumber: 1,
  demoSource: (d) => demos[d],
  missingDemo: 'omit',
  warn: (m) => warnings.push(m),
  ...over,
});

describe('renderMath', () => {
  it('typesets inline and display math as MathML and leaves other text alone', () => {
    const { html } = renderMath('<p>Es gilt $a^2$ und</p>\n$$ b \\tag{1.3} $$', 'f');
    expect(html).toContain('<p>Es gilt <math><msup><mi>a</mi><mn>2</mn></msup></math> und</p>');
    expect(html).toMatch(/^<span class="equation tagged" id="eq-1-3"><math display="block"[^>]*><mi>b<\/mi><\/math><span class="eq-tag">\(1\.3\)<\/span><\/span>$/m);
    expect(html).not.toContain('$');
    expect(html).not.toContain('tml-tag'); // the number is not inside the formula
  });

  it('numbers tagged equations and refuses a tag used twice', () => {
    expect(renderMath('$$x\\tag{2.1}$$ $$y\\tag{2.10}$$', 'f').equations).toEqual([
      { tag: '2.1', id: 'eq-2-1' }, { tag: '2.10', id: 'eq-2-10' },
    ]);
    expect(() => renderMath('$$x\\tag{2.1}$$ $$y\\tag{2.1}$$', 'f')).toThrow(/\(2\.1\) is tagged twice/);
  });

  it('keeps an escaped dollar literal and ignores $ in tags, code and comments', () => {
    const src = '<p data-x="$a$">Preis \\$5, <code>$b$</code> <!-- $c --></p>';
    expect(renderMath(src, 'f').html).toBe('<p data-x="$a$">Preis $5, <code>$b$</code> <!-- $c --></p>');
  });

  it('decodes entities inside formulas and allows & in matrices', () => {
    const { html } = renderMath('$a &lt; b$ $\\begin{pmatrix} 1 & 0 \\end{pmatrix}$', 'f');
    expect(html).toContain('<mo>&lt;</mo>');
    expect(html).toContain('<mtable');
  });

  it('names file, line and formula when a formula cannot be typeset, and rejects unclosed math', () => {
    expect(() => renderMath('ok\n\n$\\frac{1}$', 'src/x.html')).toThrow(/^src\/x\.html:3: cannot typeset \$\\frac\{1\}\$: Unexpected end of input/);
    expect(() => renderMath('$\\nosuchmacro$', 'src/x.html')).toThrow(/^src\/x\.html:1: cannot typeset \$\\nosuchmacro\$: Unsupported function name: \\nosuchmacro/);
    expect(() => renderMath('<p>Kosten $5</p>', 'src/x.html')).toThrow(/src\/x\.html:1: formula opened with \$ is not closed/);
    expect(() => renderMath('$x \\tag{1}$', 'f')).toThrow(/f:1: cannot typeset .*\\tag works only in display/);
    expect(() => renderMath('$$x \\tag{1} \\tag{2}$$', 'f')).toThrow(/f:1: a formula has one \\tag/);
    expect(() => renderMath('$$x \\tag{ }$$', 'f')).toThrow(/f:1: empty \\tag\{\}/);
  });
});

describe('processChapter', () => {
  const text = `<section id="s-1-1" data-nr="1.1">
<h2>Eins $x$</h2>
<p>Der <dfn data-term="Viewport" data-def="Das Rechteck.">Viewport</dfn>, nochmals <dfn data-term="Viewport">Viewport</dfn>.</p>
<section id="s-1-1-1" data-nr="1.1.1">
<h3>Unter</h3>
<figure class="demo" id="fig-a" data-demo="ch1/my-first-3d">
<figcaption>Bild $M$</figcaption>
</figure>
<figure class="demo" id="fig-b" data-demo="ch1/missing">
<figcaption>Fehlt</figcaption>
</figure>
</section>
</section>
<section id="s-1-2" data-nr="1.2">
<h2>Zwei</h2>
$$X = Mx \\tag{1.1}$$
</section>`;

  it('numbers sections, builds the nested TOC and labels every anchor', () => {
    const r = processChapter(text, opts());
    expect(r.toc.map((e) => [e.nr, e.id, e.children.map((c) => c.nr)])).toEqual([
      ['1.1', 's-1-1', ['1.1.1']], ['1.2', 's-1-2', []],
    ]);
    expect(r.toc[0]!.titleHtml).toContain('<math><mi>x</mi></math>');
    expect(r.html).toContain('<h2><a class="secnr" href="#s-1-1">1.1</a> Eins');
    expect(r.labels.get('s-1-1-1')).toBe('Abschnitt 1.1.1');
    expect(r.labels.get('eq-1-1')).toBe('(1.1)');
    expect(r.labels.get('fig-a')).toBe('Abbildung 1.1');
  });

  it('gives glossary terms ids and the section they are explained in', () => {
    const r = processChapter(text, opts());
    expect(r.terms).toEqual([
      { term: 'Viewport', definition: 'Das Rechteck.', id: 'term-viewport', sectionNr: '1.1', written: 'text.html:3' },
      { term: 'Viewport', definition: undefined, id: 'term-viewport-2', sectionNr: '1.1', written: 'text.html:3' },
    ]);
    expect(r.html).toContain('<dfn data-term="Viewport" id="term-viewport">Viewport</dfn>');
    expect(r.html).not.toContain('data-def');
  });

  it('numbers figures, appends the demo source as Code, and leaves out a figure without demo in a build', () => {
    warnings.length = 0;
    const r = processChapter(text, opts());
    expect(r.figures).toEqual([{ id: 'fig-a', demo: 'ch1/my-first-3d', label: 'Abbildung 1.1' }]);
    expect(r.omitted).toEqual([{ id: 'fig-b', demo: 'ch1/missing' }]);
    expect(r.html).toContain('<figcaption><a class="fig-nr" href="#fig-a">Abbildung 1.1</a> Bild <math><mi>M</mi></math></figcaption>');
    expect(r.html).toContain('<details class="code"><summary>Code</summary><p class="code-file">src/chapters/ch1/my-first-3d.demo.ts</p>');
    expect(r.html).toContain('<span class="tok-c">// (1.1)</span>');
    expect(r.html).not.toContain('fig-b');
    expect(warnings.join('\n')).toMatch(/text\.html:9: figure fig-b left out of the build: src\/chapters\/ch1\/missing\.demo\.ts/);
    // the omitted figure keeps its lines, so what follows it stays on its source line
    const lineWith = (s: string, needle: string) => s.split('\n').findIndex((l) => l.includes(needle));
    expect(lineWith(text, 'Zwei</h2>')).toBe(14); // 0-based
    expect(lineWith(r.html, 'Zwei</h2>')).toBe(lineWith(text, 'Zwei</h2>'));
  });

  it('an omitted figure keeps the line count, so a formula error after it names its source line', () => {
    const src = [
      '<section id="s-1-1" data-nr="1.1">',
      '<h2>A</h2>',
      '<figure class="demo" id="fig-b" data-demo="ch1/missing">',
      '<figcaption>Fehlt</figcaption>',
      '</figure>',
      '<p>$\\frac{1}$</p>',
      '</section>',
    ].join('\n');
    expect(() => processChapter(src, opts())).toThrow(/^text\.html:6: cannot typeset/);
  });

  it('numbers exercises, labels them for links and refuses a misplaced one', () => {
    const src = '<section id="s-1-2" data-nr="1.2"><h2>T</h2>\n<aside class="aufgabe" id="aufgabe-a" data-exercise="ch1/a"><p>x</p></aside>\n<aside class="merke"><p>m</p></aside>\n<aside class="aufgabe" id="aufgabe-b" data-exercise="ch1/b"><p>y</p></aside>\n</section>';
    const r = processChapter(src, opts());
    expect(r.exercises).toEqual([
      { id: 'aufgabe-a', name: 'ch1/a', label: 'Aufgabe 1.1', sectionNr: '1.2' },
      { id: 'aufgabe-b', name: 'ch1/b', label: 'Aufgabe 1.2', sectionNr: '1.2' },
    ]);
    expect(r.html).toContain('<aside class="aufgabe" id="aufgabe-b" data-exercise="ch1/b"><p class="aufgabe-head"><a class="aufgabe-nr" href="#aufgabe-b">Aufgabe 1.2</a></p><p>y</p>');
    expect(r.html).toContain('<aside class="merke"><p>m</p>');
    expect(r.labels.get('aufgabe-a')).toBe('Aufgabe 1.1');
    expect(() => processChapter('<aside class="aufgabe" id="aufgabe-a" data-exercise="ch2/a"></aside>', opts())).toThrow(/must look like ch1\//);
    expect(() => processChapter('<aside class="aufgabe" id="a" data-exercise="ch1/a"></aside>', opts())).toThrow(/aufgabe-/);
    expect(() => processChapter('<aside class="merke" id="aufgabe-a" data-exercise="ch1/a"></aside>', opts())).toThrow(/aside class="aufgabe"/);
    expect(() => processChapter('<aside class="aufgabe" id="aufgabe-a" data-exercise="ch1/a"></aside><aside class="aufgabe" id="aufgabe-b" data-exercise="ch1/a"></aside>', opts())).toThrow(/placed twice/);
  });

  it('shows a listing from its file, numbered, with marked lines and a label for every line', () => {
    const listingSource = (p: string) => (p === 'public/shaders/s.frag' ? 'void main() {\n  x = 1.0;\n}\n' : undefined);
    const r = processChapter('<p>In <a href="#listing-s-2"></a></p>\n<pre class="listing" data-listing="public/shaders/s.frag" data-mark="2" id="listing-s"></pre>', opts({ listingSource }));
    expect(r.listings).toEqual([{ id: 'listing-s', file: 'public/shaders/s.frag', label: 'Listing 1.1', marks: [2], lines: 3 }]);
    expect(r.html).toContain('<figcaption><a class="listing-nr" href="#listing-s">Listing 1.1</a> <a href="../shaders/s.frag"><code>public/shaders/s.frag</code></a></figcaption>');
    expect(r.html).toContain('<span id="listing-s-2" class="mark">  x = <span class="tok-n">1.0</span>;</span>\n');
    expect(r.labels.get('listing-s-2')).toBe('Zeile 2');
    expect(() => processChapter('\n<pre class="listing" data-listing="public/shaders/s.frag" data-mark="4" id="listing-s"></pre>', opts({ listingSource })))
      .toThrow(/^text\.html:2: listing listing-s \(public\/shaders\/s\.frag\): data-mark="4": line 4 is outside the file \(lines 1-3\)/);
  });

  it('fails on a missing demo in a strict build, naming the figure', () => {
    expect(() => processChapter(text, opts({ missingDemo: 'error' }))).toThrow(/text\.html:9: figure fig-b: src\/chapters\/ch1\/missing\.demo\.ts does not exist/);
  });

  it('shows a missing demo with a visible note in dev', () => {
    const r = processChapter(text, opts({ missingDemo: 'placeholder' }));
    expect(r.html).toContain('id="fig-b"');
    expect(r.html).toContain('class="dev-warning"');
  });

  it.each([
    ['<section id="s-1-1" data-nr="1.1"><h3>x</h3></section>', /must open with <h2>/],
    ['<section id="s-1-1" data-nr="2.1"><h2>x</h2></section>', /not a section number of chapter 1/],
    ['<section id="s1" data-nr="1.1"><h2>x</h2></section>', /must have id="s-1-1"/],
    ['<section id="s-1-1" data-nr="1.1"><h2>x</h2>', /section 1.1 is not closed/],
    ['<section id="s-1-1" data-nr="1.1"><p>x</p></section>', /must be followed directly by its heading/],
    ['<section id="s-1-1" data-nr="1.1"><h2>x</h2><section id="s-1-2-1" data-nr="1.2.1"><h3>y</h3></section></section>', /lies inside section 1.1/],
    ['<h1>Titel</h1>', /<h1> is reserved/],
    ['<figure class="demo" id="a" data-demo="ch1/x"><figcaption>c</figcaption></figure>', /must look like fig-/],
    ['<figure class="demo" id="fig-a" data-demo="x"><figcaption>c</figcaption></figure>', /must look like ch1\/my-first-3d/],
    ['<figure class="demo" id="fig-a" data-demo="ch1/my-first-3d"></figure>', /exactly one <figcaption>/],
    ['<pre class="listing" data-listing="public/shaders/none.frag" id="listing-a"></pre>', /listing listing-a: public\/shaders\/none\.frag does not exist/],
    ['<pre class="listing" data-listing="public/shaders/none.frag" id="a"></pre>', /listing id "a" must look like listing-/],
  ])('rejects bad structure with file and line: %s', (src, message) => {
    expect(() => processChapter(`\n${src}`, opts())).toThrow(message);
    expect(() => processChapter(`\n${src}`, opts())).toThrow(/^text\.html:\d+: /);
  });
});

describe('resolveLinks', () => {
  const r = processChapter('<section id="s-1-1" data-nr="1.1"><h2>A</h2>$$x\\tag{1.1}$$</section>', opts());
  const site: Site = {
    root: '.',
    chapters: [{ info: chapters[0]!, text: joinParts('src/chapters/ch1/text.html', []), result: r }],
    glossary: [{ term: 'Viewport', id: 'g-viewport', definition: 'd', refs: [] }],
    fileExists: (p) => p === 'demos.html',
  };
  const resolve = (html: string): string => resolveLinks(html, 'kapitel/1.html', r.labels, site, 'src/chapters/ch1/text.html');

  it('fills empty links with their label and leaves written ones alone', () => {
    expect(resolve('<a href="#eq-1-1"></a> <a href="#s-1-1"></a> <a href="#eq-1-1">Gl.</a>'))
      .toBe('<a href="#eq-1-1">(1.1)</a> <a href="#s-1-1">Abschnitt 1.1</a> <a href="#eq-1-1">Gl.</a>');
    expect(resolve('<a href="1.html#eq-1-1"></a> <a href="../glossar.html#g-viewport"></a>'))
      .toBe('<a href="1.html#eq-1-1">(1.1)</a> <a href="../glossar.html#g-viewport">Viewport</a>');
    expect(resolve('<a href="https://example.org/">x</a>')).toBe('<a href="https://example.org/" rel="noopener">x</a>');
  });

  it('fails on links to missing ids, unwritten chapters and unknown files', () => {
    expect(() => resolve('<a href="#eq-9-9">x</a>')).toThrow(/no element with id "eq-9-9"/);
    expect(() => resolve('<a href="2.html#eq-2-1">x</a>')).toThrow(/kapitel\/2\.html is not a page of the site/);
    expect(() => resolve('<a href="../glossar.html#g-nix">x</a>')).toThrow(/glossary has no entry "g-nix"/);
    expect(resolve('<a href="../demos.html?demo=ch1/x">Galerie</a>')).toContain('demos.html');
  });
});

describe('helpers', () => {
  it('slugify handles German umlauts and punctuation', () => {
    expect(slugify('Model-Matrix')).toBe('model-matrix');
    expect(slugify('Rechte-Hand-Regel')).toBe('rechte-hand-regel');
    expect(slugify('Größe Ä')).toBe('groesse-ae');
  });

  it('highlightTs escapes HTML and marks comments, strings, numbers, keywords', () => {
    expect(highlightTs('const a = "<b>"; // x < 1\nreturn 2;')).toBe(
      '<span class="tok-k">const</span> a = <span class="tok-s">&quot;&lt;b&gt;&quot;</span>; <span class="tok-c">// x &lt; 1</span>\n<span class="tok-k">return</span> <span class="tok-n">2</span>;',
    );
  });
});

describe('inline math and punctuation', () => {
  it('keeps a period after inline math on the formula line', () => {
    const { html } = renderMath('<p>also $z + a_3$. Weiter $x$ und</p>', 'f');
    expect(html).toBe('<p>also <math><mrow><mi>z</mi><mo>+</mo></mrow><mrow><msub><mi>a</mi><mn>3</mn></msub><mtext>.</mtext></mrow></math> Weiter <math><mi>x</mi></math> und</p>');
  });
});

describe('heading levels', () => {
  it('sets a free subheading directly under an n.m heading one level down, and leaves one under n.m.k alone', async () => {
    const { headingLevels } = await import('../../../src/site/build/chapter.ts');
    const html = '<h2>A</h2><h4 id="x">B</h4><h3>C</h3><h4>D</h4><h2>E</h2><h4>F</h4>';
    expect(headingLevels(html)).toBe('<h2>A</h2><h3 class="sub" id="x">B</h3><h3>C</h3><h4>D</h4><h2>E</h2><h3 class="sub">F</h3>');
  });
});
