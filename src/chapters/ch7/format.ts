// How chapter 7's readouts write numbers, vectors and quaternions: German decimals, at most
// `decimals` of them, trailing zeros dropped, components separated by ';' (the comma is taken).
import { formatNumber } from '../../gl/format';
import type { Quaternion, Vec3 } from '../../math';

/** 3 -> '3', -0.5 -> '−0,5', 0.05882 -> '0,0588' (decimals 4). */
export function num(x: number, decimals = 4): string {
  const s = formatNumber(x, decimals);
  return s.includes(',') ? s.replace(/0+$/, '').replace(/,$/, '') : s;
}

/** (q0; q1; q2; q3). */
export function formatQuaternion(q: Quaternion, decimals = 4): string {
  return `(${[q.q0, q.q1, q.q2, q.q3].map((c) => num(c, decimals)).join('; ')})`;
}

/** (x; y; z). */
export function formatVector(v: Vec3, decimals = 4): string {
  return `(${[v.x, v.y, v.z].map((c) => num(c, decimals)).join('; ')})`;
}
