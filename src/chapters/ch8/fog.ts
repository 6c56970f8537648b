// The fog factor of 8.1 as plain functions: the same formulas as in fShaderFog.frag, for the
// plot of s over z and the readouts.

export type FogMode = 'none' | 'exp2' | 'linear';

/** s(z): 1 near the camera, falling to 0 with the distance z >= 0. */
export function fogFactor(mode: FogMode, z: number, density: number, end: number): number {
  if (!(z >= 0)) throw new RangeError(`fogFactor: the distance z must be >= 0, got ${z}`);
  if (mode === 'exp2') return Math.exp(-((density * z) ** 2));   // s = e^(-(d z)^2)
  if (mode === 'linear') {
    if (!(end > 0)) throw new RangeError(`fogFactor: the end of linear fog must be > 0, got ${end}`);
    return Math.min(1, Math.max(0, 1 - z / end));
  }
  return 1;
}

/** interpolatedColor = s * computedColor + (1 - s) * fogColor, per component. */
export function fogBlend(s: number, computed: readonly number[], fog: readonly number[]): number[] {
  return computed.map((c, i) => s * c + (1 - s) * (fog[i] ?? 0));
}

/** Distance at which exp fog has faded to s: z = sqrt(-ln s) / d. */
export function fogDistance(s: number, density: number): number {
  if (!(s > 0 && s < 1) || !(density > 0)) throw new RangeError('fogDistance: need 0 < s < 1 and d > 0');
  return Math.sqrt(-Math.log(s)) / density;
}
