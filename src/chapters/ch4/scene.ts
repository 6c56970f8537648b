// The 3D stage shared by the chapter 4 figures: a camera orbiting by azimuth / elevation
// (orbitSliders of src/gl), an orthographic view of [-r, r], the coordinate axes as arrows,
// and directions given by two angles.
import { toRadians, Vec3 } from '../../math';
import { drawArrow, fitOrtho, MAP_COLORS, type OrbitSliders, shade, thinArrow, type Transform, type VertexArray } from '../../gl';

/** Clears, sets P (orthographic, [-r, r] across the shorter side) and V (lookAt2), and draws the axes. */
export function beginScene(gl: WebGL2RenderingContext, t: Transform, va: VertexArray, view: OrbitSliders, r: number, width: number, height: number, axisLength = r * 0.85): void {
  t.setP(gl, fitOrtho({ width, height }, r, -4 * r, 4 * r, 'shorter'));
  gl.clearColor(0, 0, 0, 1);
  gl.enable(gl.DEPTH_TEST);
  gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
  t.lookAt2(gl, 2 * r, view.azimuth.value, view.elevation.value);
  const O = new Vec3(0, 0, 0);
  drawArrow(gl, va, O, new Vec3(axisLength, 0, 0), thinArrow(shade(MAP_COLORS.e1, 0.5), 0.1 * r / 2));
  drawArrow(gl, va, O, new Vec3(0, axisLength, 0), thinArrow(shade(MAP_COLORS.e2, 0.5), 0.1 * r / 2));
  drawArrow(gl, va, O, new Vec3(0, 0, axisLength), thinArrow(shade(MAP_COLORS.e3, 0.5), 0.1 * r / 2));
}

/** The unit vector with azimuth (from the z-axis towards the x-axis) and elevation (above the xz-plane) in degrees. */
export function direction(azimuthDeg: number, elevationDeg: number): Vec3 {
  const az = toRadians(azimuthDeg);
  const el = toRadians(elevationDeg);
  return new Vec3(Math.cos(el) * Math.sin(az), Math.sin(el), Math.cos(el) * Math.cos(az));
}
