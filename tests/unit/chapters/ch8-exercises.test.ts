// Special checks of chapter 8's exercises beyond the generic test (exercises.test.ts): the expected
// fog values agree with values worked by hand.
import { describe, expect, it } from 'vitest';
import { checkTyped } from '../../../src/gl/exercise';
import { exercises } from '../../../src/chapters/ch8/exercises';

describe('chapter 8 expected values worked by hand', () => {
  it('nebelfaktor: e^(-(0.015·60)²) = e^(-0.81) = 0.44486', () => {
    expect(checkTyped(exercises.nebelfaktor!, '0.44486')).toMatchObject({ status: 'right' });
  });

  it('nebel-haelfte: d = √(ln 2)/100 = 0.0083255 and the end of linear fog 200', () => {
    const state = new Map([['nebeldichte-d', '0.0083255'], ['linear-s-0-bei-z', '200']]);
    expect(checkTyped(exercises['nebel-haelfte']!, state)).toMatchObject({ status: 'right' });
    // one step of either slider off is refused
    expect(checkTyped(exercises['nebel-haelfte']!, new Map([['nebeldichte-d', '0.009'], ['linear-s-0-bei-z', '200']]))).toMatchObject({ status: 'wrong' });
    expect(checkTyped(exercises['nebel-haelfte']!, new Map([['nebeldichte-d', '0.008'], ['linear-s-0-bei-z', '205']]))).toMatchObject({ status: 'wrong' });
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
