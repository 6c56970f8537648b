// What the e2e tests ask of a canvas's picture (tests/e2e/pixels.ts), on pictures made up here.
import { describe, expect, it } from 'vitest';
import { blank, channelDifference, colours, countPixels, fingerprint, pixel, type Picture, samePixels, summary } from '../../e2e/pixels';

/** A picture of `width` x `height` whose pixel (x, y) is `at(x, y)`. */
function made(width: number, height: number, at: (x: number, y: number) => [number, number, number, number]): Picture {
  const data = new Uint8Array(width * height * 4);
  for (let y = 0; y < height; y++) for (let x = 0; x < width; x++) data.set(at(x, y), (y * width + x) * 4);
  return { width, height, data };
}

const black = made(4, 3, () => [0, 0, 0, 255]);
// a white pixel at (2, 1), from the top left
const dot = made(4, 3, (x, y) => (x === 2 && y === 1 ? [255, 255, 255, 255] : [0, 0, 0, 255]));

describe('pixels', () => {
  it('reads a pixel from the top left and refuses one outside the picture', () => {
    expect(pixel(dot, 2, 1)).toEqual([255, 255, 255, 255]);
    expect(pixel(dot, 1, 2)).toEqual([0, 0, 0, 255]);
    expect(() => pixel(dot, 4, 0)).toThrow('outside the 4x3 picture');
  });

  it('counts pixels, leaving out a margin at the edges', () => {
    expect(countPixels(dot, ([r]) => r > 100)).toBe(1);
    expect(countPixels(dot, ([r]) => r > 100, 1)).toBe(1);             // (2, 1) is inside the 2 x 1 middle
    expect(countPixels(made(4, 3, (x) => (x === 0 ? [255, 0, 0, 255] : [0, 0, 0, 255])), ([r]) => r > 100, 1)).toBe(0);
    expect(countPixels(black, () => true)).toBe(12);
  });

  it('says whether a canvas shows a frame, and what stands out', () => {
    expect(summary(black)).toEqual({ opaque: true, varied: false, bright: 0 });
    expect(summary(dot)).toEqual({ opaque: true, varied: true, bright: 1 });
    const never = made(4, 3, () => [0, 0, 0, 0]);
    expect(summary(never)).toEqual({ opaque: false, varied: false, bright: 0 });
    expect(blank(never)).toBe(true);
    expect(blank(black)).toBe(false);
  });

  it('lists the distinct colours in the order they first occur, up to a limit', () => {
    expect(colours(dot)).toEqual([0x000000ff, 0xffffffff]);
    expect(colours(made(5, 1, (x) => [x, 0, 0, 255]), 3)).toEqual([0x000000ff, 0x010000ff, 0x020000ff]);
  });

  it('compares two pictures: the same pixels, the same fingerprint, and by how much they differ', () => {
    const again = made(4, 3, (x, y) => pixel(dot, x, y));
    expect(samePixels(dot, again)).toBe(true);
    expect(fingerprint(dot)).toBe(fingerprint(again));
    expect(samePixels(dot, black)).toBe(false);
    expect(fingerprint(dot)).not.toBe(fingerprint(black));
    expect(samePixels(black, made(3, 4, () => [0, 0, 0, 255]))).toBe(false);   // the same bytes, another size
    expect(channelDifference(dot, black)).toEqual({ most: 255, share: 3 / 48 });
    const offByOne = made(4, 3, (x, y) => (x === 0 && y === 0 ? [1, 0, 0, 255] : [0, 0, 0, 255]));
    expect(channelDifference(black, offByOne)).toEqual({ most: 1, share: 1 / 48 });
    expect(() => channelDifference(dot, made(3, 4, () => [0, 0, 0, 255]))).toThrow('sizes differ');
  });
});
