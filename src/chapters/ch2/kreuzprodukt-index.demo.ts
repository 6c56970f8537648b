// The index rule of the cross product (section 2.3): c_i = a_j b_k − a_k b_j, where (i, j, k) runs
// cyclically 1 → 2 → 3 → 1 from i. On the circle of the indices the first product follows the arrows,
// the second, with j and k swapped, goes against them. Initial state: the notes' example
// (1, −2, 3) × (3, −2, 4) = (−2, 5, 4).
import { Vec3 } from '../../math';
import { Demo, type Dispose, figureHeader, formatShort, formatVector, PHONG_SHADERS } from '../../gl';
import { COLORS, Scene } from './scene';

/** An index of the R³. */
export type Index = 1 | 2 | 3;

const SUB = { 1: '₁', 2: '₂', 3: '₃' } as const;

/** The cycle (i, j, k) starting at i: j follows i and k follows j in 1 → 2 → 3 → 1. */
export function cycle(i: Index): [Index, Index, Index] {
  const next = (n: Index) => ((n % 3) + 1) as Index;
  return [i, next(i), next(next(i))];
}

/** The component number n (1, 2, 3) of v. */
const comp = (v: Vec3, n: Index) => [v.x, v.y, v.z][n - 1]!;

/** c_i = a_j b_k − a_k b_j with (i, j, k) = cycle(i): one line of the definition of a × b. */
export function crossComponent(i: Index, a: Vec3, b: Vec3): number {
  const [, j, k] = cycle(i);
  return comp(a, j) * comp(b, k) - comp(a, k) * comp(b, j);
}

/** A number as a factor of a product: in brackets when negative, (−2)·4. */
function factor(x: number): string {
  const text = formatShort(x, 4);
  return text.startsWith('−') ? `(${text})` : text;
}

/** "c₁ = a₂b₃ − a₃b₂ = (−2)·4 − 3·(−2) = −2": the component c_i in symbols, with the numbers, and its value. */
export function componentFormula(i: Index, a: Vec3, b: Vec3): string {
  const [, j, k] = cycle(i);
  const symbols = `a${SUB[j]}b${SUB[k]} − a${SUB[k]}b${SUB[j]}`;
  const numbers = `${factor(comp(a, j))}·${factor(comp(b, k))} − ${factor(comp(a, k))}·${factor(comp(b, j))}`;
  return `c${SUB[i]} = ${symbols} = ${numbers} = ${formatShort(crossComponent(i, a, b), 4)}`;
}

const CENTER = new Vec3(0.6, -0.25, 0);
const R = 1.5;                                  // radius of the circle of the indices
const ANGLE: Record<Index, number> = { 1: 90, 2: -30, 3: 210 };   // 1 at the top, then clockwise
/** The unit vector at `deg` degrees from the x-axis. */
const dir = (deg: number) => new Vec3(Math.cos((deg * Math.PI) / 180), Math.sin((deg * Math.PI) / 180), 0);
const node = (n: Index) => CENTER.add(dir(ANGLE[n]).scale(R));

export const header = figureHeader({ aspect: 4 / 3, shaders: { phong: PHONG_SHADERS } });

export function mount(figure: HTMLElement): Dispose {
  const demo = new Demo(figure, header);
  const scene = new Scene(demo, { mode: '2d', extent: 3 });
  const component = demo.radio<'c1' | 'c2' | 'c3'>({ label: 'Komponente', options: { c1: 'c₁', c2: 'c₂', c3: 'c₃' }, value: 'c1' });
  const coordinate = (label: string, value: number) => demo.slider({ label, min: -5, max: 5, step: 1, value });
  const a = [coordinate('a₁', 1), coordinate('a₂', -2), coordinate('a₃', 3)];
  const b = [coordinate('b₁', 3), coordinate('b₂', -2), coordinate('b₃', 4)];
  const A = () => new Vec3(a[0]!.value, a[1]!.value, a[2]!.value);
  const B = () => new Vec3(b[0]!.value, b[1]!.value, b[2]!.value);
  const i = () => Number(component.value.slice(1)) as Index;

  demo.readout({ label: 'a', value: () => formatVector(A(), 4, 'short') });
  demo.readout({ label: 'b', value: () => formatVector(B(), 4, 'short') });
  demo.readout({ label: 'Rechnung', value: () => componentFormula(i(), A(), B()) });
  demo.readout({ label: 'c = a × b', value: () => formatVector(A().cross(B()), 4, 'short') });
  demo.describe(() => `Indexkreis 1, 2, 3 mit dem Zyklus ab ${i()}: ${componentFormula(i(), A(), B())}; `
    + `a × b = ${formatVector(A().cross(B()), 4, 'short')}`);

  return demo.start({
    init(gl) {
      scene.init(gl, header.shaders.phong);
    },
    display(gl, frame) {
      scene.begin(gl, frame.width, frame.height);
      const [first, j, k] = cycle(i());
      const along = (from: Index) => from === first || from === j;   // arcs i → j and j → k: the first product
      // In the plane everything lies at the same depth: what is drawn first stays in front.
      for (const n of [1, 2, 3] as const) {
        scene.ring(gl, node(n), n === first ? COLORS.c : COLORS.grey, 15);
        scene.dot(gl, node(n), COLORS.grid, 15);
        scene.label(gl, node(n), String(n), n === first ? COLORS.c : COLORS.white, 'center');
      }
      // The arrows n → n + 1 on the circle, clockwise, with a gap at each index.
      const gap = 11;
      for (const n of [1, 2, 3] as const) {
        const from = dir(ANGLE[n] - gap), to = dir(ANGLE[n] - 120 + gap);
        scene.arc(gl, CENTER, from, to, R, along(n) ? COLORS.c : COLORS.grey, { head: true, widthPx: along(n) ? 4 : 2 });
      }
      // The second product a_k b_j: from i to k and on to j, against the arrows, on an inner circle.
      for (const [from, to] of [[first, k], [k, j]] as const) {
        scene.arc(gl, CENTER, dir(ANGLE[from] + 12), dir(ANGLE[to] - 12), 0.68 * R, COLORS.e, { head: true, widthPx: 3 });
      }
      const ab = (m: Index, n: Index) => `a${SUB[m]}b${SUB[n]}`;
      const value = (m: Index, n: Index) => formatShort(comp(A(), m) * comp(B(), n), 4);
      scene.label(gl, new Vec3(-2.9, 1.95, 0), `c${SUB[first]} = ${ab(j, k)} − ${ab(k, j)}`, COLORS.white);
      scene.label(gl, new Vec3(-2.9, 1.5, 0), `${ab(j, k)} = ${value(j, k)}`, COLORS.c);
      scene.label(gl, new Vec3(-2.9, 1.05, 0), `${ab(k, j)} = ${value(k, j)}`, COLORS.e);
    },
  });
}
