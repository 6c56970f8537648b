// @vitest-environment happy-dom
// The demo controls in a DOM without a browser: typed numbers (clamped, never snapped; bad text
// refused with a message, the old value kept), setValue from outside data, reset, and the matrix
// editor as a control of the Demo.
import { beforeEach, describe, expect, test, vi } from 'vitest';
import { Choice, Demo, MatrixEditor, Slider, Toggle } from '../../../src/gl';

/** Types `text` into a number field and commits it as the reader does (Enter). */
function type(input: HTMLInputElement, text: string): void {
  input.value = text;
  input.dispatchEvent(new Event('input'));
  input.dispatchEvent(new KeyboardEvent('keydown', { key: 'Enter' }));
}

function fieldsOf(slider: Slider) {
  const [range, number] = slider.element.querySelectorAll('input');
  return { range: range!, number: number! };
}

function slider(options: Partial<ConstructorParameters<typeof Slider>[0]> = {}, changed = () => {}) {
  return new Slider({ label: 'Azimut', min: -180, max: 180, value: 30, ...options }, changed);
}

describe('Slider', () => {
  test('a typed number is clamped to [min, max]', () => {
    const s = slider();
    type(fieldsOf(s).number, '500');
    expect(s.value).toBe(180);
    expect(fieldsOf(s).number.value).toBe('180');
    type(fieldsOf(s).number, '−1000');
    expect(s.value).toBe(-180);
  });

  test('a typed number is not snapped to the step; the range shows the nearest position', () => {
    const s = slider();
    const { number, range } = fieldsOf(s);
    type(number, '−12,4');
    expect(s.value).toBe(-12.4);
    expect(number.value).toBe('−12,4');
    expect(range.value).toBe('-12');
    type(number, '7.6');
    expect(s.value).toBe(7.6);
    expect(range.value).toBe('8');
  });

  test('a typed number keeps the decimals typed, up to two more than the step shows', () => {
    const s = slider({ min: 0, max: 1, step: 0.1, value: 0.5 });
    const { number, range } = fieldsOf(s);
    type(number, '0,25');
    expect(s.value).toBe(0.25);
    expect(number.value).toBe('0,25');
    expect(range.value).toBe('0.3');
    type(number, '0,123456');          // more than the field's precision of 3 decimals: rounded
    expect(s.value).toBe(0.123);
    expect(number.value).toBe('0,123');
    type(number, '1');                 // fewer: shown with the step's decimals
    expect(number.value).toBe('1,0');
  });

  test('text that is no number is refused with a message, the old value stays', () => {
    const changed = vi.fn();
    const s = slider({}, changed);
    const { number } = fieldsOf(s);
    for (const garbage of ['abc', '', '1,2,3', '12°', 'NaN']) {
      type(number, garbage);
      expect(s.value).toBe(30);
      expect(number.value).toBe('30');
      expect(number.getAttribute('aria-invalid')).toBe('true');
      expect(number.title).toBe('Keine Zahl – der bisherige Wert bleibt.');
    }
    expect(changed).not.toHaveBeenCalled();
    type(number, '40');
    expect(number.hasAttribute('aria-invalid')).toBe(false);
    expect(changed).toHaveBeenCalledOnce();
  });

  test('nudge steps along the grid, from a typed value to the next position', () => {
    const s = slider({ min: 0, max: 1, step: 0.05, value: 0.1 });
    s.nudge(1);
    expect(s.value).toBe(0.15);
    type(fieldsOf(s).number, '0,123');
    s.nudge(1);
    expect(s.value).toBe(0.15);
    type(fieldsOf(s).number, '0,123');
    s.nudge(-1);
    expect(s.value).toBe(0.1);
    s.value = 1;
    s.nudge(1);
    expect(s.value).toBe(1);
  });

  test('setValue clamps a number and refuses anything else with a RangeError naming the control', () => {
    const s = slider();
    s.setValue(1e9);
    expect(s.value).toBe(180);
    s.setValue(-12.5);
    expect(s.value).toBe(-12.5);
    expect(fieldsOf(s).number.value).toBe('−12,5');
    for (const bad of ['12', NaN, Infinity, null, [1]]) {
      expect(() => s.setValue(bad)).toThrow(/Control 'Azimut': .* is not a number/);
      expect(s.value).toBe(-12.5);
    }
  });

  test('reset: back to the initial value, the field with the step\'s decimals', () => {
    const onChange = vi.fn();
    const s = slider({ onChange });
    type(fieldsOf(s).number, '12,25');
    s.reset();
    expect(s.value).toBe(30);
    expect(fieldsOf(s).number.value).toBe('30');
    expect(onChange.mock.calls).toEqual([[12.25], [30]]);
  });
});

describe('Toggle and Choice', () => {
  test('setValue takes only their kind of value', () => {
    const t = new Toggle({ label: 'Licht', value: true }, () => {});
    t.setValue(false);
    expect(t.value).toBe(false);
    expect(() => t.setValue('false')).toThrow(/Control 'Licht': "false" is not true or false/);
    expect(t.value).toBe(false);
    t.reset();
    expect(t.value).toBe(true);

    const c = new Choice({ label: 'Schattierung', options: { phong: 'Phong', gouraud: 'Gouraud' }, value: 'phong' }, 'select', () => {});
    c.setValue('gouraud');
    expect(c.value).toBe('gouraud');
    expect(() => c.setValue('flat')).toThrow(/Control 'Schattierung': "flat" is not one of phong, gouraud/);
    expect(() => c.setValue('toString')).toThrow(RangeError);
    expect(c.value).toBe('gouraud');
    c.reset();
    expect(c.value).toBe('phong');
  });
});

describe('MatrixEditor', () => {
  const cell = (m: MatrixEditor, i: number, j: number) => m.input(i, j)!;

  test('a typed entry is taken (German decimals), clamped to ±limit; bad text is refused', () => {
    const onChange = vi.fn();
    const m = new MatrixEditor({ label: 'A', value: [[1, 2], [3, 4]], limit: 10, onChange }, () => {});
    type(cell(m, 0, 1), '−2,5');
    expect(m.value).toEqual([[1, -2.5], [3, 4]]);
    expect(onChange).toHaveBeenLastCalledWith([[1, -2.5], [3, 4]]);
    type(cell(m, 1, 0), '99');
    expect(m.value[1]![0]).toBe(10);
    expect(cell(m, 1, 0).value).toBe('10');
    type(cell(m, 1, 1), 'vier');
    expect(m.value[1]![1]).toBe(4);
    expect(cell(m, 1, 1).value).toBe('4');
    expect(cell(m, 1, 1).getAttribute('aria-invalid')).toBe('true');
    expect(cell(m, 1, 1).title).toBe('Keine Zahl – der bisherige Wert bleibt.');
    expect(onChange).toHaveBeenCalledTimes(2);
  });

  test('value set and get: copies, the fields follow, a new size too', () => {
    const m = new MatrixEditor({ label: 'B', value: [[1, 0], [0, 1]] }, () => {});
    const rows = m.value;
    rows[0]![0] = 7;
    expect(m.value[0]![0]).toBe(1);
    m.value = [[1, 2, 3]];
    expect(m.value).toEqual([[1, 2, 3]]);
    expect(m.element.querySelectorAll('input')).toHaveLength(3);
    expect(cell(m, 0, 2).getAttribute('aria-label')).toBe('B Zeile 1, Spalte 3');
    expect(() => (m.value = [[1, 2], [3]])).toThrow(/MatrixEditor 'B'/);
    expect(() => (m.value = [[NaN]])).toThrow(RangeError);
  });

  test('setValue: rows of the shown size, clamped; anything else refused and the value kept', () => {
    const m = new MatrixEditor({ label: 'A', value: [[1, 2], [3, 4]] }, () => {});
    m.setValue([[5, 6], [7, 1e9]]);
    expect(m.value).toEqual([[5, 6], [7, 1000]]);
    expect(cell(m, 1, 1).value).toBe('1000');
    for (const bad of [[[1, 2]], [[1, 2], [3]], [[1, 2], [3, '4']], [[1, 2], [3, NaN]], 'A', null]) {
      expect(() => m.setValue(bad)).toThrow(/Control 'A': .* is not a 2 × 2 matrix of numbers/);
      expect(m.value).toEqual([[5, 6], [7, 1000]]);
    }
  });

  test('reset brings back the initial entries and size, and reports the change', () => {
    const onChange = vi.fn();
    const m = new MatrixEditor({ label: 'A', value: [[1, 2], [3, 4]], onChange }, () => {});
    m.value = [[0]];
    m.reset();
    expect(m.value).toEqual([[1, 2], [3, 4]]);
    expect(cell(m, 1, 1).value).toBe('4');
    expect(onChange).toHaveBeenCalledTimes(2);
    m.reset();                                         // no change: no call
    expect(onChange).toHaveBeenCalledTimes(2);
  });
});

describe('Demo controls', () => {
  let figure: HTMLElement;
  beforeEach(() => {
    document.body.innerHTML = '<figure class="demo"><figcaption>Test</figcaption></figure>';
    figure = document.querySelector('figure')!;
  });

  test('every control is listed by name, in order, with its value; Zurücksetzen resets them all', () => {
    const demo = new Demo(figure, { aspect: 4 / 3, shaders: {} });
    const az = demo.slider({ label: 'Azimut', min: -180, max: 180, value: 30 });
    const lit = demo.toggle({ label: 'Licht', value: true });
    const shading = demo.radio({ label: 'Schattierung', options: { phong: 'Phong', gouraud: 'Gouraud' }, value: 'phong' });
    const A = demo.matrixEditor({ label: 'A', value: [[1, 2], [3, 4]] });
    const hook = vi.fn();
    demo.onReset(hook);
    expect(demo.controls().map((c) => [c.name, c.value])).toEqual([
      ['Azimut', 30], ['Licht', true], ['Schattierung', 'phong'], ['A', [[1, 2], [3, 4]]],
    ]);
    expect(figure.querySelector('.demo-controls [data-editor="A"]')).toBe(A.element);

    const values: Record<string, unknown> = { Azimut: -45.5, Licht: false, Schattierung: 'gouraud', A: [[0, 1], [1, 0]] };
    for (const c of demo.controls()) c.setValue(values[c.name]);
    expect([az.value, lit.value, shading.value, A.value]).toEqual([-45.5, false, 'gouraud', [[0, 1], [1, 0]]]);

    figure.querySelector<HTMLButtonElement>('.demo-reset')!.click();
    expect([az.value, lit.value, shading.value, A.value]).toEqual([30, true, 'phong', [[1, 2], [3, 4]]]);
    expect(hook).toHaveBeenCalledOnce();
  });

  test('two controls of one demo may not share a name', () => {
    const demo = new Demo(figure, { aspect: 4 / 3, shaders: {} });
    demo.slider({ label: 'A', min: 0, max: 1, step: 0.1, value: 0 });
    expect(() => demo.matrixEditor({ label: 'A', value: [[1]] })).toThrow("Demo: two controls are named 'A'");
  });
});
