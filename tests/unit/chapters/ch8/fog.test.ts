import { describe, expect, it } from 'vitest';
import { fogBlend, fogDistance, fogFactor } from '../../../../src/chapters/ch8/fog';

describe('fog factor s(z) (8.1)', () => {
  it('the notes\' d = 0.015: s = e^-((d z)^2), 1 at the camera, e^-2.25 = 0.105 at z = 100', () => {
    expect(fogFactor('exp2', 0, 0.015, 100)).toBe(1);
    expect(fogFactor('exp2', 100, 0.015, 100)).toBeCloseTo(0.1054, 4);
    expect(fogFactor('exp2', 50, 0.015, 100)).toBeCloseTo(Math.exp(-0.5625), 12);
  });

  it('falls monotonically and stays in [0, 1] for every mode', () => {
    for (const mode of ['exp2', 'linear', 'none'] as const) {
      let last = 1;
      for (let z = 0; z <= 400; z += 5) {
        const s = fogFactor(mode, z, 0.02, 150);
        expect(s).toBeGreaterThanOrEqual(0);
        expect(s).toBeLessThanOrEqual(last);
        last = s;
      }
    }
  });

  it('linear fog reaches 0 at z_end and stays there; no fog is always 1', () => {
    expect(fogFactor('linear', 60, 0, 120)).toBeCloseTo(0.5, 12);
    expect(fogFactor('linear', 120, 0, 120)).toBe(0);
    expect(fogFactor('linear', 300, 0, 120)).toBe(0);
    expect(fogFactor('none', 1000, 1, 1)).toBe(1);
  });

  it('fogDistance inverts the exponential fog', () => {
    const z = fogDistance(0.5, 0.015);
    expect(fogFactor('exp2', z, 0.015, 1)).toBeCloseTo(0.5, 12);
  });

  it('bad input is a RangeError, not NaN', () => {
    expect(() => fogFactor('exp2', -1, 0.015, 1)).toThrow(RangeError);
    expect(() => fogFactor('exp2', Number.NaN, 0.015, 1)).toThrow(RangeError);
    expect(() => fogFactor('linear', 10, 0, 0)).toThrow(RangeError);
    expect(() => fogDistance(0, 0.015)).toThrow(RangeError);
    expect(() => fogDistance(0.5, 0)).toThrow(RangeError);
  });
});

describe('colour blend', () => {
  it('s = 1 keeps the computed colour, s = 0 gives the fog colour, in between linear', () => {
    const c = [1, 0.5, 0];
    const fog = [0, 0, 0.8];
    expect(fogBlend(1, c, fog)).toEqual(c);
    expect(fogBlend(0, c, fog)).toEqual(fog);
    // 0.25 c + 0.75 fog by hand: (0.25, 0.125, 0.6); compared with a tolerance, not the float it rounds to.
    expect(fogBlend(0.25, c, fog)).toBeCloseToVec([0.25, 0.125, 0.6], 1e-15);
  });
});
