// followVertex against hand calculations and gl-matrix as an independent oracle.
import { mat4, vec4 } from 'gl-matrix';
import { describe, expect, it } from 'vitest';
import { followVertex } from '../../../../src/chapters/ch1/pipeline';
import { Mat4, Vec3 } from '../../../../src/math';

const I = Mat4.identity();

describe('followVertex', () => {
  it('default configuration (M = V = P = I): NDC = the coordinates; a 200 x 100 viewport at (10, 20)', () => {
    const s = followVertex(new Vec3(0.5, -0.5, 0.2), I, I, I, { x0: 10, y0: 20, width: 200, height: 100 });
    expect(s.inside).toBe(true);
    expect(s.ndc).toBeCloseToVec([0.5, -0.5, 0.2]);
    // x_w = 10 + 100 (0.5 + 1) = 160, y_w = 20 + 50 (-0.5 + 1) = 45, depth (0.2 + 1) / 2 = 0.6
    expect(s.window!.x).toBeCloseTo(160, 12);
    expect(s.window!.y).toBeCloseTo(45, 12);
    expect(s.window!.depth).toBeCloseTo(0.6, 12);
    expect(s.pixel).toEqual({ col: 160, line: 45 });
  });

  it('perspective: clip = P V M x as gl-matrix computes it, NDC = clip / w', () => {
    const M = Mat4.translate(0.5, 0, 0).postMultiply(Mat4.rotate(30, 0, 1, 0));
    const V = Mat4.lookAt2(6, 25, 20);
    const P = Mat4.perspective(-1, 1, -0.75, 0.75, 2, 20);
    const s = followVertex(new Vec3(1, 0.5, -0.5), M, V, P, { x0: 0, y0: 0, width: 640, height: 480 });
    const pvm = mat4.create();
    mat4.multiply(pvm, P.toArray() as unknown as mat4, V.toArray() as unknown as mat4);
    mat4.multiply(pvm, pvm, M.toArray() as unknown as mat4);
    const clip = vec4.transformMat4(vec4.create(), vec4.fromValues(1, 0.5, -0.5, 1), pvm);
    expect(s.clip).toBeCloseToVec(Array.from(clip), 1e-5);
    expect(s.inside).toBe(true);
    expect(s.ndc).toBeCloseToVec([clip[0]! / clip[3]!, clip[1]! / clip[3]!, clip[2]! / clip[3]!], 1e-5);
  });

  it('a vertex outside the clip volume is cut away: no NDC, no pixel', () => {
    const s = followVertex(new Vec3(3, 0, 0), I, I, I, { x0: 0, y0: 0, width: 10, height: 10 });
    expect(s.inside).toBe(false);
    expect([s.ndc, s.window, s.pixel]).toEqual([null, null, null]);
  });

  it('a vertex behind the camera (w < 0) is cut away before any division', () => {
    const P = Mat4.perspective(-1, 1, -1, 1, 1, 10);
    const s = followVertex(new Vec3(0, 0, 2), I, I, P, { x0: 0, y0: 0, width: 10, height: 10 });
    expect(s.clip.w).toBeLessThan(0);
    expect(s.inside).toBe(false);
  });
});
