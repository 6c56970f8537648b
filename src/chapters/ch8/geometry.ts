// Geometry of chapter 8: the unit cube [-1, 1]^3 with normals and texture coordinates, and the
// corners of a textured square.
import type { VertexArray } from '../../gl';

/** Texture coordinates (s, t) of the four corners of a face: bottom left, bottom right, top right, top left. */
export type Corners = readonly [readonly [number, number], readonly [number, number], readonly [number, number], readonly [number, number]];

export const UNIT_SQUARE: Corners = [[0, 0], [1, 0], [1, 1], [0, 1]];

// Each face: outward normal, and its corners bottom left, bottom right, top right, top left seen from outside.
const FACES: { n: [number, number, number]; c: [number, number, number][] }[] = [
  { n: [0, 0, 1], c: [[-1, -1, 1], [1, -1, 1], [1, 1, 1], [-1, 1, 1]] },
  { n: [1, 0, 0], c: [[1, -1, 1], [1, -1, -1], [1, 1, -1], [1, 1, 1]] },
  { n: [0, 0, -1], c: [[1, -1, -1], [-1, -1, -1], [-1, 1, -1], [1, 1, -1]] },
  { n: [-1, 0, 0], c: [[-1, -1, -1], [-1, -1, 1], [-1, 1, 1], [-1, 1, -1]] },
  { n: [0, 1, 0], c: [[-1, 1, 1], [1, 1, 1], [1, 1, -1], [-1, 1, -1]] },
  { n: [0, -1, 0], c: [[-1, -1, -1], [1, -1, -1], [1, -1, 1], [-1, -1, 1]] },
];

/** Puts one face (two triangles, 6 vertices) with the texture coordinates `tex` at its corners. */
function putFace(vArray: VertexArray, face: (typeof FACES)[number], tex: Corners): void {
  vArray.setNormal(...face.n);
  for (const i of [0, 1, 2, 0, 2, 3]) {
    vArray.setTexCoord(tex[i]![0], tex[i]![1]);
    const p = face.c[i]!;
    vArray.putVertex(p[0], p[1], p[2]);
  }
}

/** Puts the unit cube (36 vertices) in the current colour; every face gets the texture coordinates `tex`. */
export function putCube(vArray: VertexArray, tex: Corners = UNIT_SQUARE): void {
  for (const face of FACES) putFace(vArray, face, tex);
}

/** Puts the square [-1, 1]^2 in the plane z = 0, facing +z (6 vertices). */
export function putSquare(vArray: VertexArray, tex: Corners = UNIT_SQUARE): void {
  putFace(vArray, { n: [0, 0, 1], c: [[-1, -1, 0], [1, -1, 0], [1, 1, 0], [-1, 1, 0]] }, tex);
}
