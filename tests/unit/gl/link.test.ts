// Figure links (src/gl/link.ts): names, values of every control kind, and garbage.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { applyLink, decode, encode, type LinkPart, linkParams, queryString, slug } from '../../../src/gl/link';

/** A part holding a value of the kind of `initial`, as demo.ts makes one of a control. */
function part(key: string, initial: unknown, clamp?: (v: number) => number): LinkPart & { value: unknown } {
  const p = {
    key,
    value: initial,
    initial: encode(initial)!,
    save: () => encode(p.value)!,
    load: (text: string) => {
      let v = decode(text, p.value);
      if (v === undefined) return false;
      if (clamp && typeof v === 'number') v = clamp(v);
      p.value = v;
      return encode(v) === text;
    },
  };
  return p;
}

// -0 is written as 0 (String(-0)): the same slider position
const finite = fc.double({ noNaN: true, noDefaultInfinity: true, min: -1e9, max: 1e9 }).map((x) => (Object.is(x, -0) ? 0 : x));

describe('slug', () => {
  it('writes German labels and Greek letters in ASCII', () => {
    expect(slug('Seitenlänge s')).toBe('seitenlaenge-s');
    expect(slug('Winkel φ (Grad)')).toBe('winkel-phi-grad');
    expect(slug('Größe ß')).toBe('groesse-ss');
    expect(slug('Azimut θ₁')).toBe('azimut-theta-1');
    expect(slug('Élévation')).toBe('elevation');
    expect(slug('∑')).toBe('wert');
  });
});

describe('encode / decode', () => {
  it('round-trips every kind: number, on/off, choice, matrix, point', () => {
    fc.assert(fc.property(finite, (x) => decode(encode(x)!, 0) === x));
    fc.assert(fc.property(fc.boolean(), (b) => decode(encode(b)!, false) === b));
    fc.assert(fc.property(fc.string(), (s) => decode(encode(s)!, '') === s));
    fc.assert(fc.property(fc.integer({ min: 1, max: 4 }), fc.integer({ min: 1, max: 4 }), fc.array(finite, { minLength: 16, maxLength: 16 }),
      (rows, cols, pool) => {
        const m = [...Array(rows).keys()].map((r) => pool.slice(r * cols, r * cols + cols));
        expect(decode(encode(m)!, m)).toEqual(m);
      }));
    fc.assert(fc.property(fc.array(finite, { minLength: 2, maxLength: 3 }), (p) => {
      expect(decode(encode(p)!, p)).toEqual(p);
    }));
  });

  it('writes values readably', () => {
    expect(encode(-12.5)).toBe('-12.5');
    expect(encode(true)).toBe('an');
    expect(encode([[1, 0], [0, 1]])).toBe('1_0~0_1');
    expect(encode([0.5, -2, 3])).toBe('0.5_-2_3');
    expect(encode(NaN)).toBeUndefined();
    expect(encode({})).toBeUndefined();
  });

  it('refuses text that is not a value of the kind, or a matrix of another shape', () => {
    for (const t of ['', 'abc', '1e', '--1', '1.2.3', 'Infinity', 'NaN', '0x10', '1 2']) expect(decode(t, 0), t).toBeUndefined();
    expect(decode('2,5', 0)).toBe(2.5);           // a German decimal comma typed into a link
    expect(decode('ja', true)).toBeUndefined();
    expect(decode('1_0~0', [[1, 0], [0, 1]])).toBeUndefined();
    expect(decode('1_0_0', [1, 2])).toBeUndefined();
  });
});

describe('linkParams / applyLink', () => {
  it('carries only what differs from the start, and any valid state comes back from its link', () => {
    fc.assert(fc.property(finite, fc.boolean(), fc.constantFrom('summe', 'differenz', 'vielfaches'), fc.array(finite, { minLength: 4, maxLength: 4 }),
      (n, b, choice, m) => {
        const made = () => [part('laenge', 1), part('frei', false), part('art', 'summe'), part('m', [[1, 0], [0, 1]])];
        const source = made();
        source[0]!.value = n;
        source[1]!.value = b;
        source[2]!.value = choice;
        source[3]!.value = [m.slice(0, 2), m.slice(2)];
        const params = linkParams('fig-x', source);
        expect(params.every(([k]) => k.startsWith('fig-x.'))).toBe(true);
        const target = made();
        const result = applyLink('fig-x', queryString(params), target);
        expect(result.refused).toBe(0);
        expect(target.map((p) => p.value)).toEqual(source.map((p) => p.value));
      }));
    expect(linkParams('fig-x', [part('laenge', 1)])).toEqual([]);
  });

  it('keeps the characters of its format readable', () => {
    expect(queryString([['fig-a.m', '1_0~0_1'], ['fig-a.winkel', '-30.5']])).toBe('?fig-a.m=1_0~0_1&fig-a.winkel=-30.5');
    expect(queryString([['fig-a.art', 'a&b=c']])).toBe('?fig-a.art=a%26b%3Dc');
  });

  it('takes what it can, clamps, and counts the rest; other figures are left alone', () => {
    const a = part('a', 1, (v) => Math.min(10, v));
    const b = part('b', false);
    const r = applyLink('fig-x', '?fig-x.a=99&fig-x.b=vielleicht&fig-x.unbekannt=1&fig-y.a=5&test', [a, b]);
    expect(a.value).toBe(10);
    expect(b.value).toBe(false);
    expect(r).toEqual({ taken: 0, refused: 3 });
    expect(applyLink('fig-x', '?fig-x.a=3&fig-x.a=4', [a])).toEqual({ taken: 1, refused: 1 });
    expect(a.value).toBe(3);
  });

  it('counts every parameter of the figure as taken or refused, exactly as it should', () => {
    // The figure's own parameters with a value of the part's kind or not, a name no part has or
    // one given twice (the first counts); other figures' parameters, also one whose id starts alike.
    const VALID: Record<string, fc.Arbitrary<string>> = {
      a: finite.map((x) => encode(x)!), b: fc.boolean().map((x) => encode(x)!), m: finite.map((x) => encode([[x]])!), s: fc.string(),
    };
    const INVALID: Record<string, string[]> = { a: ['', 'abc', '1e', 'Infinity', '0x10'], b: ['', 'ja', 'true', '1'], m: ['', '1_2', '1~2', 'x'], s: [] };
    const entry = fc.oneof(
      fc.constantFrom('a', 'b', 'm', 's').chain((key) => VALID[key]!.map((text) => ({ figure: 'fig-x', key, text, valid: true }))),
      fc.constantFrom('a', 'b', 'm').chain((key) => fc.constantFrom(...INVALID[key]!).map((text) => ({ figure: 'fig-x', key, text, valid: false }))),
      fc.string().map((text) => ({ figure: 'fig-x', key: 'unbekannt', text, valid: false })),
      fc.tuple(fc.constantFrom('fig-y', 'fig-x2', 'fig'), fc.constantFrom('a', 'b'), fc.string()).map(([figure, key, text]) => ({ figure, key, text, valid: false })),
    );
    fc.assert(fc.property(fc.array(entry, { maxLength: 12 }), (entries) => {
      const parts = [part('a', 1), part('b', true), part('m', [[1]]), part('s', 'x')];
      const seen = new Set<string>();
      let taken = 0;
      let refused = 0;
      for (const e of entries.filter((e) => e.figure === 'fig-x')) {
        if (e.valid && !seen.has(e.key)) taken++;
        else refused++;
        seen.add(e.key);
      }
      const search = queryString(entries.map((e) => [`${e.figure}.${e.key}`, e.text]));
      expect(applyLink('fig-x', search, parts), search).toEqual({ taken, refused });
    }));
  });

  it('never throws on garbage: every parameter of the figure is counted, every part keeps a value of its kind', () => {
    const sameKind = (value: unknown, like: unknown): boolean => (Array.isArray(like)
      ? Array.isArray(value) && value.length === like.length && value.every((v, i) => sameKind(v, like[i]))
      : typeof value === typeof like && (typeof value !== 'number' || Number.isFinite(value)));
    const initial = [1, true, [[1]], 'x'];
    fc.assert(fc.property(fc.string(), fc.string(), (search, id) => {
      const parts = [part('a', initial[0]), part('b', initial[1]), part('m', initial[2]), part('s', initial[3])];
      const r = applyLink(id, search, parts);
      // what applyLink reads the search as: the parameters named `<id>.<something>`
      const own = [...new URLSearchParams(search).keys()].filter((name) => name.startsWith(`${id}.`)).length;
      expect(r.taken + r.refused, search).toBe(own);
      expect(r.taken).toBeLessThanOrEqual(parts.length);
      parts.forEach((p, i) => expect(sameKind(p.value, initial[i]), `${p.key} = ${JSON.stringify(p.value)}`).toBe(true));
    }));
    expect(applyLink('fig-x', '?fig-x.a=%E0%A4%A', [part('a', 1)])).toEqual({ taken: 0, refused: 1 });
  });
});
