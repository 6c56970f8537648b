// Compares two pictures of the same figure "in layout": whether the same things are drawn in
// the same places, not whether every pixel agrees. Engines rasterise lines, edges and
// multisampling differently (Chromium's SwiftShader against Mesa's llvmpipe), so a strict
// comparison cannot work across engines, while a picture squashed into half the canvas or
// shifted by 20 pixels must fail.
//
// Each picture becomes a content mask (pixels that differ clearly from its background colour),
// the mask a grid of coverage fractions in blocks of BLOCK x BLOCK pixels, slightly blurred so a
// line rasterised one pixel over stays in its block. Two grids are compared by the share of
// coverage they do not have in common; the bounding boxes of what is clearly drawn must agree too.
import { PNG } from 'pngjs';

export interface Picture {
  readonly width: number;
  readonly height: number;
  /** RGBA, rows from the top. */
  readonly data: Uint8Array;
}

export interface LayoutDifference {
  /** 0 (the same coverage in every block) .. 1 (nothing in common). */
  readonly coverage: number;
  /** Largest distance in pixels between corresponding edges of the bounding boxes of what is clearly drawn. */
  readonly bounds: number;
}

/**
 * What the engines' pictures stay within. Calibrated on every figure of every page on
 * 2026-12-15: Firefox and WebKit against Chromium at most 0.04 coverage and 1 px bounds, while
 * each of Chromium's baselines moved by 20 px reaches 20 px bounds (tests/unit/engines). (The
 * content's centroid was tried too and dropped: a faint line one pixel over moves it 5 px.)
 */
export const LAYOUT_TOLERANCE: LayoutDifference = { coverage: 0.15, bounds: 6 };

const BLOCK = 16;
/**
 * How much a pixel counts as drawn, by its channel distance d = |dr| + |dg| + |db| from the
 * background: nothing below FAINT, fully from FULL on, in between in proportion. Faint lines and
 * edge pixels, which the engines antialias differently, count a little in both pictures rather
 * than fully in one and not at all in the other.
 */
const FAINT = 24;
const FULL = 240;

export function decodePng(png: Buffer): Picture {
  const image = PNG.sync.read(png);
  return { width: image.width, height: image.height, data: new Uint8Array(image.data) };
}

export function decodeDataUrl(url: string): Picture {
  return decodePng(Buffer.from(url.replace(/^data:image\/png;base64,/, ''), 'base64'));
}

/** The picture moved by (dx, dy) pixels, uncovered pixels in its background colour (for the suite's own test). */
export function shifted(p: Picture, dx: number, dy: number): Picture {
  const bg = background(p);
  const data = new Uint8Array(p.data.length);
  for (let y = 0; y < p.height; y++) {
    for (let x = 0; x < p.width; x++) {
      const sx = x - dx, sy = y - dy;
      const o = (y * p.width + x) * 4;
      if (sx >= 0 && sy >= 0 && sx < p.width && sy < p.height) data.set(p.data.subarray((sy * p.width + sx) * 4, (sy * p.width + sx) * 4 + 4), o);
      else data.set([...bg, 255], o);
    }
  }
  return { width: p.width, height: p.height, data };
}

/** The most frequent colour (to 4 bits per channel), as the mean of the pixels that have it. */
function background(p: Picture): [number, number, number] {
  const counts = new Map<number, { n: number; r: number; g: number; b: number }>();
  for (let i = 0; i < p.data.length; i += 4 * 3) {   // every third pixel is plenty
    const r = p.data[i]!, g = p.data[i + 1]!, b = p.data[i + 2]!;
    const key = ((r >> 4) << 8) | ((g >> 4) << 4) | (b >> 4);
    const e = counts.get(key) ?? { n: 0, r: 0, g: 0, b: 0 };
    e.n++;
    e.r += r;
    e.g += g;
    e.b += b;
    counts.set(key, e);
  }
  let best = { n: 0, r: 0, g: 0, b: 0 };
  for (const e of counts.values()) if (e.n > best.n) best = e;
  return [best.r / best.n, best.g / best.n, best.b / best.n];
}

interface Mask {
  readonly cols: number;
  readonly rows: number;
  readonly grid: Float64Array;
  readonly box: [number, number, number, number] | null;   // left, top, right, bottom
}

function mask(p: Picture): Mask {
  const [br, bg, bb] = background(p);
  const cols = Math.ceil(p.width / BLOCK), rows = Math.ceil(p.height / BLOCK);
  const raw = new Float64Array(cols * rows);
  let left = Infinity, top = Infinity, right = -Infinity, bottom = -Infinity;
  for (let y = 0; y < p.height; y++) {
    for (let x = 0; x < p.width; x++) {
      const i = (y * p.width + x) * 4;
      const d = Math.abs(p.data[i]! - br) + Math.abs(p.data[i + 1]! - bg) + Math.abs(p.data[i + 2]! - bb);
      if (d < FAINT) continue;
      const w = Math.min(1, (d - FAINT) / (FULL - FAINT));
      raw[Math.floor(y / BLOCK) * cols + Math.floor(x / BLOCK)]! += w / (BLOCK * BLOCK);
      if (d < FULL / 2) continue;          // the bounding box of what is clearly drawn
      if (x < left) left = x;
      if (x > right) right = x;
      if (y < top) top = y;
      if (y > bottom) bottom = y;
    }
  }
  // A 3 x 3 blur over the blocks: content near a block edge counts half for its neighbours.
  const grid = new Float64Array(cols * rows);
  for (let r = 0; r < rows; r++) {
    for (let c = 0; c < cols; c++) {
      let sum = 0, weight = 0;
      for (let dr = -1; dr <= 1; dr++) {
        for (let dc = -1; dc <= 1; dc++) {
          const rr = r + dr, cc = c + dc;
          if (rr < 0 || cc < 0 || rr >= rows || cc >= cols) continue;
          const w = dr === 0 && dc === 0 ? 1 : 0.5;
          sum += w * raw[rr * cols + cc]!;
          weight += w;
        }
      }
      grid[r * cols + c] = sum / weight;
    }
  }
  return {
    cols, rows, grid,
    box: right >= left ? [left, top, right, bottom] : null,
  };
}

/** How far `picture` is from `reference` in layout; both must have the same size. */
export function layoutDifference(reference: Picture, picture: Picture): LayoutDifference {
  if (reference.width !== picture.width || reference.height !== picture.height) {
    throw new Error(`sizes differ: ${reference.width}x${reference.height} against ${picture.width}x${picture.height}`);
  }
  const a = mask(reference), b = mask(picture);
  let differ = 0, total = 0;
  for (let i = 0; i < a.grid.length; i++) {
    differ += Math.abs(a.grid[i]! - b.grid[i]!);
    total += Math.max(a.grid[i]!, b.grid[i]!);
  }
  const coverage = total === 0 ? 0 : differ / total;
  const bounds = a.box && b.box ? Math.max(...a.box.map((v, i) => Math.abs(v - b.box![i]!)))
    : a.box || b.box ? Infinity : 0;
  return { coverage, bounds };
}

/** The ways `d` exceeds the tolerance, in words; empty when the layout agrees. */
export function layoutProblems(d: LayoutDifference, tolerance: LayoutDifference = LAYOUT_TOLERANCE): string[] {
  const problems: string[] = [];
  if (d.coverage > tolerance.coverage) problems.push(`coverage differs by ${d.coverage.toFixed(3)} (at most ${tolerance.coverage})`);
  if (d.bounds > tolerance.bounds) problems.push(`bounding box moved ${d.bounds.toFixed(1)} px (at most ${tolerance.bounds})`);
  return problems;
}

/** More than one colour (alpha aside). */
export function varied(p: Picture): boolean {
  for (let i = 4; i < p.data.length; i += 4) {
    if (p.data[i] !== p.data[0] || p.data[i + 1] !== p.data[1] || p.data[i + 2] !== p.data[2]) return true;
  }
  return false;
}

/** More than one colour, and opaque (a drawn frame is; an empty canvas is transparent). */
export function drawsSomething(p: Picture): boolean {
  return p.data[3] !== 0 && varied(p);
}

/** Drawn like Chromium: varied where Chromium's picture is, else (a cleared canvas, 1.8.1) its one colour. */
export function drawsLike(reference: Picture, p: Picture): boolean {
  if (drawsSomething(reference)) return drawsSomething(p);
  return p.data[3] !== 0 && [0, 1, 2].every((i) => Math.abs(p.data[i]! - reference.data[i]!) <= 2);
}
