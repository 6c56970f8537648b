// Transform against the recording fake context: every method must upload its matrix or value to
// the uniforms of its own program at once. The expected matrices are worked out on paper and
// written as rows; uniformMatrix4fv receives them column by column (transpose = false), so
// `rowsOf` reads entry (row r, column c) from element c * 4 + r of the uploaded array.
import { beforeEach, describe, expect, it } from 'vitest';
import { Mat4, Vec3 } from '../../../src/math';
import { initShaders, MyShaders } from '../../../src/gl/shaders';
import { normalMatrixOf, Transform } from '../../../src/gl/transform';
import { FakeGL } from './fake-gl';

const EPS = 1e-6; // the uploads are Float32Arrays

let fake: FakeGL;
let gl: WebGL2RenderingContext;
let program: WebGLProgram;
let t: Transform;

beforeEach(() => {
  fake = new FakeGL();
  gl = fake.gl;
  program = initShaders(gl, MyShaders.vShader1, MyShaders.fShader1);
  t = new Transform(gl, program);
});

function rowsOf(a: ArrayLike<number>): number[][] {
  expect(a.length).toBe(16);
  return [0, 1, 2, 3].map((r) => [0, 1, 2, 3].map((c) => a[c * 4 + r]!));
}

/** The matrix last uploaded to uniform `name`, as rows. */
function uploaded(name: 'M' | 'V' | 'P' | 'normalMatrix'): number[][] {
  const last = fake.uploadsOf(name).at(-1);
  expect(last).toBeDefined();
  const [transpose, data] = last as [boolean, Float32Array];
  expect(transpose).toBe(false);
  expect(data).toBeInstanceOf(Float32Array);
  return rowsOf(data);
}

/** rows · (x, y, z, w) */
function apply(rows: number[][], p: number[]): number[] {
  return rows.map((row) => row.reduce((sum, v, c) => sum + v * p[c]!, 0));
}

const I = [
  [1, 0, 0, 0],
  [0, 1, 0, 0],
  [0, 0, 1, 0],
  [0, 0, 0, 1],
];

describe('Transform: the constructor uploads the defaults', () => {
  it('M = V = P = I, light at (0, 0, 10, 1), shading level 0, ambient 0.2, diffuse 0.4, specular 0.4, specExp 20', () => {
    expect(uploaded('M')).toBeCloseToMat(I, 0);
    expect(uploaded('V')).toBeCloseToMat(I, 0);
    expect(uploaded('P')).toBeCloseToMat(I, 0);
    expect(fake.uniform(program, 'lightPosition')).toEqual([0, 0, 10, 1]);
    // int for the level, float for the rest: the shader's uniform types
    const setter = (name: string) => fake.calls.find((c) => c.name.startsWith('uniform') && (c.args[0] as { name: string } | null)?.name === name)?.name;
    expect(setter('shadingLevel')).toBe('uniform1i');
    expect(fake.uniform(program, 'shadingLevel')).toEqual([0]);
    for (const [name, value] of [['ambient', 0.2], ['diffuse', 0.4], ['specular', 0.4], ['specExp', 20]] as const) {
      expect(setter(name)).toBe('uniform1f');
      expect(fake.uniform(program, name)).toEqual([value]);
    }
    expect(fake.errors).toEqual([]);
  });
});

describe('Transform: M is post-multiplied, M = M · X, and uploaded by every call', () => {
  it('translateM(1, 2, 3) then scaleM(2, 2, 2): M = T · S scales first, so (1, 1, 1) goes to (3, 4, 5)', () => {
    t.resetM(gl);
    expect(fake.uploadsOf('M')).toHaveLength(2); // constructor + resetM
    expect(uploaded('M')).toBeCloseToMat(I, 0);
    t.translateM(gl, 1, 2, 3);
    expect(fake.uploadsOf('M')).toHaveLength(3);
    expect(uploaded('M')).toBeCloseToMat([
      [1, 0, 0, 1],
      [0, 1, 0, 2],
      [0, 0, 1, 3],
      [0, 0, 0, 1],
    ], EPS);
    t.scaleM(gl, 2, 2, 2);
    expect(fake.uploadsOf('M')).toHaveLength(4);
    const M = uploaded('M');
    expect(M).toBeCloseToMat([
      [2, 0, 0, 1],
      [0, 2, 0, 2],
      [0, 0, 2, 3],
      [0, 0, 0, 1],
    ], EPS);
    // (1, 1, 1) scaled to (2, 2, 2), then moved by (1, 2, 3). (S · T would give (4, 6, 8).)
    expect(apply(M, [1, 1, 1, 1])).toBeCloseToVec([3, 4, 5, 1], EPS);
    expect(fake.errors).toEqual([]);
  });

  it('scaleM(2, 2, 2) then translateM(1, 2, 3): M = S · T moves along the scaled axes, the origin goes to (2, 4, 6)', () => {
    t.scaleM(gl, 2, 2, 2);
    t.translateM(gl, 1, 2, 3);
    const M = uploaded('M');
    expect(M).toBeCloseToMat([
      [2, 0, 0, 2],
      [0, 2, 0, 4],
      [0, 0, 2, 6],
      [0, 0, 0, 1],
    ], EPS);
    // T · S would put the origin at (1, 2, 3)
    expect(apply(M, [0, 0, 0, 1])).toBeCloseToVec([2, 4, 6, 1], EPS);
  });

  it('translateM(1, 0, 0) then rotateM(90°, z): (1, 0, 0) turns to (0, 1, 0), then moves to (1, 1, 0)', () => {
    t.translateM(gl, 1, 0, 0);
    t.rotateM(gl, 90, 0, 0, 1);
    const M = uploaded('M');
    // T(1, 0, 0) · R3(90°); R3(90°) has columns e2, -e1, e3
    expect(M).toBeCloseToMat([
      [0, -1, 0, 1],
      [1, 0, 0, 0],
      [0, 0, 1, 0],
      [0, 0, 0, 1],
    ], EPS);
    // the other order, R · T, would give (0, 2, 0)
    expect(apply(M, [1, 0, 0, 1])).toBeCloseToVec([1, 1, 0, 1], EPS);
  });

  it('rotateM about x by 90°: y goes to z, z to -y; the axis need not be unit length', () => {
    t.rotateM(gl, 90, 3, 0, 0);
    expect(uploaded('M')).toBeCloseToMat([
      [1, 0, 0, 0],
      [0, 0, -1, 0],
      [0, 1, 0, 0],
      [0, 0, 0, 1],
    ], EPS);
  });

  it('resetM after motions uploads I again; multM post-multiplies a given matrix', () => {
    t.translateM(gl, 5, 5, 5);
    t.resetM(gl);
    expect(uploaded('M')).toBeCloseToMat(I, 0);
    t.scaleM(gl, 1, 2, 3);
    // A swaps x and y
    t.multM(gl, Mat4.fromRows(0, 1, 0, 0, 1, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1));
    // S(1, 2, 3) · A: (1, 0, 0) -> A -> (0, 1, 0) -> S -> (0, 2, 0)
    expect(uploaded('M')).toBeCloseToMat([
      [0, 1, 0, 0],
      [2, 0, 0, 0],
      [0, 0, 3, 0],
      [0, 0, 0, 1],
    ], EPS);
  });

  it('uploads to its own program even when another one is in use', () => {
    const other = initShaders(gl, MyShaders.vShader2, MyShaders.fShader2);
    gl.useProgram(other);
    t.translateM(gl, 1, 0, 0);
    t.setShadingLevel(gl, 1);
    const last = fake.callsOf('uniformMatrix4fv').at(-1)!;
    expect(last.program).toBe(program);
    expect(fake.callsOf('uniform1i').at(-1)!.program).toBe(program);
    expect(fake.errors).toEqual([]); // a uniform set while another program is in use would be one
  });
});

describe('Transform: pushM / popM', () => {
  it('popM restores and uploads the matrix last pushed, last in first out', () => {
    t.translateM(gl, 1, 2, 3);
    t.pushM();
    t.scaleM(gl, 2, 2, 2);
    t.pushM();
    t.rotateM(gl, 90, 0, 1, 0);
    const before = fake.uploadsOf('M').length;
    t.popM(gl);
    expect(fake.uploadsOf('M')).toHaveLength(before + 1);
    expect(uploaded('M')).toBeCloseToMat([
      [2, 0, 0, 1],
      [0, 2, 0, 2],
      [0, 0, 2, 3],
      [0, 0, 0, 1],
    ], EPS);
    const popped = t.popM(gl);
    const T123 = [
      [1, 0, 0, 1],
      [0, 1, 0, 2],
      [0, 0, 1, 3],
      [0, 0, 0, 1],
    ];
    expect(popped).toBeCloseToMat(T123, EPS);
    expect(uploaded('M')).toBeCloseToMat(T123, EPS);
    expect(t.getM()).toBeCloseToMat(T123, EPS);
  });

  it('popM on an empty stack throws a RangeError and leaves M as it was', () => {
    expect(() => t.popM(gl)).toThrow(RangeError);
    t.translateM(gl, 0, 0, 4);
    t.pushM();
    t.popM(gl);
    const uploads = fake.uploadsOf('M').length;
    expect(() => t.popM(gl)).toThrow(RangeError); // one push, two pops
    expect(fake.uploadsOf('M')).toHaveLength(uploads);
    expect(t.getM()).toBeCloseToMat([
      [1, 0, 0, 0],
      [0, 1, 0, 0],
      [0, 0, 1, 4],
      [0, 0, 0, 1],
    ], EPS);
  });
});

describe('Transform: V', () => {
  // V = T(0, 0, -r) · R1(elevation) · R2(-azimuth), with
  // R1(a) = [[1, 0, 0], [0, cos a, -sin a], [0, sin a, cos a]], R2(a) = [[cos a, 0, sin a], [0, 1, 0], [-sin a, 0, cos a]].
  const SIDE = [
    // r = 8, azimuth 90°, elevation 0: R2(-90°) = [[0, 0, -1], [0, 1, 0], [1, 0, 0]], then z - 8.
    // Camera at (8, 0, 0) on +x, looking down -x: image right = -z, image up = +y.
    [0, 0, -1, 0],
    [0, 1, 0, 0],
    [1, 0, 0, -8],
    [0, 0, 0, 1],
  ];

  it('lookAt2(8, 90°, 0°): the eye on +x; the origin lies 8 in front, +z to the left', () => {
    t.lookAt2(gl, 8, 90, 0);
    const V = uploaded('V');
    expect(V).toBeCloseToMat(SIDE, EPS);
    expect(apply(V, [8, 0, 0, 1])).toBeCloseToVec([0, 0, 0, 1], EPS); // the eye -> the camera's origin
    expect(apply(V, [0, 0, 0, 1])).toBeCloseToVec([0, 0, -8, 1], EPS);
    expect(apply(V, [0, 0, 1, 1])).toBeCloseToVec([-1, 0, -8, 1], EPS);
  });

  it('lookAt2(8, 0°, 90°): the eye straight above on +y, world -z pointing up in the image', () => {
    t.lookAt2(gl, 8, 0, 90);
    // R1(90°) = [[1, 0, 0], [0, 0, -1], [0, 1, 0]], then z - 8
    const V = uploaded('V');
    expect(V).toBeCloseToMat([
      [1, 0, 0, 0],
      [0, 0, -1, 0],
      [0, 1, 0, -8],
      [0, 0, 0, 1],
    ], EPS);
    expect(apply(V, [0, 8, 0, 1])).toBeCloseToVec([0, 0, 0, 1], EPS);
    expect(apply(V, [0, 0, -1, 1])).toBeCloseToVec([0, 1, -8, 1], EPS);
  });

  it('lookAt2(8, 90°, 30°): the eye at 8 (cos 30° sin 90°, sin 30°, cos 30° cos 90°) = (6.9282032, 4, 0)', () => {
    t.lookAt2(gl, 8, 90, 30);
    const V = uploaded('V');
    expect(apply(V, [6.92820323, 4, 0, 1])).toBeCloseToVec([0, 0, 0, 1], EPS);
    expect(apply(V, [0, 0, 0, 1])).toBeCloseToVec([0, 0, -8, 1], EPS);
  });

  it('lookAt from (8, 0, 0) to the origin with up +y gives the same V as lookAt2(8, 90°, 0°); resetV gives I', () => {
    t.lookAt(gl, new Vec3(8, 0, 0), new Vec3(0, 0, 0), new Vec3(0, 1, 0));
    expect(uploaded('V')).toBeCloseToMat(SIDE, EPS);
    t.resetV(gl);
    expect(uploaded('V')).toBeCloseToMat(I, 0);
  });
});

describe('Transform: P', () => {
  it('ortho(0, 4, -1, 3, 1, 11): x/2 - 1, y/2 - 1/2, -z/5 - 6/5', () => {
    t.ortho(gl, 0, 4, -1, 3, 1, 11);
    const P = uploaded('P');
    expect(P).toBeCloseToMat([
      [0.5, 0, 0, -1],
      [0, 0.5, 0, -0.5],
      [0, 0, -0.2, -1.2],
      [0, 0, 0, 1],
    ], EPS);
    // the box corners (left, bottom, -near) and (right, top, -far) go to (-1, -1, -1) and (1, 1, 1)
    expect(apply(P, [0, -1, -1, 1])).toBeCloseToVec([-1, -1, -1, 1], EPS);
    expect(apply(P, [4, 3, -11, 1])).toBeCloseToVec([1, 1, 1, 1], EPS);
  });

  it('perspective(0, 2, -1, 1, 1, 3): 2n/(r-l) = 1, (r+l)/(r-l) = 1, -(f+n)/(f-n) = -2, -2fn/(f-n) = -3, w = -z', () => {
    t.perspective(gl, 0, 2, -1, 1, 1, 3);
    const P = uploaded('P');
    expect(P).toBeCloseToMat([
      [1, 0, 1, 0],
      [0, 1, 0, 0],
      [0, 0, -2, -3],
      [0, 0, -1, 0],
    ], EPS);
    // near corner (2, 1, -1) -> (1, 1, -1, 1); on the far plane z = -3: depth 6 - 3 = 3 = w -> 1
    expect(apply(P, [2, 1, -1, 1])).toBeCloseToVec([1, 1, -1, 1], EPS);
    expect(apply(P, [0, 0, -3, 1])).toBeCloseToVec([-3, 0, 3, 3], EPS);
  });
});

describe('Transform: light and shading', () => {
  it('setLightPosition transforms by V · M: M = T(1, 0, 0), camera on +x at 8, light (0, 2, 0) -> (0, 2, -7, 1)', () => {
    t.translateM(gl, 1, 0, 0);
    t.lookAt2(gl, 8, 90, 0);
    t.setLightPosition(gl, 0, 2, 0);
    // M: (0, 2, 0) -> (1, 2, 0) in the world; the camera at (8, 0, 0) sees it 7 ahead and 2 up.
    // (M · V would give (1, 2, -8).)
    const p = fake.uniform(program, 'lightPosition') as number[];
    expect(fake.callsOf('uniform4f').at(-1)!.program).toBe(program);
    expect(p).toBeCloseToVec([0, 2, -7, 1], 1e-12);
  });

  it('the light uses V and M of the moment of the call; later changes do not move it', () => {
    t.setLightPosition(gl, 1, 2, 3);
    t.translateM(gl, 10, 0, 0);
    expect(fake.uniform(program, 'lightPosition')).toEqual([1, 2, 3, 1]);
  });

  it('setShadingLevel and setShadingParam/2 reach their uniforms', () => {
    t.setShadingLevel(gl, 1);
    t.setShadingParam(gl, 0.3, 0.5);
    t.setShadingParam2(gl, 0.6, 8);
    expect(fake.uniform(program, 'shadingLevel')).toEqual([1]);
    expect(fake.uniform(program, 'ambient')).toEqual([0.3]);
    expect(fake.uniform(program, 'diffuse')).toEqual([0.5]);
    expect(fake.uniform(program, 'specular')).toEqual([0.6]);
    expect(fake.uniform(program, 'specExp')).toEqual([8]);
    expect(fake.errors).toEqual([]);
  });

  it('a program without these uniforms (pass-through shaders) gets null locations, which GL ignores', () => {
    const bare = new FakeGL();
    bare.activeUniforms = new Set();
    const p0 = initShaders(bare.gl, MyShaders.vShader0, MyShaders.fShader0);
    const t0 = new Transform(bare.gl, p0);
    t0.translateM(bare.gl, 1, 2, 3);
    t0.setLightPosition(bare.gl, 1, 1, 1);
    expect(bare.callsOf('uniformMatrix4fv').every((c) => c.args[0] === null)).toBe(true);
    expect(bare.errors).toEqual([]);
  });
});

describe('Transform: the normal matrix (1.9) goes with M', () => {
  /** The float32 values of the last upload to `name`, exactly. */
  const raw = (name: 'M' | 'normalMatrix') => Array.from((fake.uploadsOf(name).at(-1) as [boolean, Float32Array])[1]);

  it('starts as I and follows every change of M; for motions and uniform scalings it is M itself, the same floats', () => {
    expect(uploaded('normalMatrix')).toBeCloseToMat(I, 0);
    t.rotateM(gl, 30, 1, 2, 3);
    t.translateM(gl, 1, -2, 0.5);
    t.scaleM(gl, 0.25, 0.25, 0.25);
    expect(raw('normalMatrix')).toEqual(raw('M'));
    expect(t.getNormalMatrix()).toBe(t.getM());
    t.setM(gl, Mat4.lookAt2(8, 30, 20).inverse());   // a camera's Lage-Matrix: a rigid motion
    expect(raw('normalMatrix')).toEqual(raw('M'));
    expect(fake.uploadsOf('normalMatrix').length).toBe(fake.uploadsOf('M').length);
  });

  it('under scaleM(1, 2, 1) it is (M₃⁻¹)ᵀ = diag(1, 1/2, 1): the normal (1, 1, 0) of the plane x + y = 0 stays perpendicular to it', () => {
    t.translateM(gl, 5, 0, 0);
    t.scaleM(gl, 1, 2, 1);
    expect(uploaded('normalMatrix')).toBeCloseToMat([[1, 0, 0, 0], [0, 0.5, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]], 6);
    // the tangent (1, -1, 0) of the plane goes to M t = (1, -2, 0); M n = (1, 2, 0) is not perpendicular to it, N n = (1, 0.5, 0) is
    const t2 = apply(uploaded('M'), [1, -1, 0, 0]);
    const byM = apply(uploaded('M'), [1, 1, 0, 0]);
    const byN = apply(uploaded('normalMatrix'), [1, 1, 0, 0]);
    const dot = (a: number[], b: number[]) => a.reduce((s, x, i) => s + x * b[i]!, 0);
    expect(dot(byM, t2)).toBeCloseTo(-3, 6);
    expect(dot(byN, t2)).toBeCloseTo(0, 6);
  });

  it('for a rotation after a non-uniform scaling it is the rotation times the inverse scaling, as (R S)⁻ᵀ = R S⁻¹', () => {
    t.rotateM(gl, 90, 0, 0, 1);
    t.scaleM(gl, 3, 1, 1);
    // R = Rz(90°) maps x to y; N = R · diag(1/3, 1, 1)
    expect(uploaded('normalMatrix')).toBeCloseToMat([[0, -1, 0, 0], [1 / 3, 0, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]], 6);
  });

  it('a flattened M (scale 0 in one axis) has no inverse: M stands in; a mirror is handled as any matrix', () => {
    expect(normalMatrixOf(Mat4.scale(1, 0, 1))).toEqual(Mat4.scale(1, 0, 1));
    expect(normalMatrixOf(Mat4.scale(1, 1, -1))).toEqual(Mat4.scale(1, 1, -1));                 // orthogonal: itself
    expect(normalMatrixOf(Mat4.scale(2, 1, -1)).equals(Mat4.scale(0.5, 1, -1))).toBe(true);
  });

  it('setNormalMatrix sets it directly until M changes (to show what M itself would do to the normals)', () => {
    t.scaleM(gl, 1, 2, 1);
    t.setNormalMatrix(gl, t.getM());
    expect(raw('normalMatrix')).toEqual(raw('M'));
    t.translateM(gl, 1, 0, 0);
    expect(uploaded('normalMatrix')).toBeCloseToMat([[1, 0, 0, 0], [0, 0.5, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]], 6);
    expect(fake.errors).toEqual([]);
  });
});
