// Listings (listing.ts, chapter.ts) and the Quelltext page (quelltext.ts): what a page shows of a
// shader or a class is the file itself, line for line, with the marks and anchors the text asks for.
import { readdirSync, readFileSync, statSync } from 'node:fs';
import { dirname, join, posix, relative, resolve } from 'node:path';
import { describe, expect, it } from 'vitest';
import { processChapter, type ChapterOptions } from '../../../src/site/build/chapter.ts';
import { highlightGlsl, highlightLines, highlightTs, languageOf } from '../../../src/site/build/highlight.ts';
import { decodeEntities } from '../../../src/site/build/html.ts';
import { lineCount, listingCode, parseMarks } from '../../../src/site/build/listing.ts';
import { loadDemoAspects } from '../../../src/site/build/headers.ts';
import { membersOf, quelltextPage, sourceFiles } from '../../../src/site/build/quelltext.ts';
import { readShell, renderPage } from '../../../src/site/build/shell.ts';
import { loadSite, resolveLinks, type Site } from '../../../src/site/build/site.ts';
import { chapters } from '../../../src/site/pages.ts';

const root = resolve(__dirname, '../../..');
const read = (path: string): string => readFileSync(resolve(root, path), 'utf8');
const site = loadSite({ root, missingDemo: 'error', warn: () => {}, demoAspects: await loadDemoAspects(root) });

/** The text of an HTML fragment as a browser gives it (textContent): tags dropped, entities decoded. */
const textOf = (html: string): string => decodeEntities(html.replace(/<[^>]*>/g, ''));

/** The `<figure class="listing">` with this id (or data-file) in a page, as HTML. */
function figureHtml(html: string, attr: string): string {
  const start = html.indexOf(`<figure class="listing" ${attr}`);
  expect(start, attr).toBeGreaterThanOrEqual(0);
  return html.slice(start, html.indexOf('</figure>', start) + '</figure>'.length);
}
const codeOf = (figure: string): string => /<pre><code[^>]*>([\s\S]*)<\/code><\/pre>/.exec(figure)![1]!;
/** Line spans of a listing's code: [id, class, html] for each line. */
const linesOf = (code: string): [string, string | undefined][] =>
  [...code.matchAll(/<span id="([^"]+)"(?: class="([^"]+)")?>/g)].filter((m) => /-\d+$/.test(m[1]!)).map((m) => [m[1]!, m[2]]);
/** The HTML of one line of a listing (its element, up to the line break after it). */
const lineHtml = (code: string, id: string): string => {
  const start = code.indexOf(`<span id="${id}"`);
  const end = code.indexOf('\n', start);
  return code.slice(start, end < 0 ? undefined : end);
};

const listed = site.chapters.flatMap((c) => c.result.listings.map((l) => ({ chapter: c, listing: l })));

describe('the shader listings of the chapters', () => {
  it('show the shaders the notes print: 1.8.1, 1.9 (with the Gouraud pair) and 8.1, 8.2', () => {
    const where = (n: number) => listed.filter((x) => x.chapter.info.number === n).map((x) => x.listing.file);
    expect(where(1)).toEqual([
      'public/shaders/vShader0.vert', 'public/shaders/fShader0.frag', 'public/shaders/vShader1.vert',
      'public/shaders/fShader1.frag', 'public/shaders/vShader2.vert', 'public/shaders/fShader2.frag',
    ]);
    expect(where(8)).toEqual(['src/chapters/ch8/fShaderFog.frag', 'src/chapters/ch8/vShaderTex.vert', 'src/chapters/ch8/fShaderTex.frag']);
  });

  it.each(listed.map((x) => [x.listing.id, x] as const))('%s is its file, line for line, highlighted', (_, { chapter, listing }) => {
    const file = read(listing.file);
    const figure = figureHtml(chapter.result.html, `id="${listing.id}"`);
    const code = codeOf(figure);
    expect(textOf(code)).toBe(file);
    const lines = linesOf(code);
    expect(lines.map(([id]) => id)).toEqual(file.replace(/\n$/, '').split('\n').map((_, i) => `${listing.id}-${i + 1}`));
    expect(listing.lines).toBe(lines.length);
    // every line is an element of its own, the line breaks stand between them
    expect(code.split('</span>\n<span id="').length).toBe(lines.length);
    expect(code.endsWith('</span>\n')).toBe(true);
    expect(code).toContain('<span class="tok-k">');
    expect(code).toContain('<span class="tok-c">//');
  });

  it.each(listed.map((x) => [x.listing.id, x] as const))('%s: the marked lines are the ones asked for, and its caption names the file', (_, { chapter, listing }) => {
    const figure = figureHtml(chapter.result.html, `id="${listing.id}"`);
    const marked = linesOf(codeOf(figure)).filter(([, cls]) => cls === 'mark').map(([id]) => Number(id.split('-').pop()));
    expect(marked).toEqual(listing.marks);
    const text = chapter.text.source;
    const asked = new RegExp(`data-listing="${listing.file}"(?: data-mark="([^"]*)")? id="${listing.id}"`).exec(text);
    expect(asked, `the <pre> of ${listing.id} in ${chapter.text.name}`).not.toBeNull();
    expect(parseMarks(asked![1] ?? '', listing.lines)).toEqual({ lines: new Set(listing.marks) });
    const served = listing.file.startsWith('public/') ? listing.file.slice('public/'.length) : undefined;
    expect(figure).toContain(served === undefined
      ? `</a> <code>${listing.file}</code></figcaption>`
      : `</a> <a href="../${served}"><code>${listing.file}</code></a></figcaption>`);
    expect(chapter.result.labels.get(listing.id)).toBe(listing.label);
    expect(chapter.result.labels.get(`${listing.id}-1`)).toBe('Zeile 1');
  });

  it('the text links only to marked lines, and every listing is linked from the text', () => {
    for (const { chapter } of listed) {
      const text = chapter.text.source;
      for (const m of text.matchAll(/href="#(listing-[a-z0-9]+)-(\d+)"/g)) {
        const listing = chapter.result.listings.find((l) => l.id === m[1]);
        expect(listing, m[0]).toBeDefined();
        expect(listing!.marks, `${chapter.text.name}: ${m[0]} links to an unmarked line`).toContain(Number(m[2]));
      }
    }
    for (const { chapter, listing } of listed) {
      if (listing.id === 'listing-fshader2') continue; // the pass-through half of the Gouraud pair: nothing to explain
      expect(chapter.text.source, listing.id).toMatch(new RegExp(`href="#${listing.id}-\\d+"`));
    }
  });

  // What the text says about a line; a shader edited so that its lines move must move the marks too.
  const explained: [string, number, string][] = [
    ['listing-vshader0', 4, 'in vec4 vPosition'], ['listing-vshader0', 5, 'in vec4 vColor'],
    ['listing-vshader0', 7, 'out vec4 fColor'], ['listing-vshader0', 10, 'gl_Position = vPosition'], ['listing-vshader0', 11, 'fColor = vColor'],
    ['listing-fshader0', 3, 'precision highp float'], ['listing-fshader0', 9, 'fragColor = fColor'],
    ['listing-vshader1', 5, 'uniform mat4 M, V, P'], ['listing-vshader1', 6, 'uniform mat4 normalMatrix'], ['listing-vshader1', 17, 'V * M * vPosition'],
    ['listing-vshader1', 19, 'gl_Position = P * vEyeCoord'], ['listing-vshader1', 22, 'V * normalMatrix * vec4(vNormal, 0.0)'],
    ['listing-fshader1', 19, 'shadingLevel < 1'], ['listing-fshader1', 23, 'toEye = -normalize(fPosition.xyz)'],
    ['listing-fshader1', 24, 'normal = normalize(fNormal.xyz)'], ['listing-fshader1', 25, 'toLight = normalize(lightPosition.xyz - fPosition.xyz)'],
    ['listing-fshader1', 31, 'ndotl < 0.0 || ndotl * ndote < 0.0'], ['listing-fshader1', 35, '(ambient + diffuse * ndotl)'],
    ['listing-fshader1', 36, 'halfway = normalize(toLight + toEye)'], ['listing-fshader1', 38, 'ndoth > 0.0'],
    ['listing-fshader1', 39, 'pow(ndoth, specExp)'], ['listing-fshader1', 41, 'min(color, vec3(1.0))'],
    ['listing-vshader2', 17, 'vec3 lit('], ['listing-vshader2', 35, 'V * normalMatrix * vec4(vNormal, 0.0)'], ['listing-vshader2', 36, 'lit(vEyeCoord.xyz'],
    ['listing-fshaderfog', 36, 'z = -fPosition.z'], ['listing-fshaderfog', 38, 'fogMode == 1'], ['listing-fshaderfog', 40, 'exp(-dz * dz)'],
    ['listing-fshaderfog', 42, '1.0 - z / fogEnd'], ['listing-fshaderfog', 44, 's * computedColor + (1.0 - s) * fogColor'],
    ['listing-vshadertex', 10, 'layout(location = 3) in vec2 vTexCoord'], ['listing-vshadertex', 23, 'fTexCoord = vTexCoord'],
    ['listing-fshadertex', 11, 'uniform sampler2D tex'], ['listing-fshadertex', 18, 'texture(tex, fTexCoord)'],
  ];
  it.each(explained)('%s line %i holds %s, and is marked', (id, line, text) => {
    const { chapter, listing } = listed.find((x) => x.listing.id === id)!;
    expect(read(listing.file).split('\n')[line - 1]).toContain(text);
    expect(listing.marks).toContain(line);
    expect(textOf(lineHtml(codeOf(figureHtml(chapter.result.html, `id="${id}"`)), `${id}-${line}`))).toContain(text);
  });

  it('every shader the demos compile is shown in a listing, taken from the very file they import', () => {
    const imported = new Set<string>();
    const walk = (dir: string): void => {
      for (const name of readdirSync(resolve(root, dir))) {
        const path = posix.join(dir, name);
        if (statSync(resolve(root, path)).isDirectory()) walk(path);
        else if (path.endsWith('.ts')) {
          for (const m of read(path).matchAll(/from '([^']+\.(?:vert|frag))\?raw'/g)) {
            imported.add(relative(root, join(dirname(resolve(root, path)), m[1]!)).split('\\').join('/'));
          }
        }
      }
    };
    walk('src');
    expect(imported.size).toBeGreaterThanOrEqual(9);
    expect([...imported].sort()).toEqual(listed.map((x) => x.listing.file).sort());
  });

  it('a linked line gets the label "Zeile n"; a written link text stays', () => {
    const ch1 = site.chapters.find((c) => c.info.number === 1)!;
    const html = resolveLinks(ch1.result.html, 'kapitel/1.html', ch1.result.labels, site, ch1.text.name);
    expect(html).toContain('<a href="#listing-fshader1-31">Zeile 31</a>');
    expect(html).toContain('<a href="#listing-fshader1-36">Zeile 36</a>');
    expect(html).toContain('<a href="#listing-fshader1-23">Zeilen 23–25</a>');
  });
});

describe('the listing element of the text format', () => {
  const files: Record<string, string> = {
    'public/shaders/a.frag': '#version 300 es\n/* two\nlines */\nout vec4 c; // <out>\n',
    'src/chapters/ch1/b.vert': 'void main() {}',
  };
  const opts = (over: Partial<ChapterOptions> = {}): ChapterOptions => ({
    file: 'text.html', chapterNumber: 1, demoSource: () => undefined, missingDemo: 'omit', warn: () => {},
    listingSource: (p) => files[p], ...over,
  });

  it('becomes a numbered figure: caption with the served file, one element per line, marks, labels', () => {
    const r = processChapter('<p>x</p>\n<pre class="listing" data-listing="public/shaders/a.frag" data-mark="2-3" id="listing-a"></pre>\n<pre class="listing" data-listing="src/chapters/ch1/b.vert" id="listing-b" data-caption="Der Shader $b$"></pre>', opts());
    expect(r.listings).toEqual([
      { id: 'listing-a', file: 'public/shaders/a.frag', label: 'Listing 1.1', marks: [2, 3], lines: 4 },
      { id: 'listing-b', file: 'src/chapters/ch1/b.vert', label: 'Listing 1.2', marks: [], lines: 1 },
    ]);
    expect(r.html).toContain('<figure class="listing" id="listing-a" data-file="public/shaders/a.frag"><figcaption><a class="listing-nr" href="#listing-a">Listing 1.1</a> <a href="../shaders/a.frag"><code>public/shaders/a.frag</code></a></figcaption><pre><code class="language-glsl">'
      + '<span id="listing-a-1"><span class="tok-k">#version</span> <span class="tok-n">300</span> es</span>\n'
      + '<span id="listing-a-2" class="mark"><span class="tok-c">/* two</span></span>\n'
      + '<span id="listing-a-3" class="mark"><span class="tok-c">lines */</span></span>\n'
      + '<span id="listing-a-4"><span class="tok-k">out vec4</span> c; <span class="tok-c">// &lt;out&gt;</span></span>\n</code></pre></figure>');
    // not served: the path without a link; the caption's formula is typeset
    expect(r.html).toMatch(/<a class="listing-nr" href="#listing-b">Listing 1\.2<\/a> <code>src\/chapters\/ch1\/b\.vert<\/code> Der Shader <math><mi>b<\/mi><\/math><\/figcaption>/);
    expect(r.html).toContain('<span id="listing-b-1"><span class="tok-k">void</span> main() {}</span></code>');
    expect(r.labels.get('listing-a')).toBe('Listing 1.1');
    expect(r.labels.get('listing-a-4')).toBe('Zeile 4');
    expect(r.labels.has('listing-a-5')).toBe(false);
  });

  it('keeps the source lines, so an error after a listing names its line', () => {
    expect(() => processChapter('<pre class="listing" data-listing="public/shaders/a.frag"\n  id="listing-a">\n</pre>\n<p>$\\frac{1}$</p>', opts()))
      .toThrow(/^text\.html:4: cannot typeset/);
  });

  it.each([
    ['<pre class="listing" data-listing="public/shaders/nope.frag" id="listing-a"></pre>', /^text\.html:2: listing listing-a: public\/shaders\/nope\.frag does not exist/],
    ['<pre class="listing" data-listing="public/shaders/a.frag" data-mark="5" id="listing-a"></pre>', /^text\.html:2: listing listing-a \(public\/shaders\/a\.frag\): data-mark="5": line 5 is outside the file \(lines 1-4\)/],
    ['<pre class="listing" data-listing="public/shaders/a.frag" data-mark="3-9" id="listing-a"></pre>', /^text\.html:2: .*line 9 is outside the file/],
    ['<pre class="listing" data-listing="public/shaders/a.frag" data-mark="0" id="listing-a"></pre>', /^text\.html:2: .*line 0 is outside the file/],
    ['<pre class="listing" data-listing="public/shaders/a.frag" data-mark="3-2" id="listing-a"></pre>', /^text\.html:2: .*the range 3-2 runs backwards/],
    ['<pre class="listing" data-listing="public/shaders/a.frag" data-mark="two" id="listing-a"></pre>', /^text\.html:2: .*"two" is neither a line/],
    ['<pre class="listing" data-listing="public/shaders/a.frag" id="a"></pre>', /^text\.html:2: listing id "a" must look like listing-/],
    ['<pre class="listing" data-listing="public/shaders/a.frag"></pre>', /^text\.html:2: <pre class="listing"> without id/],
    ['<pre class="listing" id="listing-a"></pre>', /^text\.html:2: listing listing-a without data-listing/],
    ['<pre class="listing" data-listing="README.md" id="listing-a"></pre>', /^text\.html:2: listing listing-a: no highlighter for README\.md/],
    ['<pre class="listing" data-listing="../secret.ts" id="listing-a"></pre>', /^text\.html:2: .*must be a path from the project root/],
    ['<pre class="listing" data-listing="public/shaders/a.frag" id="listing-a">void main() {}</pre>', /^text\.html:2: listing listing-a: leave the <pre> empty/],
    ['<pre class="listing" data-listing="public/shaders/a.frag" id="listing-a"></pre><pre class="listing" data-listing="public/shaders/a.frag" id="listing-a"></pre>', /^text\.html:2: id "listing-a" used twice/],
  ])('fails the build with file and line: %s', (src, message) => {
    expect(() => processChapter(`<p>x</p>\n${src}`, opts())).toThrow(message);
  });

  it('leaves other <pre> blocks alone', () => {
    const src = '<pre><code>a &lt; b</code></pre><pre class="listings-note">x</pre>';
    expect(processChapter(src, opts()).html).toBe(src);
  });
});

describe('highlighting line by line', () => {
  it('GLSL: directives, types and qualifiers as keywords, numbers, comments; everything escaped', () => {
    expect(highlightGlsl('#version 300 es\nuniform vec4 p; // a < b\nfloat x = 1.0 + .5e2 * vec3(2).x;')).toBe(
      '<span class="tok-k">#version</span> <span class="tok-n">300</span> es\n<span class="tok-k">uniform</span> <span class="tok-k">vec4</span> p; <span class="tok-c">// a &lt; b</span>\n'
      + '<span class="tok-k">float</span> x = <span class="tok-n">1.0</span> + <span class="tok-n">.5e2</span> * <span class="tok-k">vec3</span>(<span class="tok-n">2</span>).x;',
    );
    expect(highlightGlsl('fColor.rgb; x2 = 2u;')).toBe('fColor.rgb; x2 = <span class="tok-n">2u</span>;');
  });

  it('closes a token at the end of a line and opens it again on the next, and merges neighbours of one kind', () => {
    expect(highlightLines('a /* b\nc */ d\n', 'glsl')).toEqual(['a <span class="tok-c">/* b</span>', '<span class="tok-c">c */</span> d']);
    expect(highlightLines('const s = `x\n\ny`;', 'ts')).toEqual(['<span class="tok-k">const</span> s = <span class="tok-s">`x</span>', '', '<span class="tok-s">y`</span>;']);
    expect(highlightLines('in  vec4 a;', 'glsl')).toEqual(['<span class="tok-k">in  vec4</span> a;']);
    expect(highlightLines('', 'ts')).toEqual(['']);
    expect(highlightLines('\n\n', 'ts')).toEqual(['', '']);
  });

  it('highlightTs is the Code disclosure highlighter as before', () => {
    const src = "import { x } from './y';\n/* a\n b */ const n = 2e3; // <c>\n";
    expect(highlightTs(src)).toBe(
      '<span class="tok-k">import</span> { x } <span class="tok-k">from</span> <span class="tok-s">\'./y\'</span>;\n'
      + '<span class="tok-c">/* a\n b */</span> <span class="tok-k">const</span> n = <span class="tok-n">2e3</span>; <span class="tok-c">// &lt;c&gt;</span>\n',
    );
  });

  it('knows the languages by the file name', () => {
    expect(['a.ts', 'a.vert', 'a.frag', 'a.glsl', 'a.js'].map(languageOf)).toEqual(['ts', 'glsl', 'glsl', 'glsl', undefined]);
  });

  it('listingCode: the text is the source, also without a final line break; named anchors go first in their line', () => {
    const code = listingCode('a\nb', 'ts', 'p', new Set([2]), new Map([[1, ['p-a']]]));
    expect(code).toBe('<pre><code class="language-ts"><span id="p-1"><span id="p-a"></span>a</span>\n<span id="p-2" class="mark">b</span></code></pre>');
    expect(textOf(code)).toBe('a\nb');
    expect(lineCount('a\nb')).toBe(2);
    expect(lineCount('a\nb\n')).toBe(2);
    expect(listingCode('x\n'.repeat(100), 'ts', 'p')).toContain('<code class="language-ts wide">');
  });
});

describe('the Quelltext page', () => {
  const page = site.quelltext!;

  it('names the helper classes of 1.8.1–1.8.7 and their source files', () => {
    expect(sourceFiles.map((f) => f.file)).toEqual([
      'src/gl/shaders.ts', 'src/gl/vertex-array.ts', 'src/gl/transform.ts',
      'src/math/vec3.ts', 'src/math/vec4.ts', 'src/math/mat3.ts', 'src/math/mat4.ts',
    ]);
  });

  it.each(sourceFiles.map((f) => [f.file, f] as const))('shows the full text of %s, with an anchor on every line', (_, f) => {
    const file = read(f.file);
    const figure = figureHtml(page.html, `data-file="${f.file}"`);
    const code = codeOf(figure);
    expect(textOf(code)).toBe(file);
    expect(linesOf(code).map(([id]) => id)).toEqual(file.replace(/\n$/, '').split('\n').map((_l, i) => `quelltext-${f.slug}-${i + 1}`));
    expect(page.html).toContain(`<section class="source-file" id="quelltext-${f.slug}">`);
    expect(page.labels.get(`quelltext-${f.slug}`)).toBe(`Quelltext von ${f.title}`);
  });

  it('gives every class, function and method an anchor, where its comment begins', () => {
    const at = (slug: string, name: string): number => {
      const f = sourceFiles.find((s) => s.slug === slug)!;
      const code = codeOf(figureHtml(page.html, `data-file="${f.file}"`));
      const before = code.slice(0, code.indexOf(`<span id="quelltext-${slug}-${name}"></span>`));
      expect(before.length, `${slug}-${name}`).toBeGreaterThan(0);
      // the line the anchor stands in: the last line opened before it
      return Number([...before.matchAll(new RegExp(`<span id="quelltext-${slug}-(\\d+)"`, 'g'))].pop()![1]);
    };
    const lines = (file: string) => read(file).split('\n');
    for (const [slug, name, file, declaration] of [
      ['transform', 'pushM', 'src/gl/transform.ts', '  pushM(): void {'],
      ['transform', 'popM', 'src/gl/transform.ts', '  popM(gl: WebGL2RenderingContext): Mat4 {'],
      ['mat4', 'lookAt', 'src/math/mat4.ts', '  static lookAt('],
      ['mat4', 'rotate', 'src/math/mat4.ts', '  static rotate('],
      ['shaders', 'initShaders', 'src/gl/shaders.ts', 'export function initShaders('],
      ['vertex-array', 'putVertex', 'src/gl/vertex-array.ts', '  putVertex('],
      ['vec3', 'cross', 'src/math/vec3.ts', '  cross('],
    ] as const) {
      const all = lines(file);
      const decl = all.findIndex((l) => l.startsWith(declaration)) + 1;
      expect(decl, declaration).toBeGreaterThan(0);
      const anchor = at(slug, name);
      // the anchor is on the declaration or on the first line of the comment right above it
      expect(anchor).toBeLessThanOrEqual(decl);
      for (let n = anchor; n < decl; n++) expect(all[n - 1]!.trim()).toMatch(/^(\/\/|\/\*|\*)/);
      expect(anchor === 1 || !/^\s*(\/\/|\/\*|\*)/.test(all[anchor - 2]!)).toBe(true);
    }
    expect(page.labels.get('quelltext-transform-pushM')).toBe('Transform.pushM');
    expect(page.labels.get('quelltext-mat4-lookAt')).toBe('Mat4.lookAt');
    expect(page.labels.get('quelltext-shaders-initShaders')).toBe('initShaders');
    expect(page.labels.get('quelltext-transform-12')).toBe('transform.ts, Zeile 12');
  });

  it('finds the members of our classes by their shape; overloads count once, private ones are not in the index', () => {
    const src = [
      '/** A. */', 'export class A {', '  static readonly ZERO = new A();', '  private x = 1;', '', '  // the one', '  /** B. */',
      '  static f(a: number): A;', '  static f(a: A): A;', '  static f(a: number | A): A {', '    return g(1);', '  }', '', '  private h(): void {}',
      '  get size(): number { return 1; }', '}', '', 'function g(n: number): A {', '  return new A();', '}', 'const k = 1;',
    ].join('\n');
    expect(membersOf(src).map((m) => [m.owner ?? '', m.name, m.line, m.anchorLine, m.isPrivate])).toEqual([
      ['', 'A', 2, 1, false], ['A', 'ZERO', 3, 3, false], ['A', 'f', 8, 6, false], ['A', 'h', 14, 14, true],
      ['A', 'size', 15, 15, false], ['', 'g', 18, 18, true],
    ]);
    const p = quelltextPage((path) => (path === 'a.ts' ? src : undefined), [{ file: 'a.ts', title: 'A', slug: 'a', section: '1.8.7', about: 'Die Klasse $A$ mit wenig.' }]);
    expect(p.html).toContain('<p class="source-members"><a href="#quelltext-a-A"><code>A</code></a> <a href="#quelltext-a-ZERO"><code>A.ZERO</code></a> <a href="#quelltext-a-f"><code>A.f</code></a> <a href="#quelltext-a-size"><code>A.size</code></a></p>');
    expect(p.html).toContain('<p>Die Klasse <math><mi>A</mi></math> mit wenig. Erklärt in <a href="kapitel/1.html#s-1-8-7"></a>.</p>');
    expect(p.html).toContain('<span id="quelltext-a-6"><span id="quelltext-a-f"></span>');
    expect(() => quelltextPage(() => undefined, [{ file: 'nope.ts', title: 'N', slug: 'n', section: '1.8', about: '' }])).toThrow(/shows nope\.ts, which does not exist/);
  });

  it('is a page of the site with its links checked: in the navigation of every page, linked from the start page', () => {
    const html = renderPage(readShell(read('quelltext.html'), 'quelltext.html'), 'quelltext.html', site);
    expect(html).toContain('<h1>Quelltext</h1>');
    expect(html).toContain('<a href="kapitel/1.html#s-1-8-4">Abschnitt 1.8.4</a>');
    expect(html).toContain('<a href="kapitel/1.html#listing-fshader1"><code>fShader1</code></a>');
    expect(html).not.toMatch(/ß/);
    for (const page of ['index.html', 'glossar.html', 'kapitel/1.html']) {
      const rendered = renderPage(readShell(read(page), page), page, site);
      const nav = /<nav class="site-nav"[^>]*>([\s\S]*?)<\/nav>/.exec(rendered)![1]!;
      expect([...nav.matchAll(/>([^<]+)<\/a>/g)].map((m) => m[1])).toEqual(['Kapitel', 'Glossar', 'Literatur', 'Quelltext']);
      expect(nav).toContain(`href="${page.includes('/') ? '../' : ''}quelltext.html"`);
    }
    expect(renderPage(readShell(read('index.html'), 'index.html'), 'index.html', site)).toMatch(/<main[\s\S]*<a href="quelltext\.html">Quelltext<\/a>/);
  });

  it('chapter links to it are checked against its anchors and labelled', () => {
    const ch1 = site.chapters.find((c) => c.info.number === 1)!;
    const resolve1 = (html: string) => resolveLinks(html, 'kapitel/1.html', ch1.result.labels, site, ch1.text.name);
    expect(resolve1('<a href="../quelltext.html#quelltext-transform-pushM"></a> <a href="../quelltext.html"></a>'))
      .toBe('<a href="../quelltext.html#quelltext-transform-pushM">Transform.pushM</a> <a href="../quelltext.html">Quelltext</a>');
    expect(() => resolve1('<a href="../quelltext.html#quelltext-transform-nope">x</a>')).toThrow(/the Quelltext page has no anchor "quelltext-transform-nope"/);
    // the files of public/ are pages of the site where they are served
    expect(resolve1('<a href="../shaders/fShader1.frag">f</a>')).toBe('<a href="../shaders/fShader1.frag">f</a>');
    expect(() => resolve1('<a href="../shaders/nope.frag">f</a>')).toThrow(/shaders\/nope\.frag is not a page of the site/);
    // the links of chapter 1's 1.8.x sections lead into it, written or made from a signature mark
    for (const id of ['quelltext-shaders-initShaders', 'quelltext-vertex-array', 'quelltext-transform', 'quelltext-transform-pushM', 'quelltext-vec3', 'quelltext-mat4', 'quelltext-mat4-lookAt']) {
      expect(ch1.result.html).toContain(`href="../quelltext.html#${id}"`);
    }
  });

  it('a site without the page (a test fixture) still checks the file exists', () => {
    const bare: Site = { root, chapters: [], glossary: [], fileExists: (p) => p === 'quelltext.html' };
    expect(resolveLinks('<a href="quelltext.html#x">Q</a>', 'index.html', new Map(), bare, 'f')).toContain('quelltext.html#x');
    expect(chapters.length).toBe(8);
  });
});
