// Custom vitest matchers for the math tests: vectors and matrices compared entry by entry with the
// relative tolerance of gl-matrix, |a - b| <= eps * max(1, |a|, |b|).
import { expect } from 'vitest';
import { Mat3, Mat4, Quaternion, Vec3, Vec4 } from '../../src/math';

/** A vector given as one of our values or as plain components. */
export type VecLike = Vec3 | Vec4 | Quaternion | readonly number[] | ArrayLike<number>;
/** A matrix given as one of our values or as rows written as on paper. */
export type MatLike = Mat3 | Mat4 | readonly (readonly number[])[];

interface MathMatchers<R = unknown> {
  /** Componentwise closeness; default eps 1e-9. */
  toBeCloseToVec(expected: VecLike, eps?: number): R;
  /** Entrywise closeness; `expected` as rows [[a11, a12, ...], ...] or a matrix; default eps 1e-9. */
  toBeCloseToMat(expected: MatLike, eps?: number): R;
}

declare module 'vitest' {
  // eslint-disable-next-line @typescript-eslint/no-empty-object-type
  interface Matchers<T = any> extends MathMatchers<T> {}
}

/** A list of finite numbers, or null. */
function numbers(v: unknown): number[] | null {
  if (!(Array.isArray(v) || (ArrayBuffer.isView(v) && !(v instanceof DataView)))) return null;
  const a = Array.from(v as ArrayLike<unknown>);
  return a.length > 0 && a.every((x) => typeof x === 'number' && Number.isFinite(x)) ? (a as number[]) : null;
}

function components(v: unknown): number[] | null {
  if (v instanceof Vec3) return [v.x, v.y, v.z];
  if (v instanceof Vec4) return [v.x, v.y, v.z, v.w];
  if (v instanceof Quaternion) return [v.q0, v.q1, v.q2, v.q3];
  return numbers(v);
}

function rows(m: unknown): number[][] | null {
  if (m instanceof Mat3 || m instanceof Mat4) {
    const n = m instanceof Mat3 ? 3 : 4;
    return Array.from({ length: n }, (_, r) => Array.from({ length: n }, (_, c) => m.get(r, c)));
  }
  if (!Array.isArray(m) || m.length === 0) return null;
  const r = m.map(numbers);
  return r.every((row) => row !== null) ? (r as number[][]) : null;
}

/**
 * Input that is not a vector / matrix of finite numbers, or a bad eps, is a mistake in the test,
 * not a mismatch: it throws, so that `.not` cannot pass on garbage either.
 */
function requireInput(name: string, what: string, received: unknown, expected: unknown, ok: [unknown, unknown], eps: unknown): void {
  if (ok[0] === null) throw new TypeError(`${name}: received is not a ${what} of finite numbers: ${String(received)}`);
  if (ok[1] === null) throw new TypeError(`${name}: expected is not a ${what} of finite numbers: ${String(expected)}`);
  if (!(typeof eps === 'number' && eps >= 0 && Number.isFinite(eps))) throw new TypeError(`${name}: eps must be a number >= 0, got ${String(eps)}`);
}

function close(a: number, b: number, eps: number): boolean {
  return Math.abs(a - b) <= eps * Math.max(1, Math.abs(a), Math.abs(b));
}

function fmt(rowsOrVec: number[] | number[][]): string {
  return JSON.stringify(rowsOrVec, (_k, v: unknown) => (typeof v === 'number' ? Number(v.toPrecision(8)) : v));
}

expect.extend({
  toBeCloseToVec(received: unknown, expected: VecLike, eps = 1e-9) {
    const a = components(received);
    const b = components(expected);
    requireInput('toBeCloseToVec', 'vector', received, expected, [a, b], eps);
    if (a === null || b === null) throw new TypeError('unreachable');
    const pass = a.length === b.length && a.every((x, i) => close(x, b[i]!, eps));
    return {
      pass,
      message: () => `expected ${fmt(a)} ${pass ? 'not ' : ''}to be close to ${fmt(b)} (eps ${eps})`,
    };
  },
  toBeCloseToMat(received: unknown, expected: MatLike, eps = 1e-9) {
    const a = rows(received);
    const b = rows(expected);
    requireInput('toBeCloseToMat', 'matrix', received, expected, [a, b], eps);
    if (a === null || b === null) throw new TypeError('unreachable');
    const pass =
      a.length === b.length && a.every((row, r) => row.length === b[r]!.length && row.every((x, c) => close(x, b[r]![c]!, eps)));
    return {
      pass,
      message: () => `expected ${fmt(a)} ${pass ? 'not ' : ''}to be close to ${fmt(b)} (eps ${eps})`,
    };
  },
});
