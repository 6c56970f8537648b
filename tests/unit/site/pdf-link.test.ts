// The PDF's offer on the pages (src/site/build/pdf-link.ts): written as a note that the PDF is not
// there, turned into the download link once the PDF is printed beside the pages.
import { describe, expect, it } from 'vitest';
import { pdfOffer, withPdfLinks } from '../../../src/site/build/pdf-link.ts';

const fromChapter = (target: string): string => `../${target}`;
const fromStart = (target: string): string => target;

describe('the PDF offer', () => {
  it('is written as a note without a link, keeping the target the link will have', () => {
    const note = pdfOffer(fromChapter, 'kapitel-3');
    expect(note).not.toContain('<a ');
    expect(note).toContain('Eine PDF-Ausgabe liegt dieser Fassung des Buchs nicht bei.');
    expect(note).toContain('data-pdf="../mathe-3d-grafik.pdf#nameddest=kapitel-3"');
  });

  it('becomes the download link to the same place, and nothing else on the page changes', () => {
    const page = `<header><h1>Kapitel 3</h1>${pdfOffer(fromChapter, 'kapitel-3')}</header>\n<p class="pdf-what">Text</p>\n${pdfOffer(fromStart)}`;
    const { html, count } = withPdfLinks(page);
    expect(count).toBe(2);
    expect(html).toBe('<header><h1>Kapitel 3</h1><p class="pdf-download"><a href="../mathe-3d-grafik.pdf#nameddest=kapitel-3" download>Als PDF herunterladen</a> '
      + '<span class="pdf-what">(das ganze Buch, A4, jede Abbildung im Anfangszustand)</span></p></header>\n<p class="pdf-what">Text</p>\n'
      + '<p class="pdf-download"><a href="mathe-3d-grafik.pdf" download>Als PDF herunterladen</a> '
      + '<span class="pdf-what">(das ganze Buch, A4, jede Abbildung im Anfangszustand)</span></p>');
  });

  it('is linked once: a page linked already stays as it is', () => {
    const { html } = withPdfLinks(pdfOffer(fromStart));
    expect(withPdfLinks(html)).toEqual({ html, count: 0 });
  });
});
