// The stored progress is read back as data: only exercise names of this book count.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { parseSolved, progressText } from '../../../src/site/progress';

describe('solved exercises', () => {
  it('reads back the stored list and drops whatever is not an exercise name', () => {
    expect([...parseSolved('["ch2/cheops","ch3/diagonal-inverse"]')]).toEqual(['ch2/cheops', 'ch3/diagonal-inverse']);
    expect([...parseSolved('["ch2/cheops", 42, "<img src=x>", "ch2/../x", null]')]).toEqual(['ch2/cheops']);
    for (const t of [null, '', '{', '{"a":1}', '"ch2/cheops"', 'null']) expect(parseSolved(t).size, String(t)).toBe(0);
    fc.assert(fc.property(fc.string(), (t) => [...parseSolved(t)].every((n) => /^ch\d+\/[a-z0-9-]+$/.test(n))));
  });

  it('counts as the start page says it', () => {
    expect(progressText(0, 5)).toBe('5 Aufgaben');
    expect(progressText(0, 1)).toBe('1 Aufgabe');
    expect(progressText(3, 5)).toBe('3 von 5 Aufgaben gelöst');
    expect(progressText(5, 5)).toBe('alle 5 Aufgaben gelöst');
  });
});
