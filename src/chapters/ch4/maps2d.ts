// The standard linear maps of the plane used by the figures of 4.3 and 4.4, as 2 x 2 matrices
// (rows). Angles in degrees.
import { toRadians } from '../../math';

/** R(phi) of (4.5). */
export function rotation(phiDeg: number): number[][] {
  const c = Math.cos(toRadians(phiDeg));
  const s = Math.sin(toRadians(phiDeg));
  return [[c, -s], [s, c]];
}

/** Scaling by sx along x and sy along y. */
export function scaling(sx: number, sy: number): number[][] {
  return [[sx, 0], [0, sy]];
}

/** Shear parallel to the x-axis: (x, y) -> (x + k y, y). */
export function shear(k: number): number[][] {
  return [[1, k], [0, 1]];
}

/** Reflection in the line through the origin at angle thetaDeg to the x-axis. */
export function reflection(thetaDeg: number): number[][] {
  const c = Math.cos(toRadians(2 * thetaDeg));
  const s = Math.sin(toRadians(2 * thetaDeg));
  return [[c, s], [s, -c]];
}

/** The maps to pick from in the composition figure. */
export const NAMED_MAPS = {
  drehung: { label: 'Drehung um 60°', matrix: rotation(60) },
  streckung: { label: 'Streckung (1,5; 0,5)', matrix: scaling(1.5, 0.5) },
  scherung: { label: 'Scherung (k = 1)', matrix: shear(1) },
  spiegelung: { label: 'Spiegelung an der x-Achse', matrix: reflection(0) },
  diagonale: { label: 'Spiegelung an y = x', matrix: reflection(45) },
} as const;

export type MapName = keyof typeof NAMED_MAPS;
