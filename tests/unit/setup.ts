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

function components(v: unknown): number[] | null {
  if (v instanceof Vec3) return [v.x, v.y, v.z];
  if (v instanceof Vec4) return [v.x, v.y, v.z, v.w];
  if (v instanceof Quaternion) return [v.q0, v.q1, v.q2, v.q3];
  if (Array.isArray(v) || ArrayBuffer.isView(v)) return Array.from(v as ArrayLike<number>);
  return null;
}

function rows(m: unknown): number[][] | null {
  if (m instanceof Mat3 || m instanceof Mat4) {
    const n = m instanceof Mat3 ? 3 : 4;
    return Array.from({ length: n }, (_, r) => Array.from({ length: n }, (_, c) => m.get(r, c)));
  }
  if (Array.isArray(m) && m.every((row) => Array.isArray(row))) return m.map((row: number[]) => [...row]);
  return null;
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
    if (a === null || b === null) {
      return { pass: false, message: () => 'toBeCloseToVec: received and expected must be vectors' };
    }
    const pass = a.length === b.length && a.every((x, i) => close(x, b[i]!, eps));
    return {
      pass,
      message: () => `expected ${fmt(a)} ${pass ? 'not ' : ''}to be close to ${fmt(b)} (eps ${eps})`,
    };
  },
  toBeCloseToMat(received: unknown, expected: MatLike, eps = 1e-9) {
    const a = rows(received);
    const b = rows(expected);
    if (a === null || b === null) {
      return { pass: false, message: () => 'toBeCloseToMat: received and expected must be matrices' };
    }
    const pass =
      a.length === b.length && a.every((row, r) => row.length === b[r]!.length && row.every((x, c) => close(x, b[r]![c]!, eps)));
    return {
      pass,
      message: () => `expected ${fmt(a)} ${pass ? 'not ' : ''}to be close to ${fmt(b)} (eps ${eps})`,
    };
  },
});
