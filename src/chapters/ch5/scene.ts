// The scene of the camera demos of chapter 5: a little town, and circles on the globe.
import { Vec3 } from '../../math';
import { drawAxes, drawBox, drawGrid, drawVertices, type Labels, type RGB, type Transform, type VertexArray } from '../../gl';

/** A circle of radius r about the centre c in the plane spanned by the unit vectors u and v. */
export function circle(gl: WebGL2RenderingContext, va: VertexArray, c: Vec3, u: Vec3, v: Vec3, r: number, color: RGB, n = 96): void {
  const pts: Vec3[] = [];
  for (let k = 0; k < n; k++) {
    const a = (2 * Math.PI * k) / n;
    pts.push(c.add(u.scale(r * Math.cos(a))).add(v.scale(r * Math.sin(a))));
  }
  drawVertices(gl, va, gl.LINE_LOOP, pts, color);
}

/** The little town of the camera demos: a floor grid, the world axes and a few coloured houses. */
export function drawTown(gl: WebGL2RenderingContext, va: VertexArray, transform: Transform, labels?: Labels): void {
  transform.setShadingLevel(gl, 0);
  va.setColor(0.25, 0.27, 0.32);
  drawGrid(gl, va, 'xz', 6, 1);
  transform.setShadingLevel(gl, 1);
  drawAxes(gl, va, { length: 2.5, ...(labels ? { names: ['x', 'y', 'z'] as const, labels, transform } : {}) });
  const houses: [number, number, number, number, RGB][] = [
    [-3, -3, 1.2, 1.6, [0.9, 0.45, 0.3]], [2.5, -2, 1, 2.4, [0.35, 0.6, 0.95]],
    [-2.5, 2, 1.4, 1, [0.4, 0.8, 0.45]], [3, 3, 0.8, 1.2, [0.85, 0.8, 0.35]], [0, -5, 2, 0.8, [0.7, 0.5, 0.85]],
  ];
  for (const [x, z, s, h, c] of houses) drawBox(gl, va, new Vec3(x - s / 2, 0, z - s / 2), new Vec3(x + s / 2, h, z + s / 2), c);
  transform.setShadingLevel(gl, 0);
}
