// The exercises of chapter 7 (src/gl/exercise.ts): the product in the other order (7.2), an
// inverse (7.8), the matrix of a quaternion (7.16) and what its columns show, angle and axis of a
// composition and whether the axis changes with the order (7.4), the
// composition set in its figure, a SLERP midpoint (7.17) and the shorter way (7.5). Every
// expected value is computed here with src/math and the chapter's ./interpolation.
import {
  checkChoice, checkMatrix, checkNumber, checkVector, type Exercise, type FigureState, formatShort, show, stateNumber, type Verdict,
} from '../../gl';
import { Mat3, Quaternion, Vec3 } from '../../math';
import { angleBetween, eulerQuaternion, keys, lerp, rotationAngleBetween } from './interpolation';

// ---- formatting for hints and solutions ----

const short = formatShort;   // at most n decimals, trailing zeros dropped
const list = (values: readonly number[], decimals = 4): string => `(${values.map((v) => short(v, decimals)).join('; ')})`;
const quat = (q: Quaternion, decimals = 4): string => list(components(q), decimals);
const vec = (v: Vec3, decimals = 4): string => list([v.x, v.y, v.z], decimals);
const components = (q: Quaternion): number[] => [q.q0, q.q1, q.q2, q.q3];
const vecComponents = (v: Vec3): number[] => [v.x, v.y, v.z];
const rows = (m: Mat3): number[][] => [0, 1, 2].map((i) => [0, 1, 2].map((j) => m.get(i, j)));

// ---- 7.2: the product in the other order ----

const A = new Quaternion(3, 1, 4, 5);
const B = new Quaternion(2, 3, 1, 2);
const AB = A.multiply(B);
const BA = B.multiply(A);
const aVec = A.vector();
const bVec = B.vector();

// ---- 7.3: an inverse ----

const Q_INV = new Quaternion(1, 2, -2, 4);
const normSquared = Q_INV.dot(Q_INV);

// ---- 7.4: the matrix of q = (1/2, 1/2, 1/2, 1/2); the same rotation is the target of 'vierteldrehungen' ----

const CYCLIC = new Quaternion(0.5, 0.5, 0.5, 0.5);
const R_CYCLIC = CYCLIC.toMat3();
const { angle: cyclicAngle, axis: cyclicAxis } = CYCLIC.toAxisAngle();

// ---- 7.4: first 90° about x, then 90° about y ----

const QX = Quaternion.fromAxisAngle(90, Vec3.E1);
const QY = Quaternion.fromAxisAngle(90, Vec3.E2);
const Q21 = QY.multiply(QX);                 // R2·R1 <-> q2·q1
const Q12 = QX.multiply(QY);                 // the other order
const composed = Q21.toAxisAngle();          // (7.11)
const reversed = Q12.toAxisAngle();

// ---- 7.4 figure: two rotations about coordinate axes whose composition is R_CYCLIC ----

type AxisName = 'x' | 'y' | 'z';
const AXES: Record<AxisName, Vec3> = { x: Vec3.E1, y: Vec3.E2, z: Vec3.E3 };
const isAxis = (a: string | undefined): a is AxisName => a === 'x' || a === 'y' || a === 'z';
/** The slider φ₁, φ₂ of fig-composition moves in steps of 1°: a composition within 0.75° of R counts. */
const FIGURE_TOLERANCE_DEG = 0.75;
/** Every pair (R1 axis, R2 axis) of quarter turns +90° whose composition is R_CYCLIC (the solution lists them). */
const QUARTER_PAIRS = (['x', 'y', 'z'] as const).flatMap((a1) => (['x', 'y', 'z'] as const).map((a2) => [a1, a2] as const))
  .filter(([a1, a2]) => rotationAngleBetween(CYCLIC, Quaternion.fromAxisAngle(90, AXES[a2]).multiply(Quaternion.fromAxisAngle(90, AXES[a1]))) < 1e-6);

// ---- 7.5: SLERP midpoint between 90° about x and 90° about y ----

const S0 = { x: 90, y: 0, z: 0 };
const S1 = { x: 0, y: 90, z: 0 };
const { q0: SQ0, q1: SQ1 } = keys(S0, S1, false);
const slerpPhi = angleBetween(SQ0, SQ1);
const MID = Quaternion.slerp(SQ0, SQ1, 0.5);
const weight = Math.sin((0.5 * slerpPhi * Math.PI) / 180) / Math.sin((slerpPhi * Math.PI) / 180);
const CHORD = lerp(SQ0, SQ1, 0.5);
const weightRightAngle = Math.sin(Math.PI / 4) / Math.sin(Math.PI / 2);   // the mistake: phi taken as 90°
const EULER_MID = eulerQuaternion({ x: 45, y: 45, z: 0 });
const midAxisAngle = MID.toAxisAngle();

// ---- 7.5: the shorter way, from -120° to +120° about z ----

const W0 = { x: 0, y: 0, z: -120 };
const W1 = { x: 0, y: 0, z: 120 };
const longWay = keys(W0, W1, false);
const shortWay = keys(W0, W1, true);
const longPhi = angleBetween(longWay.q0, longWay.q1);
const shortPhi = angleBetween(shortWay.q0, shortWay.q1);
const longMid = Quaternion.slerp(longWay.q0, longWay.q1, 0.5);
const shortMid = Quaternion.slerp(shortWay.q0, shortWay.q1, 0.5);

export const exercises: Record<string, Exercise> = {
  // 7.2: b·a for the example of the text; it differs from a·b by 2 a×b in the vector part (7.3)
  'produkt-vertauscht': {
    kind: 'vector',
    label: 'b·a',
    components: ['c₀', 'c₁', 'c₂', 'c₃'],
    figure: 'fig-quaternion-calculator',
    check: (value) => checkVector(value, {
      accept: [components(BA)],
      decimals: 2,
      mistakes: [
        { value: components(AB), hint: `Das ist a·b = ${quat(AB)} aus dem Beispiel: Die Faktoren sind noch nicht vertauscht. In b·a steht b vorne, also ist der Vektoranteil b₀a⃗ + a₀b⃗ + b⃗ × a⃗.` },
        { value: [BA.q0, ...vecComponents(aVec.scale(B.q0).add(bVec.scale(A.q0)))], hint: 'Im Vektoranteil fehlt das Vektorprodukt b⃗ × a⃗ aus (7.3).' },
        { value: [B.q0 * A.q0 + bVec.dot(aVec), BA.q1, BA.q2, BA.q3], hint: 'Der Skalaranteil ist b₀a₀ − b⃗·a⃗: Das Skalarprodukt wird abgezogen, nicht addiert.' },
      ],
      otherwise: 'Rechnen Sie mit (7.3): Skalaranteil b₀a₀ − b⃗·a⃗, Vektoranteil b₀a⃗ + a₀b⃗ + b⃗ × a⃗. Achten Sie beim Vektorprodukt auf die Reihenfolge der Faktoren.',
    }),
    hints: [
      'Nach (7.3) ist b·a = (b₀a₀ − b⃗·a⃗, b₀a⃗ + a₀b⃗ + b⃗ × a⃗): dieselbe Formel wie für a·b, mit vertauschten Rollen von a und b.',
      'Das Skalarprodukt und die Summe b₀a⃗ + a₀b⃗ ändern sich beim Vertauschen nicht. Nur das Vektorprodukt wechselt das Vorzeichen: b⃗ × a⃗ = −(a⃗ × b⃗).',
      `Aus dem Beispiel kennen Sie a⃗ × b⃗ = ${vec(aVec.cross(bVec))}.`,
    ],
    solution: () => [
      `a = ${quat(A)}, b = ${quat(B)}, also a₀ = ${short(A.q0)}, a⃗ = ${vec(aVec)}, b₀ = ${short(B.q0)}, b⃗ = ${vec(bVec)}`,
      `Skalaranteil: b₀a₀ − b⃗·a⃗ = ${short(B.q0 * A.q0)} − ${short(bVec.dot(aVec))} = ${short(BA.q0)}`,
      `b₀a⃗ + a₀b⃗ = ${vec(aVec.scale(B.q0))} + ${vec(bVec.scale(A.q0))} = ${vec(aVec.scale(B.q0).add(bVec.scale(A.q0)))}`,
      `b⃗ × a⃗ = ${vec(bVec.cross(aVec))}, also Vektoranteil ${vec(BA.vector())}`,
      `b·a = ${quat(BA)}`,
      `Verglichen mit a·b = ${quat(AB)} ist der Skalaranteil derselbe; die Vektoranteile unterscheiden sich um 2 a⃗ × b⃗ = ${vec(aVec.cross(bVec).scale(2))}. Der Quaternionenrechner zeigt beide Produkte und ihre Differenz.`,
    ],
  },

  // 7.3: the inverse conj(q) / |q|^2 (7.8)
  inverses: {
    kind: 'vector',
    label: 'q⁻¹',
    components: ['q₀', 'q₁', 'q₂', 'q₃'],
    figure: 'fig-quaternion-calculator',
    check: (value) => checkVector(value, {
      accept: [components(Q_INV.inverse())],
      decimals: 3,
      mistakes: [
        { value: components(Q_INV.conjugate()), hint: `Das ist das konjugierte Quaternion q̄. Es ist nur für |q| = 1 schon das Inverse (7.9); hier ist |q| = ${short(Q_INV.norm())}. Teilen Sie noch durch |q|².` },
        { value: components(Q_INV.conjugate().scale(1 / Q_INV.norm())), hint: `Sie haben durch |q| = ${short(Q_INV.norm())} geteilt; nach (7.8) gehört |q|² in den Nenner.` },
        { value: components(Q_INV.scale(1 / normSquared)), hint: 'Beim Konjugieren wechselt der Vektoranteil das Vorzeichen, der Skalaranteil bleibt.' },
      ],
      otherwise: 'Nach (7.8) ist q⁻¹ = q̄ / |q|²: zuerst den Vektoranteil negieren, dann alle vier Komponenten durch die Summe der vier Quadrate teilen.',
    }),
    hints: [
      'Das Inverse ist nach (7.8) das konjugierte Quaternion, geteilt durch das Quadrat der Norm.',
      `Das Quadrat der Norm ist die Summe der Quadrate aller vier Komponenten: |q|² = ${short(normSquared)}.`,
    ],
    solution: () => [
      `q̄ = ${quat(Q_INV.conjugate())}`,
      `|q|² = 1² + 2² + (−2)² + 4² = ${short(normSquared)}`,
      `q⁻¹ = q̄ / |q|² = ${quat(Q_INV.conjugate())} / ${short(normSquared)} = ${quat(Q_INV.inverse())}`,
      `Probe: q·q⁻¹ = ${quat(Q_INV.multiply(Q_INV.inverse()))}, das Quaternion 1.`,
    ],
  },

  // 7.4: the matrix (7.16) of q = (1/2, 1/2, 1/2, 1/2)
  drehmatrix: {
    kind: 'matrix',
    label: 'R',
    rows: 3,
    cols: 3,
    figure: 'fig-rotate-vector',
    check: (value) => checkMatrix(value, {
      accept: [rows(R_CYCLIC)],
      decimals: 2,
      mistakes: [
        { value: rows(R_CYCLIC.add(Mat3.identity())), hint: 'Auf der Diagonale von (7.16) steht 2(q₀² + q₁²) − 1 usw.: Die −1 fehlt.' },
      ],
      otherwise: 'Setzen Sie die vier Komponenten in (7.16) ein. Jedes Produkt zweier Komponenten ist hier ½ · ½ = ¼.',
    }),
    hints: [
      'Alle Einträge von (7.16) sind aus Produkten zweier Komponenten gebildet, und hier ist jedes solche Produkt ½ · ½ = ¼.',
      'Auf der Diagonale steht 2(¼ + ¼) − 1, ausserhalb 2(¼ − ¼) oder 2(¼ + ¼).',
    ],
    solution: () => [
      'Jedes Produkt zweier Komponenten ist ¼. Diagonale: 2(¼ + ¼) − 1 = 0. Ausserhalb: 2(¼ − ¼) = 0 oder 2(¼ + ¼) = 1.',
      { name: 'R', matrix: rows(R_CYCLIC), decimals: 0 },
      'Probe: Jede Spalte hat die Länge 1, je zwei stehen senkrecht aufeinander, wie es sich für eine Drehmatrix gehört.',
    ],
  },

  // 7.4: what the columns of that R show, and its angle and axis by (7.11) (choice: work it out, then choose)
  'drehmatrix-spalten': {
    kind: 'choice',
    figure: 'fig-rotate-vector',
    options: [
      { value: 'zyklisch-120', label: 'Die Spalten sind e⃗₂, e⃗₃, e⃗₁: R vertauscht die Achsen zyklisch, e⃗₁ → e⃗₂ → e⃗₃ → e⃗₁, und dreht um 120° um die Achse (1, 1, 1)/√3.' },
      { value: 'zyklisch-60', label: 'Die Spalten sind e⃗₂, e⃗₃, e⃗₁: R vertauscht die Achsen zyklisch und dreht um 60° um die Achse (1, 1, 1)/√3.' },
      { value: 'zyklisch-90', label: 'Die Spalten sind e⃗₂, e⃗₃, e⃗₁: R vertauscht die Achsen zyklisch, mit einer Vierteldrehung, 90° um die Achse (1, 1, 1)/√3.' },
      { value: 'rueckwaerts', label: 'Die Spalten sind e⃗₃, e⃗₁, e⃗₂: R bringt e⃗₁ nach e⃗₃ und dreht um 120° um die Achse −(1, 1, 1)/√3.' },
      { value: 'spiegelung', label: 'Die Spalten sind die Basisvektoren in anderer Reihenfolge: R ist eine Spiegelung und hat keine Drehachse.' },
    ],
    check: (value) => checkChoice(value, 'zyklisch-120', {
      'zyklisch-120': `Richtig: Die Spalten sind die Bilder der Basisvektoren, R e⃗₁ = e⃗₂, R e⃗₂ = e⃗₃, R e⃗₃ = e⃗₁. Nach (7.11) ist φ = 2·arccos(½) = ${short(cyclicAngle, 2)}° und n⃗ = q⃗ / |q⃗| = (½, ½, ½) / (√3/2) = (1, 1, 1)/√3.`,
      'zyklisch-60': 'arccos(q₀) = arccos(½) = 60° ist erst der halbe Winkel: Nach (7.11) ist φ = 2·arccos(q₀).',
      'zyklisch-90': 'Dreimal ausgeführt bringt R jede Achse an ihren Platz zurück, e⃗₁ → e⃗₂ → e⃗₃ → e⃗₁: R³ = I, also 3φ = 360°. Dasselbe liefert (7.11): φ = 2·arccos(½).',
      rueckwaerts: 'Sie lesen die Zeilen statt der Spalten. Die erste Spalte von R ist (0, 1, 0), das Bild von e⃗₁: R bringt e⃗₁ nach e⃗₂. Die Drehung um −(1, 1, 1)/√3 wäre die inverse Drehung Rᵀ.',
      spiegelung: 'Jedes Einheitsquaternion stellt eine Drehung dar, und hier ist det R = 1. Die Achsen zyklisch zu vertauschen ist eine Drehung; nur zwei Achsen allein zu vertauschen wäre eine Spiegelung.',
    }),
    hints: [
      'Die Spalten einer Matrix sind die Bilder der Basisvektoren: Lesen Sie ab, wohin R die Vektoren e⃗₁, e⃗₂ und e⃗₃ bringt.',
      'Nach (7.11) ist φ = 2·arccos(q₀) und n⃗ = q⃗ / |q⃗|, hier mit q₀ = ½ und q⃗ = (½, ½, ½).',
    ],
    solution: () => [
      'Die Spalten sind die Bilder der Basisvektoren: R bringt e⃗₁ nach e⃗₂, e⃗₂ nach e⃗₃ und e⃗₃ nach e⃗₁, vertauscht die Achsen also zyklisch.',
      `Nach (7.11) ist das die Drehung um φ = 2·arccos(½) = ${short(cyclicAngle, 2)}° um n⃗ = ${vec(cyclicAxis)} = (1; 1; 1)/√3.`,
      'Die Achse (1, 1, 1) bleibt fest, denn sie ist die Summe von e⃗₁, e⃗₂, e⃗₃, und R vertauscht nur die Summanden. Dreimal ausgeführt kehrt jede Achse zurück: 3 · 120° = 360°.',
    ],
  },

  // 7.4: the angle of R2·R1 for 90° about x, then 90° about y
  'zusammensetzung-winkel': {
    kind: 'number',
    label: 'φ',
    unit: '°',
    figure: 'fig-composition',
    check: (value) => checkNumber(value, {
      exact: composed.angle,
      decimals: 2,
      angle: 'deg',
      mistakes: [
        { value: composed.angle / 2, hint: 'Das ist arccos(q₀), der halbe Winkel: Nach (7.11) ist φ = 2·arccos(q₀).' },
        { value: 180, hint: 'Drehwinkel addieren sich nur bei Drehungen um dieselbe Achse. Rechnen Sie das Produkt q₂·q₁ aus und lesen Sie φ aus seinem Skalaranteil ab.' },
        { value: 90, hint: 'Das ist der Winkel einer einzelnen Vierteldrehung. Gesucht ist der Winkel der Zusammensetzung, aus dem Skalaranteil von q₂·q₁.' },
      ],
      otherwise: 'Bilden Sie q₁ und q₂ nach (7.10) mit dem halben Winkel 45° und multiplizieren Sie mit (7.1); der Skalaranteil von q₂·q₁ ergibt φ nach (7.11).',
    }),
    hints: [
      'Nach (7.10) ist q₁ = cos 45° + sin 45° i⃗ und q₂ = cos 45° + sin 45° j⃗.',
      'Beim Ausmultiplizieren von q₂·q₁ entsteht der Skalaranteil aus cos 45° · cos 45° und aus Produkten gleicher Basisvektoren wie i⃗·i⃗ = −1; ein solches kommt hier nicht vor.',
      'Mit dem Skalaranteil q₀ des Produkts ist φ = 2·arccos(q₀).',
    ],
    solution: () => [
      `Mit c = cos 45° und s = sin 45°, beide ${short(Math.SQRT1_2)}: q₁ = c + s i⃗ = ${quat(QX)}, q₂ = c + s j⃗ = ${quat(QY)}`,
      `q = q₂·q₁ = (c + s j⃗)·(c + s i⃗) = c² + cs i⃗ + cs j⃗ + s² j⃗·i⃗ = c² + cs i⃗ + cs j⃗ − s² k⃗ = ${quat(Q21)}`,
      `φ = 2·arccos(${short(Q21.q0)}) = ${short(composed.angle, 2)}°`,
      'In der Abbildung zur Zusammensetzung: R₁ um die x-Achse mit φ₁ = 90°, R₂ um die y-Achse mit φ₂ = 90°.',
    ],
  },

  // 7.4: the axis of the same composition
  'zusammensetzung-achse': {
    kind: 'vector',
    label: 'n⃗',
    components: ['n₁', 'n₂', 'n₃'],
    figure: 'fig-composition',
    check: (value) => checkVector(value, {
      accept: [vecComponents(composed.axis)],
      decimals: 4,
      mistakes: [
        { value: vecComponents(reversed.axis), hint: 'Das ist die Achse von q₁·q₂, also von «erst R₂, dann R₁». Zur Zusammensetzung R₂R₁ gehört das Produkt q₂·q₁.' },
        { value: vecComponents(Q21.vector()), hint: 'Das ist der Vektoranteil q⃗ selbst. Nach (7.11) ist die Achse der normierte Vektoranteil, n⃗ = q⃗ / |q⃗|.' },
        { value: vecComponents(Q12.vector()), hint: 'Das ist der Vektoranteil von q₁·q₂, noch nicht normiert: Nehmen Sie das Produkt in der Reihenfolge q₂·q₁ und teilen Sie durch |q⃗|.' },
      ],
      otherwise: 'Die Achse ist der normierte Vektoranteil von q = q₂·q₁. Prüfen Sie beim Ausmultiplizieren das Vorzeichen von j⃗·i⃗ nach (7.1).',
    }),
    hints: [
      'Nach (7.11) ist n⃗ = q⃗ / |q⃗|: der Vektoranteil von q₂·q₁, auf die Länge 1 gebracht.',
      `Das Produkt ist q = q₂·q₁ = ${quat(Q21)}.`,
    ],
    solution: () => [
      `q = q₂·q₁ = ${quat(Q21)}, also q⃗ = ${vec(Q21.vector())} und |q⃗| = ${short(Q21.vector().length())} = √3/2`,
      `n⃗ = q⃗ / |q⃗| = ${vec(composed.axis)} = (1; 1; −1)/√3`,
    ],
  },

  // 7.4: does the axis change when the two rotations are swapped? (choice: work it out, then look in fig-composition)
  'zusammensetzung-umgekehrt': {
    kind: 'choice',
    figure: 'fig-composition',
    options: [
      { value: 'gleich', label: 'Nichts ändert sich: dieselbe Achse n⃗ und derselbe Winkel.' },
      { value: 'gegenachse', label: 'Die Achse wird −n⃗ bei demselben Winkel: Die Zusammensetzung läuft rückwärts.' },
      { value: 'andere-achse', label: 'Der Winkel bleibt derselbe, aber die Achse ist eine andere.' },
      { value: 'winkel', label: 'Die Achse bleibt, aber der Winkel ist ein anderer.' },
    ],
    check: (value) => checkChoice(value, 'andere-achse', {
      'andere-achse': 'Richtig: Vertauscht man die Faktoren, wechselt in (7.3) nur das Vektorprodukt q⃗₁ × q⃗₂ sein Vorzeichen. Der Skalaranteil und damit der Winkel bleiben, der Vektoranteil und damit die Achse nicht. Stellen Sie in der Abbildung R₁ um y und R₂ um x ein und vergleichen Sie die gelbe Achse.',
      gleich: 'Dann wären R₁R₂ und R₂R₁ gleich. Drehungen um verschiedene Achsen vertauschen aber nicht: q₁·q₂ und q₂·q₁ unterscheiden sich nach (7.3) im Vektorprodukt q⃗₁ × q⃗₂.',
      gegenachse: 'Die Drehung um −n⃗ wäre die inverse Zusammensetzung (R₂R₁)⁻¹ = R₁⁻¹R₂⁻¹, aus Drehungen um −90°. Hier werden dieselben Drehungen um +90° nur in der anderen Reihenfolge ausgeführt.',
      winkel: 'Der Winkel hängt nach (7.11) nur vom Skalaranteil q₀ ab, und der ist in beiden Reihenfolgen derselbe: das Produkt der Skalaranteile minus q⃗₁·q⃗₂.',
    }),
    hints: [
      'Erst um y, dann um x heisst: Die Zusammensetzung ist R₁R₂ mit dem Quaternion q₁·q₂. Vergleichen Sie es nach (7.3) mit q₂·q₁.',
      'Vertauscht man in (7.3) die Faktoren a und b, bleiben a₀b₀ − a⃗·b⃗ und a₀b⃗ + b₀a⃗, wie sie sind; nur das Vektorprodukt wechselt das Vorzeichen, b⃗ × a⃗ = −(a⃗ × b⃗).',
    ],
    solution: () => [
      `q₂·q₁ = ${quat(Q21)} (erst um x, dann um y), q₁·q₂ = ${quat(Q12)} (erst um y, dann um x)`,
      `Der Skalaranteil ist derselbe, also auch der Winkel: ${short(composed.angle, 2)}° und ${short(reversed.angle, 2)}°. Die Achsen sind ${vec(composed.axis)} und ${vec(reversed.axis)}: Die z-Komponente wechselt ihr Vorzeichen, denn sie stammt aus dem Vektorprodukt i⃗ × j⃗ = k⃗.`,
      'In der Abbildung zur Zusammensetzung: R₁ um die y-Achse mit φ₁ = 90°, R₂ um die x-Achse mit φ₂ = 90°.',
    ],
  },

  // 7.4, fig-composition: two rotations about coordinate axes whose composition is 120° about (1, 1, 1)
  vierteldrehungen: {
    kind: 'figure',
    figure: 'fig-composition',
    check: (state: FigureState): Verdict => {
      const a1 = state.get('r1-um-die');
      const a2 = state.get('r2-um-die');
      if (!isAxis(a1) || !isAxis(a2)) throw new Error(`exercise: fig-composition has no axes 'r1-um-die', 'r2-um-die' (${[...state.keys()].join(', ')})`);
      const phi1 = stateNumber(state, 'phi-1');
      const phi2 = stateNumber(state, 'phi-2');
      const q1 = Quaternion.fromAxisAngle(phi1, AXES[a1]);
      const q2 = Quaternion.fromAxisAngle(phi2, AXES[a2]);
      const q = q2.multiply(q1);
      const off = rotationAngleBetween(CYCLIC, q);
      if (off <= FIGURE_TOLERANCE_DEG) {
        return { status: 'right', text: `Richtig: Erst ${short(phi1, 1)}° um die ${a1}-Achse, dann ${short(phi2, 1)}° um die ${a2}-Achse ergibt q₂·q₁ = ${quat(q, 3)}, die Drehung um 120° um (1; 1; 1)/√3.` };
      }
      if (rotationAngleBetween(CYCLIC, q1.multiply(q2)) <= FIGURE_TOLERANCE_DEG) {
        return { status: 'wrong', hint: 'Die Reihenfolge ist vertauscht: Ihr Paar ergäbe R, wenn erst R₂ und dann R₁ ausgeführt würde. Zur Zusammensetzung R₂R₁ gehört q₂·q₁; tauschen Sie die beiden Drehungen.' };
      }
      if (a1 === a2) {
        return { status: 'wrong', hint: 'Zwei Drehungen um dieselbe Achse ergeben wieder eine Drehung um diese Achse. Sie brauchen zwei verschiedene Koordinatenachsen.' };
      }
      if (off < 5) {
        return { status: 'wrong', hint: `Fast: Ihre Zusammensetzung weicht noch um ${short(off, 1)}° von R ab. Stellen Sie die Winkel genau ein.` };
      }
      const { angle, axis } = q.toAxisAngle();
      return { status: 'wrong', hint: `Ihre Zusammensetzung ist die Drehung um ${short(angle, 1)}° um ${vec(axis, 3)}; gesucht ist die Drehung um 120° um (1; 1; 1)/√3 = ${vec(cyclicAxis, 3)}. Rechnen Sie q₂·q₁ mit (7.1) aus, bevor Sie einstellen.` };
    },
    hints: [
      'Versuchen Sie Vierteldrehungen, φ = 90°: Jede hat nach (7.10) das Quaternion cos 45° + sin 45° mal i⃗, j⃗ oder k⃗.',
      'Mit c = s = √2/2 und zwei verschiedenen Achsen u⃗ (von R₂) und v⃗ (von R₁) ist (c + s u⃗)·(c + s v⃗) = ½ (1 + u⃗ + v⃗ + u⃗·v⃗), und u⃗·v⃗ ist nach (7.1) der dritte Basisvektor oder sein Negatives.',
      'Gesucht ist ½ (1 + i⃗ + j⃗ + k⃗): Das Produkt u⃗·v⃗ muss in Pfeilrichtung des Kreises i⃗ → j⃗ → k⃗ → i⃗ laufen.',
    ],
    solution: () => [
      `Gesucht ist das Quaternion ${quat(CYCLIC)} der Drehung um 120° um (1; 1; 1)/√3 (die Matrix R der Aufgabe zu (7.16)).`,
      'Mit R₁ = 90° um x und R₂ = 90° um z, c = s = √2/2: q₂·q₁ = (c + s k⃗)·(c + s i⃗) = c² + cs i⃗ + cs k⃗ + s² k⃗·i⃗ = ½ (1 + i⃗ + j⃗ + k⃗).',
      `Alle Lösungen mit Vierteldrehungen: ${QUARTER_PAIRS.map(([a1, a2]) => `erst 90° um ${a1}, dann 90° um ${a2}`).join('; ')}.`,
      `Erst um x, dann um y ergibt dagegen ${quat(Q21)}, die Drehung um 120° um (1; 1; −1)/√3 aus der vorigen Aufgabe.`,
    ],
  },

  // 7.5: the SLERP midpoint (7.17) between 90° about x and 90° about y; q and -q are both right
  'slerp-mitte': {
    kind: 'vector',
    label: 'm',
    components: ['m₀', 'm₁', 'm₂', 'm₃'],
    figure: 'fig-slerp',
    check: (value) => checkVector(value, {
      accept: [components(MID), components(MID.negate())],
      decimals: 3,
      mistakes: [
        { value: components(CHORD), hint: `Das ist der Mittelpunkt der Sehne, (q₀ + q₁)/2, mit der Länge ${short(CHORD.norm(), 3)}: kein Einheitsquaternion und damit keine Drehung. SLERP bleibt auf der Einheitskugel.` },
        { value: components(SQ0.add(SQ1).scale(weightRightAngle)), hint: 'φ ist der Winkel zwischen q₀ und q₁ in R⁴, φ = arccos(q₀·q₁), nicht der Winkel zwischen den beiden Drehachsen.' },
        { value: components(EULER_MID), hint: 'Das ist «Winkel linear»: erst 45° um x, dann 45° um y. Auch das ist eine Drehung, aber nicht die Mitte des SLERP-Bogens.' },
      ],
      otherwise: 'Bei t = ½ haben beide Gewichte in (7.17) denselben Wert sin(φ/2)/sin φ. Prüfen Sie q₀, q₁ nach (7.10) und φ = arccos(q₀·q₁).',
    }),
    hints: [
      `Nach (7.10) ist q₀ = ${quat(SQ0)} und q₁ = ${quat(SQ1)}.`,
      `Das Skalarprodukt in R⁴ ist q₀·q₁ = ${short(SQ0.dot(SQ1))}, also φ = ${short(slerpPhi, 2)}°.`,
      `Bei t = ½ sind beide Gewichte sin(φ/2)/sin φ = ${short(weight)} = 1/√3.`,
    ],
    solution: () => [
      `q₀ = ${quat(SQ0)}, q₁ = ${quat(SQ1)}`,
      `q₀·q₁ = ${short(SQ0.dot(SQ1))}, φ = arccos(${short(SQ0.dot(SQ1))}) = ${short(slerpPhi, 2)}°`,
      `m = q(½) = sin(${short(slerpPhi / 2, 2)}°)/sin(${short(slerpPhi, 2)}°) · (q₀ + q₁) = ${short(weight)} · ${quat(SQ0.add(SQ1))} = ${quat(MID)}`,
      `|m| = ${short(MID.norm())}; auch −m = ${quat(MID.negate())} ist richtig, es stellt dieselbe Drehung dar.`,
      `Nach (7.11) ist m die Drehung um ${short(midAxisAngle.angle, 2)}° um ${vec(midAxisAngle.axis)} = (1; 1; 0)/√2.`,
      'In der SLERP-Abbildung: Lage 0 um x = 90°, Lage 1 um x = 0°, um y = 90°, um z = 0° und t = 0,5; die Zeile q(t) zeigt m.',
    ],
  },

  // 7.5, fig-slerp: q1 or -q1 from -120° to +120° about z (choice: predict, then look)
  'kuerzerer-weg': {
    kind: 'choice',
    figure: 'fig-slerp',
    options: [
      { value: 'lang-kurz', label: 'Mit q₁ dreht der Körper um 240° und kommt bei t = ½ an der unverdrehten Lage vorbei; mit −q₁ dreht er um 120° in der Gegenrichtung, über die Lage 180° um z.' },
      { value: 'kurz-lang', label: 'Mit q₁ dreht er auf dem kürzeren Weg um 120°, über die Lage 180° um z; mit −q₁ nimmt er den längeren Weg um 240°.' },
      { value: 'gleich', label: 'Beide Male dieselbe Bewegung: q₁ und −q₁ stellen dieselbe Drehung dar.' },
      { value: 'endlage', label: 'Mit −q₁ kommt der Körper in einer anderen Endlage an, bei −120° statt +120° um z.' },
    ],
    check: (value) => checkChoice(value, 'lang-kurz', {
      'lang-kurz': `Richtig: q₀·q₁ = ${short(longWay.q0.dot(longWay.q1))} < 0, also φ = ${short(longPhi, 0)}° in R⁴ und ${short(2 * longPhi, 0)}° Drehung des Körpers; mit −q₁ ist φ = ${short(shortPhi, 0)}°, der Körper dreht um ${short(2 * shortPhi, 0)}°.`,
      'kurz-lang': `Umgekehrt: q₀·q₁ = ${short(longWay.q0.dot(longWay.q1))} ist negativ, mit q₁ selbst ist φ = ${short(longPhi, 0)}° der grössere Winkel. Der Körper dreht sich um das Doppelte des Winkels in R⁴.`,
      gleich: 'Die Endlage ist dieselbe, der Weg nicht: In R⁴ läuft SLERP von q₀ nach q₁ und von q₀ nach −q₁ auf zwei verschiedenen Bögen des Grosskreises.',
      endlage: 'Nach 7.4 stellen q₁ und −q₁ dieselbe Drehung dar; bei t = 1 steht der Körper in beiden Fällen in Lage 1. Verschieden ist nur der Weg dorthin.',
    }),
    hints: [
      'Berechnen Sie q₀ und q₁ nach (7.10) und ihr Skalarprodukt q₀·q₁ in R⁴.',
      'Ist q₀·q₁ < 0, so ist φ = arccos(q₀·q₁) > 90°; der Körper dreht sich auf dem SLERP-Bogen um 2φ.',
    ],
    solution: () => [
      `q₀ = ${quat(longWay.q0)} (−120° um z), q₁ = ${quat(longWay.q1)} (+120° um z)`,
      `q₀·q₁ = ${short(longWay.q0.dot(longWay.q1))} < 0: φ = ${short(longPhi, 0)}°, der Körper dreht sich um ${short(2 * longPhi, 0)}°. In der Mitte ist q(½) = ${quat(longMid)}, die unverdrehte Lage.`,
      `Mit −q₁ = ${quat(shortWay.q1)} ist q₀·(−q₁) = ${short(shortWay.q0.dot(shortWay.q1))}: φ = ${short(shortPhi, 0)}°, der Körper dreht sich um ${short(2 * shortPhi, 0)}° in der Gegenrichtung. In der Mitte ist q(½) = ${quat(shortMid)}, die Drehung um 180° um z.`,
      'In der SLERP-Abbildung: Lage 0 um z = −120°, Lage 1 um x = 0° und um z = 120°, t = 0,5. Ohne den Schalter «kürzerer Weg» zeigt die Zeile φ den Wert 120° und der Körper steht bei t = 0,5 unverdreht; mit dem Schalter zeigt sie 60°, und der Körper ist um 180° gedreht.',
    ],
  },
};
