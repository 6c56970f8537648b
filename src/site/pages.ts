// Page metadata of the site: the eight chapters of the notes and the extra pages.
// Used at build time by src/site/build (navigation, start page, glossary) — no DOM here.

export interface ChapterInfo {
  /** Folder name under src/chapters and value of `<body data-page>`, e.g. 'ch1'. */
  readonly id: string;
  /** Chapter number as in the notes. */
  readonly number: number;
  /** Page path relative to the site root, e.g. 'kapitel/1.html'. */
  readonly file: string;
  /** German title as in the notes. */
  readonly title: string;
  /** One line: what the reader will be able to do after the chapter. */
  readonly summary: string;
}

export const chapters: readonly ChapterInfo[] = [
  {
    id: 'ch1', number: 1, file: 'kapitel/1.html', title: 'Grundlagen von OpenGL',
    summary: 'Die drei Koordinatensysteme, die Matrizen M, V und P und die Rendering-Pipeline verstehen und ein erstes 2D- und 3D-Programm lesen.',
  },
  {
    id: 'ch2', number: 2, file: 'kapitel/2.html', title: 'Vektoren',
    summary: 'Mit Vektoren, Skalar- und Vektorprodukt rechnen und damit Winkel, Normalen und die Beleuchtung bestimmen.',
  },
  {
    id: 'ch3', number: 3, file: 'kapitel/3.html', title: 'Matrix-Algebra',
    summary: 'Matrizen addieren, multiplizieren und invertieren und wissen, warum die Reihenfolge der Faktoren zählt.',
  },
  {
    id: 'ch4', number: 4, file: 'kapitel/4.html', title: 'Lineare Abbildungen',
    summary: 'Drehungen, Spiegelungen und Skalierungen als Matrizen aufstellen, zusammensetzen und um beliebige Achsen drehen.',
  },
  {
    id: 'ch5', number: 5, file: 'kapitel/5.html', title: 'Koordinatentransformationen',
    summary: 'Koordinaten zwischen Systemen umrechnen und Objekt- und Kamera-System mit Model- und View-Matrix bewegen.',
  },
  {
    id: 'ch6', number: 6, file: 'kapitel/6.html', title: 'Die Projektionsmatrix',
    summary: 'Zentral- und Normalprojektion als Matrix herleiten, den Sichtbereich festlegen und Stereobilder erzeugen.',
  },
  {
    id: 'ch7', number: 7, file: 'kapitel/7.html', title: 'Quaternionen',
    summary: 'Mit Quaternionen rechnen, Drehungen damit darstellen und zwischen zwei Drehungen glatt interpolieren (SLERP).',
  },
  {
    id: 'ch8', number: 8, file: 'kapitel/8.html', title: 'Ergänzungen',
    summary: 'Nebel und Dunst simulieren und Oberflächen mit Texturen versehen.',
  },
];

export interface ExtraPageInfo {
  readonly id: string;
  readonly file: string;
  readonly title: string;
}

/** Pages that are not chapters. `data-page` of their shell is the id. */
export const extraPages: readonly ExtraPageInfo[] = [
  { id: 'start', file: 'index.html', title: 'Mathematische Grundlagen der 3D-Grafik' },
  { id: 'glossar', file: 'glossar.html', title: 'Glossar' },
  { id: 'literatur', file: 'literatur.html', title: 'Literatur' },
  { id: 'korrekturen', file: 'korrekturen.html', title: 'Korrekturen zum Skript' },
  { id: 'quelltext', file: 'quelltext.html', title: 'Quelltext' },
  { id: 'demos', file: 'demos.html', title: 'Demo-Galerie' },
  // the print edition: the whole book in one document, printed to mathe-3d-grafik.pdf by `npm run pdf`; not a reading page
  { id: 'buch', file: 'buch.html', title: 'Druckausgabe' },
];

export const siteTitle = 'Mathematische Grundlagen der 3D-Grafik';

/** The chapter with this id, or undefined. */
export function chapterById(id: string): ChapterInfo | undefined {
  return chapters.find((c) => c.id === id);
}
