// The lighting model of 2.4 as pure functions: reflected ray, halfway vector, Lambert's diffuse
// and Phong's specular intensity with their sign conditions. All directions point AWAY from the
// surface point (toLight, toEye) and the normal points outwards.

import { DEGENERATE, requireFinite } from './common';
import { Vec3 } from './vec3';

/** The parameters of 2.4.3 and of the shader fShader1: I_ambient 0.2, a 0.4, b 0.4, p 20. */
export const SHADING_DEFAULTS = { ambient: 0.2, diffuse: 0.4, specular: 0.4, specExp: 20 } as const;

/**
 * The mirrored ray r = 2 (l.n) n - l (2.16), from the orthogonal decomposition of l along n (2.12).
 * n is normalised first; r has the length of l.
 */
export function reflect(toLight: Vec3, normal: Vec3): Vec3 {
  const n = normal.normalize();
  return n.scale(2 * toLight.dot(n)).subtract(toLight);
}

/**
 * The halfway vector h = normalize(l + e) of the Phong approximation (2.4.2); l and e are normalised
 * first. Opposite directions (|l + e| zero against |l| + |e| = 2) have none and throw.
 */
export function halfway(toLight: Vec3, toEye: Vec3): Vec3 {
  const sum = toLight.normalize().add(toEye.normalize());
  if (sum.length() <= 2 * DEGENERATE) throw new RangeError('halfway: toLight and toEye point in opposite directions');
  return sum.normalize();
}

/** Lambert's law I = a (l.n) for unit l and n (2.15); I = 0 when the light is behind the surface (l.n < 0). */
export function diffuseIntensity(a: number, toLight: Vec3, normal: Vec3): number {
  requireFinite('diffuseIntensity', a);
  const ln = toLight.normalize().dot(normal.normalize());
  return ln < 0 ? 0 : a * ln;
}

/**
 * Specular intensity I = b (n.h)^p with h = normalize(l + e) (2.4.3). I = 0 when light and eye are on
 * different sides of the surface, (l.n)(e.n) < 0 (2.18), and, as in fShader1, when n.h <= 0.
 * The notes print (2.17) with h.e; the angle beta is the one between n and h, as in 2.4.3.
 */
export function specularIntensity(b: number, p: number, toLight: Vec3, toEye: Vec3, normal: Vec3): number {
  requireFinite('specularIntensity', b, p);
  const n = normal.normalize();
  const l = toLight.normalize();
  const e = toEye.normalize();
  if (l.dot(n) * e.dot(n) < 0) return 0;
  const nh = n.dot(halfway(l, e));
  return nh <= 0 ? 0 : b * nh ** p;
}
