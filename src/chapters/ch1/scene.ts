// Shared pieces of the chapter-1 figures that show the three coordinate systems: the colours
// of the systems, an outside observer's view of the scene, and the camera drawn as a body with
// its Kamera-System and its viewing volume.
import { Mat4, Vec3 } from '../../math';
import { drawAxes, drawBox, drawGrid, drawTripod, drawViewingVolume, type Labels, type Transform, type VertexArray } from '../../gl';

/** Colour of each system: Welt-System grey, Objekt-System red/green/blue axes, Kamera-System yellow. */
export const WORLD_COLOR = new Vec3(0.75, 0.75, 0.75);
export const CAMERA_COLOR = new Vec3(1, 0.8, 0.2);
export const VOLUME_COLOR = new Vec3(0.95, 0.6, 0.15);
export const GRID_COLOR = new Vec3(0.28, 0.28, 0.28);

/**
 * The outside observer: a camera far away looking at the origin, with a central projection so
 * the scene has depth. Its P follows the canvas's aspect ratio (height / width).
 */
export function observerView(azimuthDeg: number, elevationDeg: number, dist: number): Mat4 {
  return Mat4.lookAt2(dist, azimuthDeg, elevationDeg);
}

export function observerProjection(aspect: number): Mat4 {
  return Mat4.perspective(-1, 1, -aspect, aspect, 2, 100);
}

/**
 * An orthographic camera window for a canvas of the given aspect (height / width): x from
 * -half to half, y scaled so that circles stay round (as in MyFirst3D).
 */
export function orthoBounds(half: number, aspect: number): { left: number; right: number; bottom: number; top: number } {
  return { left: -half, right: half, bottom: -half * aspect, top: half * aspect };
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
  transform.setM(gl, Vcam.inverse());          // draw in camera coordinates
  transform.setShadingLevel(gl, 1);
  vArray.setColor(CAMERA_COLOR.x * 0.8, CAMERA_COLOR.y * 0.8, CAMERA_COLOR.z * 0.8);
  drawBox(gl, vArray, new Vec3(-0.3, -0.22, 0.05), new Vec3(0.3, 0.22, 0.6));
  transform.setShadingLevel(gl, 0);
  drawTripod(gl, vArray, Vec3.ZERO, [Vec3.E1, Vec3.E2, Vec3.E3], {
    length: axisLength, colors: CAMERA_COLOR, ...(labels ? { names: ["x'", "y'", "z'"] as const, labels, transform } : {}),
  });
  if (Pcam) {
    vArray.setColor(VOLUME_COLOR.x, VOLUME_COLOR.y, VOLUME_COLOR.z);
    drawViewingVolume(gl, vArray, Pcam);
  }
  transform.resetM(gl);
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
