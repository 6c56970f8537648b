// The book's search: German words to terms, the snippet around a hit, and the index taken from
// built pages (sections, figures, exercises, glossary, references; formulas and code left out).
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import MiniSearch from 'minisearch';
import { describe, expect, it } from 'vitest';
import { renderMath } from '../../../src/site/build/math.ts';
import { Window } from 'happy-dom';
import temml from 'temml';
import { loadDemoAspects } from '../../../src/site/build/headers.ts';
import { mathMacros } from '../../../src/site/build/math.ts';
import { mathText } from '../../../src/site/build/math-text.ts';
import { searchEntries } from '../../../src/site/build/search-index.ts';
import { readShell, renderPage } from '../../../src/site/build/shell.ts';
import { loadSite } from '../../../src/site/build/site.ts';
import { formulaEnd, formulaStart, searchTerm, searchWords, snippet, subEnd, subStart, supEnd, supStart } from '../../../src/site/search-terms.ts';

describe('searchTerm', () => {
  it('gives singular and plural the same term, also where the plural is Latin', () => {
    for (const [plural, singular] of [
      ['Matrizen', 'Matrix'], ['Drehmatrizen', 'Drehmatrix'], ['Vektoren', 'Vektor'], ['Indizes', 'Index'],
      ['Vertices', 'Vertex'], ['Ortsbasen', 'Ortsbasis'], ['Drehungen', 'Drehung'], ['Koordinaten', 'Koordinate'],
      ['Quaternionen', 'Quaternion'], ['Ebenen', 'Ebene'],
    ]) {
      expect(searchTerm(plural!), plural).toBe(searchTerm(singular!));
    }
  });

  it('does not make different words one', () => {
    expect(searchTerm('Matrix')).not.toBe(searchTerm('Vektor'));
    expect(searchTerm('Basis')).not.toBe(searchTerm('Base'.concat('ball')));
  });

  it('reads ß as ss, ignores case, drops common little words and keeps numbers', () => {
    expect(searchTerm('heißt')).toBe(searchTerm('heisst'));
    expect(searchTerm('NEBEL')).toBe(searchTerm('Nebel'));
    for (const w of ['der', 'und', 'ist', 'x']) expect(searchTerm(w), w).toBeNull();
    expect(searchTerm('2025')).toBe('2025');
  });
});

describe('searchWords', () => {
  it('splits at everything but letters and digits, keeps section numbers, skips formulas', () => {
    expect(searchWords('Die Ebene (2.3) ist «eben»; Kapitel 5.4.1!')).toEqual(['Die', 'Ebene', '2.3', 'ist', 'eben', 'Kapitel', '5.4.1']);
    expect(searchWords(`Für ${formulaStart}x⃗ = M·y${formulaEnd} gilt`)).toEqual(['Für', 'gilt']);
  });
});

describe('snippet', () => {
  const terms = (...words: string[]): Set<string> => new Set(words.map((w) => searchTerm(w)!));

  it('marks every form of the searched word and cuts at spaces around the first hit', () => {
    const text = `${'Anfang '.repeat(30)}Zwei Matrizen werden multipliziert, das Produkt ist wieder eine Matrix. ${'Ende '.repeat(40)}`;
    const parts = snippet(text, terms('Matrix'), 120);
    expect(parts.filter((p) => p.kind === 'hit').map((p) => p.text)).toEqual(['Matrizen', 'Matrix']);
    expect(parts[0]!.text.startsWith('… ')).toBe(true);
    expect(parts[parts.length - 1]!.text.endsWith(' …')).toBe(true);
    const joined = parts.map((p) => p.text).join('');
    expect(joined.length).toBeLessThanOrEqual(125);
    expect(joined).not.toMatch(/… \S*nfan\b|Anfan …/);   // never half a word
  });

  it('shows a formula as a formula part and never marks its letters', () => {
    const text = `Die Ebene ${formulaStart}E: x = 0${formulaEnd} ist eine Ebene.`;
    expect(snippet(text, terms('Ebene'))).toEqual([
      { kind: 'text', text: 'Die ' }, { kind: 'hit', text: 'Ebene' }, { kind: 'text', text: ' ' },
      { kind: 'formula', text: 'E: x = 0' }, { kind: 'text', text: ' ist eine ' }, { kind: 'hit', text: 'Ebene' }, { kind: 'text', text: '.' },
    ]);
  });

  it('does not cut into a formula', () => {
    const text = `${'Wort '.repeat(20)}${formulaStart}a+b+c+d+e+f+g+h${formulaEnd} Nebel`;
    const parts = snippet(text, terms('Nebel'), 30);
    const formula = parts.find((p) => p.kind === 'formula');
    expect(formula?.text).toBe('a+b+c+d+e+f+g+h');
  });

  it('without a hit shows the beginning', () => {
    expect(snippet('Kurzer Text.', terms('Nebel'))).toEqual([{ kind: 'text', text: 'Kurzer Text.' }]);
  });
});

describe('searchEntries', () => {
  const chapter = renderMath(`<main><section id="s-2-3" data-nr="2.3">
<h2><a class="secnr" href="#s-2-3">2.3</a> Das Vektorprodukt</h2>
<p>Das Vektorprodukt $\\vec a \\times \\vec b$ von $a \\in \\mathbb{R}^3$ steht senkrecht.</p>
$$c_1 = a_2 b_3 - a_3 b_2 \\tag{2.12}$$
<figure class="demo" id="fig-cross"><div class="demo-body">Platzhalter</div><figcaption><a class="fig-nr" href="#fig-cross">Abbildung 2.7</a> Das Parallelogramm und sein Normalenvektor.</figcaption>
<details class="code"><summary>Code</summary><pre><code>const geheim = 1;</code></pre></details></figure>
<aside class="aufgabe" id="aufgabe-normale"><p class="aufgabe-head"><a class="aufgabe-nr" href="#aufgabe-normale">Aufgabe 2.4</a></p><p>Berechnen Sie die Normale.</p></aside>
<section id="s-2-3-1" data-nr="2.3.1"><h3><a class="secnr" href="#s-2-3-1">2.3.1</a> Rechengesetze</h3><p>Antikommutativ.</p></section>
</section></main>`, 'test').html;
  const glossary = '<main><dl><dt id="g-matrix">Matrix</dt><dd><p>Ein Zahlenschema.</p><p class="refs">Erklärt in <a href="#">Abschnitt 3.1</a></p></dd></dl></main>';
  const references = '<main><section id="notizen"><h2>Literatur der Notizen</h2><ol><li id="ref-1">D. Shreiner: <cite>OpenGL Programming Guide</cite>.</li></ol></section></main>';
  const entries = searchEntries([
    { file: 'kapitel/2.html', html: chapter }, { file: 'glossar.html', html: glossary },
    { file: 'literatur.html', html: references }, { file: 'quelltext.html', html: '<main><p>Code</p></main>' },
  ]);
  const byUrl = new Map(entries.map((e) => [e.url, e]));

  it('has one entry per section, figure, exercise, glossary term and reference, and none for other pages', () => {
    expect([...byUrl.keys()]).toEqual([
      'kapitel/2.html#s-2-3', 'kapitel/2.html#fig-cross', 'kapitel/2.html#aufgabe-normale', 'kapitel/2.html#s-2-3-1',
      'glossar.html#g-matrix', 'literatur.html#ref-1',
    ]);
  });

  it('names where each entry stands and its title, without the section number', () => {
    expect(byUrl.get('kapitel/2.html#s-2-3')).toMatchObject({ where: 'Kapitel 2 · 2.3', title: 'Das Vektorprodukt', label: '' });
    expect(byUrl.get('kapitel/2.html#fig-cross')).toMatchObject({ where: 'Kapitel 2 · 2.3', title: 'Das Vektorprodukt', label: 'Abbildung 2.7', text: 'Das Parallelogramm und sein Normalenvektor.' });
    expect(byUrl.get('kapitel/2.html#aufgabe-normale')).toMatchObject({ label: 'Aufgabe 2.4', text: 'Berechnen Sie die Normale.' });
    expect(byUrl.get('kapitel/2.html#s-2-3-1')).toMatchObject({ where: 'Kapitel 2 · 2.3.1', title: 'Rechengesetze', text: 'Antikommutativ.' });
    expect(byUrl.get('glossar.html#g-matrix')).toMatchObject({ where: 'Glossar', title: 'Matrix', text: 'Ein Zahlenschema.' });
    expect(byUrl.get('literatur.html#ref-1')).toMatchObject({ where: 'Literatur', title: 'Literatur der Notizen', text: 'D. Shreiner: OpenGL Programming Guide.' });
  });

  it('keeps a section\'s own text: inline formulas as readable text between markers, no display formula, no code, no nested parts', () => {
    const text = byUrl.get('kapitel/2.html#s-2-3')!.text;
    expect(text).toBe(`Das Vektorprodukt ${formulaStart}a⃗×b⃗${formulaEnd} von ${formulaStart}a ∈ ℝ³${formulaEnd} steht senkrecht. (2.12)`);
    for (const e of entries) expect(e.text, e.url).not.toMatch(/geheim|Platzhalter|c₁|Antikommutativ.*Antikommutativ/);
  });

  it('finds "Matrizen" in an index built the way the page builds it', () => {
    const index = new MiniSearch({ fields: ['title', 'text'], tokenize: searchWords, processTerm: searchTerm });
    index.addAll(entries.map((e, id) => ({ id, title: e.title, text: e.text })));
    expect(index.search('Matrizen').map((r) => entries[r.id as number]!.url)).toEqual(['glossar.html#g-matrix']);
    // a letter of a formula is not a word of the text
    expect(index.search('b', { prefix: false })).toEqual([]);
  });
});

const root = resolve(__dirname, '../../..');
const site = loadSite({ root, missingDemo: 'error', warn: () => {}, demoAspects: await loadDemoAspects(root) });

describe('a formula in a snippet', () => {
  const window = new Window();
  /** The snippet text of a formula as the build gives it, from its TeX through Temml's MathML. */
  const text = (tex: string): string => {
    const doc = new window.DOMParser().parseFromString(temml.renderToString(tex, { macros: { ...mathMacros } }), 'text/html') as unknown as Document;
    return mathText(doc.querySelector('math')!);
  };
  const sub = (s: string): string => `${subStart}${s}${subEnd}`;
  const sup = (s: string): string => `${supStart}${s}${supEnd}`;

  it('is shown as the page shows it, not as TeX: the examples of the issue', () => {
    expect(text('\\R^m')).toBe('ℝᵐ');
    expect(text("\\vv{x}' = (1 - \\cos\\varphi) \\, (\\vv{x} \\cdot \\vv{a}) \\, \\vv{a}")).toBe('x⃗′ = (1−cos φ) (x⃗⋅a⃗) a⃗');
    expect(text("\\Delta x = x_{P'} - x_{P''}")).toBe(`Δx = x${sub('P′')}−x${sub('P″')}`);
    expect(text('s = e^{-(d z)^2}')).toBe('s = e⁻⁽ᵈᶻ⁾²');
  });

  it('writes scripts in Unicode where it has them, and a script it cannot write between the markers of <sub> and <sup>', () => {
    expect(text('x_1 + a_{ij} + A^{-1} + A^{T} + 90^\\circ')).toBe('x₁+aᵢⱼ+A⁻¹+Aᵀ+90°');
    expect(text('x_\\text{left} \\le x\' \\le x_\\text{right}')).toBe(`x${sub('left')} ≤ x′ ≤ x${sub('right')}`);
    expect(text('\\R^{m \\times n}')).toBe(`ℝ${sup('m×n')}`);
    expect(text('\\sqrt{14} \\cdot \\sqrt{1 - q_0^2}')).toBe('√14⋅√(1−q₀²)');
    expect(text('\\frac{\\vv{a} + \\vv{b}}{2} = \\tfrac{5}{3}')).toBe('(a⃗+b⃗)/2 = 5/3');
    expect(text('\\frac{\\sqrt{3}}{2} + \\frac{1}{|\\vv{x}|}')).toBe('√3/2+1/|x⃗|');
    expect(text('\\overline{q} \\ne q')).toBe('q̄ ≠ q');
    expect(text('R = \\begin{pmatrix} 1 & 0 \\\\ 0 & 1 \\end{pmatrix}')).toBe('R = (1 0; 0 1)');
    expect(text('\\operatorname{Spur}(A) = 1 + 2\\cos\\varphi')).toBe('Spur(A) = 1+2 cos φ');
  });

  // the index of every page of the book: a few seconds of DOM parsing on a loaded machine
  it('never shows TeX or an invisible operator in the search index of the book', { timeout: 60_000 }, () => {
    const files = [...site.chapters.map((c) => c.info.file), 'glossar.html', 'literatur.html'];
    const built = files.map((file) => ({ file, html: renderPage(readShell(readFileSync(resolve(root, file), 'utf8'), file), file, site) }));
    const formulas = searchEntries(built).flatMap((e) => [...e.text.matchAll(new RegExp(`${formulaStart}([^${formulaEnd}]*)${formulaEnd}`, 'g'))].map((m) => `${e.url}: ${m[1]}`));
    expect(formulas.length).toBeGreaterThan(500);
    expect(formulas.filter((f) => /[\^_\u2061-\u2064]/.test(f))).toEqual([]);
    expect(formulas.filter((f) => /√$|√ /.test(f))).toEqual([]);
  });
});
