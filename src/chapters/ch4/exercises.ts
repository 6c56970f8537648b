// The exercises of chapter 4 (src/gl/exercise.ts): the matrix b bᵀ of the projection onto a
// direction with its check (4.2, example 4); the order of a composition (4.3); the angle of a
// rotation matrix from its trace (4.12); Euler angles for the quarter turn about the x-axis in the
// figure of 4.7; y = A x in homogeneous coordinates with its check (4.8, 4.16) and what a
// translation does to a normal (w = 0). Every expected value is computed with src/math and the
// chapter's modules.
import { checkChoice, checkMatrix, checkNumber, checkVector, type Exercise, type FigureState, formatShort, show, type SolutionLine, stateNumber, type Verdict } from '../../gl';
import { azimuthElevation, crossProductMatrix, eulerYZY, Mat3, Mat4, MatrixMN, projectionMatrix, Vec3, Vec4 } from '../../math';
import { reflection, rotation } from './maps2d';
import { angleFromTrace } from './rodrigues';

const { multiply } = MatrixMN;
type Rows = number[][];

/** The numbers the tasks give (the text prints them; tests/unit/chapters/ch4-exercises.test.ts compares). */
export const given = {
  /** The direction of the line to project onto (not a unit vector). */
  w: [2, -1, 2],
  /** A vector perpendicular to w, for the check B v = 0. */
  wPerp: [1, 2, 0],
  /** First the rotation by this angle, then the reflection in the x-axis (4.3). */
  turnDeg: 90,
  /** A rotation matrix whose angle is asked for (4.12). */
  R: [[0, 0, 1], [1, 0, 0], [0, 1, 0]],
  /** The quarter turn about the x-axis that the Euler angles must produce (4.7). */
  eulerTargetDeg: 90,
  /** The affine map y = A0 x + v (A0 the matrix of 4.2) and the point it maps (4.8). */
  A0: [[2, 4, 3], [-1, 3, 2], [4, -2, 1]],
  v: [-1, 2, -4],
  x: [2, -1, 1],
  /** The translation and the normal of the figure of 4.8 (w = 0) and its point (w = 1). */
  translation: [1.2, 0.8, -0.5],
  normal: [0, 0.8, 0.6],
  point: [-0.8, 0.4, 0.4],
};

const vec3 = (a: readonly number[]): Vec3 => new Vec3(a[0]!, a[1]!, a[2]!);
const mat3 = (rows: readonly (readonly number[])[]): Mat3 => Mat3.fromRows(...rows.flat());
const rows3 = (m: Mat3): Rows => [0, 1, 2].map((i) => [0, 1, 2].map((j) => m.get(i, j)));
const rows4 = (m: Mat4): Rows => [0, 1, 2, 3].map((i) => [0, 1, 2, 3].map((j) => m.get(i, j)));
const arr3 = (v: Vec3): number[] => [v.x, v.y, v.z];
const arr4 = (v: Vec4): number[] => [v.x, v.y, v.z, v.w];
/** At most 4 decimals, trailing zeros dropped: 2, −0,5, 0,6667. */
const short = formatShort;   // at most n decimals, trailing zeros dropped
/** A sum of products as written by hand: '2 · 2 + 4 · (−1) − 1 · 1'. */
function products(pairs: readonly (readonly [number, number])[]): string {
  const factor = (x: number) => (x < 0 ? `(${short(x)})` : short(x));
  return pairs.map(([c, x], k) => {
    const term = `${short(Math.abs(c))} · ${factor(x)}`;
    return k === 0 ? (c < 0 ? `−${term}` : term) : `${c < 0 ? ' − ' : ' + '}${term}`;
  }).join('');
}
const list = (a: readonly number[], decimals = 4): string => `(${a.map((x) => short(x, decimals)).join('; ')})`;
const angleBetween = (R: Mat3, S: Mat3): number => angleFromTrace(R.transpose().postMultiply(S));   // the angle of Rᵀ S

// ---------------------------------------------------------------- 4.2 projection onto w

const w = vec3(given.w);
const b = w.normalize();
const B = rows3(projectionMatrix(w));
const outer = (u: Vec3): Rows => multiply([[u.x], [u.y], [u.z]], [[u.x, u.y, u.z]]);
const wwT = outer(w);
const wPerp = vec3(given.wPerp);
const dir = azimuthElevation(w);

// ---------------------------------------------------------------- 4.3 first R, then S

const Rq = rotation(given.turnDeg);
const Sx = reflection(0);
const SR = multiply(Sx, Rq);
const RS = multiply(Rq, Sx);

// ---------------------------------------------------------------- 4.5 angle from the trace

const Rcyc = mat3(given.R);
const spur = Rcyc.trace();
const phiSpur = angleFromTrace(Rcyc);
const acosDeg = (c: number) => (Math.acos(Math.max(-1, Math.min(1, c))) * 180) / Math.PI;
const axisCyc = new Vec3(1, 1, 1);
const axisDir = azimuthElevation(axisCyc);

// ---------------------------------------------------------------- 4.7 Euler angles for R1(90°)

const eulerTarget = Mat3.rotateX(given.eulerTargetDeg);
const eulerWrongWay = Mat3.rotateX(-given.eulerTargetDeg);
const EULER_STEP_DEG = 1;   // the step of the figure's angle sliders
const eulerSolution = { alpha: -90, beta: 90, gamma: 90 };
const eulerOther = { alpha: 90, beta: -90, gamma: -90 };

// ---------------------------------------------------------------- 4.8 affine map in homogeneous coordinates

const A0 = mat3(given.A0);
const v = vec3(given.v);
const xp = vec3(given.x);
const Aaff = Mat4.affine(A0, v);
const y = Aaff.transform(Vec4.point(xp));
// A common slip: v written into the last row instead of the last column.
const lastRowV = Mat4.fromRows(
  A0.get(0, 0), A0.get(0, 1), A0.get(0, 2), 0,
  A0.get(1, 0), A0.get(1, 1), A0.get(1, 2), 0,
  A0.get(2, 0), A0.get(2, 1), A0.get(2, 2), 0,
  v.x, v.y, v.z, 1,
);

// ---------------------------------------------------------------- 4.8 a translation and a normal

const T = Mat4.translate(vec3(given.translation));
const nImage = T.transform(Vec4.direction(vec3(given.normal)));
const pImage = T.transform(Vec4.point(vec3(given.point)));

export const exercises: Record<string, Exercise> = {
  // 4.2, example 4: B = b bᵀ for the unit vector b of a direction w, and the check
  projektionsmatrix: {
    kind: 'matrix',
    label: 'B',
    rows: 3,
    cols: 3,
    figure: 'fig-kreuz-projektion',
    check: (value) => checkMatrix(value, {
      accept: [B],
      decimals: 2,
      mistakes: [
        { value: wwT, hint: `Das ist w · wᵀ. Die Formel B = b · bᵀ gilt nur für einen Einheitsvektor b; w hat die Länge ${short(w.length())}.` },
        { value: MatrixMN.multiplyScalar(wwT, 1 / w.length()), hint: `Sie haben durch |w| = ${short(w.length())} geteilt. Aber b und bᵀ enthalten je den Faktor 1/|w|, zusammen also 1/|w|².` },
        { value: rows3(Mat3.identity().subtract(projectionMatrix(w))), hint: 'Das ist I − b · bᵀ, die Projektion auf die Ebene senkrecht zu b (der Teil x − (x · b) b). Gesucht ist die Projektion auf die Gerade.' },
        { value: rows3(crossProductMatrix(b)), hint: 'Das ist die Matrix des Vektorprodukts b × x (4.6). Die Projektion (x · b) b hat die Matrix b · bᵀ.' },
      ],
      otherwise: 'Normieren Sie zuerst w zum Einheitsvektor b und bilden Sie dann die Matrix mit den Elementen bᵢ · bⱼ.',
    }),
    hints: [
      'Die Formel B = b · bᵀ verlangt einen Einheitsvektor b. Teilen Sie w durch seine Länge.',
      `|w| = ${short(w.length())}, also b = w / ${short(w.length())}. Das Element in Zeile i und Spalte j von B ist bᵢ · bⱼ.`,
      `Alle Elemente haben den Nenner |w|² = ${short(w.dot(w))}; Brüche wie 4/9 dürfen Sie so eintippen.`,
    ],
    solution: () => {
      const Bm = projectionMatrix(w);
      return [
        `|w| = √(${given.w.map((c) => (c < 0 ? `(${short(c)})²` : `${short(c)}²`)).join(' + ')}) = ${short(w.length())}, b = w / ${short(w.length())} = ${list(arr3(b))}`,
        `B = b · bᵀ = w · wᵀ / ${short(w.dot(w))}, mit den Elementen bᵢ · bⱼ:`,
        { name: 'B', matrix: B, decimals: 4 },
        `Probe: B · w = ${list(arr3(Bm.transform(w)))} = w, denn w liegt auf der Geraden. Für v = ${list(given.wPerp)} senkrecht zu w (w · v = ${short(w.dot(wPerp))}) ist B · v = ${list(arr3(Bm.transform(wPerp)))}.`,
        'Zweimal projizieren ändert nichts mehr: B · B = B.',
        { name: 'B · B', matrix: rows3(Bm.postMultiply(Bm)), decimals: 4 },
        `In der Abbildung zum Vektorprodukt und zur Projektion: «Projektion» wählen, a: Azimut ${short(dir.azimuth, 0)}° und a: Elevation ${short(dir.elevation, 2)}° einstellen (die Richtung von w); die Matrix A der Anzeige ist dann B.`,
      ];
    },
  },

  // 4.3: first R(90°), then the reflection in the x-axis: S · R (4.7)
  'zusammensetzung-reihenfolge': {
    kind: 'matrix',
    label: 'C',
    rows: 2,
    cols: 2,
    check: (value) => checkMatrix(value, {
      accept: [SR],
      decimals: 2,
      mistakes: [
        { value: RS, hint: 'Das ist R · S: erst die Spiegelung, dann die Drehung. Bei „erst R, dann S“ steht die erste Abbildung rechts (4.7).' },
        { value: Rq, hint: 'Das ist nur die Drehung R. Danach wird noch gespiegelt.' },
        { value: Sx, hint: 'Das ist nur die Spiegelung S. Vorher wird noch gedreht.' },
      ],
      otherwise: 'Stellen Sie R und S auf und multiplizieren Sie in der Reihenfolge von (4.7), oder verfolgen Sie die Bilder von e₁ und e₂.',
    }),
    hints: [
      'Nach (4.7) hat „erst A, dann B“ die Matrix B · A: Die zuerst ausgeführte Abbildung steht rechts.',
      `R(${given.turnDeg}°) hat die Spalten (cos φ, sin φ) und (−sin φ, cos φ); die Spiegelung an der x₁-Achse ist S = diag(1, −1).`,
      'Kontrolle mit den Basisvektoren: Die erste Spalte von C ist das Bild von e₁, erst gedreht, dann gespiegelt.',
    ],
    solution: () => {
      const e1 = [Rq[0]![0]!, Rq[1]![0]!], e2 = [Rq[0]![1]!, Rq[1]![1]!];
      return [
        { name: `R(${given.turnDeg}°)`, matrix: Rq, decimals: 0 },
        { name: 'S', matrix: Sx, decimals: 0 },
        'Erst R, dann S hat nach (4.7) die Matrix C = S · R:',
        { name: 'C = S · R', matrix: SR, decimals: 0 },
        `Kontrolle: R bringt e₁ nach ${list(e1, 0)}, S spiegelt das nach ${list([SR[0]![0]!, SR[1]![0]!], 0)}, die erste Spalte von C. Ebenso geht e₂ über R · e₂ = ${list(e2, 0)} nach ${list([SR[0]![1]!, SR[1]![1]!], 0)}, die zweite Spalte.`,
        'C ist die Spiegelung an der Geraden x₂ = −x₁. In der anderen Reihenfolge ergäbe sich R · S, die Spiegelung an der Geraden x₂ = x₁:',
        { name: 'R · S', matrix: RS, decimals: 0 },
      ];
    },
  },

  // 4.5, remark 1: the rotation angle from the trace, Spur(R) = 1 + 2 cos φ (4.12)
  'spur-drehwinkel': {
    kind: 'number',
    label: 'φ',
    unit: '°',
    figure: 'fig-rodrigues',
    check: (value) => checkNumber(value, {
      exact: phiSpur,
      decimals: 1,
      angle: 'deg',
      mistakes: [
        { value: acosDeg(spur / 2), hint: 'Nach (4.12) ist Spur(R) = 1 + 2 cos φ: Ziehen Sie zuerst die 1 ab, dann ist cos φ = (Spur − 1) / 2.' },
        { value: acosDeg(spur - 1), hint: 'Nach (4.12) ist 2 cos φ = Spur − 1; teilen Sie noch durch 2.' },
        { value: acosDeg((spur + 1) / 2), hint: 'Vorzeichen: Aus Spur = 1 + 2 cos φ folgt cos φ = (Spur − 1) / 2, hier negativ.' },
        { value: 360 - phiSpur, hint: `Auch das ist eine Lösung von cos φ = ${short((spur - 1) / 2)}, aber gefragt ist der Winkel zwischen 0° und 180°. Eine Drehung um ${short(360 - phiSpur, 0)}° um a ist dieselbe wie eine um ${short(phiSpur, 0)}° um −a.` },
      ],
      otherwise: 'Bilden Sie die Spur (die Summe der Diagonalelemente) und lösen Sie (4.12) nach cos φ auf.',
    }),
    hints: [
      'Die Spur ist die Summe der Diagonalelemente: Spur(R) = r₁₁ + r₂₂ + r₃₃.',
      'Nach (4.12) ist Spur(R) = 1 + 2 cos φ, also cos φ = (Spur(R) − 1) / 2.',
    ],
    solution: () => [
      `Spur(R) = ${given.R.map((r, i) => short(r[i]!)).join(' + ')} = ${short(spur)}`,
      `cos φ = (Spur(R) − 1) / 2 = (${short(spur)} − 1) / 2 = ${short((spur - 1) / 2)}, also φ = ${short(phiSpur, 1)}°.`,
      `Probe: R bringt e₁ nach e₂, e₂ nach e₃ und e₃ nach e₁ (die Spalten) und lässt die Achse (1; 1; 1) fest: R · (1; 1; 1) = ${list(arr3(Rcyc.transform(axisCyc)))}. Drei solche Drehungen ergeben die Identität, und 3 · ${short(phiSpur, 0)}° = 360°.`,
      `In der Abbildung zur Formel von Rodrigues: Achse mit Azimut ${short(axisDir.azimuth, 0)}° und Elevation ${short(axisDir.elevation, 2)}° (die Richtung von (1; 1; 1)) und Drehwinkel φ = ${short(phiSpur, 0)}° einstellen; die Matrix R(φ, a) der Anzeige ist dann R.`,
    ],
  },

  // 4.7: Euler angles for the quarter turn about the x-axis, set in the figure
  'euler-x-achse': {
    kind: 'figure',
    figure: 'fig-euler',
    check: (state: FigureState): Verdict => {
      const R = eulerYZY(stateNumber(state, 'alpha-y-achse'), stateNumber(state, 'beta-z-achse'), stateNumber(state, 'gamma-y-achse'));
      const off = angleBetween(eulerTarget, R);
      if (off <= EULER_STEP_DEG) return { status: 'right' };
      if (angleBetween(eulerWrongWay, R) <= EULER_STEP_DEG) {
        return { status: 'wrong', hint: 'Ihre Winkel drehen um die x-Achse, aber im falschen Sinn: y\' zeigt nach −z. Nach der Rechte-Hand-Regel (Daumen in Richtung x) geht y bei +90° nach z.' };
      }
      const x1 = R.column(0);
      if (x1.subtract(new Vec3(1, 0, 0)).length() <= 2 * Math.sin((EULER_STEP_DEG * Math.PI) / 360)) {
        return { status: 'wrong', hint: `Die x-Achse bleibt schon fest, aber y' zeigt nach ${list(arr3(R.column(1)), 2)} statt nach z = (0; 0; 1).` };
      }
      return { status: 'wrong', hint: `Ihre Drehung bringt die x-Achse nach ${list(arr3(x1), 2)}; sie soll fest bleiben. Die Winkel weichen noch um ${short(off, 0)}° von der gesuchten Drehung ab.` };
    },
    hints: [
      'Die Euler\'schen Winkel drehen nur um y und z. Drehen Sie mit α die x-Achse auf die z-Achse, dann mit β um die z-Achse, und mit γ alles zurück.',
      `R₂(${short(eulerSolution.alpha)}°) bringt e₁ nach ${list(arr3(Mat3.rotateY(eulerSolution.alpha).transform(new Vec3(1, 0, 0))), 0)}, also auf die z-Achse. Welches γ bringt e₃ danach wieder auf die x-Achse?`,
      'Achten Sie auf den Drehsinn von β: Es dreht um die z-Achse, auf der nach dem ersten Schritt die x-Achse liegt. Zeigt sie dort nach +z oder nach −z? Die Rechte-Hand-Regel sagt, in welche Richtung y\' dann geht.',
    ],
    solution: (): SolutionLine[] => {
      const { alpha, beta, gamma } = eulerSolution;
      const Rsol = eulerYZY(alpha, beta, gamma);
      const e1 = new Vec3(1, 0, 0), e3 = new Vec3(0, 0, 1);
      return [
        `α = ${short(alpha)}°: R₂(${short(alpha)}°) bringt e₁ nach ${list(arr3(Mat3.rotateY(alpha).transform(e1)), 0)}, die x-Achse auf die z-Achse.`,
        `β = ${short(beta)}°: die Vierteldrehung um die z-Achse, also um die Stelle, an der jetzt die ursprüngliche x-Achse liegt.`,
        `γ = ${short(gamma)}°: R₂(${short(gamma)}°) bringt e₃ nach ${list(arr3(Mat3.rotateY(gamma).transform(e3)), 0)}, die z-Achse mit allem zurück auf die x-Achse.`,
        `Zusammen R₂(${short(gamma)}°) · R₃(${short(beta)}°) · R₂(${short(alpha)}°) = R₁(${given.eulerTargetDeg}°), die Drehung um die x-Achse: x' bleibt, y' zeigt nach z, z' nach −y.`,
        { name: `R₂(${short(gamma)}°)·R₃(${short(beta)}°)·R₂(${short(alpha)}°)`, matrix: rows3(Rsol), decimals: 0 },
        `Ebenso richtig ist α = ${short(eulerOther.alpha)}°, β = ${short(eulerOther.beta)}°, γ = ${short(eulerOther.gamma)}°: Dann liegt die x-Achse bei der Drehung mit β auf der negativen z-Achse, und β dreht im Gegensinn.`,
      ];
    },
  },

  // 4.8: y = A x in homogeneous coordinates (4.16) and the check y = A0 x + v (4.15)
  'affin-homogen': {
    kind: 'vector',
    label: 'y',
    components: ['y₁', 'y₂', 'y₃', 'y₄'],
    figure: 'fig-affin',
    check: (value) => checkVector(value, {
      accept: [arr4(y)],
      decimals: 2,
      mistakes: [
        { value: arr4(Aaff.transform(Vec4.direction(xp))), hint: 'Ein Punkt hat die homogene Koordinate 1, nicht 0. Mit 0 fällt die Translation weg, und auch y₄ muss 1 sein.' },
        { value: arr4(Vec4.point(A0.transform(xp))), hint: 'Die Translation fehlt: Die vierte Spalte von A ist v, und sie wird mit der homogenen Koordinate 1 des Punktes multipliziert.' },
        { value: arr4(Vec4.point(A0.transform(xp.add(v)))), hint: 'Sie haben zuerst verschoben und dann A₀ angewandt. Nach (4.14) kommt erst die lineare Abbildung, dann die Translation.' },
        { value: arr4(lastRowV.transform(Vec4.point(xp))), hint: 'v gehört in die vierte Spalte von A; die vierte Zeile ist (0, 0, 0, 1).' },
        { value: arr4(Aaff.transpose().transform(Vec4.point(xp))), hint: 'Zeilen und Spalten von A sind vertauscht: Jede Komponente von y ist eine Zeile von A mal x.' },
      ],
      otherwise: 'Ergänzen Sie den Punkt um die homogene Koordinate 1, stellen Sie A aus A₀ und v wie in (4.15) zusammen und rechnen Sie y = A · x Zeile für Zeile.',
    }),
    hints: [
      'Homogene Koordinaten des Punktes: x = (x₁, x₂, x₃, 1). Die Matrix A hat A₀ links oben, v als vierte Spalte und (0, 0, 0, 1) als vierte Zeile.',
      'Jede Komponente von y ist eine Zeile von A mal x: y₁ = a₁₁x₁ + a₁₂x₂ + a₁₃x₃ + v₁ · 1.',
      'Probe: Die ersten drei Komponenten sind A₀ · x + v (4.15), die vierte ist 1.',
    ],
    solution: (): SolutionLine[] => {
      const A0x = A0.transform(xp);
      return [
        { name: 'A', matrix: rows4(Aaff), decimals: 0 },
        `x = ${list([...given.x, 1])} (homogen)`,
        ...[0, 1, 2, 3].map((i) => `y${'₁₂₃₄'[i]} = ${products([0, 1, 2, 3].map((j) => [Aaff.get(i, j), [...given.x, 1][j]!]))} = ${short(arr4(y)[i]!)}`),
        `Also y = ${list(arr4(y))}: der Punkt (${arr3(new Vec3(y.x, y.y, y.z)).map((c) => short(c)).join('; ')}).`,
        `Probe mit (4.15): A₀ · x = ${list(arr3(A0x))}, dazu v = ${list(given.v)}, ergibt ${list(arr3(A0x.add(v)))}.`,
      ];
    },
  },

  // 4.8, remark: a translation applied to a normal stored with w = 0
  'normale-translation': {
    kind: 'choice',
    figure: 'fig-affin',
    options: [
      { value: 'verschoben', label: 'Die Normale wird wie ein Punkt um v verschoben.' },
      { value: 'unveraendert', label: 'Die Normale bleibt, wie sie ist.' },
      { value: 'punkt', label: 'Die Normale bekommt die homogene Koordinate 1 und wird zu einem Punkt.' },
      { value: 'null', label: 'Die Normale wird zum Nullvektor.' },
    ],
    check: (value) => checkChoice(value, 'unveraendert', {
      verschoben: 'Die Verschiebung steht in der vierten Spalte von T(v), und diese wird mit der vierten Komponente des Vektors multipliziert. Welche ist das bei einer Normalen?',
      unveraendert: 'Die vierte Spalte von T(v) wird mit w = 0 multipliziert; übrig bleibt I · n = n.',
      punkt: 'Die vierte Zeile von T(v) ist (0, 0, 0, 1); sie ergibt mit (n₁, n₂, n₃, 0) wieder 0.',
      null: 'Der linke obere Teil von T(v) ist die Einheitsmatrix, und die lässt n stehen.',
    }),
    hints: [
      'Schreiben Sie T(v) · (n₁, n₂, n₃, 0) Zeile für Zeile aus: Womit wird v₁ multipliziert?',
      'Die Bemerkung zu (4.16): A · (n, 0) = (A₀ · n, 0). Was ist A₀ bei einer Translation?',
    ],
    solution: () => [
      `Mit v = ${list(given.translation)} und der Normalen n = ${list([...given.normal, 0])}:`,
      `T(v) · n = ${list(arr4(nImage))}: Die Verschiebung v in der vierten Spalte wird mit der homogenen Koordinate 0 multipliziert, und der lineare Teil ist I. Die Normale bleibt unverändert.`,
      `Ein Punkt dagegen, p = ${list([...given.point, 1])}, wird verschoben: T(v) · p = ${list(arr4(pImage))}.`,
      'In der Abbildung zu den affinen Abbildungen (Beispiel «Translation von Punkt und Normale»): Ändern Sie v₁, v₂, v₃. Der weisse Punkt wandert um v, der gelbe Pfeil der Normalen wird mit ihm mitgezeichnet, behält aber Richtung und Länge; die Anzeige zeigt A · (n, 0) unverändert.',
      'Deshalb speichert man Normalen mit w = 0: Sie sind Richtungen, keine Orte.',
    ],
  },
};
