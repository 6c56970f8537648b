// The stored reading place is read back as data: only a well-formed place is offered.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { parsePlace, placeText } from '../../../src/site/reading-place';

describe('the place last read', () => {
  const place = { chapter: 5, section: { nr: '5.3', title: 'Bewegungen eines Koordinatensystems', id: 's-5-3' } };

  it('reads back what a chapter page stored, and says it as the start page offers it', () => {
    expect(parsePlace(JSON.stringify(place))).toEqual(place);
    expect(placeText(place)).toBe('Kapitel 5, 5.3 Bewegungen eines Koordinatensystems');
    expect(placeText({ chapter: 8, section: null })).toBe('Kapitel 8');
  });

  it('refuses anything else: no JSON, a wrong chapter, a section number or anchor of another form', () => {
    for (const text of [null, '', '{', '[]', 'null', '5', '{"chapter":"5"}', '{"chapter":0}', '{"chapter":2.5}',
      JSON.stringify({ ...place, section: { ...place.section, nr: '5.3a' } }),
      JSON.stringify({ ...place, section: { ...place.section, id: 's 5 3' } }),
      JSON.stringify({ ...place, section: { ...place.section, id: '"><b>' } }),
      JSON.stringify({ ...place, section: { ...place.section, title: 7 } })]) {
      expect(parsePlace(text), String(text)).toBeNull();
    }
    // Stored values of about the right shape, so that some are taken: what is taken is exactly the
    // place stored, with a chapter number, a section number and an anchor of their form.
    const section = fc.record({
      nr: fc.oneof(fc.stringMatching(/^\d{1,2}(\.\d{1,2}){0,2}$/), fc.string()),
      title: fc.oneof(fc.string({ maxLength: 200 }), fc.string({ minLength: 201, maxLength: 240 }), fc.integer()),
      id: fc.oneof(fc.stringMatching(/^[\w-]{1,80}$/), fc.string()),
    }, { requiredKeys: ['nr', 'title'] });
    const stored = fc.record({ chapter: fc.oneof(fc.integer({ min: -1, max: 9 }), fc.double(), fc.string()), section: fc.oneof(fc.constant(null), section) }, { requiredKeys: ['chapter'] });
    let taken = 0;
    fc.assert(fc.property(fc.oneof(stored.map((v) => JSON.stringify(v)), fc.json(), fc.string()), (text) => {
      const p = parsePlace(text);
      if (p === null) return;
      taken++;
      const v = JSON.parse(text) as { chapter: number; section?: { nr: string; title: string; id: string } | null };
      expect(p, text).toEqual({ chapter: v.chapter, section: v.section ? { nr: v.section.nr, title: v.section.title, id: v.section.id } : null });
      expect(Number.isInteger(p.chapter) && p.chapter >= 1, text).toBe(true);
      if (p.section) {
        expect(p.section.nr).toMatch(/^\d+(\.\d+)*$/);
        expect(p.section.id).toMatch(/^[\w-]{1,80}$/);
        expect(p.section.title.length).toBeLessThanOrEqual(200);
      }
    }), { numRuns: 500 });
    expect(taken, 'stored places taken').toBeGreaterThan(5);
  });
});
