// lighting.ts: properties and sign conditions of 2.4 (hand-computed examples are in examples/kapitel2).
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { SHADING_DEFAULTS, Vec3, diffuseIntensity, halfway, reflect, specularIntensity } from '../../../src/math';
import { nonZeroVec3 } from './arbitraries';

describe('lighting helpers', () => {
  it('reflect keeps the length and the normal component and flips the tangential one (2.16)', () => {
    fc.assert(
      fc.property(nonZeroVec3, nonZeroVec3, (l, nRaw) => {
        const n = nRaw.normalize();
        const r = reflect(l, nRaw);
        expect(r.length()).toBeCloseTo(l.length(), 9);
        expect(r.dot(n)).toBeCloseTo(l.dot(n), 9);
        expect(r.add(l).cross(n).length()).toBeLessThan(1e-9 * Math.max(1, l.length()));
        expect(reflect(r, n)).toBeCloseToVec(l, 1e-9);
      }),
    );
  });

  it('halfway bisects the angle between toLight and toEye', () => {
    fc.assert(
      fc.property(nonZeroVec3, nonZeroVec3, (l, e) => {
        fc.pre(l.normalize().add(e.normalize()).length() > 1e-3);
        const h = halfway(l, e);
        expect(h.length()).toBeCloseTo(1, 12);
        expect(h.angle(l)).toBeCloseTo(h.angle(e), 6);
      }),
    );
  });

  it('intensities stay in [0, a] and [0, b]; diffuse is 0 exactly when l.n < 0', () => {
    fc.assert(
      fc.property(nonZeroVec3, nonZeroVec3, nonZeroVec3, (l, e, n) => {
        fc.pre(l.normalize().add(e.normalize()).length() > 1e-3);
        // The sign conditions are those of the unit vectors, which the functions (like the
        // shader) use: with the raw vectors a dot product near 0 can round to the other sign
        // (fast-check seed -1321100958 found such a case).
        const [ln, en] = [l, e].map((v) => v.normalize().dot(n.normalize())) as [number, number];
        const d = diffuseIntensity(SHADING_DEFAULTS.diffuse, l, n);
        expect(d).toBeGreaterThanOrEqual(0);
        expect(d).toBeLessThanOrEqual(SHADING_DEFAULTS.diffuse + 1e-15);
        if (ln < 0) expect(d).toBe(0);
        const s = specularIntensity(SHADING_DEFAULTS.specular, SHADING_DEFAULTS.specExp, l, e, n);
        expect(s).toBeGreaterThanOrEqual(0);
        expect(s).toBeLessThanOrEqual(SHADING_DEFAULTS.specular + 1e-15);
        if (ln * en < 0) expect(s).toBe(0); // (2.18)
      }),
    );
  });

  it('defaults of 2.4.3: ambient 0.2, a = 0.4, b = 0.4, p = 20', () => {
    expect(SHADING_DEFAULTS).toEqual({ ambient: 0.2, diffuse: 0.4, specular: 0.4, specExp: 20 });
  });

  it('light and eye both behind the surface: (2.18) holds but n.h < 0, so no highlight (as fShader1)', () => {
    const n = Vec3.E2;
    expect(specularIntensity(0.4, 20, new Vec3(1, -1, 0), new Vec3(-1, -1, 0), n)).toBe(0);
  });

  it('degenerate input: opposite light and eye, zero normal', () => {
    expect(() => halfway(Vec3.E1, Vec3.E1.negate())).toThrow(/opposite/);
    expect(() => reflect(Vec3.E1, Vec3.ZERO)).toThrow(/zero vector/);
    expect(() => diffuseIntensity(0.4, Vec3.E1, Vec3.ZERO)).toThrow(/zero vector/);
    expect(() => diffuseIntensity(Number.NaN, Vec3.E1, Vec3.E2)).toThrow(/finite/);
    expect(() => specularIntensity(0.4, Number.NaN, Vec3.E1, Vec3.E2, Vec3.E2)).toThrow(/finite/);
  });
});
