// One vertex through the rendering pipeline (1.7), stage by stage, computed with the math
// library exactly as the GPU does it: vertex shader (ModelView transformation and projection),
// clipping against the clip volume, perspective division, viewport transformation, fragment.
import { type Mat4, perspectiveDivide, type Vec3, Vec4, type Viewport, viewportTransform } from '../../math';

export interface VertexStages {
  /** Homogeneous object coordinates (w = 1). */
  object: Vec4;
  /** X = M x (1.1). */
  world: Vec4;
  /** x' = V X (1.2), the Kamera-System. */
  eye: Vec4;
  /** P x': clip coordinates, what the vertex shader writes to gl_Position. */
  clip: Vec4;
  /** Inside the clip volume -w <= x, y, z <= w (w > 0)? Otherwise the vertex is cut away. */
  inside: boolean;
  /** Normalised device coordinates (x, y, z) / w, each in [-1, 1]; null when clipped. */
  ndc: Vec3 | null;
  /** Window coordinates: x, y in pixels from the lower-left corner, depth in [0, 1]; null when clipped. */
  window: { x: number; y: number; depth: number } | null;
  /** The pixel the fragment belongs to: column and line (from the bottom), null when clipped. */
  pixel: { col: number; line: number } | null;
}

/** Follows the vertex x (object coordinates) through the pipeline with M, V, P and the viewport. */
export function followVertex(x: Vec3, M: Mat4, V: Mat4, P: Mat4, viewport: Viewport): VertexStages {
  const object = Vec4.point(x);
  const world = M.transform(object);
  const eye = V.transform(world);
  const clip = P.transform(eye);
  const { w } = clip;
  const inside = w > 0 && [clip.x, clip.y, clip.z].every((c) => -w <= c && c <= w);
  if (!inside) return { object, world, eye, clip, inside, ndc: null, window: null, pixel: null };
  const ndc = perspectiveDivide(clip);
  const xy = viewportTransform(ndc, viewport);
  const window = { x: xy.x, y: xy.y, depth: (ndc.z + 1) / 2 };   // default depth range [0, 1]
  return { object, world, eye, clip, inside, ndc, window, pixel: { col: Math.floor(window.x), line: Math.floor(window.y) } };
}
