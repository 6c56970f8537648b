import { describe, expect, it } from 'vitest';
import { checkerboard } from '../../../../src/gl/texture';
import { putCube, putSquare, UNIT_SQUARE } from '../../../../src/chapters/ch8/geometry';
import type { VertexArray } from '../../../../src/gl';

describe('checkerboard', () => {
  it('n x n cells of k texels, colour a at the bottom left, alternating', () => {
    const board = checkerboard(8, 2, [255, 255, 255], [200, 0, 0]);
    expect(board.width).toBe(16);
    expect(board.height).toBe(16);
    expect(board.data.length).toBe(16 * 16 * 4);
    const texel = (i: number, j: number) => Array.from(board.data.slice((j * 16 + i) * 4, (j * 16 + i) * 4 + 4));
    expect(texel(0, 0)).toEqual([255, 255, 255, 255]);
    expect(texel(1, 1)).toEqual([255, 255, 255, 255]);   // same cell
    expect(texel(2, 0)).toEqual([200, 0, 0, 255]);
    expect(texel(2, 2)).toEqual([255, 255, 255, 255]);
    expect(texel(15, 0)).toEqual([200, 0, 0, 255]);
  });

  it('rejects sizes that are not positive integers', () => {
    expect(() => checkerboard(0, 2, [0, 0, 0], [1, 1, 1])).toThrow(RangeError);
    expect(() => checkerboard(4, 1.5, [0, 0, 0], [1, 1, 1])).toThrow(RangeError);
  });
});

/** A stand-in VertexArray that records what is put. */
function recorder() {
  const vertices: { p: number[]; n: number[]; st: number[] }[] = [];
  let n = [0, 0, 0];
  let st = [0, 0];
  const va = {
    setNormal: (x: number, y: number, z: number) => (n = [x, y, z]),
    setTexCoord: (s: number, t: number) => (st = [s, t]),
    putVertex: (x: number, y: number, z: number) => vertices.push({ p: [x, y, z], n, st }),
  } as unknown as VertexArray;
  return { va, vertices };
}

describe('textured geometry', () => {
  it('the square carries the corner coordinates (s, t) at its corners', () => {
    const { va, vertices } = recorder();
    putSquare(va, [[0, 0], [3, 0], [3, 3], [0, 3]]);
    expect(vertices).toHaveLength(6);
    const at = (x: number, y: number) => vertices.find((v) => v.p[0] === x && v.p[1] === y)!.st;
    expect(at(-1, -1)).toEqual([0, 0]);
    expect(at(1, -1)).toEqual([3, 0]);
    expect(at(1, 1)).toEqual([3, 3]);
    expect(at(-1, 1)).toEqual([0, 3]);
  });

  it('the cube: 36 vertices, each face counter-clockwise seen from outside (normal = edge cross product)', () => {
    const { va, vertices } = recorder();
    putCube(va, UNIT_SQUARE);
    expect(vertices).toHaveLength(36);
    for (let f = 0; f < 12; f++) {
      const [a, b, c] = vertices.slice(3 * f, 3 * f + 3).map((v) => v.p) as [number[], number[], number[]];
      const u = b.map((x, i) => x - a[i]!);
      const w = c.map((x, i) => x - a[i]!);
      const cross = [u[1]! * w[2]! - u[2]! * w[1]!, u[2]! * w[0]! - u[0]! * w[2]!, u[0]! * w[1]! - u[1]! * w[0]!];
      const n = vertices[3 * f]!.n;
      expect(cross[0]! * n[0]! + cross[1]! * n[1]! + cross[2]! * n[2]!).toBeGreaterThan(0);
      // every vertex of the face lies on the face: p . n = 1
      for (const v of vertices.slice(3 * f, 3 * f + 3)) expect(v.p[0]! * n[0]! + v.p[1]! * n[1]! + v.p[2]! * n[2]!).toBe(1);
    }
  });
});
