// Bodies and viewing volumes of chapter 6: where an axis-parallel box lies with respect to the
// viewing volume of a projection (inside, cut by its faces, outside), tested in clip coordinates.
import { type Mat4, Vec3, Vec4 } from '../../math';

export type Lage = 'innen' | 'geschnitten' | 'aussen';

/** A body of the demo scenes: an axis-parallel box with a German name and a colour. */
export interface Body {
  readonly name: string;
  readonly min: Vec3;
  readonly max: Vec3;
  readonly color: readonly [number, number, number];
}

/** The eight corners of the box [min, max]. */
export function corners(min: Vec3, max: Vec3): Vec3[] {
  const out: Vec3[] = [];
  for (const x of [min.x, max.x]) for (const y of [min.y, max.y]) for (const z of [min.z, max.z]) out.push(new Vec3(x, y, z));
  return out;
}

/**
 * Where the box lies relative to the viewing volume of the clip matrix C = P·V (6.1): a point with
 * clip coordinates (x, y, z, w) is inside iff -w <= x, y, z <= w. All corners inside: 'innen'.
 * All corners beyond one and the same face: 'aussen'. Otherwise the faces cut the box.
 */
export function classifyBox(C: Mat4, min: Vec3, max: Vec3): Lage {
  const clip = corners(min, max).map((p) => C.transform(new Vec4(p.x, p.y, p.z, 1)));
  const planes: ((c: Vec4) => number)[] = [
    (c) => c.w + c.x, (c) => c.w - c.x,   // left, right
    (c) => c.w + c.y, (c) => c.w - c.y,   // bottom, top
    (c) => c.w + c.z, (c) => c.w - c.z,   // near, far
  ];
  if (planes.some((d) => clip.every((c) => d(c) < 0))) return 'aussen';
  if (clip.every((c) => planes.every((d) => d(c) >= 0))) return 'innen';
  return 'geschnitten';
}

const box = (name: string, c: [number, number, number], s: [number, number, number], color: [number, number, number]): Body => ({
  name, color, min: new Vec3(c[0] - s[0] / 2, c[1] - s[1] / 2, c[2] - s[2] / 2), max: new Vec3(c[0] + s[0] / 2, c[1] + s[1] / 2, c[2] + s[2] / 2),
});

/**
 * The scene of the frustum figures, in the Kamera-System of the camera (eye at O, looking along -z).
 * With the default volume l, r, b, t = -1, 1, -0.75, 0.75, near 2, far 10 some bodies lie inside,
 * some cross a face, one lies outside.
 */
export const SCENE: readonly Body[] = [
  box('blauer Würfel', [0.2, -0.2, -6], [1.2, 1.2, 1.2], [0.3, 0.5, 1]),
  box('oranger Würfel', [0.8, -0.4, -2.2], [0.9, 0.9, 0.9], [1, 0.55, 0.15]),
  box('grüner Quader', [2.6, 0.4, -5], [1.2, 1, 1], [0.3, 0.8, 0.35]),
  box('violette Platte', [-1.4, 0.2, -10], [2, 1.6, 1.6], [0.7, 0.4, 0.9]),
  box('roter Pfeiler', [-1.2, 0, -7.5], [0.5, 6, 0.5], [0.9, 0.25, 0.25]),
  box('grauer Würfel', [-4.2, 0, -4], [0.8, 0.8, 0.8], [0.65, 0.65, 0.65]),
];
