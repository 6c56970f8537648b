// Depth in normalised device coordinates (6.1): z_n as a function of the eye coordinate z, and back.

/** z_n = (f + n)/(f - n) + 2fn/(f - n) · 1/z for a point with eye coordinate z < 0 (6.1). */
export function ndcDepth(z: number, n: number, f: number): number {
  if (!(n > 0 && f > n)) throw new RangeError(`ndcDepth: need 0 < near < far, got near ${n}, far ${f}`);
  if (!(z < 0)) throw new RangeError('ndcDepth: the point must lie in front of the camera (z < 0)');
  return (f + n) / (f - n) + ((2 * f * n) / (f - n)) * (1 / z);
}

/** The distance -z from the camera at which the depth is z_n (the inverse of ndcDepth). */
export function distanceForDepth(zn: number, n: number, f: number): number {
  if (!(n > 0 && f > n)) throw new RangeError(`distanceForDepth: need 0 < near < far, got near ${n}, far ${f}`);
  return (2 * f * n) / (f + n - (f - n) * zn);
}
