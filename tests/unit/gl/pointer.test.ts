// The pure part of src/gl/pointer.ts: from a client position to NDC and back through a view's
// matrix, checked on canvases whose numbers are worked out by hand, and the azimuth wrap.
import { describe, expect, it } from 'vitest';
import { Mat4, Vec3 } from '../../../src/math';
import { canvasPointOf, insideNdc, ndcAt, projectToNdc, unproject, viewPointAt } from '../../../src/gl/pointer';
import { wrapDegrees } from '../../../src/gl/orbit-drag';

/** A stand-in for a canvas: device size width x height shown in a CSS box at (left, top). */
function fakeCanvas(width: number, height: number, box: { left: number; top: number; width: number; height: number }): HTMLCanvasElement {
  return {
    width, height, clientWidth: box.width, clientHeight: box.height,
    getBoundingClientRect: () => ({ ...box, right: box.left + box.width, bottom: box.top + box.height, x: box.left, y: box.top }),
  } as unknown as HTMLCanvasElement;
}

describe('ndcAt', () => {
  // 800 x 600 device pixels in a 400 x 300 CSS box at (10, 20): device pixel ratio 2.
  const canvas = fakeCanvas(800, 600, { left: 10, top: 20, width: 400, height: 300 });

  it('maps the corners and the centre of the CSS box to NDC ±1 and 0, y up', () => {
    expect(ndcAt(canvas, { clientX: 10, clientY: 20 })).toEqual({ x: -1, y: 1 });
    expect(ndcAt(canvas, { clientX: 410, clientY: 320 })).toEqual({ x: 1, y: -1 });
    expect(ndcAt(canvas, { clientX: 210, clientY: 170 })).toEqual({ x: 0, y: 0 });
  });

  it('measures inside a viewport given in device pixels from the bottom left', () => {
    // Left half of the canvas: device x 0..400. CSS x 110 is device 200, the middle of it; CSS y 95 is device y 450 from the bottom.
    const left = { x: 0, y: 0, width: 400, height: 600 };
    expect(ndcAt(canvas, { clientX: 110, clientY: 95 }, left)).toEqual({ x: 0, y: 0.5 });
    expect(insideNdc(ndcAt(canvas, { clientX: 310, clientY: 95 }, left))).toBe(false);   // device x 600: right half
    expect(insideNdc(ndcAt(canvas, { clientX: 110, clientY: 95 }, left))).toBe(true);
  });
});

describe('unproject and projectToNdc', () => {
  it('an orthographic plane view: NDC back to the bounds it was built from', () => {
    const P = Mat4.ortho(-4, 4, -3, 3, -1, 1);
    expect(unproject(P, -1, -1)).toBeCloseToVec([-4, -3, 0]);
    expect(unproject(P, 0.5, 1)).toBeCloseToVec([2, 3, 0]);
    expect(projectToNdc(P, new Vec3(2, 3, 0))).toBeCloseToVec([0.5, 1, 0]);
  });

  it('a perspective view: a point seen at NDC (x, y, z) comes back at the depth it was seen', () => {
    // Frustum l = -1, r = 1, b = -1, t = 1, n = 1, f = 10: the point (1, 0.5, -2) lies on the ray through
    // (0.5, 0.25) of the near plane; its NDC z is (f + n)/(f - n) + 2fn/((f - n)(-2)) = 11/9 - 10/9 = 1/9.
    const P = Mat4.perspective(-1, 1, -1, 1, 1, 10);
    const ndc = projectToNdc(P, new Vec3(1, 0.5, -2));
    expect(ndc).toBeCloseToVec([0.5, 0.25, 1 / 9]);
    expect(unproject(P, ndc.x, ndc.y, ndc.z)).toBeCloseToVec([1, 0.5, -2]);
  });

  it('viewPointAt and canvasPointOf are inverse through a view: a top view looking down the y-axis', () => {
    const canvas = fakeCanvas(640, 360, { left: 0, top: 0, width: 320, height: 180 });
    // The left half (device pixels 0..320 of 640 x 360) shows x in -5..5 and -z in -1..4.625.
    const view = {
      matrix: Mat4.ortho(-5, 5, -1, 4.625, 1, 40).postMultiply(Mat4.lookAt(new Vec3(0, 20, 0), Vec3.ZERO, new Vec3(0, 0, -1))),
      viewport: { x: 0, y: 0, width: 320, height: 360 },
    };
    // The middle of the left half: CSS (80, 90) -> x = 0, -z = (−1 + 4.625)/2 = 1.8125.
    const p = viewPointAt(canvas, { clientX: 80, clientY: 90 }, view, projectToNdc(view.matrix, Vec3.ZERO).z);
    expect(p).toBeCloseToVec([0, 0, -1.8125]);
    const q = canvasPointOf(canvas, view, new Vec3(2.5, 0, -1));
    expect(q.x).toBeCloseTo(120, 9);                     // x = 2.5: three quarters of 160 CSS px
    expect(q.y).toBeCloseTo(180 - (2 / 5.625) * 180, 9);  // -z = 1 lies 2/5.625 of the height above the bottom
  });
});

describe('wrapDegrees', () => {
  it('a full-circle range wraps past either end', () => {
    expect(wrapDegrees(181, -180, 180)).toBe(-179);
    expect(wrapDegrees(-190, -180, 180)).toBe(170);
    expect(wrapDegrees(900, -180, 180)).toBe(180);        // 900 - 2·360
    expect(wrapDegrees(0, 0, 360)).toBe(0);
  });

  it('values inside the range, the ends themselves included, stay as they are', () => {
    expect(wrapDegrees(180, -180, 180)).toBe(180);
    expect(wrapDegrees(-180, -180, 180)).toBe(-180);
    expect(wrapDegrees(12.5, -180, 180)).toBe(12.5);
  });

  it('a range that is not a full circle is left to the slider to clamp', () => {
    expect(wrapDegrees(100, -90, 90)).toBe(100);
  });
});
