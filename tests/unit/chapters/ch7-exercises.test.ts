// Special checks of chapter 7's exercises beyond the generic test (exercises.test.ts): the expected
// values agree with independent sources (gl-matrix, values worked by hand).
import { mat3, quat } from 'gl-matrix';
import { describe, expect, it } from 'vitest';
import { checkTyped } from '../../../src/gl/exercise';
import { exercises } from '../../../src/chapters/ch7/exercises';

describe('chapter 7 expected values against independent sources', () => {
  it('slerp-mitte: the midpoint agrees with gl-matrix quat.slerp ([x, y, z, w]), and -m is right too', () => {
    const h = Math.SQRT1_2;
    const m = quat.slerp(quat.create(), [h, 0, 0, h], [0, h, 0, h], 0.5);   // 90° about x, 90° about y
    const typed = [m[3], m[0], m[1], m[2]].map((c) => c.toFixed(4));
    expect(checkTyped(exercises['slerp-mitte']!, typed)).toMatchObject({ status: 'right' });
    expect(checkTyped(exercises['slerp-mitte']!, typed.map((c) => String(-Number(c))))).toMatchObject({ status: 'right' });
  });

  it('zusammensetzung: 90° about x, then 90° about y is 120° about (1, 1, -1)/√3 (by hand: (½, ½, ½, −½))', () => {
    expect(checkTyped(exercises['zusammensetzung-winkel']!, '120')).toMatchObject({ status: 'right' });
    const n = (1 / Math.sqrt(3)).toFixed(5);
    expect(checkTyped(exercises['zusammensetzung-achse']!, [n, n, `-${n}`])).toMatchObject({ status: 'right' });
  });

  it('drehmatrix: q = (½, ½, ½, ½) permutes the axes cyclically (gl-matrix mat3.fromQuat)', () => {
    const m = mat3.fromQuat(mat3.create(), [0.5, 0.5, 0.5, 0.5]);   // column-major
    const rows = [0, 1, 2].map((i) => [0, 1, 2].map((j) => m[3 * j + i]!.toFixed(3)));
    expect(rows).toEqual([['0.000', '0.000', '1.000'], ['1.000', '0.000', '0.000'], ['0.000', '1.000', '0.000']]);
    expect(checkTyped(exercises.drehmatrix!, rows)).toMatchObject({ status: 'right' });
  });
});
