// Special checks of chapter 8's exercises beyond the generic test (exercises.test.ts): the expected
// fog values agree with values worked by hand.
import { describe, expect, it } from 'vitest';
import { checkTyped } from '../../../src/gl/exercise';
import { exercises, fogCrossing } from '../../../src/chapters/ch8/exercises';

describe('chapter 8 expected values worked by hand', () => {
  it('nebelfaktor: e^(-(0.015·60)²) = e^(-0.81) = 0.44486', () => {
    expect(checkTyped(exercises.nebelfaktor!, '0.44486')).toMatchObject({ status: 'right' });
  });

  it('nebel-haelfte: d = √(ln 2)/100 = 0.0083255 and the end of linear fog 200', () => {
    const state = new Map([['nebeldichte-d', '0.0083255'], ['linear-s-0-bei-z', '200']]);
    expect(checkTyped(exercises['nebel-haelfte']!, state)).toMatchObject({ status: 'right' });
    // one step of either slider off is refused
    expect(checkTyped(exercises['nebel-haelfte']!, new Map([['nebeldichte-d', '0.009'], ['linear-s-0-bei-z', '200']]))).toMatchObject({ status: 'wrong' });
    expect(checkTyped(exercises['nebel-haelfte']!, new Map([['nebeldichte-d', '0.0083'], ['linear-s-0-bei-z', '205']]))).toMatchObject({ status: 'wrong' });
  });

  it('nebel-haelfte: what the task says holds for every accepted d: s(100) = 0.5 to 0.005 and the curves cross within 3 of z = 100, at half height', () => {
    const exp = (d: number, z: number) => Math.exp(-((d * z) ** 2));   // (8.1), worked here, not with ./fog
    const lin = (end: number, z: number) => Math.max(0, 1 - z / end);
    const accepted = (d: number) => checkTyped(exercises['nebel-haelfte']!, new Map([['nebeldichte-d', String(d)], ['linear-s-0-bei-z', '200']])).status === 'right';
    // every density a reader can type (the field keeps five decimals) from 0.007 to 0.010, and finer ones
    const typeable = Array.from({ length: 301 }, (_, i) => Number((0.007 + i * 1e-5).toFixed(5)));
    const densities = [...typeable, 0.008326, 0.0083255].filter(accepted);
    expect(densities).toEqual([0.0083, 0.00833, 0.008326, 0.0083255]);
    for (const d of densities) {
      expect(Math.abs(exp(d, 100) - 0.5), String(d)).toBeLessThan(0.005);
      expect(lin(200, 100)).toBe(0.5);
      const c = fogCrossing(d, 200)!;
      expect(Math.abs(c.z - 100), String(d)).toBeLessThan(3);
      expect(Math.abs(exp(d, c.z) - lin(200, c.z))).toBeLessThan(1e-9);
      expect(Math.abs(c.s - 0.5)).toBeLessThan(0.015);
    }
    // the message names the crossing it saw
    const verdict = checkTyped(exercises['nebel-haelfte']!, new Map([['nebeldichte-d', '0.0083'], ['linear-s-0-bei-z', '200']]));
    expect(verdict).toMatchObject({ status: 'right', text: expect.stringContaining('z ≈ 101,1, s ≈ 0,494, auf halber Höhe') });
  });

  it('nebel-haelfte: d = 0.008, three decimals and a slider step, is refused: s(100) = 0.527, the curves cross near z = 118 at s = 0.41', () => {
    expect(Math.exp(-0.64)).toBeCloseTo(0.527, 3);
    const c = fogCrossing(0.008, 200)!;
    expect(c.z).toBeCloseTo(118.16, 1);
    expect(c.s).toBeCloseTo(0.409, 3);
    const verdict = checkTyped(exercises['nebel-haelfte']!, new Map([['nebeldichte-d', '0.008'], ['linear-s-0-bei-z', '200']]));
    expect(verdict.status).toBe('wrong');
    expect(verdict.status === 'wrong' ? verdict.hint : '').toMatch(/0,527.*z ≈ 118,2.*vier Nachkommastellen/);
  });

  it('fogCrossing: the first z where the exponential curve falls below the linear one, null when it never does', () => {
    expect(fogCrossing(0.0083255, 200)!.z).toBeCloseTo(100, 1);
    expect(fogCrossing(0.008, 195)).toBeNull();   // the exponential curve stays above the line to its end
  });

  it('textur-spiegeln: with MIRRORED_REPEAT, t running from 1 down to 0 through a mirrored copy is right too', () => {
    // t from -1 (bottom) to 0 (top) reads, mirrored, from 1 down to 0
    const corners = { 'a-s': '0', 'a-t': '-1', 'b-s': '1', 'b-t': '-1', 'c-s': '1', 'c-t': '0', 'd-s': '0', 'd-t': '0' };
    const state = new Map(Object.entries({ ...corners, 'wrap-modus': 'MIRRORED_REPEAT', textur: 'photo' }));
    expect(checkTyped(exercises['textur-spiegeln']!, state)).toMatchObject({ status: 'right' });
    state.set('wrap-modus', 'REPEAT');   // with REPEAT the same corners show the picture upright
    expect(checkTyped(exercises['textur-spiegeln']!, state)).toMatchObject({ status: 'wrong' });
  });
});
