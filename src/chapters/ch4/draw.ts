// Drawing helpers of the chapter 4 figures on top of src/gl: dashed helper lines, circle arcs
// spanned by two vectors, the division point of a segment, and the 2 x 2 block of a Mat3.
import { type Mat3, Vec3 } from '../../math';
import { drawVertices, type RGB, type VertexArray } from '../../gl';

/** A dashed segment from a to b (for helper lines, e.g. the parts of a decomposition). */
export function drawDashed(gl: WebGL2RenderingContext, va: VertexArray, a: Vec3, b: Vec3, color: RGB, dash = 0.1): void {
  const n = Math.max(1, Math.round(a.distance(b) / dash));
  const pts: Vec3[] = [];
  for (let k = 0; k < n; k += 2) pts.push(lerp(a, b, k / n), lerp(a, b, Math.min(1, (k + 1) / n)));
  drawVertices(gl, va, gl.LINES, pts, color);
}

/** The circle with centre c in the plane spanned by the orthogonal vectors u, v of equal length (radius |u|). */
export function circlePoints(c: Vec3, u: Vec3, v: Vec3, fromDeg = 0, toDeg = 360, n = 72): Vec3[] {
  const pts: Vec3[] = [];
  for (let k = 0; k <= n; k++) {
    const t = ((fromDeg + ((toDeg - fromDeg) * k) / n) * Math.PI) / 180;
    pts.push(c.add(u.scale(Math.cos(t))).add(v.scale(Math.sin(t))));
  }
  return pts;
}

/** Linear interpolation (1 - t) a + t b: the division point of 4.1. */
export function lerp(a: Vec3, b: Vec3, t: number): Vec3 {
  return a.scale(1 - t).add(b.scale(t));
}

/** The upper left 2 x 2 block of a Mat3, as rows. */
export function block2(m: Mat3): number[][] {
  return [[m.get(0, 0), m.get(0, 1)], [m.get(1, 0), m.get(1, 1)]];
}
