// Small grayscale pictures for the bitmap figure of 3.1: each is an m x n matrix of brightness
// values 0 (black) .. 255 (white), row 0 at the top as in an image file.
import { MatrixMN } from '../../math';

const { build } = MatrixMN;   // m x n matrices as rows (src/math/matrix-mn.ts)
type Matrix = MatrixMN.Matrix;

export const ROWS = 8;
export const COLS = 10;

const LETTER = [
  '..........',
  '...####...',
  '..##..##..',
  '..##..##..',
  '..######..',
  '..##..##..',
  '..##..##..',
  '..........',
];

export const IMAGES = {
  /** The letter A, white on black, with a soft grey edge. */
  buchstabe: build(ROWS, COLS, (i, j) => (LETTER[i]![j] === '#' ? 255 : neighbours(i, j) ? 64 : 0)),
  /** Brightness rising from left to right: a_ij depends on j only. */
  verlauf: build(ROWS, COLS, (_i, j) => Math.round((255 * j) / (COLS - 1))),
  /** A bright disc fading outwards. */
  kreis: build(ROWS, COLS, (i, j) => {
    const r = Math.hypot(i - (ROWS - 1) / 2, (j - (COLS - 1) / 2) * 0.9);
    return Math.round(255 * Math.max(0, Math.min(1, 1.25 - r / 3.2)));
  }),
} satisfies Record<string, Matrix>;

export type ImageName = keyof typeof IMAGES;

function neighbours(i: number, j: number): boolean {
  for (const [di, dj] of [[0, 1], [0, -1], [1, 0], [-1, 0]] as const) if (LETTER[i + di]?.[j + dj] === '#') return true;
  return false;
}
