import { describe, expect, it } from 'vitest';
import { Mat3, Vec3, Vec4 } from '../../../src/math';
import { fitOrtho, fitPerspective, fitWindow, letterbox, planeView, sideBySide } from '../../../src/gl/views';
import { arrowMesh } from '../../../src/gl/meshes';
import { embed2, mappedGridLines, thinArrow } from '../../../src/gl/plane';
import { formatVector } from '../../../src/gl/format';

describe('sideBySide', () => {
  it('splits 801 px into 398 + 4 gap + 399, the right view taking the odd pixel', () => {
    expect(sideBySide(801, 300)).toEqual([{ x: 0, y: 0, width: 398, height: 300 }, { x: 402, y: 0, width: 399, height: 300 }]);
  });
  it('without a gap the views touch', () => {
    expect(sideBySide(800, 300, 0)).toEqual([{ x: 0, y: 0, width: 400, height: 300 }, { x: 400, y: 0, width: 400, height: 300 }]);
  });
  it('gives the left view the width asked for and the right one the rest after the gap', () => {
    expect(sideBySide(801, 300, 2, 400)).toEqual([{ x: 0, y: 0, width: 400, height: 300 }, { x: 402, y: 0, width: 399, height: 300 }]);
  });
});

describe('letterbox', () => {
  it('puts a 4 : 3 rect into a wide one, centred, full height', () => {
    expect(letterbox({ x: 10, y: 0, width: 800, height: 300 }, 4 / 3)).toEqual({ x: 210, y: 0, width: 400, height: 300 });
  });
  it('and into a tall one, full width', () => {
    expect(letterbox({ x: 0, y: 0, width: 400, height: 900 }, 4 / 3)).toEqual({ x: 0, y: 300, width: 400, height: 300 });
  });
});

describe('fitWindow: no distortion', () => {
  it("'width': x from -half to half, y in the view's proportions", () => {
    expect(fitWindow({ width: 400, height: 300 }, 2)).toEqual({ left: -2, right: 2, bottom: -1.5, top: 1.5 });
  });
  it("'height': y from -half to half", () => {
    expect(fitWindow({ width: 400, height: 200 }, 1, 'height')).toEqual({ left: -2, right: 2, bottom: -1, top: 1 });
  });
  it("'shorter': the shorter side spans -half..half, in landscape and portrait", () => {
    expect(fitWindow({ width: 400, height: 200 }, 1, 'shorter')).toEqual({ left: -2, right: 2, bottom: -1, top: 1 });
    expect(fitWindow({ width: 200, height: 400 }, 1, 'shorter')).toEqual({ left: -1, right: 1, bottom: -2, top: 2 });
  });
  it('a circle stays round: window width / height equals the view aspect', () => {
    for (const fit of ['width', 'height', 'shorter'] as const) {
      const b = fitWindow({ width: 640, height: 360 }, 3, fit, 1, -2);
      expect((b.right - b.left) / (b.top - b.bottom)).toBeCloseTo(640 / 360, 12);
      expect((b.left + b.right) / 2).toBeCloseTo(1, 12);
      expect((b.bottom + b.top) / 2).toBeCloseTo(-2, 12);
    }
  });
  it('fitOrtho maps the window corners to the NDC corners; fitPerspective does so at the near plane', () => {
    const O = fitOrtho({ width: 400, height: 300 }, 2, -10, 10);
    expect(O.transform(new Vec3(2, 1.5, 0)).x).toBeCloseTo(1, 12);
    expect(O.transform(new Vec3(2, 1.5, 0)).y).toBeCloseTo(1, 12);
    const P = fitPerspective({ width: 400, height: 300 }, 0.5, 1, 100);
    const c = P.transform(new Vec4(-0.5, 0.375, -1, 1));
    expect(c.x / c.w).toBeCloseTo(-1, 12);
    expect(c.y / c.w).toBeCloseTo(1, 12);
    expect(c.z / c.w).toBeCloseTo(-1, 12);
  });
});

describe('planeView', () => {
  it('maps the CSS pixel corners of the canvas to the window corners', () => {
    const v = planeView(800, 600, 3);
    expect([v.left, v.right, v.bottom, v.top]).toEqual([-4, 4, -3, 3]);
    expect(v.toPlane(0, 0, 400, 300)).toEqual(new Vec3(-4, 3, 0));
    expect(v.toPlane(400, 300, 400, 300)).toEqual(new Vec3(4, -3, 0));
    expect(v.toPlane(200, 150, 400, 300)).toEqual(new Vec3(0, 0, 0));
  });
});

describe('arrow proportions', () => {
  it('maxHead shortens the head of a short arrow, headWidth and shaftWidth scale with it', () => {
    // |AB| = 1, head 0.5 asked, at most 0.4: head 0.4, radius 0.32 * 0.4, shaft 0.06 * 0.4.
    const mesh = arrowMesh(Vec3.ZERO, Vec3.E1, { headLength: 0.5, maxHead: 0.4, headWidth: 0.32, shaftWidth: 0.06, segments: 8 });
    const radial = (p: Vec3) => Math.hypot(p.y, p.z);
    const shaft = mesh.positions.filter((p) => p.x < 0.6 - 1e-9);
    const base = mesh.positions.filter((p) => Math.abs(p.x - 0.6) < 1e-9 && radial(p) > 0.05);
    expect(Math.max(...shaft.map(radial))).toBeCloseTo(0.024, 12);
    expect(Math.max(...base.map(radial))).toBeCloseTo(0.128, 12);
  });
  it('thinArrow has a line shaft (no cylinder) and skips arrows shorter than 1e-9', () => {
    const options = thinArrow([1, 0, 0], 0.1);
    expect(options).toMatchObject({ shaftRadius: 0, maxHead: 0.4, minLength: 1e-9, color: [1, 0, 0] });
    const mesh = arrowMesh(Vec3.ZERO, Vec3.E2, options);
    expect(Math.min(...mesh.positions.map((p) => p.y))).toBeCloseTo(0.9, 12);   // only the cone: 0.9 .. 1
  });
});

describe('map figures', () => {
  it('embed2 keeps z and maps the plane like the 2 x 2 matrix', () => {
    const A = embed2([[2, -1], [1, 1]]);
    expect(A.transform(new Vec3(1, 2, 5))).toEqual(new Vec3(0, 3, 5));
  });
  it('mappedGridLines: 2 (2r + 1) lines, each a pair of points', () => {
    const pts = mappedGridLines(Mat3.identity(), 2);
    expect(pts.length).toBe(4 * 5);
    expect(pts.slice(0, 2)).toEqual([new Vec3(-2, -2, 0), new Vec3(-2, 2, 0)]);
  });
});

describe('formatVector of a Vec4 and a list', () => {
  it('writes four components for a Vec4 and any list of numbers', () => {
    expect(formatVector(new Vec4(1, 2, 3, 1), 1)).toBe('(1,0; 2,0; 3,0; 1,0)');
    expect(formatVector([0.5, -2], 1)).toBe('(0,5; −2,0)');
  });
});
