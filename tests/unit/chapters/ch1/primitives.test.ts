// What glDrawArrays makes of n vertices (OpenGL ES 3.0 spec, 2.6.1; the notes' figure in 1.6).
import { describe, expect, it } from 'vitest';
import { primitivesOf, VERTICES } from '../../../../src/chapters/ch1/primitives';

describe('primitivesOf (6 vertices)', () => {
  it('points, lines, strips and loops', () => {
    expect(primitivesOf('POINTS', 6)).toEqual([[0], [1], [2], [3], [4], [5]]);
    expect(primitivesOf('LINES', 6)).toEqual([[0, 1], [2, 3], [4, 5]]);
    expect(primitivesOf('LINE_STRIP', 6)).toEqual([[0, 1], [1, 2], [2, 3], [3, 4], [4, 5]]);
    expect(primitivesOf('LINE_LOOP', 6)).toEqual([[0, 1], [1, 2], [2, 3], [3, 4], [4, 5], [5, 0]]);
  });
  it('triangles: 2 separate, 4 in a strip (every second one reordered), 4 in a fan around vertex 0', () => {
    expect(primitivesOf('TRIANGLES', 6)).toEqual([[0, 1, 2], [3, 4, 5]]);
    expect(primitivesOf('TRIANGLE_STRIP', 6)).toEqual([[0, 1, 2], [2, 1, 3], [2, 3, 4], [4, 3, 5]]);
    expect(primitivesOf('TRIANGLE_FAN', 6)).toEqual([[0, 1, 2], [0, 2, 3], [0, 3, 4], [0, 4, 5]]);
  });
  it('odd leftovers are dropped: 5 vertices give 2 lines and 1 triangle', () => {
    expect(primitivesOf('LINES', 5)).toEqual([[0, 1], [2, 3]]);
    expect(primitivesOf('TRIANGLES', 5)).toEqual([[0, 1, 2]]);
  });
  it('the strip of the figure is wound consistently: all its triangles have the orientation of the first', () => {
    const orientation = primitivesOf('TRIANGLE_STRIP', VERTICES.length).map(([a, b, c]) => {
      const [A, B, C] = [VERTICES[a!]!.p, VERTICES[b!]!.p, VERTICES[c!]!.p];
      return Math.sign(B.subtract(A).cross(C.subtract(A)).z);
    });
    expect(orientation).toEqual([-1, -1, -1, -1]);   // vertex 0 below, 1 above: clockwise
  });
});
