// The vertices of figure 1.6 and what glDrawArrays makes of them for each primitive type (pure).
import { Vec3 } from '../../math';

export type Mode = 'POINTS' | 'LINES' | 'LINE_STRIP' | 'LINE_LOOP' | 'TRIANGLES' | 'TRIANGLE_STRIP' | 'TRIANGLE_FAN';

/** The six vertices: position in the xy-plane (z = 0) and colour; the normal is (0, 0, 1) for all. */
export const VERTICES: readonly { p: Vec3; color: Vec3 }[] = [
  { p: new Vec3(-1.25, -0.6, 0), color: new Vec3(1, 0.25, 0.25) },
  { p: new Vec3(-0.75, 0.6, 0), color: new Vec3(1, 0.65, 0.1) },
  { p: new Vec3(-0.25, -0.6, 0), color: new Vec3(0.95, 0.95, 0.2) },
  { p: new Vec3(0.25, 0.6, 0), color: new Vec3(0.3, 0.9, 0.3) },
  { p: new Vec3(0.75, -0.6, 0), color: new Vec3(0.3, 0.6, 1) },
  { p: new Vec3(1.25, 0.6, 0), color: new Vec3(0.75, 0.4, 1) },
];

/** What glDrawArrays makes of vertices 0..n-1: the index groups of the primitives. */
export function primitivesOf(mode: Mode, n: number): number[][] {
  const out: number[][] = [];
  const range = (k: number) => Array.from({ length: k }, (_, i) => i);
  switch (mode) {
    case 'POINTS': return range(n).map((i) => [i]);
    case 'LINES': for (let i = 0; i + 1 < n; i += 2) out.push([i, i + 1]); return out;
    case 'LINE_STRIP': for (let i = 0; i + 1 < n; i++) out.push([i, i + 1]); return out;
    case 'LINE_LOOP': for (let i = 0; i < n; i++) out.push([i, (i + 1) % n]); return out;
    case 'TRIANGLES': for (let i = 0; i + 2 < n; i += 3) out.push([i, i + 1, i + 2]); return out;
    // Every further vertex makes a triangle with the two before it (every second one reordered so all keep the orientation of the first).
    case 'TRIANGLE_STRIP': for (let i = 0; i + 2 < n; i++) out.push(i % 2 === 0 ? [i, i + 1, i + 2] : [i + 1, i, i + 2]); return out;
    case 'TRIANGLE_FAN': for (let i = 1; i + 1 < n; i++) out.push([0, i, i + 1]); return out;
  }
}

