// Reading what a canvas shows, the one way for every e2e test: in the page the canvas is copied
// into a 2D canvas and leaves as a PNG (canvasPng in engines/in-page.ts, which Firefox and
// WebKit run too), decoded here into RGBA rows (a Picture, engines/layout.ts); a PNG that
// Playwright took (a screenshot) decodes the same way (decodePng). What a test asks of a picture
// is then plain code on its pixels.
import { createHash } from 'node:crypto';
import type { Locator } from '@playwright/test';
import { canvasPng, type CanvasPng } from './engines/in-page';
import { decodeDataUrl, decodePng, type Picture, varied } from './engines/layout';

export { decodePng, type Picture };

/** RGBA. */
export type Rgba = [number, number, number, number];

/** A canvas's picture and whether it was drawn in motion (null outside test mode). */
export type CanvasPicture = Picture & { moving: boolean | null };

/**
 * What `canvas` shows (the HTML labels over it aside). `steps`: test mode first advances the
 * page's animations by that many frames and the picture is read in the same task as the last of
 * them landed, before a frame at rest can replace it.
 */
export async function canvasPicture(canvas: Locator, options: { steps?: number } = {}): Promise<CanvasPicture> {
  const { png, moving } = await canvas.evaluate<CanvasPng, { steps?: number }, HTMLCanvasElement>(canvasPng, options);
  return { ...decodeDataUrl(png), moving };
}

/** The pixel at (x, y), from the top left. */
export function pixel(p: Picture, x: number, y: number): Rgba {
  if (x < 0 || y < 0 || x >= p.width || y >= p.height) throw new Error(`(${x}, ${y}) is outside the ${p.width}x${p.height} picture`);
  const i = (y * p.width + x) * 4;
  return [p.data[i]!, p.data[i + 1]!, p.data[i + 2]!, p.data[i + 3]!];
}

/** How many pixels pass `test`, leaving out `margin` pixels at every edge. */
export function countPixels(p: Picture, test: (rgba: Rgba) => boolean, margin = 0): number {
  let n = 0;
  for (let y = margin; y < p.height - margin; y++) {
    for (let x = margin; x < p.width - margin; x++) if (test(pixel(p, x, y))) n++;
  }
  return n;
}

/** What the tests ask of a canvas most: whether it shows a frame, and what stands out. */
export interface PixelSummary {
  /** The top-left pixel is opaque (a drawn frame is; an empty canvas is transparent). */
  opaque: boolean;
  /** More than one colour. */
  varied: boolean;
  /** Pixels whose r + g + b exceeds 150 (of 765): what stands out on a black background. */
  bright: number;
}

export function summary(p: Picture): PixelSummary {
  return { opaque: p.data[3] !== 0, varied: varied(p), bright: countPixels(p, ([r, g, b]) => r + g + b > 150) };
}

/** The summary of what `canvas` shows. */
export async function canvasPixels(canvas: Locator): Promise<PixelSummary> {
  return summary(await canvasPicture(canvas));
}

/** The distinct colours (RGBA as one number), at most `limit` of them, in the order they first occur. */
export function colours(p: Picture, limit = Infinity): number[] {
  const seen = new Set<number>();
  for (let i = 0; i < p.data.length && seen.size < limit; i += 4) {
    seen.add(((p.data[i]! << 24) | (p.data[i + 1]! << 16) | (p.data[i + 2]! << 8) | p.data[i + 3]!) >>> 0);
  }
  return [...seen];
}

/** Every channel of every pixel is 0: a canvas nothing was ever drawn into. */
export function blank(p: Picture): boolean {
  return p.data.every((v) => v === 0);
}

/** A short name of the picture's size and pixels: equal pictures have equal fingerprints. */
export function fingerprint(p: Picture): string {
  return `${p.width}x${p.height} ${createHash('sha1').update(p.data).digest('hex').slice(0, 16)}`;
}

/** The same size and every channel of every pixel alike. */
export function samePixels(a: Picture, b: Picture): boolean {
  return a.width === b.width && a.height === b.height && Buffer.from(a.data).equals(Buffer.from(b.data));
}

/** How two pictures of one size differ: the largest difference of a channel, and the share of channels that differ at all. */
export function channelDifference(a: Picture, b: Picture): { most: number; share: number } {
  if (a.width !== b.width || a.height !== b.height) throw new Error(`sizes differ: ${a.width}x${a.height} and ${b.width}x${b.height}`);
  let most = 0;
  let off = 0;
  for (let i = 0; i < a.data.length; i++) {
    const d = Math.abs(a.data[i]! - b.data[i]!);
    if (d) off++;
    if (d > most) most = d;
  }
  return { most, share: off / a.data.length };
}
