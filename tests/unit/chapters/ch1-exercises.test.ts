// Special checks of chapter 1's exercises beyond the generic run (exercises.test.ts): the figure
// answers agree with what the figures compute, and the claims of the solutions hold.
import { describe, expect, it } from 'vitest';
import { exercises } from '../../../src/chapters/ch1/exercises';
import { checkTyped } from '../../../src/gl/exercise';
import { Mat4, toRadians, Vec3 } from '../../../src/math';

const state = (entries: Record<string, number>) => new Map(Object.entries(entries).map(([k, v]) => [k, String(v)]));

describe('ch1 kamera-position', () => {
  it('the camera of lookAt2 sits at c = r (cos θ sin φ, sin θ, cos θ cos φ), the formula of 1.4', () => {
    for (const [r, phi, theta] of [[4, 40, 30], [3, -63.43, 41.81], [2.5, 150, -20]] as const) {
      const eye = Mat4.lookAt2(r, phi, theta).inverse().transform(Vec3.ZERO);
      const [p, t] = [toRadians(phi), toRadians(theta)];
      expect(eye.distance(new Vec3(r * Math.cos(t) * Math.sin(p), r * Math.sin(t), r * Math.cos(t) * Math.cos(p)))).toBeLessThan(1e-9);
    }
  });

  it('accepts only slider positions whose camera is within a few hundredths of (−2, 2, 1)', () => {
    const ex = exercises['kamera-position']!;
    for (let phi = -70; phi <= -57; phi++) {
      for (let theta = 36; theta <= 48; theta++) {
        const ok = checkTyped(ex, state({ azimut: phi, elevation: theta, 'distanz-r': 3 })).status === 'right';
        const eye = Mat4.lookAt2(3, phi, theta).inverse().transform(Vec3.ZERO);
        if (ok) expect(eye.distance(new Vec3(-2, 2, 1))).toBeLessThan(0.05);
        expect(ok).toBe(phi === -63 && theta === 42);
      }
    }
  });

  it('does not accept the figure as it starts', () => {
    expect(checkTyped(exercises['kamera-position']!, state({ azimut: 40, elevation: 30, 'distanz-r': 4 })).status).toBe('wrong');
  });
});

describe('ch1 default-wuerfel', () => {
  it('the tilted and lifted triangle of fig-default-config is partly inside and partly outside the cube', () => {
    const s = 1.2, h = 0.5 * s * Math.sqrt(3);
    const M = Mat4.translate(0, 0, 0.9).postMultiply(Mat4.rotate(60, 1, 0, 0));
    const corners = [new Vec3(-s / 2, -h / 3, 0), new Vec3(s / 2, -h / 3, 0), new Vec3(0, (2 * h) / 3, 0)].map((p) => M.transform(p));
    expect(corners.map((p) => p.z > 1)).toEqual([false, false, true]);
    // Orthographic onto the xy-plane: the heights are halved.
    expect(corners[2]!.y - corners[0]!.y).toBeCloseTo(h / 2, 12);
  });
});

describe('ch1 drehen-verschieben', () => {
  it('every accepted slider position puts the origin near (−1, 1), the left matrix R · T of the figure', () => {
    const ex = exercises['drehen-verschieben']!;
    for (let phi = -180; phi <= 180; phi += 1) {
      for (let d = -20; d <= 20; d++) {
        const ok = checkTyped(ex, state({ 'drehwinkel-phi': phi, 'verschiebung-d': d / 10 })).status === 'right';
        const O = Mat4.rotate(phi, 0, 0, 1).postMultiply(Mat4.translate(d / 10, 0, 0)).transform(Vec3.ZERO);
        expect(ok).toBe(O.distance(new Vec3(-1, 1, 0)) <= 0.05);
      }
    }
  });
});
