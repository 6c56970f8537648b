// The Earth example of 5.2 (example 3): a local system on the Earth's surface and the direction
// from it to a geostationary satellite. The Earth's axis is the y-axis, the equator lies in the
// xz-plane and longitude 0 points along +z (the graphics convention; hence sine and cosine swap).
import { azimuthElevation, Mat4, toRadians, Vec3 } from '../../math';

/** Earth radius in km (notes: r_E = 6370 km). */
export const R_EARTH = 6370;

/**
 * Lage-Matrix of the local system at east longitude alpha, north latitude beta (5.2, example 3):
 * (a) T up the y-axis to the north pole, (b) R1 by 90° - beta down to the latitude, (c) R2 by alpha
 * to the longitude; M = R2 · R1 · T. Its axes: x' east, y' up, z' south.
 */
export function ortsMatrix(alphaDeg: number, betaDeg: number, r = R_EARTH): Mat4 {
  if (!(betaDeg >= -90 && betaDeg <= 90)) throw new RangeError(`ortsMatrix: latitude must lie in [-90, 90], got ${betaDeg}`);
  return Mat4.rotateY(alphaDeg).postMultiply(Mat4.rotateX(90 - betaDeg)).postMultiply(Mat4.translate(0, r, 0));
}

/** A satellite above the equator at east longitude alphaA, distance r from the centre: (r sin, 0, r cos). */
export function satellitePosition(alphaDeg: number, r: number): Vec3 {
  const a = toRadians(alphaDeg);
  return new Vec3(r * Math.sin(a), 0, r * Math.cos(a));
}

/** The satellite in the local system, x' = M⁻¹ · x (5.1), with azimuth (from south towards east) and elevation. */
export function lookAtSatellite(M: Mat4, satellite: Vec3): { local: Vec3; azimuth: number; elevation: number } {
  const local = M.inverse().transform(satellite);
  return { local, ...azimuthElevation(local) };
}
