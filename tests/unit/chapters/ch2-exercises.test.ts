// Special checks of chapter 2's exercises beyond the generic run (exercises.test.ts).
import { describe, expect, it } from 'vitest';
import { exercises } from '../../../src/chapters/ch2/exercises';
import { checkTyped } from '../../../src/gl/exercise';
import { Mat4, tracePoint, Vec3 } from '../../../src/math';

const trace = (b: Vec3) => new Map([
  ['azimut', '40'], ['elevation', '25'], ['a-x1', '2'], ['a-x2', '5'], ['a-x3', '10'],
  ['b-x1', String(b.x)], ['b-x2', String(b.y)], ['b-x3', String(b.z)],
]);

describe('ch2 spurpunkt', () => {
  it('accepts exactly the points B of the slider grid whose line pierces the x1x2-plane at (10, −3, 0)', () => {
    const A = new Vec3(2, 5, 10);
    const accepted: string[] = [];
    for (let x = -10; x <= 10; x += 0.5) {
      for (let y = -10; y <= 10; y += 0.5) {
        for (let z = -10; z <= 10; z += 0.5) {
          const B = new Vec3(x, y, z);
          if (checkTyped(exercises.spurpunkt!, trace(B)).status !== 'right') continue;
          expect(tracePoint(A, B.subtract(A), 'x1x2').point.distance(new Vec3(10, -3, 0))).toBeLessThan(0.05);
          accepted.push(`${x},${y},${z}`);
        }
      }
    }
    // B = A + s (S − A) with s = 1/4, 1/2, 3/4, 1, 5/4 lies on the grid and in the sliders' range.
    expect(accepted.sort()).toEqual(['4,3,7.5', '6,1,5', '8,-1,2.5', '10,-3,0'].sort());
  });
});

describe('ch2 lookat-achse', () => {
  it("accepts the y'-axis that Mat4.lookAt puts in the second row of V, as the figure shows it", () => {
    const V = Mat4.lookAt(new Vec3(2, 1, 2), Vec3.ZERO, Vec3.E2);
    const row = [0, 1, 2].map((c) => V.get(1, c).toFixed(4));
    expect(checkTyped(exercises['lookat-achse']!, row).status).toBe('right');
  });
});
