// "Als PDF herunterladen" on the start page and at the head of every chapter. The PDF is printed
// from the built pages (scripts/pdf.mts prints buch.html), so it cannot exist yet when they are
// written: the build writes a note that the PDF is not there, and the print, once it has written
// <dir>/mathe-3d-grafik.pdf, turns each note into the link (withPdfLinks). So every page says what
// the directory beside it holds: a static host serves it right with no script and no request asking.
import { bookPdf } from './book.ts';

/** The note the build writes where the link will go; it keeps the link's target for the print. */
export function pdfOffer(href: (target: string) => string, place?: string): string {
  const target = pdfTarget(href, place);
  return `<p class="pdf-download" data-pdf="${target}">Eine PDF-Ausgabe liegt dieser Fassung des Buchs nicht bei.</p>`;
}

/**
 * The link to the PDF from a page (`href` makes the address relative to it). From a chapter it
 * names the chapter's place in the PDF (a named destination, `#nameddest=kapitel-3`), where a PDF
 * viewer opens it.
 */
function pdfTarget(href: (target: string) => string, place?: string): string {
  return href(bookPdf) + (place ? `#nameddest=${place}` : '');
}

function pdfLink(target: string): string {
  return `<p class="pdf-download"><a href="${target}" download>Als PDF herunterladen</a> <span class="pdf-what">(das ganze Buch, A4, jede Abbildung im Anfangszustand)</span></p>`;
}

const note = /<p class="pdf-download" data-pdf="([^"<>]*)">[^<]*<\/p>/g;

/** A built page with every note of pdfOffer turned into the link to the PDF; `count` notes were. */
export function withPdfLinks(html: string): { html: string; count: number } {
  let count = 0;
  const linked = html.replace(note, (_, target: string) => {
    count++;
    return pdfLink(target);
  });
  return { html: linked, count };
}
