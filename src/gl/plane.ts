// Figures of linear maps (chapters 3 and 4): the colours of the unit vectors and their images,
// the thin arrow of those figures, the letter F (nothing symmetric about it, so every reflection
// and turn shows), the image of the coordinate grid, and a 2 x 2 matrix embedded in a Mat3.
import { Mat3, Vec3 } from '../math';
import type { ArrowOptions, RGB } from './meshes';

/** The colours of the map figures: images of e1, e2, e3 red, green, blue as the axes of chapter 1. */
export const MAP_COLORS = {
  e1: [1, 0.3, 0.3], e2: [0.3, 0.9, 0.3], e3: [0.4, 0.6, 1],
  grid: [0.16, 0.16, 0.16], gridImage: [0.42, 0.42, 0.42], image: [0.45, 0.7, 1], original: [0.6, 0.6, 0.6],
  point: [1, 1, 1], accent: [1, 0.7, 0.2], violet: [0.85, 0.5, 1], axis: [0.7, 0.7, 0.7],
} as const satisfies Record<string, RGB>;

/**
 * The arrow of the map figures, for drawArrow: a line as shaft and a 12-sided cone head `head`
 * long (at most 0.4 of the arrow); arrows shorter than 1e-9 are not drawn.
 */
export function thinArrow(color: RGB, head = 0.18): ArrowOptions {
  return { color, headLength: head, maxHead: 0.4, headWidth: 0.35, shaftRadius: 0, segments: 12, minLength: 1e-9 };
}

/** The letter F as a closed outline in the unit square. */
export const LETTER_F: readonly Vec3[] = [
  [0, 0], [0.25, 0], [0.25, 0.4], [0.65, 0.4], [0.65, 0.6], [0.25, 0.6], [0.25, 0.8], [0.8, 0.8], [0.8, 1], [0, 1],
].map(([x, y]) => new Vec3(x!, y!, 0));

/** The letter F as triangles (for a filled F), in the same coordinates as LETTER_F. */
export const LETTER_F_TRIANGLES: readonly Vec3[] = [
  [0, 0, 0.25, 0, 0.25, 1], [0, 0, 0.25, 1, 0, 1],             // stem
  [0.25, 0.8, 0.8, 0.8, 0.8, 1], [0.25, 0.8, 0.8, 1, 0.25, 1], // top bar
  [0.25, 0.4, 0.65, 0.4, 0.65, 0.6], [0.25, 0.4, 0.65, 0.6, 0.25, 0.6], // middle bar
].flatMap(([a, b, c, d, e, f]) => [new Vec3(a!, b!, 0), new Vec3(c!, d!, 0), new Vec3(e!, f!, 0)]);

/** The lines x = k and y = k (k = -r..r) of the plane mapped by the 2 x 2 part of A: the image of the grid, as pairs of points. */
export function mappedGridLines(A: Mat3, r: number): Vec3[] {
  const pts: Vec3[] = [];
  for (let k = -r; k <= r; k++) {
    pts.push(A.transform(new Vec3(k, -r, 0)), A.transform(new Vec3(k, r, 0)));
    pts.push(A.transform(new Vec3(-r, k, 0)), A.transform(new Vec3(r, k, 0)));
  }
  return pts;
}

/** A 2 x 2 matrix (rows) as the Mat3 that maps the plane z = 0 the same way and leaves z alone. */
export function embed2(m: readonly (readonly number[])[]): Mat3 {
  const [[a, b], [c, d]] = m as [[number, number], [number, number]];
  return Mat3.fromRows(a, b, 0, c, d, 0, 0, 0, 1);
}
