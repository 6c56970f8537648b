import { describe, expect, it } from 'vitest';
import { Quaternion, Vec3 } from '../../../src/math';
import { decimalsOf, formatNumber, formatQuaternion, formatShort, formatVector, parseNumber } from '../../../src/gl/format';
import { excerpt } from '../../../src/gl/shaders';

describe('formatNumber (German readouts)', () => {
  it('uses the decimal comma, a real minus sign and fixed decimals', () => {
    expect(formatNumber(0.5, 2)).toBe('0,50');
    expect(formatNumber(-0.5, 2)).toBe('−0,50');
    expect(formatNumber(30, 0)).toBe('30');
    expect(formatNumber(1234.5678, 1)).toBe('1234,6');   // no grouping: matrix cells stay compact
  });
  it('shows values that round to zero without a sign', () => {
    expect(formatNumber(-0.001, 2)).toBe('0,00');
    expect(formatNumber(-0, 0)).toBe('0');
  });
});

describe('formatShort, formatVector, formatQuaternion', () => {
  it('drop trailing zeros and the minus of a zero (short style)', () => {
    expect([3, -0.5, 0.05882, 10, -1e-9].map((x) => formatShort(x, 4))).toEqual(['3', '−0,5', '0,0588', '10', '0']);
    expect(formatQuaternion(new Quaternion(-11, 14, 24, 5))).toBe('(−11; 14; 24; 5)');
  });
  it('write vectors with semicolons, fixed or short, in 3 or 2 dimensions', () => {
    const v = new Vec3(1, -0.25, 0.5);
    expect(formatVector(v)).toBe('(1,00; −0,25; 0,50)');
    expect(formatVector(v, 3, 'short')).toBe('(1; −0,25; 0,5)');
    expect(formatVector(v, 1, 'fixed', 2)).toBe('(1,0; −0,3)');
  });
});

describe('parseNumber (typed into a number field)', () => {
  it('accepts comma and point, signs, the typographic minus and spaces', () => {
    expect(parseNumber('1,5')).toBe(1.5);
    expect(parseNumber('1.5')).toBe(1.5);
    expect(parseNumber(' −2 ')).toBe(-2);
    expect(parseNumber('+3')).toBe(3);
    expect(parseNumber('.25')).toBe(0.25);
    expect(parseNumber('1e2')).toBe(100);
  });
  it('rejects text that is no number', () => {
    for (const bad of ['', ' ', 'abc', '1,2,3', '12°', 'NaN', 'Infinity', '1-2', '--1', ',']) {
      expect(parseNumber(bad), bad).toBeNull();
    }
  });
});

describe('decimalsOf', () => {
  it('gives the decimals a step needs', () => {
    expect(decimalsOf(1)).toBe(0);
    expect(decimalsOf(0.05)).toBe(2);
    expect(decimalsOf(0.1)).toBe(1);
    expect(decimalsOf(1e-7)).toBe(7);
  });

  it('counts the mantissa of exponent notation too: 1.5e-7 = 0.00000015 needs 8', () => {
    expect(decimalsOf(1.5e-7)).toBe(8);
    expect(decimalsOf(2.25e-10)).toBe(12);
    expect(decimalsOf(1e21)).toBe(0);
  });
});

describe('excerpt (shader error context)', () => {
  const source = ['#version 300 es', 'a', 'b', 'c', 'd', 'e  bad;', 'f', 'g', 'h', 'i', 'j'].join('\n');
  it('numbers the lines around the one the log names, marks it and underlines it', () => {
    const text = excerpt(source, "ERROR: 0:6: 'bad' : undeclared identifier");
    expect(text.split('\n')).toEqual([
      '  3 | b',
      '  4 | c',
      '  5 | d',
      '> 6 | e  bad;',
      '    | ^^^^^^^',
      '  7 | f',
      '  8 | g',
      '  9 | h',
    ]);
  });
  it('shows the whole source when the log names no line', () => {
    expect(excerpt('x\ny', 'link failed').split('\n')).toEqual(['  1 | x', '  2 | y']);
  });
});

describe('formatNumber rounds as Intl.NumberFormat does', () => {
  const formats = new Map<number, Intl.NumberFormat>();
  const intl = (x: number, decimals: number): string => {
    if (!formats.has(decimals)) formats.set(decimals, new Intl.NumberFormat('de-DE', { minimumFractionDigits: decimals, maximumFractionDigits: decimals, useGrouping: false }));
    const text = formats.get(decimals)!.format(x);
    return /^-0(,0*)?$/.test(text) ? text.slice(1) : text.replace('-', '−');
  };
  it('halves away from zero on the decimal that reads back as the number (1,005 -> 1,01; toFixed gives 1.00)', () => {
    expect(formatNumber(1.005, 2)).toBe('1,01');
    expect(formatNumber(-2.5, 0)).toBe('−3');
    expect(formatNumber(0.125, 2)).toBe('0,13');
    expect(formatNumber(9.995, 2)).toBe('10,00');
    expect(formatNumber(99.96, 1)).toBe('100,0');
    expect(formatNumber(0.0004, 3)).toBe('0,000');
    expect(formatNumber(-0.0005, 3)).toBe('−0,001');
  });
  it('agrees with Intl on large, tiny, exponent-written and random numbers', () => {
    const fixed = [0, 1, 0.1, 0.05, 1e-7, 1.5e-7, 123456789.125, 1e21, 1.7976931348623157e308, 5e-324, 2 ** 53, 0.1 + 0.2, 1 / 3, 2 / 3, 1e-3, 4.35, 1.45, 8.345];
    let seed = 7;
    const random = (): number => ((seed = (seed * 16807) % 2147483647) / 2147483647);
    const samples = [...fixed, ...Array.from({ length: 4000 }, (_, i) => {
      const r = random();
      // also numbers that end exactly on a five at the rounding place, the hard cases
      return i % 4 === 0 ? Math.round(r * 20000) / 2000 - 5 : (r - 0.5) * 10 ** Math.floor(random() * 12 - 6);
    })];
    const wrong: string[] = [];
    for (const x of samples) for (const d of [0, 1, 2, 3, 4, 6]) {
      for (const v of [x, -x]) if (formatNumber(v, d) !== intl(v, d)) wrong.push(`${v} (${d}): ${formatNumber(v, d)} vs ${intl(v, d)}`);
    }
    expect(wrong.slice(0, 10)).toEqual([]);
  });
});
