// The pure builders of src/gl/lines.ts, checked by what a sketch on paper gives: a band lies in
// the screen plane at half its width from the line, dashes and gaps are as long as asked, a flat
// arrow's head ends at the tip, and the facing of a view comes from the rows of V.
import { describe, expect, it } from 'vitest';
import { Mat4, Vec3 } from '../../../src/math';
import { bandTriangles, dashSegments, discTriangles, flatArrowParts, type ScreenFacing, screenFacing } from '../../../src/gl/lines';

// Looking down -z at the xy-plane, one CSS pixel = 0.1 units.
const FRONT: ScreenFacing = { right: Vec3.E1, up: Vec3.E2, back: Vec3.E3, pixel: 0.1 };

describe('screenFacing', () => {
  it('the rows of V are the camera axes: seen from +x (azimuth 90°), right is -z and back is +x', () => {
    const f = screenFacing(Mat4.lookAt2(10, 90, 0), 0.5);
    expect(f.right).toBeCloseToVec([0, 0, -1]);
    expect(f.up).toBeCloseToVec([0, 1, 0]);
    expect(f.back).toBeCloseToVec([1, 0, 0]);
    expect(f.pixel).toBe(0.5);
  });
});

describe('bandTriangles', () => {
  it('a segment along x, 4 px wide: two triangles, corners 0.2 units above and below, in the plane z = 0', () => {
    const corners = bandTriangles([new Vec3(0, 0, 0), new Vec3(1, 0, 0)], FRONT, 4);
    expect(corners).toHaveLength(6);
    for (const c of corners) {
      expect(Math.abs(c.y)).toBeCloseTo(0.2, 12);
      expect(c.z).toBe(0);
      expect([0, 1]).toContain(c.x);
    }
  });

  it('a segment seen end-on still gets a band (sideways along right); fewer than two points give none', () => {
    const corners = bandTriangles([new Vec3(0, 0, 0), new Vec3(0, 0, -1)], FRONT, 2);
    expect(corners.map((c) => Math.abs(c.x))).toEqual([0.1, 0.1, 0.1, 0.1, 0.1, 0.1]);
    expect(bandTriangles([new Vec3(1, 2, 3)], FRONT)).toEqual([]);
  });
});

describe('dashSegments', () => {
  it('a 4-unit line with 8 px (0.8 unit) dashes: 5 pieces, of which the 1st, 3rd and 5th are drawn', () => {
    const ends = dashSegments(new Vec3(0, 0, 0), new Vec3(4, 0, 0), FRONT, 8);
    expect(ends.map((p) => p.x)).toEqual([0, 0.8, 1.6, 2.4, 3.2, 4]);
  });
});

describe('discTriangles', () => {
  it('20 triangles from the centre to points 5 px (0.5 units) away in the screen plane', () => {
    const c = new Vec3(1, 1, 0);
    const corners = discTriangles(c, FRONT, 5);
    expect(corners).toHaveLength(60);
    for (let i = 0; i < corners.length; i += 3) {
      expect(corners[i]).toBe(c);
      expect(corners[i + 1]!.distance(c)).toBeCloseTo(0.5, 12);
      expect(corners[i + 2]!.z).toBe(0);
    }
  });
});

describe('flatArrowParts', () => {
  it('a long arrow: the head is 14 px long, 0.84 times as wide, its tip at B; the shaft ends at its base', () => {
    const parts = flatArrowParts(new Vec3(0, 0, 0), new Vec3(5, 0, 0), FRONT)!;
    expect(parts.head[0]).toEqual(new Vec3(5, 0, 0));
    expect(parts.shaft[1]).toBeCloseToVec([3.6, 0, 0]);          // 5 − 14 · 0.1
    // One base corner on either side, half a width 0.42 · 1.4 away (side = direction × back = −y first).
    expect(parts.head[1]).toBeCloseToVec([3.6, -0.588, 0]);
    expect(parts.head[2]).toBeCloseToVec([3.6, 0.588, 0]);
  });

  it('a short arrow: the head is 45 % of it; a zero arrow has no parts', () => {
    const parts = flatArrowParts(new Vec3(0, 0, 0), new Vec3(0, 1, 0), FRONT)!;
    expect(parts.shaft[1]).toBeCloseToVec([0, 0.55, 0]);
    expect(flatArrowParts(new Vec3(1, 1, 1), new Vec3(1, 1, 1), FRONT)).toBeNull();
  });
});
