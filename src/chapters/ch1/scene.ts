// Shared pieces of the chapter-1 figures that show the three coordinate systems: the colours
// of the systems, an outside observer's view of the scene, and the camera drawn as a body with
// its Kamera-System and its viewing volume.
import { Mat4, Vec3 } from '../../math';
import { drawAxes, drawBox, drawCameraGlyph, drawGrid, fitPerspective, type Labels, type Size, type Transform, type VertexArray } from '../../gl';

/** Colour of each system: Welt-System grey, Objekt-System red/green/blue axes, Kamera-System yellow. */
export const WORLD_COLOR = new Vec3(0.75, 0.75, 0.75);
export const CAMERA_COLOR = new Vec3(1, 0.8, 0.2);
export const VOLUME_COLOR = new Vec3(0.95, 0.6, 0.15);
export const GRID_COLOR = new Vec3(0.28, 0.28, 0.28);

/** The outside observer: a camera far away looking at the origin (lookAt2). */
export function observerView(azimuthDeg: number, elevationDeg: number, dist: number): Mat4 {
  return Mat4.lookAt2(dist, azimuthDeg, elevationDeg);
}

/** The observer's central projection, so the scene has depth; fitted to the view's proportions. */
export function observerProjection(view: Size): Mat4 {
  return fitPerspective(view, 1, 2, 100);
}

/**
 * Draws a camera whose view matrix is Vcam and projection Pcam, seen from the current V and P:
 * its body at the eye, the axes x', y', z' of its Kamera-System and the edges of its viewing
 * volume (none when Pcam is null). The Kamera-System's position in the world is Vcam^-1 (the inverse of X -> x' = V X).
 * Leaves M = I.
 */
export function drawCamera(
  gl: WebGL2RenderingContext, vArray: VertexArray, transform: Transform, Vcam: Mat4, Pcam: Mat4 | null,
  labels?: Labels, axisLength = 1.2,
): void {
  transform.resetM(gl);
  drawCameraGlyph(gl, vArray, transform, Vcam.inverse(), {
    body: [CAMERA_COLOR.x * 0.8, CAMERA_COLOR.y * 0.8, CAMERA_COLOR.z * 0.8], axisColors: CAMERA_COLOR, litAxes: false, axisLength,
    names: ["x'", "y'", "z'"], volume: Pcam, volumeColor: [VOLUME_COLOR.x, VOLUME_COLOR.y, VOLUME_COLOR.z], ...(labels ? { labels } : {}),
  });
}

/** The Welt-System: a grid in its xz-plane (the floor) and its axes X, Y, Z. Leaves M = I, unlit. */
export function drawWorld(gl: WebGL2RenderingContext, vArray: VertexArray, transform: Transform, labels?: Labels, axisLength = 2.5): void {
  transform.resetM(gl);
  transform.setShadingLevel(gl, 0);
  vArray.setColor(GRID_COLOR.x, GRID_COLOR.y, GRID_COLOR.z);
  drawGrid(gl, vArray, 'xz', 4, 1);
  drawAxes(gl, vArray, { length: axisLength, colors: WORLD_COLOR, ...(labels ? { names: ['X', 'Y', 'Z'] as const, labels, transform } : {}) });
}

/** Corners of the chapter's example object, a box given in object coordinates. */
export const OBJECT_MIN = new Vec3(0.2, 0, 0.2);
export const OBJECT_MAX = new Vec3(1, 0.8, 1);

/**
 * The Objekt-System with Lage M: its axes x, y, z and the object (a lit box) in its coordinates.
 * Leaves M as given, lit.
 */
export function drawObject(gl: WebGL2RenderingContext, vArray: VertexArray, transform: Transform, M: Mat4, labels?: Labels): void {
  transform.setM(gl, M);
  transform.setShadingLevel(gl, 0);
  drawAxes(gl, vArray, { length: 1.6, ...(labels ? { names: ['x', 'y', 'z'] as const, labels, transform } : {}) });
  transform.setShadingLevel(gl, 1);
  vArray.setColor(0.3, 0.55, 0.9);
  drawBox(gl, vArray, OBJECT_MIN, OBJECT_MAX);
}
