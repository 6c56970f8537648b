// The exercises of chapter 6 (src/gl/exercise.ts): the projection matrix (6.2) of an asymmetric
// frustum, a point's clip and normalised device coordinates, the smallest far that takes a body
// of the clipping figure whole (figure), the depth z_n halfway between near and far, a corner's
// window coordinates (6.3), the bound left of a stereo camera and the parallax of a far point
// (6.4, choice). Every expected value is computed with src/math and the chapter's modules.
import { checkChoice, checkMatrix, checkNumber, checkVector, type Exercise, type FigureState, show, stateNumber } from '../../gl';
import { centralProjection, Mat4, perspectiveDivide, stereoFrustumBounds, Vec3, Vec4, viewportTransform } from '../../math';
import { ndcDepth } from './depth';
import { classifyBox, SCENE } from './frustum';
import { parallax } from './stereo';

const rowsOf = (m: Mat4): number[][] => [0, 1, 2, 3].map((r) => [0, 1, 2, 3].map((c) => m.get(r, c)));
const xyz = (v: Vec3 | Vec4): number[] => [v.x, v.y, v.z];
const vec = (v: Vec3 | Vec4, decimals = 2): string => `(${show(v.x, decimals)}; ${show(v.y, decimals)}; ${show(v.z, decimals)})`;
const vec4 = (v: Vec4, decimals = 2): string => `(${show(v.x, decimals)}; ${show(v.y, decimals)}; ${show(v.z, decimals)}; ${show(v.w, decimals)})`;
/** The rows of m with entry (row, col) (0-based) replaced: a slip in one place of a formula. */
const withEntries = (m: Mat4, changes: readonly [number, number, number][]): number[][] => {
  const rows = rowsOf(m);
  for (const [r, c, v] of changes) rows[r]![c] = v;
  return rows;
};

// --- 6.1: the projection matrix (6.2) of an asymmetric frustum -----------------------------------
const PM = { l: -0.5, r: 1.5, b: -1, t: 1, n: 1, f: 9 } as const;
const pm = Mat4.perspective(PM.l, PM.r, PM.b, PM.t, PM.n, PM.f);

// --- 6.1: clip and normalised device coordinates of a point (the frustum of fig-perspektive-division)
const FR = { l: -1, r: 1, b: -0.75, t: 0.75, n: 2, f: 10 } as const;
const frP = Mat4.perspective(FR.l, FR.r, FR.b, FR.t, FR.n, FR.f);
const NDC_X = new Vec4(1, -0.6, -4, 1);
const ndcClip = frP.transform(NDC_X);
const ndc = perspectiveDivide(ndcClip);
const ndcOverZ = new Vec3(ndcClip.x / NDC_X.z, ndcClip.y / NDC_X.z, ndcClip.z / NDC_X.z);

// --- 6.1: the smallest far that takes the violet plate whole (the state of fig-frustum-clipping) --
const PLATTE = SCENE.find((b) => b.name === 'violette Platte')!;
const FAR_MIN = -PLATTE.min.z;          // the far plane must reach the plate's back face
const FAR_STEP = 0.1;                   // the far slider's step
const CLIP_INITIAL = { left: FR.l, right: FR.r, bottom: FR.b, top: FR.t, near: FR.n } as const;

// --- 6.1: depth halfway between near and far ----------------------------------------------------
const TIEFE = { n: 2, f: 18 } as const;
const tiefeZ = -(TIEFE.n + TIEFE.f) / 2;
const tiefe = ndcDepth(tiefeZ, TIEFE.n, TIEFE.f);
const tiefeA = (TIEFE.f + TIEFE.n) / (TIEFE.f - TIEFE.n);
const tiefeB = (2 * TIEFE.f * TIEFE.n) / (TIEFE.f - TIEFE.n);

// --- 6.3: window coordinates of a corner of the triangle in fig-viewport -----------------------
const VP = { x0: 100, y0: 50, width: 200, height: 160 } as const;
const VP_C = new Vec3(0, 0.8, 0);
const vpC = viewportTransform(VP_C, VP);
const xy = (p: { x: number; y: number }): number[] => [p.x, p.y];

// --- 6.4: the bound left of the right camera ---------------------------------------------------
const ST = { e: 0.5, d: 5, w: 4, n: 1 } as const;
const stRight = stereoFrustumBounds('right', ST.e, ST.d, ST.w, ST.n);
const stLeft = stereoFrustumBounds('left', ST.e, ST.d, ST.w, ST.n);
const stXA = -ST.w / 2 - ST.e;

// --- 6.4: the parallax of a point moving far behind the screen (fig-stereo's e and d) ----------
const PAR = { e: 0.4, d: 4, x: 0.6 } as const;
const parAt = (z: number) => parallax(new Vec3(PAR.x, 0, z), PAR.e, PAR.d);

/** The numbers the asides in text.html give (tests/unit/chapters/ch6-exercises.test.ts checks that they do). */
export const given = {
  pm: PM, frustum: FR, ndcX: NDC_X, plate: PLATTE, tiefe: TIEFE, viewport: VP, corner: VP_C, stereo: ST,
} as const;

export const exercises: Record<string, Exercise> = {
  // 6.1: the projection matrix (6.2) of an asymmetric frustum
  projektionsmatrix: {
    kind: 'matrix',
    label: 'P',
    rows: 4,
    cols: 4,
    figure: 'fig-frustum-clipping',
    check: (value) => checkMatrix(value, {
      accept: [rowsOf(pm)],
      decimals: 2,
      mistakes: [
        { value: rowsOf(Mat4.ortho(PM.l, PM.r, PM.b, PM.t, PM.n, PM.f)), hint: 'Das ist die Matrix der Normalprojektion für denselben Quader. Gesucht ist die Zentralprojektion: Ihre letzte Zeile (0, 0, −1, 0) macht w′ = −z.' },
        { value: withEntries(pm, [[0, 2, -pm.get(0, 2)]]), hint: 'Das Vorzeichen von (r + ℓ)/(r − ℓ) stimmt nicht: Mit ℓ = −0,5 und r = 1,5 ist r + ℓ positiv.' },
        { value: withEntries(pm, [[3, 2, 1]]), hint: 'In der letzten Zeile steht −1, nicht 1: w′ = −z, damit Punkte vor der Kamera (z < 0) ein positives w′ bekommen.' },
        { value: withEntries(pm, [[2, 2, pm.get(2, 3)], [2, 3, pm.get(2, 2)]]), hint: 'In der dritten Zeile sind die beiden Einträge vertauscht: −(f + n)/(f − n) multipliziert z, −2fn/(f − n) steht in der letzten Spalte.' },
        { value: withEntries(pm, [[0, 0, pm.get(0, 0) / 2], [1, 1, pm.get(1, 1) / 2]]), hint: 'Auf der Diagonalen steht 2n/(r − ℓ) und 2n/(t − b), nicht n/(r − ℓ) und n/(t − b).' },
      ],
      otherwise: 'Setzen Sie die sechs Zahlen in (6.2) ein und rechnen Sie die sechs Brüche einzeln aus; alle übrigen Einträge sind 0.',
    }),
    hints: [
      'Die Matrix (6.2) hat nur sechs Einträge, die nicht 0 sind: zwei in jeder der ersten beiden Zeilen, zwei in der dritten und die −1 in der vierten.',
      `Hier ist r − ℓ = ${show(PM.r - PM.l, 0)}, r + ℓ = ${show(PM.r + PM.l, 0)}, t − b = ${show(PM.t - PM.b, 0)}, t + b = ${show(PM.t + PM.b, 0)}, f − n = ${show(PM.f - PM.n, 0)} und f + n = ${show(PM.f + PM.n, 0)}.`,
      'Weil das Fenster nicht symmetrisch zur z-Achse liegt, ist (r + ℓ)/(r − ℓ) nicht 0: Die erste Zeile hat einen Eintrag in der dritten Spalte.',
    ],
    solution: () => [
      `2n/(r − ℓ) = ${show(2 * PM.n, 0)}/${show(PM.r - PM.l, 0)} = ${show(pm.get(0, 0))}, (r + ℓ)/(r − ℓ) = ${show(PM.r + PM.l, 0)}/${show(PM.r - PM.l, 0)} = ${show(pm.get(0, 2))}`,
      `2n/(t − b) = ${show(2 * PM.n, 0)}/${show(PM.t - PM.b, 0)} = ${show(pm.get(1, 1))}, (t + b)/(t − b) = ${show(pm.get(1, 2))}`,
      `−(f + n)/(f − n) = −${show(PM.f + PM.n, 0)}/${show(PM.f - PM.n, 0)} = ${show(pm.get(2, 2))}, −2fn/(f − n) = −${show(2 * PM.f * PM.n, 0)}/${show(PM.f - PM.n, 0)} = ${show(pm.get(2, 3))}`,
      { name: 'P', matrix: rowsOf(pm), decimals: 2 },
      `Probe: Die Ecke (r; t; −n) des Fensters geht nach der Division in ${vec(perspectiveDivide(pm.transform(new Vec4(PM.r, PM.t, -PM.n, 1))))} über, eine Ecke des Standardwürfels.`,
    ],
  },

  // 6.1: clip coordinates and normalised device coordinates of a point
  'ndc-punkt': {
    kind: 'vector',
    label: 'xₙ',
    components: ['xₙ', 'yₙ', 'zₙ'],
    figure: 'fig-perspektive-division',
    check: (value) => checkVector(value, {
      accept: [xyz(ndc)],
      decimals: 2,
      mistakes: [
        { value: xyz(ndcClip), hint: 'Das sind die Clip-Koordinaten x′, y′, z′. Es fehlt noch die perspektive Division durch w′.' },
        { value: xyz(ndcOverZ), hint: 'Sie haben durch z geteilt. Geteilt wird durch die vierte Clip-Koordinate w′ = −z.' },
        { value: xyz(centralProjection(new Vec3(NDC_X.x, NDC_X.y, NDC_X.z), FR.n)), hint: 'Das ist der Bildpunkt der Zentralprojektion (6.1) in der Bildebene z = −n. Die normierten Device-Koordinaten sind noch in den Standardwürfel gestreckt und verschoben: Rechnen Sie mit der vollständigen Matrix (6.2).' },
      ],
      otherwise: 'Rechnen Sie in zwei Schritten: zuerst P · x mit der Matrix (6.2) und dem homogenen Vektor (1; −0,6; −4; 1), dann die ersten drei Komponenten durch die vierte teilen.',
    }),
    hints: [
      'Zuerst die Clip-Koordinaten: (x′; y′; z′; w′) = P · x mit der Matrix (6.2) und x = (1; −0,6; −4; 1).',
      `Für dieses Frustum ist 2n/(r − ℓ) = ${show(frP.get(0, 0))}, 2n/(t − b) = ${show(frP.get(1, 1), 4)}, −(f + n)/(f − n) = ${show(frP.get(2, 2))} und −2fn/(f − n) = ${show(frP.get(2, 3))}; die übrigen Einträge der ersten beiden Zeilen sind 0.`,
      'Dann die perspektive Division: xₙ = x′/w′, yₙ = y′/w′, zₙ = z′/w′ mit w′ = −z.',
    ],
    solution: () => [
      `P · x = ${vec4(ndcClip)}: x′ = ${show(frP.get(0, 0))} · 1, y′ = ${show(frP.get(1, 1), 4)} · (−0,6), z′ = ${show(frP.get(2, 2))} · (−4) ${frP.get(2, 3) < 0 ? '−' : '+'} ${show(Math.abs(frP.get(2, 3)))}, w′ = −z = ${show(ndcClip.w)}`,
      `Division durch w′ = ${show(ndcClip.w)}: (xₙ; yₙ; zₙ) = ${vec(ndc)}`,
      `Alle drei liegen zwischen −1 und 1: Der Punkt liegt im Frustum (in den Clip-Koordinaten: −w′ ≤ x′, y′, z′ ≤ w′).`,
    ],
  },

  // 6.1: the smallest far that takes the violet plate whole (the state of fig-frustum-clipping)
  'platte-far': {
    kind: 'figure',
    figure: 'fig-frustum-clipping',
    check: (state: FigureState) => {
      const moved = Object.entries(CLIP_INITIAL).filter(([key, v]) => Math.abs(stateNumber(state, key) - v) > 1e-9).map(([key]) => key);
      if (moved.length > 0) {
        return { status: 'wrong', hint: `Ändern Sie nur far: ${moved.join(', ')} ${moved.length === 1 ? 'steht' : 'stehen'} nicht mehr auf dem Anfangswert (Zurücksetzen hilft).` };
      }
      const far = stateNumber(state, 'far');
      const P = Mat4.perspective(FR.l, FR.r, FR.b, FR.t, FR.n, far);
      const lage = classifyBox(P, PLATTE.min, PLATTE.max);
      if (lage !== 'innen') return { status: 'wrong', hint: 'Die violette Platte wird noch von der far-Ebene geschnitten: far muss bis zu ihrer hinteren Fläche reichen.' };
      if (far > FAR_MIN + FAR_STEP / 2) return { status: 'wrong', hint: 'Jetzt ist die Platte ganz im Sichtbereich, aber far geht noch kleiner. Gesucht ist der kleinste Wert.' };
      return { status: 'right', text: `far = ${show(far, 1)}: Die far-Ebene liegt genau auf der hinteren Fläche der Platte.` };
    },
    hints: [
      'Seitlich, oben und unten liegt die Platte schon im Frustum; sie ragt nur hinten über die far-Ebene hinaus.',
      'Die far-Ebene schneidet die z-Achse in (0, 0, −far). Sie muss mindestens so weit weg sein wie die hintere Fläche der Platte.',
    ],
    solution: () => [
      `Die violette Platte reicht in z von ${show(PLATTE.min.z, 1)} bis ${show(PLATTE.max.z, 1)}, in x von ${show(PLATTE.min.x, 1)} bis ${show(PLATTE.max.x, 1)}.`,
      `Mit far = ${show(FR.f, 0)} liegt die far-Ebene bei z = −${show(FR.f, 0)}, mitten in der Platte: Sie wird geschnitten.`,
      `Ganz im Sichtbereich ist sie, sobald die far-Ebene hinter ihrer hinteren Fläche liegt: far ≥ ${show(FAR_MIN, 1)}. Seitlich passt sie dann, denn in dieser Tiefe reicht das Frustum in x von ${show(FR.l * FAR_MIN / FR.n, 1)} bis ${show(FR.r * FAR_MIN / FR.n, 1)}.`,
      `Der kleinste Wert ist far = ${show(FAR_MIN, 1)}; die Anzeige unter dem Bild meldet dann «ganz im Sichtbereich».`,
    ],
  },

  // 6.1: the depth z_n halfway between near and far
  'tiefe-mitte': {
    kind: 'number',
    label: 'zₙ',
    figure: 'fig-tiefe',
    check: (value) => checkNumber(value, {
      exact: tiefe,
      decimals: 2,
      mistakes: [
        { value: 0, hint: 'Das wäre richtig, wenn zₙ linear von z abhinge. Wegen der Division durch w′ = −z ist es aber eine Funktion von 1/z.' },
        { value: tiefeA + tiefeB / -tiefeZ, hint: `Im Kamera-System liegt der Punkt bei negativem z: Vor der Kamera ist z < 0, hier z = ${show(tiefeZ, 0)}.` },
        { value: ndcDepth(-(TIEFE.f - TIEFE.n) / 2, TIEFE.n, TIEFE.f), hint: 'Die Mitte zwischen near und far liegt beim Abstand (n + f)/2, nicht (f − n)/2.' },
      ],
      otherwise: `Setzen Sie n = ${TIEFE.n}, f = ${TIEFE.f} und das z des Punktes in der Mitte in die Formel für zₙ ein.`,
    }),
    hints: [
      `Die Mitte zwischen near und far liegt im Abstand (n + f)/2 = ${show(-tiefeZ, 0)} vor der Kamera, also bei z = ${show(tiefeZ, 0)}.`,
      'zₙ = (f + n)/(f − n) + 2fn/(f − n) · 1/z.',
    ],
    solution: () => [
      `z = −(n + f)/2 = ${show(tiefeZ, 0)}`,
      `(f + n)/(f − n) = ${show(TIEFE.f + TIEFE.n, 0)}/${show(TIEFE.f - TIEFE.n, 0)} = ${show(tiefeA, 3)}, 2fn/(f − n) = ${show(2 * TIEFE.f * TIEFE.n, 0)}/${show(TIEFE.f - TIEFE.n, 0)} = ${show(tiefeB, 3)}`,
      `zₙ = ${show(tiefeA, 3)} + ${show(tiefeB, 3)} · 1/(${show(tiefeZ, 0)}) = ${show(tiefe, 2)}`,
      `Die erste Hälfte der Strecke von near bis far verbraucht also schon ${show(((tiefe + 1) / 2) * 100, 0)} % des Bereichs von zₙ; für die zweite Hälfte bleiben die Werte von ${show(tiefe, 1)} bis 1.`,
    ],
  },

  // 6.3: window coordinates of a corner of the triangle
  'viewport-ecke': {
    kind: 'vector',
    label: '(x_w; y_w)',
    components: ['x_w', 'y_w'],
    figure: 'fig-viewport',
    check: (value) => checkVector(value, {
      accept: [xy(vpC)],
      decimals: 0,
      mistakes: [
        { value: [vpC.x - VP.width / 2, vpC.y - VP.height / 2], hint: 'Es fehlt das +1: Die Ecke xₙ = yₙ = −1 des Würfels soll nach (x₀, y₀) kommen, also x_w = x₀ + w/2 · (xₙ + 1).' },
        { value: xy(viewportTransform(VP_C, { ...VP, x0: 0, y0: 0 })), hint: 'Es fehlt die linke untere Ecke (x₀, y₀) des Viewports: Die Window-Koordinaten werden von der Ecke des Fensters aus gezählt.' },
        { value: xy(viewportTransform(VP_C, { ...VP, width: 2 * VP.width, height: 2 * VP.height })), hint: 'Die Faktoren sind w/2 und h/2, nicht w und h: Die normierten Koordinaten laufen von −1 bis 1, über die Länge 2.' },
        { value: xy(viewportTransform(VP_C, { ...VP, width: VP.height, height: VP.width })), hint: 'Breite und Höhe sind vertauscht: x_w gehört zur Breite w, y_w zur Höhe h.' },
      ],
      otherwise: 'Setzen Sie in x_w = x₀ + w/2 · (xₙ + 1) und y_w = y₀ + h/2 · (yₙ + 1) ein.',
    }),
    hints: [
      'Die Viewport-Transformation bildet [−1, 1] auf [x₀, x₀ + w] und [y₀, y₀ + h] ab.',
      'x_w = x₀ + w/2 · (xₙ + 1), y_w = y₀ + h/2 · (yₙ + 1).',
    ],
    solution: () => [
      `x_w = ${VP.x0} + ${show(VP.width / 2, 0)} · (${show(VP_C.x, 1)} + 1) = ${show(vpC.x, 0)}`,
      `y_w = ${VP.y0} + ${show(VP.height / 2, 0)} · (${show(VP_C.y, 1)} + 1) = ${show(vpC.y, 0)}`,
      `Die Ecke C liegt also im Pixel (${show(vpC.x, 0)}; ${show(vpC.y, 0)}) des Fensters, von seiner linken unteren Ecke aus gezählt.`,
    ],
  },

  // 6.4: the bound left of the right camera of a stereo pair
  'stereo-left': {
    kind: 'number',
    label: 'left',
    figure: 'fig-stereo',
    check: (value) => checkNumber(value, {
      exact: stRight.left,
      decimals: 2,
      mistakes: [
        { value: stLeft.left, hint: 'Das ist left der linken Kamera. Für die rechte Kamera liegt die Leinwand um e nach links verschoben: x_A = −w/2 − e.' },
        { value: stRight.right, hint: 'Das ist right, die rechte Grenze. Gesucht ist left, die Grenze zum linken Rand A der Leinwand.' },
        { value: stXA, hint: 'Das ist x_A, der Rand der Leinwand im Abstand d. left liegt in der near-Ebene: Nach dem Strahlensatz kommt noch der Faktor n/d dazu.' },
        { value: (ST.n / ST.d) * (-ST.w - ST.e), hint: 'Der Rand A liegt eine halbe Leinwandbreite links der Mitte, bei −w/2, nicht bei −w.' },
      ],
      otherwise: 'Bestimmen Sie zuerst x_A im System der rechten Kamera und rechnen Sie es mit dem Strahlensatz auf die near-Ebene um.',
    }),
    hints: [
      'Im System der rechten Kamera, die bei x = +e steht, liegt der linke Rand A der Leinwand bei x_A = −w/2 − e.',
      'left ist die x-Koordinate des Punktes, in dem der Strahl zu A die near-Ebene trifft: left = (n/d) · x_A.',
    ],
    solution: () => [
      `x_A = −w/2 − e = −${show(ST.w / 2, 0)} − ${show(ST.e, 1)} = ${show(stXA, 1)}`,
      `left = (n/d) · x_A = (${show(ST.n, 0)}/${show(ST.d, 0)}) · (${show(stXA, 1)}) = ${show(stRight.left, 2)}`,
      `Zum Vergleich right = (n/d) · (w/2 − e) = ${show(stRight.right, 2)}: Die Pyramide ist asymmetrisch, sie reicht nach links weiter als nach rechts.`,
    ],
  },

  // 6.4: the parallax of a point far behind the screen (prediction)
  'parallaxe-ferne': {
    kind: 'choice',
    figure: 'fig-stereo',
    options: [
      { value: 'unbegrenzt', label: 'Δx wächst ohne Grenze: Je weiter weg, desto grösser die Parallaxe.' },
      { value: 'grenze', label: 'Δx wächst, bleibt aber kleiner als der Kameraabstand 2e und nähert sich ihm.' },
      { value: 'null', label: 'Δx nimmt wieder ab und geht gegen 0, weil ferne Punkte für beide Augen gleich aussehen.' },
      { value: 'negativ', label: 'Δx wechselt irgendwann das Vorzeichen.' },
    ],
    check: (value) => checkChoice(value, 'grenze', {
      grenze: `Die Strahlen der beiden Kameras zu einem sehr fernen Punkt werden fast parallel und treffen die Leinwand im Abstand 2e = ${show(2 * PAR.e, 1)}.`,
      unbegrenzt: 'Die beiden Strahlen zu P werden mit wachsendem Abstand fast parallel; weiter als die Kameras voneinander entfernt sind, können ihre Durchstosspunkte auf der Leinwand nicht auseinanderliegen.',
      null: 'Gleich aussehen würden ferne Punkte nur, wenn beide Strahlen sich auf der Leinwand träfen. Fast parallele Strahlen treffen sie aber fast im Abstand der Kameras.',
      negativ: 'Ein Vorzeichenwechsel gehört zur Leinwand selbst: Nur wer vor die Leinwand rückt, bekommt Δx < 0. Hinter der Leinwand bleibt Δx positiv.',
    }),
    hints: [
      'Denken Sie an die beiden Strahlen von den Kameras zu P: Wie liegen sie zueinander, wenn P sehr weit weg ist?',
      'Mit dem Strahlensatz: Die rechte Kamera bei x = e sieht P auf der Leinwand bei e + (x − e) · d/(−z), die linke bei −e + (x + e) · d/(−z).',
    ],
    solution: () => [
      'Aus dem Strahlensatz: x_P′ = e + (x − e) · d/(−z) und x_P″ = −e + (x + e) · d/(−z), also Δx = 2e · (1 − d/(−z)).',
      `Δx hängt nicht von x ab. Für −z → ∞ geht d/(−z) → 0 und Δx → 2e, von unten: Mit e = ${show(PAR.e, 1)} und d = ${show(PAR.d, 0)} ist`,
      ...[-7, -12, -100, -1000].map((z) => `  z = ${show(z, 0)}: Δx = ${show(parAt(z).dx, 3)}`),
      `Die Grenze ist 2e = ${show(2 * PAR.e, 1)}, der Abstand der Kameras. In der Abbildung: Ziehen Sie P nach hinten (P: z bis −12); die Anzeige der Parallaxe wächst, bleibt aber unter ${show(2 * PAR.e, 1)}.`,
    ],
  },
};
