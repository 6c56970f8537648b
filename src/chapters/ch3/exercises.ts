// The exercises of chapter 3 (src/gl/exercise.ts): the product in the other order in the Falk
// scheme (3.3); the inverse of a diagonal matrix and when it exists, the inverse of a product of
// two swaps, the solution x = A⁻¹b of a system with its check A x = b (3.4, 3.8); and, in the
// figure of the three planes, a singular system whose planes share a whole line.
import { checkChoice, checkMatrix, checkVector, type Exercise, type FigureState, formatShort, show, type SolutionLine } from '../../gl';
import { EPSILON, isNegligible, Mat3, MatrixMN, Vec3 } from '../../math';
import { solve } from './planes';

const { canMultiply, describe, identity, inverse, isInvertible, multiply } = MatrixMN;
type Rows = number[][];

/** The numbers the tasks give (the text prints them; tests/unit/chapters/ch3-exercises.test.ts compares). */
export const given = {
  /** The Falk example of 3.3: A · B with A 2×2 and B 2×3. */
  falkA: [[-2, 3], [3, -2]],
  falkB: [[4, -2, 2], [5, 2, -1]],
  /** The diagonal matrix whose inverse is asked for. */
  D: [[4, 0, 0], [0, -2, 0], [0, 0, 0.5]],
  /** A diagonal matrix with a 0 on its diagonal. */
  D0: [[2, 0, 0], [0, 1, 0], [0, 0, 0]],
  /** The swap of the 2nd and 3rd coordinate of 3.4 (its own inverse) and the swap of the 1st and 2nd. */
  A: [[1, 0, 0, 0], [0, 0, 1, 0], [0, 1, 0, 0], [0, 0, 0, 1]],
  S: [[0, 1, 0, 0], [1, 0, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]],
  /** The system of 3.3 (the figure of the planes) with a right-hand side of its own. */
  system: [[3, 2, 1], [2, 4, 1], [7, 2, 4]],
  b: [5, 1, 16],
  /** The singular example of the figure of the planes: row 3 = row 1 + row 2, but b3 ≠ b1 + b2. */
  singular: [[1, 0, 1], [0, 1, 1], [1, 1, 2]],
  singularB: [1, 1, 3],
};

const rowText = (row: readonly number[], decimals = 0): string => `(${row.map((x) => show(x, decimals)).join('; ')})`;
const short = (x: number): string => formatShort(x, 4);   // 4, −0,5, 0,25
const arr = (v: Vec3): number[] => [v.x, v.y, v.z];
const vecText = (v: Vec3, decimals = 2): string => rowText(arr(v), decimals);
/** A sum of products as written by hand: '14 · 5 − 6 · 1 − 2 · 16', a negative second factor in brackets. */
function products(pairs: readonly (readonly [number, number])[]): string {
  const factor = (x: number) => (x < 0 ? `(${show(x, 0)})` : show(x, 0));
  return pairs.map(([c, x], k) => {
    const term = `${show(Math.abs(c), 0)} · ${factor(x)}`;
    return k === 0 ? (c < 0 ? `−${term}` : term) : `${c < 0 ? ' − ' : ' + '}${term}`;
  }).join('');
}
const mat3 = (rows: Rows): Mat3 => Mat3.fromRows(...rows.flat());
const diagonal = (d: readonly number[]): Rows => d.map((x, i) => d.map((_, j) => (i === j ? x : 0)));
const diagonalOf = (m: Rows): number[] => m.map((row, i) => row[i]!);

// ---------------------------------------------------------------- 3.3 Falk, B · A

const falkSizes = { A: describe(given.falkA), B: describe(given.falkB), AB: describe(multiply(given.falkA, given.falkB)) };

// ---------------------------------------------------------------- 3.4 diagonal matrix

const Dinv = inverse(given.D);
const d = diagonalOf(given.D);

// ---------------------------------------------------------------- 3.4 swaps

const Z = multiply(given.A, given.S);
const Zinv = inverse(Z);
const AA = multiply(given.A, given.A);

// ---------------------------------------------------------------- 3.4 system (3.8)

const Asys = mat3(given.system);
const bsys = new Vec3(given.b[0]!, given.b[1]!, given.b[2]!);
const AsysInv = Asys.inverse();
const xsys = AsysInv.transform(bsys);
const det = Asys.determinant();

// ---------------------------------------------------------------- 3.4 planes with a common line

/** The entries of a matrix editor as its link writes them ('1_0_1~0_1_1~1_1_2'); throws when the figure has no such matrix. */
function stateMatrix(state: FigureState, key: string, rows: number, cols: number): Rows {
  const text = state.get(key) ?? '';
  const m = text.split('~').map((r) => r.split('_').map(Number));
  if (m.length !== rows || m.some((r) => r.length !== cols || r.some((x) => !Number.isFinite(x)))) {
    throw new Error(`exercise: the figure has no ${rows}×${cols} matrix '${key}' (it has ${[...state.keys()].join(', ')})`);
  }
  return m;
}

/** The rank of a few rows of equal length (0 to 3), by Gram determinants, relative to the rows' lengths. */
function rank(rows: readonly (readonly number[])[]): number {
  const dot = (u: readonly number[], v: readonly number[]) => u.reduce((s, x, k) => s + x * v[k]!, 0);
  const nonzero = rows.filter((r) => dot(r, r) > 0);
  if (nonzero.length === 0) return 0;
  const pairs = nonzero.flatMap((u, i) => nonzero.slice(i + 1).map((v) => [u, v] as const));
  const independent = ([u, v]: readonly [readonly number[], readonly number[]]) => !isNegligible(dot(u, u) * dot(v, v) - dot(u, v) ** 2, dot(u, u) * dot(v, v), EPSILON);
  if (!pairs.some(independent)) return 1;
  if (nonzero.length < 3) return 2;
  const [u, v, w] = nonzero as [readonly number[], readonly number[], readonly number[]];
  const gram = Mat3.fromRows(dot(u, u), dot(u, v), dot(u, w), dot(v, u), dot(v, v), dot(v, w), dot(w, u), dot(w, v), dot(w, w));
  return isNegligible(gram.determinant(), dot(u, u) * dot(v, v) * dot(w, w), EPSILON) ? 2 : 3;
}

const singularRank = rank(given.singular);
const singularA = mat3(given.singular);
// b3 = b1 + b2: the third equation follows from the first two, and the planes share a line p + t d.
const lineB = [given.singularB[0]!, given.singularB[1]!, given.singularB[0]! + given.singularB[1]!];
const lineP = new Vec3(lineB[0]!, lineB[1]!, 0);       // x3 = 0: x1 + x3 = b1, x2 + x3 = b2
const lineD = new Vec3(...(given.singular[0] as [number, number, number])).cross(new Vec3(...(given.singular[1] as [number, number, number])));
const singularAugmentedRank = rank(given.singular.map((row, i) => [...row, given.singularB[i]!]));

export const exercises: Record<string, Exercise> = {
  // 3.3: B · A for the Falk example, where A · B is 2×3
  'falk-reihenfolge': {
    kind: 'choice',
    figure: 'fig-falk',
    options: [
      { value: 'gleich', label: 'Dasselbe wie A · B, die 2×3-Matrix des Beispiels.' },
      { value: 'transponiert', label: 'Eine 3×2-Matrix, nämlich die Transponierte von A · B.' },
      { value: 'drei', label: 'Eine 3×3-Matrix.' },
      { value: 'undefiniert', label: 'B · A lässt sich gar nicht bilden.' },
    ],
    check: (value) => checkChoice(value, 'undefiniert', {
      gleich: 'Das Kommutativgesetz gilt für Matrizen nicht. Prüfen Sie zuerst die Grössen: Passen bei B · A die inneren Grössen zusammen?',
      transponiert: 'Die Transponierte eines Produkts ist (A · B)ᵀ = Bᵀ · Aᵀ (3.4), nicht B · A. Prüfen Sie bei B · A die inneren Grössen.',
      drei: 'Ein 3×3-Produkt entstünde aus einer 3×n- und einer n×3-Matrix. Hier steht links B mit 2 Zeilen und 3 Spalten.',
      undefiniert: `B ist ${falkSizes.B}, A ist ${falkSizes.A}: Die Zeilen von B haben 3 Elemente, die Spalten von A nur 2.`,
    }),
    hints: [
      'Ein Produkt ist nur definiert, wenn die Zeilen des linken Faktors so lang sind wie die Spalten des rechten: (m × n) · (n × r).',
      `Bei B · A steht B links. B ist ${falkSizes.B}, A ist ${falkSizes.A}. Vergleichen Sie die inneren Grössen.`,
    ],
    solution: () => [
      `A · B: (${falkSizes.A}) · (${falkSizes.B}): Die inneren Grössen stimmen überein, das Produkt ist ${falkSizes.AB}.`,
      `B · A: (${falkSizes.B}) · (${falkSizes.A}): Eine Zeile von B hat 3 Elemente, eine Spalte von A nur 2; das Skalarprodukt (3.1) lässt sich nicht bilden. B · A ist ${canMultiply(given.falkB, given.falkA) ? 'definiert' : 'nicht definiert'}.`,
      'Man sieht es im Falk-Schema: Stellen Sie A auf 2 Zeilen und 3 Spalten mit den Zahlen von B und B auf 2 Zeilen und 2 Spalten mit den Zahlen von A. Das Schema meldet, dass das Produkt nicht definiert ist, weil A jetzt 3 Spalten hat, B aber nur 2 Zeilen.',
      'Bei Matrizen kann also nicht nur A · B ≠ B · A sein: Oft existiert nur eines der beiden Produkte.',
    ],
  },

  // 3.4: the inverse of a diagonal matrix (example 1, with the notes' slip 1/a₂ for 1/a₃)
  'diagonal-inverse': {
    kind: 'matrix',
    label: 'D⁻¹',
    rows: 3,
    cols: 3,
    check: (value) => checkMatrix(value, {
      accept: [Dinv],
      decimals: 2,
      mistakes: [
        { value: diagonal(d.map((x) => -x)), hint: 'Das sind die Gegenzahlen −aᵢ; sie machen D + B = 0. Gesucht ist D · D⁻¹ = I, also die Kehrwerte.' },
        { value: diagonal(d.map((x) => 1 / Math.abs(x))), hint: `Der Kehrwert einer negativen Zahl ist negativ: 1/(${short(d[1]!)}) = ${short(1 / d[1]!)}. Probe: D · D⁻¹ muss an dieser Stelle 1 ergeben.` },
        { value: diagonal([1 / d[0]!, 1 / d[1]!, 1 / d[1]!]), hint: 'An letzter Stelle steht der Kehrwert von a₂ statt von a₃ (so auch ein Druckfehler der Notizen). Machen Sie die Probe für das Element (3, 3) von D · D⁻¹.' },
        { value: given.D, hint: 'Das ist D selbst. Nur wenn alle aᵢ gleich 1 oder −1 sind, ist eine Diagonalmatrix ihre eigene Inverse.' },
      ],
      otherwise: 'Versuchen Sie es mit einer Diagonalmatrix und machen Sie die Probe D · D⁻¹ = I (3.6).',
    }),
    hints: [
      'Gesucht ist eine Matrix B mit D · B = I (3.5). Versuchen Sie es mit einer Diagonalmatrix B.',
      'Das Produkt zweier Diagonalmatrizen ist wieder diagonal, mit den Produkten aᵢ · bᵢ auf der Diagonalen. Jedes davon muss 1 sein.',
      'Also bᵢ = 1/aᵢ; das Vorzeichen bleibt erhalten.',
    ],
    solution: () => [
      `D hat die Diagonalelemente a₁ = ${short(d[0]!)}, a₂ = ${short(d[1]!)} und a₃ = ${short(d[2]!)}, alle ungleich 0.`,
      `D⁻¹ ist diagonal mit den Kehrwerten 1/a₁ = ${short(1 / d[0]!)}, 1/a₂ = ${short(1 / d[1]!)} und 1/a₃ = ${short(1 / d[2]!)}:`,
      { name: 'D⁻¹', matrix: Dinv, decimals: 2 },
      'Probe: Das Produkt zweier Diagonalmatrizen ist diagonal mit den Produkten der Diagonalelemente:',
      { name: 'D · D⁻¹', matrix: multiply(given.D, Dinv), decimals: 0 },
    ],
  },

  // 3.4: the condition a_i ≠ 0 (example 1)
  'diagonal-null': {
    kind: 'choice',
    figure: 'fig-ebenen',
    options: [
      { value: 'null', label: 'D⁻¹ existiert; an der dritten Stelle der Diagonalen steht eben 0.' },
      { value: 'gross', label: 'D⁻¹ existiert, hat aber an der dritten Stelle ein sehr grosses Element.' },
      { value: 'rechts', label: 'Es gibt eine Matrix B mit D · B = I, aber keine mit B · D = I.' },
      { value: 'keine', label: 'D hat keine Inverse.' },
    ],
    check: (value) => checkChoice(value, 'keine', {
      null: 'Dann stünde in D · D⁻¹ an der Stelle (3, 3) das Produkt 0 · 0 = 0, nicht 1.',
      gross: '1/0 ist keine Zahl, auch keine sehr grosse: Wie gross das Element auch ist, mit a₃ = 0 multipliziert ergibt es 0.',
      rechts: 'Die dritte Zeile von D ist null. Was ergibt sie mit einer beliebigen Matrix B als dritte Zeile von D · B?',
      keine: 'Für jede Matrix B ist die dritte Zeile von D · B null, also nie die dritte Zeile (0, 0, 1) von I.',
    }),
    hints: [
      'Die Inverse B muss D · B = I erfüllen (3.5). Schauen Sie auf die dritte Zeile von D.',
      'Zeile 3 von D · B ist Zeile 3 von D mal die Spalten von B (3.1), und Zeile 3 von D besteht aus lauter Nullen.',
    ],
    solution: () => [
      `D = diag${rowText(diagonalOf(given.D0))}: Die dritte Zeile von D ist (0; 0; 0).`,
      'Für jede Matrix B ist daher die dritte Zeile von D · B null (3.1). In I steht dort aber (0; 0; 1). Es gibt kein B mit D · B = I: D ist nicht invertierbar.',
      `Allgemein: D = diag(a₁, a₂, a₃) ist genau dann invertierbar, wenn alle aᵢ ≠ 0 sind. Hier ist a₃ = 0, und tatsächlich ist D ${isInvertible(given.D0) ? 'invertierbar' : 'singulär'}.`,
      'Zu sehen ist es in der Abbildung mit den drei Ebenen: Tippen Sie dort A = D und b = (2; 1; 1) ein. Die dritte Gleichung lautet dann 0 · x₁ + 0 · x₂ + 0 · x₃ = 1; die blaue Ebene fehlt, und die Anzeige meldet, dass A⁻¹ nicht existiert.',
    ],
  },

  // 3.4: A is its own inverse (example 2); the inverse of a product by (3.7)
  'vertauschung-inverse': {
    kind: 'matrix',
    label: 'Z⁻¹',
    rows: 4,
    cols: 4,
    check: (value) => checkMatrix(value, {
      accept: [Zinv],
      decimals: 2,
      mistakes: [
        { value: Z, hint: 'Das ist Z = A · S selbst. Z ist nicht ihre eigene Inverse (rechnen Sie Z · Z aus). Nach (3.7) kehrt sich beim Invertieren die Reihenfolge um: (A · S)⁻¹ = S⁻¹ · A⁻¹.' },
        { value: given.A, hint: 'Das ist A. Z = A · S vertauscht zwei Paare von Koordinaten nacheinander; die Inverse muss beide Vertauschungen rückgängig machen.' },
        { value: given.S, hint: 'Das ist S. Z = A · S vertauscht zwei Paare von Koordinaten nacheinander; die Inverse muss beide Vertauschungen rückgängig machen.' },
        { value: identity(4), hint: 'Z · I = Z, nicht I. Die Einheitsmatrix ist nur ihre eigene Inverse.' },
      ],
      otherwise: 'Verwenden Sie A⁻¹ = A, S⁻¹ = S und das Gesetz (3.7) für die Inverse eines Produkts.',
    }),
    hints: [
      'S vertauscht wie A zwei Koordinaten; zweimal vertauschen ändert nichts, also ist auch S⁻¹ = S. Probe: S · S = I.',
      'Nach (3.7) ist (A · S)⁻¹ = S⁻¹ · A⁻¹. Setzen Sie A⁻¹ = A und S⁻¹ = S ein.',
      'Rechnen Sie S · A aus: Die j-te Spalte des Produkts ist S mal die j-te Spalte von A.',
    ],
    solution: () => [
      'Probe für A⁻¹ = A: Das Produkt A · A ist die Einheitsmatrix.',
      { name: 'A · A', matrix: AA, decimals: 0 },
      'Ebenso S · S = I, also S⁻¹ = S. Nach (3.7) ist Z⁻¹ = (A · S)⁻¹ = S⁻¹ · A⁻¹ = S · A:',
      { name: 'Z = A · S', matrix: Z, decimals: 0 },
      { name: 'Z⁻¹ = S · A', matrix: Zinv, decimals: 0 },
      'Probe: Z · Z⁻¹ = I. Z vertauscht die ersten drei Koordinaten zyklisch, Z⁻¹ zyklisch in der Gegenrichtung; Z⁻¹ ist die Transponierte Zᵀ.',
      { name: 'Z · Z⁻¹', matrix: multiply(Z, Zinv), decimals: 0 },
    ],
  },

  // 3.4: x = A⁻¹ b (3.8) and the check A x = b
  gleichungssystem: {
    kind: 'vector',
    label: 'x',
    components: ['x₁', 'x₂', 'x₃'],
    figure: 'fig-ebenen',
    check: (value) => checkVector(value, {
      accept: [[xsys.x, xsys.y, xsys.z]],
      decimals: 2,
      mistakes: [
        { value: arr(Asys.transform(bsys)), hint: 'Das ist A · b. Die Lösung ist x = A⁻¹ · b (3.8): Sie multiplizieren mit der Inversen, nicht mit A.' },
        { value: arr(AsysInv.transpose().transform(bsys)), hint: 'Sie haben die Spalten von A⁻¹ mit b multipliziert (das ist bᵀ · A⁻¹). Bei A⁻¹ · b ist jede Komponente das Skalarprodukt einer Zeile von A⁻¹ mit b (3.3).' },
        { value: arr(AsysInv.multiplyScalar(det).transform(bsys)), hint: `Der Faktor 1/${show(det, 0)} vor der Matrix fehlt.` },
      ],
      otherwise: 'Berechnen Sie x = A⁻¹ · b (3.8) Zeile für Zeile und machen Sie die Probe A · x = b.',
    }),
    hints: [
      'Nach (3.8) ist x = A⁻¹ · b: die Matrix A⁻¹ mal die Spalte b, wie in (3.3).',
      `Die erste Komponente ist die erste Zeile von A⁻¹ mal b: x₁ = (${products(given.b.map((bi, j) => [AsysInv.get(0, j) * det, bi]))}) / ${show(det, 0)}.`,
      'Probe: Setzen Sie Ihr x in die drei Gleichungen ein; A · x muss wieder b ergeben.',
    ],
    solution: (): SolutionLine[] => {
      const Ax = Asys.transform(xsys);
      return [
        `x = A⁻¹ · b mit b = ${vecText(bsys, 0)}, Zeile für Zeile:`,
        ...[0, 1, 2].map((i) => `x${'₁₂₃'[i]} = (${products(given.b.map((bi, j) => [AsysInv.get(i, j) * det, bi]))}) / ${show(det, 0)} = ${show(arr(xsys)[i]!, 0)}`),
        `Also x = ${vecText(xsys, 0)}.`,
        `Probe A · x = b: ${given.system.map((row, i) => `${products(row.map((a, j) => [a, arr(xsys)[j]!]))} = ${show(arr(Ax)[i]!, 0)}`).join('; ')}.`,
        `In der Abbildung mit den drei Ebenen: Tippen Sie b = ${vecText(bsys, 0)} ein; die drei Ebenen schneiden sich im weissen Punkt ${vecText(xsys, 0)}.`,
      ];
    },
  },

  // 3.4: a singular system whose three planes share a line (the figure of the planes)
  'ebenen-gerade': {
    kind: 'figure',
    figure: 'fig-ebenen',
    check: (state) => {
      const A = stateMatrix(state, 'a', 3, 3);
      const b = stateMatrix(state, 'b', 3, 1).map((r) => r[0]!);
      if (A.some((row) => row.every((x) => x === 0))) {
        return { status: 'wrong', hint: 'Eine Zeile aus lauter Nullen beschreibt keine Ebene: Die Gleichung 0 = bᵢ gilt überall oder nirgends. Jede Zeile von A soll eine Ebene sein.' };
      }
      const rA = rank(A);
      const rAb = rank(A.map((row, i) => [...row, b[i]!]));
      if (rA === 3) {
        const s = solve(mat3(A), new Vec3(b[0]!, b[1]!, b[2]!));
        const at = s.kind === 'unique' ? ` ${vecText(s.x, 2)}` : '';
        return { status: 'wrong', hint: `Die drei Ebenen schneiden sich in genau einem Punkt${at}: A ist invertierbar. Beginnen Sie mit dem singulären Beispiel.` };
      }
      if (rA === 2 && rAb === 3) {
        return { status: 'wrong', hint: 'A ist singulär, aber die drei Ebenen haben keinen gemeinsamen Punkt: Je zwei schneiden sich in einer Geraden, und diese Geraden sind parallel. Die rechte Seite b muss zu der Abhängigkeit der Zeilen von A passen.' };
      }
      if (rA === 1 && rAb === 1) {
        return { status: 'wrong', hint: 'Jetzt beschreiben alle drei Gleichungen dieselbe Ebene: Sie haben eine ganze Ebene gemeinsam, nicht nur eine Gerade.' };
      }
      if (rA === 1) {
        return { status: 'wrong', hint: 'Die drei Ebenen sind parallel (die Zeilen von A sind Vielfache voneinander) und haben keinen gemeinsamen Punkt.' };
      }
      return { status: 'right' };
    },
    hints: [
      'Im singulären Beispiel ist die dritte Zeile von A die Summe der ersten beiden. Addiert man die ersten beiden Gleichungen, erhält man die linke Seite der dritten.',
      'Die dritte Gleichung ist nur dann mit den ersten beiden verträglich, wenn auch ihre rechte Seite die Summe der ersten beiden rechten Seiten ist: b₃ = b₁ + b₂.',
      `Im Beispiel ist b = ${rowText(given.singularB)}. Ändern Sie eine der drei Zahlen so, dass b₃ = b₁ + b₂ gilt.`,
    ],
    solution: () => [
      `Im singulären Beispiel ist A = ${given.singular.map((r) => rowText(r)).join(', ')} (zeilenweise): Zeile 3 = Zeile 1 + Zeile 2. A hat den Rang ${singularRank}, A ist singulär.`,
      `Mit b = ${rowText(given.singularB)} ist b₃ = ${show(given.singularB[2]!, 0)} ≠ b₁ + b₂ = ${show(given.singularB[0]! + given.singularB[1]!, 0)}: Die Summe der ersten beiden Gleichungen widerspricht der dritten, es gibt keinen gemeinsamen Punkt (die erweiterte Matrix (A | b) hat den Rang ${singularAugmentedRank}).`,
      `Mit b₃ = ${show(given.singularB[0]! + given.singularB[1]!, 0)} (oder b₁ = ${show(given.singularB[2]! - given.singularB[1]!, 0)}, oder b₂ = ${show(given.singularB[2]! - given.singularB[0]!, 0)}) folgt die dritte Gleichung aus den ersten beiden. Es bleiben zwei unabhängige Gleichungen, deren Ebenen sich in einer Geraden schneiden; die dritte Ebene geht durch diese Gerade.`,
      `Mit b = ${rowText(lineB)} und x₃ = 0 geben die ersten beiden Gleichungen x₁ = ${show(lineB[0]!, 0)}, x₂ = ${show(lineB[1]!, 0)}. Die gemeinsame Gerade ist x = ${vecText(lineP, 0)} + t · ${vecText(lineD, 0)}, ihre Richtung ist Zeile 1 × Zeile 2 von A.`,
      `Probe: A · ${vecText(lineP, 0)} = ${vecText(singularA.transform(lineP), 0)} = b und A · ${vecText(lineD, 0)} = ${vecText(singularA.transform(lineD), 0)}: Jeder Punkt der Geraden erfüllt alle drei Gleichungen.`,
    ],
  },
};
