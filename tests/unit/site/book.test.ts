// The print edition's page builder (src/site/build/book.ts): links between pages become links
// inside the one document, ids stay unique, and a link to an id the book lacks fails the build.
import { describe, expect, it } from 'vitest';
import { bookLinks, checkIds } from '../../../src/site/build/book.ts';

const parts = new Map([['index.html', 'buch-start'], ['kapitel/1.html', 'kapitel-1'], ['kapitel/2.html', 'kapitel-2'], ['glossar.html', 'glossar']]);

describe('bookLinks', () => {
  it('turns links into the pages of the book into links to their ids in it', () => {
    expect(bookLinks('<a href="2.html#eq-2-6">(2.6)</a>', 'kapitel/1.html', parts)).toBe('<a href="#eq-2-6">(2.6)</a>');
    expect(bookLinks('<a href="../glossar.html#g-viewport">Viewport</a>', 'kapitel/1.html', parts)).toBe('<a href="#g-viewport">Viewport</a>');
    expect(bookLinks('<a href="kapitel/2.html">Kapitel 2</a>', 'glossar.html', parts)).toBe('<a href="#kapitel-2">Kapitel 2</a>');
    expect(bookLinks('<a class="secnr" href="#s-1-3">1.3</a>', 'kapitel/1.html', parts)).toBe('<a class="secnr" href="#s-1-3">1.3</a>');
  });

  it('takes a renamed id where the target part had to rename it', () => {
    const renames = new Map([['kapitel/2.html', new Map([['term-viewport', 'kapitel-2-term-viewport']])]]);
    expect(bookLinks('<a href="kapitel/2.html#term-viewport">Abschnitt 2.1</a>', 'glossar.html', parts, renames))
      .toBe('<a href="#kapitel-2-term-viewport">Abschnitt 2.1</a>');
    expect(bookLinks('<a href="#term-viewport">hier</a>', 'kapitel/2.html', parts, renames)).toBe('<a href="#kapitel-2-term-viewport">hier</a>');
  });

  it('keeps external links and the text of links to pages outside the book', () => {
    expect(bookLinks('<a href="https://temml.org/" rel="noopener">Temml</a>', 'kapitel/1.html', parts)).toBe('<a href="https://temml.org/" rel="noopener">Temml</a>');
    expect(bookLinks('<a href="../quelltext.html#quelltext-mat4">Mat4</a>', 'kapitel/1.html', parts)).toBe('<span class="book-offsite">Mat4</span>');
    expect(bookLinks('<a href="../shaders/fShader1.frag"><code>fShader1.frag</code></a>', 'kapitel/1.html', parts))
      .toBe('<span class="book-offsite"><code>fShader1.frag</code></span>');
  });
});

describe('checkIds', () => {
  it('accepts unique ids and links to them', () => {
    expect(() => checkIds('<section id="a"><a href="#b">x</a><p id="b"></p></section>')).not.toThrow();
  });
  it('fails on an id used twice, also the page shell\'s own', () => {
    expect(() => checkIds('<p id="a"></p><div id="a"></div>')).toThrow(/buch\.html: ids used more than once in the book: a/);
    expect(() => checkIds('<p id="inhalt"></p>')).toThrow(/more than once.*inhalt/);
  });
  it('fails on a link to an id the book lacks', () => {
    expect(() => checkIds('<a href="#nirgends">x</a>')).toThrow(/links to ids the book does not have: nirgends/);
  });
});
