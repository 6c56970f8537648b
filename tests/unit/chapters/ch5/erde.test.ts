// The Earth example of 5.2 with the notes' numbers: Zürich (8.55° E, 47.38° N) and Astra (19.2° E, 42050 km).
import { describe, expect, it } from 'vitest';
import { Vec3 } from '../../../../src/math';
import { lookAtSatellite, ortsMatrix, R_EARTH, satellitePosition } from '../../../../src/chapters/ch5/erde';

describe('local system on the Earth and the direction to Astra (5.2, example 3)', () => {
  const M = ortsMatrix(8.55, 47.38);
  const astra = satellitePosition(19.2, 42050);

  it('the origin of the local system lies on the surface at the given latitude', () => {
    const p = M.transform(Vec3.ZERO);
    expect(p.length()).toBeCloseTo(R_EARTH, 6);
    expect(Math.asin(p.y / R_EARTH) * 180 / Math.PI).toBeCloseTo(47.38, 10);
  });

  it('the local axes point east (x\'), up (y\') and south (z\')', () => {
    const up = M.transformDirection(Vec3.E2);
    expect(up).toBeCloseToVec(M.transform(Vec3.ZERO).scale(1 / R_EARTH));
    // East is the direction of growing longitude: perpendicular to the axis and to up, with y = 0.
    expect(M.transformDirection(Vec3.E1).y).toBeCloseTo(0, 12);
    expect(M.transformDirection(Vec3.E3).y).toBeLessThan(0);   // south: towards the equator
  });

  it('Astra in the local system: 7771, 21613, 30410 km; elevation 34.55°, azimuth 14.34° (the notes print 14.24)', () => {
    const { local, azimuth, elevation } = lookAtSatellite(M, astra);
    expect(local).toBeCloseToVec([7771, 21613, 30410], 5e-5);
    expect(elevation).toBeCloseTo(34.55, 2);
    expect(azimuth).toBeCloseTo(14.34, 2);
  });

  it('a latitude outside [-90, 90] is refused', () => {
    expect(() => ortsMatrix(0, 95)).toThrow(RangeError);
  });
});
