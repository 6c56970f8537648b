// Number formatting for readouts and number fields: German decimal comma, a real minus sign,
// and no "-0,00". Vectors and quaternions are written "(x; y; z)": the comma is taken.
import type { Quaternion, Vec3, Vec4 } from '../math';

/** `value` with exactly `decimals` decimals, German style: formatNumber(-0.5, 2) === '−0,50'. */
export function formatNumber(value: number, decimals = 2): string {
  if (!Number.isFinite(value)) return String(value);
  const digits = roundedDigits(Math.abs(value), decimals);
  const whole = digits.slice(0, digits.length - decimals) || '0';
  const text = decimals > 0 ? `${whole},${digits.slice(-decimals)}` : whole;
  // Rounds to zero: show it without sign.
  return value < 0 && /[1-9]/.test(digits) ? `−${text}` : text;
}

/**
 * The digits of `x` ≥ 0 rounded to `decimals` decimals, without the point, at least
 * `decimals + 1` of them: roundedDigits(1.005, 2) === '101'. Like Intl.NumberFormat (and unlike
 * toFixed, which rounds the binary value 1.00499…), it rounds the shortest decimal that reads
 * back as x, half away from zero. By hand, because the first Intl.NumberFormat of a page makes
 * Chromium load its locale data before a figure can show a number (measured: bench/RESULTS.md).
 */
function roundedDigits(x: number, decimals: number): string {
  const [mantissa = '0', exponent = '0'] = x.toExponential().split('e');
  const significant = mantissa.replace('.', '');
  // x = 0.<significant> · 10^point; keep the digits before the point plus `decimals`
  const point = Number(exponent) + 1;
  const keep = point + decimals;
  if (keep < 0) return '0'.repeat(decimals + 1);
  const padded = significant.padEnd(keep + 1, '0');
  let kept = padded.slice(0, keep);
  if (padded[keep]! >= '5') kept = addOne(kept);
  const leading = Math.max(0, decimals + 1 - kept.length);
  return '0'.repeat(leading) + kept;
}

/** A string of decimal digits plus one: '129' -> '130', '99' -> '100', '' -> '1'. */
function addOne(digits: string): string {
  let i = digits.length - 1;
  while (i >= 0 && digits[i] === '9') i--;
  return i < 0 ? `1${'0'.repeat(digits.length)}` : digits.slice(0, i) + String(Number(digits[i]) + 1) + '0'.repeat(digits.length - i - 1);
}

/** At most `decimals` decimals, trailing zeros dropped: 3 -> '3', -0.5 -> '−0,5', 0.05882 -> '0,0588'. */
export function formatShort(value: number, decimals = 4): string {
  const s = formatNumber(value, decimals);
  return s.includes(',') ? s.replace(/0+$/, '').replace(/,$/, '') : s;
}

/**
 * "(x; y; z)" for readouts, "(x; y; z; w)" for a Vec4, any list of numbers likewise: each
 * component with `decimals` decimals (formatNumber), or at most that many when `style` is
 * 'short' (formatShort); `dims` shows only the first ones, e.g. 2 for (x; y).
 */
export function formatVector(v: Vec3 | Vec4 | readonly number[], decimals = 2, style: 'fixed' | 'short' = 'fixed', dims?: number): string {
  const f = style === 'short' ? formatShort : formatNumber;
  const components = isList(v) ? v : 'w' in v ? [v.x, v.y, v.z, v.w] : [v.x, v.y, v.z];
  return `(${components.slice(0, dims).map((c) => f(c, decimals)).join('; ')})`;
}

function isList(v: Vec3 | Vec4 | readonly number[]): v is readonly number[] {
  return Array.isArray(v);
}

/** "(q0; q1; q2; q3)", each component with at most `decimals` decimals (formatShort). */
export function formatQuaternion(q: Quaternion, decimals = 4): string {
  return `(${[q.q0, q.q1, q.q2, q.q3].map((c) => formatShort(c, decimals)).join('; ')})`;
}

/** Parses a typed number: "1,5", "1.5", "−2", " 3 " are numbers; "", "abc", "1,2,3" are not (null). */
export function parseNumber(text: string): number | null {
  const t = text.trim().replace(/[−–]/g, '-').replace(',', '.');
  if (!/^[-+]?(\d+\.?\d*|\.\d+)(e[-+]?\d+)?$/i.test(t)) return null;
  const v = Number(t);
  return Number.isFinite(v) ? v : null;
}

/** Decimals a step needs to be shown exactly: 1 -> 0, 0.05 -> 2. */
export function decimalsOf(step: number): number {
  // Exponent notation (1.5e-7): the mantissa's decimals plus the exponent.
  const [mantissa = '', exponent = '0'] = String(step).split('e');
  const dot = mantissa.indexOf('.');
  const decimals = (dot < 0 ? 0 : mantissa.length - dot - 1) - Number(exponent);
  return Math.max(0, decimals);
}
