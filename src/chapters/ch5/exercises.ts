// The exercises of chapter 5 (src/gl/exercise.ts): the coordinates of a point in an Ortsbasis (5.2),
// the Astra task for Genf (5.2, example 3: azimuth and elevation) and the northern limit of its
// visibility (figure), the same final pose by absolute and by relative steps (5.3, figure), a
// View-Matrix by the LookAt principle (5.4.1) and an absolute yaw of an aeroplane standing on its
// tail (5.4.2, choice). Every expected value is computed with src/math and the chapter's modules.
import { checkChoice, checkMatrix, checkNumber, checkVector, type Exercise, type FigureState, show, stateNumber } from '../../gl';
import { Mat4, toDegrees, toRadians, Vec3 } from '../../math';
import { lookAtSatellite, ortsMatrix, R_EARTH, satellitePosition } from './erde';
import { compose, formatStep, formatSteps, parseStep, parseSteps, productLabel, type Step } from './motions';

/** Astra's distance from the centre of the Earth (notes: h = 35680 km, r = 42050 km). */
const R_ASTRA = 42050;
const H_ASTRA = 35680;

const rowsOf = (m: Mat4): number[][] => [0, 1, 2, 3].map((r) => [0, 1, 2, 3].map((c) => m.get(r, c)));
/** The rows for a table in a solution, with rounding noise such as cos 90° = 6·10⁻¹⁷ taken off. */
const shownRows = (m: Mat4): number[][] => rowsOf(m).map((row) => row.map((x) => Math.round(x * 1e9) / 1e9 + 0));
const xyz = (v: Vec3): number[] => [v.x, v.y, v.z];
const vec = (v: Vec3, decimals = 2): string => `(${show(v.x, decimals)}; ${show(v.y, decimals)}; ${show(v.z, decimals)})`;

// --- 5.2: a point in an Ortsbasis, x' = M⁻¹ · x (5.1) ---------------------------------------------
const ORT_A = new Vec3(2, 0, 1);
const ORT_PSI = 90;
const ORT_P = new Vec3(3, 2, 0);
const ortM = Mat4.translate(ORT_A).postMultiply(Mat4.rotateY(ORT_PSI));
const ortX = ortM.inverse().transform(ORT_P);

// --- 5.2: Astra seen from Genf ------------------------------------------------------------------
const GENF = { alpha: 6.14, beta: 46.2 } as const;
const ZUERICH = { alpha: 8.55, beta: 47.38 } as const;
const ALPHA_A = 19.2;
const astra = satellitePosition(ALPHA_A, R_ASTRA);
const genfM = ortsMatrix(GENF.alpha, GENF.beta);
const genf = lookAtSatellite(genfM, astra);
const zuerich = lookAtSatellite(ortsMatrix(ZUERICH.alpha, ZUERICH.beta), astra);
// The typical slips, each computed the way it is made.
const swappedSinCos = lookAtSatellite(genfM, new Vec3(R_ASTRA * Math.cos(toRadians(ALPHA_A)), 0, R_ASTRA * Math.sin(toRadians(ALPHA_A))));
const heightForDistance = lookAtSatellite(genfM, satellitePosition(ALPHA_A, H_ASTRA));
const withoutT = lookAtSatellite(Mat4.rotateY(GENF.alpha).postMultiply(Mat4.rotateX(90 - GENF.beta)), astra);
const r1ByBeta = lookAtSatellite(Mat4.rotateY(GENF.alpha).postMultiply(Mat4.rotateX(GENF.beta)).postMultiply(Mat4.translate(0, R_EARTH, 0)), astra);
const alphaNegated = lookAtSatellite(ortsMatrix(-GENF.alpha, GENF.beta), astra);

const astraHints = [
  'Gehen Sie vor wie im Beispiel Zürich: Die Lage-Matrix des lokalen Systems ist M = R₂(α) · R₁(90° − β) · T mit der Translation T um r_E = 6370 km längs der y-Achse.',
  `Die absoluten Koordinaten des Satelliten sind x = r sin α_A, y = 0, z = r cos α_A mit r = ${R_ASTRA} km, dem Abstand vom Erdmittelpunkt. Ins lokale System kommen sie mit x′ = M⁻¹ · x = T⁻¹ · R₁⁻¹ · R₂⁻¹ · x.`,
];
const astraSolution = (): string[] => [
  `M = R₂(${show(GENF.alpha, 2)}°) · R₁(${show(90 - GENF.beta, 2)}°) · T(0; ${R_EARTH}; 0), M⁻¹ = T(0; −${R_EARTH}; 0) · R₁(−${show(90 - GENF.beta, 2)}°) · R₂(−${show(GENF.alpha, 2)}°)`,
  `Astra absolut: x = (${R_ASTRA} · sin ${show(ALPHA_A, 1)}°; 0; ${R_ASTRA} · cos ${show(ALPHA_A, 1)}°) = ${vec(astra, 0)} km`,
  `Astra lokal: x′ = M⁻¹ · x = ${vec(genf.local, 0)} km`,
];

// --- 5.2: the northern limit of visibility (figure) --------------------------------------------
const LIMIT_BETA = toDegrees(Math.acos(R_EARTH / R_ASTRA));
const ELEVATION_TOLERANCE = 0.05;   // degrees: a few steps (0,01°) of the latitude slider either side
const MERIDIAN_TOLERANCE = 0.05;    // degrees of longitude
const wrap180 = (deg: number): number => ((((deg + 180) % 360) + 360) % 360) - 180;

// --- 5.3: the same pose by absolute and by relative steps (figure) -------------------------------
const TARGET: readonly Step[] = [
  { kind: 'rotate', axis: 'z', amount: 90 },
  { kind: 'translate', axis: 'x', amount: 2 },
  { kind: 'rotate', axis: 'y', amount: 90 },
];
const targetM = compose(TARGET, 'absolut');
const targetText = formatSteps(TARGET, formatStep);
const relativeAnswer = [...TARGET].reverse();
const origin = (m: Mat4): Vec3 => m.transform(Vec3.ZERO);

// --- 5.4.1: LookAt ---------------------------------------------------------------------------
const LA_A = new Vec3(2, 0, 1);
const LA_B = new Vec3(5, 0, 5);
const LA_UP = Vec3.E2;
const laV = Mat4.lookAt(LA_A, LA_B, LA_UP);
const laAB = LA_B.subtract(LA_A);
const laE3 = laAB.normalize().negate();
const laE1 = laAB.cross(LA_UP).normalize();
const laE2 = laE3.cross(laE1);
/** The View-Matrix Rᵀ · T(−A) of the basis e1, e2, e3 (its rows) in A. */
const viewOf = (e1: Vec3, e2: Vec3, e3: Vec3, A: Vec3): Mat4 => Mat4.fromRows(
  e1.x, e1.y, e1.z, -e1.dot(A),
  e2.x, e2.y, e2.z, -e2.dot(A),
  e3.x, e3.y, e3.z, -e3.dot(A),
  0, 0, 0, 1,
);
const laRT = viewOf(laE1, laE2, laE3, Vec3.ZERO);
const laWrongE3 = laE3.negate();
const laWrongE1 = LA_UP.cross(laAB).normalize();

// --- 5.4.2: an absolute yaw of an aeroplane standing on its tail --------------------------------
const NOSE = new Vec3(0, 0, -1);
const PITCH_STEP = 15;
const noseUp = Array.from({ length: 6 }, () => Mat4.rotateX(PITCH_STEP)).reduce((M, R) => M.postMultiply(R), Mat4.identity());
const yawAbsolute = noseUp.preMultiply(Mat4.rotateY(PITCH_STEP));
const yawRelative = noseUp.postMultiply(Mat4.rotateY(PITCH_STEP));

/** The numbers the asides in text.html give (tests/unit/chapters/ch5-exercises.test.ts checks that they do). */
export const given = {
  ortA: ORT_A, ortPsi: ORT_PSI, ortP: ORT_P,
  genf: GENF, alphaA: ALPHA_A, rAstra: R_ASTRA,
  target: TARGET,
  lookAt: { A: LA_A, B: LA_B },
  pitchStep: PITCH_STEP,
} as const;

export const exercises: Record<string, Exercise> = {
  // 5.2: the coordinates of a point in an Ortsbasis, x' = M⁻¹ · x (5.1)
  'ortsbasis-koordinaten': {
    kind: 'vector',
    label: 'x′',
    components: ['x′₁', 'x′₂', 'x′₃'],
    figure: 'fig-ortsbasis',
    check: (value) => checkVector(value, {
      accept: [xyz(ortX)],
      decimals: 2,
      mistakes: [
        { value: xyz(ortM.transform(ORT_P)), hint: 'Sie haben M · x gerechnet. M rechnet aber die neuen Koordinaten in die absoluten um; für den Weg von x nach x′ braucht es M⁻¹ (5.1).' },
        { value: xyz(Mat4.rotateY(ORT_PSI).transform(ORT_P.subtract(ORT_A))), hint: 'Die Verschiebung stimmt, aber die Drehung geht in die falsche Richtung: In M⁻¹ steht R₂(−90°), die Punkte erscheinen im gedrehten System zurückgedreht.' },
        { value: xyz(Mat4.rotateY(-ORT_PSI).transform(ORT_P).subtract(ORT_A)), hint: 'Die Reihenfolge in M⁻¹ stimmt nicht: Aus M = T · R folgt M⁻¹ = R⁻¹ · T⁻¹, zuerst wird also A abgezogen und erst dann gedreht.' },
        { value: xyz(Mat4.rotateY(-ORT_PSI).transform(ORT_P)), hint: 'Es fehlt die Translation: Der Ursprung von S′ liegt in A, also muss auch T(−A) in M⁻¹ vorkommen.' },
        { value: xyz(ORT_P.subtract(ORT_A)), hint: 'Das ist nur x − A, der Punkt von A aus gesehen, aber noch in den Richtungen der absoluten Achsen. Es fehlt die Drehung R₂(−90°).' },
      ],
      otherwise: 'Schreiben Sie M⁻¹ mit (AB)⁻¹ = B⁻¹A⁻¹ als Produkt einer Translation und einer Drehung und wenden Sie es auf den homogenen Vektor (3; 2; 0; 1) an.',
    }),
    hints: [
      'Nach (5.1) gilt x′ = M⁻¹ · x: Die Lage-Matrix selbst rechnet in die andere Richtung.',
      `Aus M = T(A) · R₂(${ORT_PSI}°) folgt M⁻¹ = R₂(−${ORT_PSI}°) · T(−A): zuerst A abziehen, dann zurückdrehen.`,
      'Die Drehung R₂(φ) um die y-Achse bildet (x; y; z) auf (x cos φ + z sin φ; y; −x sin φ + z cos φ) ab.',
    ],
    solution: () => [
      `M⁻¹ = R₂(−${ORT_PSI}°) · T(−2; 0; −1)`,
      `T(−A) · x = x − A = ${vec(ORT_P.subtract(ORT_A), 0)}`,
      `x′ = R₂(−${ORT_PSI}°) · ${vec(ORT_P.subtract(ORT_A), 0)} = ${vec(ortX, 0)}`,
      `Probe: M · x′ = ${vec(ortM.transform(ortX), 0)} = x`,
    ],
  },

  // 5.2, example 3: the azimuth of Astra seen from Genf
  'astra-azimut': {
    kind: 'number',
    label: 'φ',
    unit: '°',
    figure: 'fig-erde',
    check: (value) => checkNumber(value, {
      exact: genf.azimuth,
      decimals: 2,
      angle: 'deg',
      mistakes: [
        { value: 90 - genf.azimuth, hint: 'Das ist 90° − φ: Sie haben z′/x′ gerechnet. Der Azimut wird von Süden (z′) gegen Osten (x′) gemessen, tan φ = x′/z′.' },
        { value: zuerich.azimuth, hint: 'Das ist der Azimut für Zürich. Setzen Sie Länge und Breite von Genf in M ein.' },
        { value: ALPHA_A - GENF.alpha, hint: 'Das ist nur der Längenunterschied α_A − α. Der Azimut hängt auch von der Breite und vom Abstand des Satelliten ab: Rechnen Sie x′ = M⁻¹ · x aus.' },
        { value: swappedSinCos.azimuth, hint: 'Sinus und Cosinus sind vertauscht: Die Länge wird von der z-Achse aus gemessen, also x = r sin α_A und z = r cos α_A.' },
        { value: r1ByBeta.azimuth, hint: 'R₁ dreht um 90° − β, nicht um β: vom Nordpol den Meridian hinunter bis zur Breite β.' },
        { value: alphaNegated.azimuth, hint: 'Die Länge von Genf hat das falsche Vorzeichen bekommen: M enthält R₂(+α), in M⁻¹ steht deshalb R₂(−α).' },
      ],
      otherwise: 'Prüfen Sie die lokalen Koordinaten: x′ zeigt nach Osten, y′ nach oben, z′ nach Süden, und der Azimut ist tan φ = x′/z′.',
    }),
    hints: [...astraHints, 'Der Azimut folgt aus den lokalen Koordinaten x′ (Ost) und z′ (Süd): tan φ = x′/z′.'],
    solution: () => [
      ...astraSolution(),
      `tan φ = x′/z′ = ${show(genf.local.x, 0)} / ${show(genf.local.z, 0)} = ${show(genf.local.x / genf.local.z, 4)}, also φ = ${show(genf.azimuth, 2)}°`,
      `Die Antenne in Genf zeigt also ${show(genf.azimuth, 2)}° östlich von Süden, etwas weiter nach Osten als in Zürich (${show(zuerich.azimuth, 2)}°): Genf liegt weiter westlich.`,
    ],
  },

  // 5.2, example 3: the elevation of Astra seen from Genf
  'astra-elevation': {
    kind: 'number',
    label: 'θ',
    unit: '°',
    figure: 'fig-erde',
    check: (value) => checkNumber(value, {
      exact: genf.elevation,
      decimals: 2,
      angle: 'deg',
      mistakes: [
        { value: withoutT.elevation, hint: 'Sie haben vom Erdmittelpunkt aus geschaut: In M fehlt die Translation T um r_E zur Erdoberfläche (in M⁻¹ steht T⁻¹, sie zieht 6370 km von y′ ab).' },
        { value: heightForDistance.elevation, hint: `Für die Koordinaten des Satelliten braucht es seinen Abstand vom Erdmittelpunkt, r = ${R_ASTRA} km, nicht die Höhe h = ${H_ASTRA} km über dem Boden.` },
        { value: 90 - genf.elevation, hint: 'Das ist der Winkel zur Senkrechten, 90° − θ. Die Elevation wird vom Horizont aus gemessen: tan θ = y′/√(x′² + z′²).' },
        { value: zuerich.elevation, hint: 'Das ist die Elevation für Zürich. Setzen Sie Länge und Breite von Genf in M ein.' },
        { value: swappedSinCos.elevation, hint: 'Sinus und Cosinus sind vertauscht: Die Länge wird von der z-Achse aus gemessen, also x = r sin α_A und z = r cos α_A.' },
        { value: r1ByBeta.elevation, hint: 'R₁ dreht um 90° − β, nicht um β: vom Nordpol den Meridian hinunter bis zur Breite β.' },
        { value: alphaNegated.elevation, hint: 'Die Länge von Genf hat das falsche Vorzeichen bekommen: M enthält R₂(+α), in M⁻¹ steht deshalb R₂(−α).' },
      ],
      otherwise: 'Die Elevation ist der Winkel über der horizontalen Ebene x′z′ des lokalen Systems: tan θ = y′/√(x′² + z′²).',
    }),
    hints: [...astraHints, 'Die Elevation ist der Winkel zwischen der Blickrichtung x′ und ihrer Projektion in die Horizontebene: tan θ = y′/√(x′² + z′²).'],
    solution: () => [
      ...astraSolution(),
      `√(x′² + z′²) = ${show(Math.hypot(genf.local.x, genf.local.z), 0)} km`,
      `tan θ = ${show(genf.local.y, 0)} / ${show(Math.hypot(genf.local.x, genf.local.z), 0)} = ${show(genf.local.y / Math.hypot(genf.local.x, genf.local.z), 4)}, also θ = ${show(genf.elevation, 2)}°`,
    ],
  },

  // 5.2: how far north Astra is still above the horizon (the state of fig-erde)
  'astra-horizont': {
    kind: 'figure',
    figure: 'fig-erde',
    check: (state: FigureState) => {
      const alpha = stateNumber(state, 'laenge-alpha-von-p-ost');
      const beta = stateNumber(state, 'breite-beta-von-p-nord');
      const alphaA = stateNumber(state, 'laenge-alpha-a-von-astra');
      if (Math.abs(wrap180(alpha - alphaA)) > MERIDIAN_TOLERANCE) {
        return { status: 'wrong', hint: 'P liegt noch nicht auf dem Meridian des Satelliten: Stellen Sie die Länge α von P gleich der Länge α_A von Astra. Nur dort reicht der Sichtbereich am weitesten nach Norden.' };
      }
      const { elevation } = lookAtSatellite(ortsMatrix(alpha, beta), satellitePosition(alphaA, R_ASTRA));
      if (elevation > ELEVATION_TOLERANCE) return { status: 'wrong', hint: 'Astra steht von hier aus noch über dem Horizont (θ > 0): Schieben Sie P weiter nach Norden.' };
      if (elevation < -ELEVATION_TOLERANCE) return { status: 'wrong', hint: 'Hier steht Astra schon unter dem Horizont (θ < 0): P liegt zu weit im Norden.' };
      if (beta < 0) return { status: 'wrong', hint: 'Auch hier steht Astra am Horizont, aber das ist die Grenze im Süden. Gesucht ist die nördliche.' };
      return { status: 'right', text: `Bei β = ${show(beta, 2)}° steht Astra genau am Horizont.` };
    },
    hints: [
      'Auf dem Meridian des Satelliten reicht der Sichtbereich am weitesten nach Norden: Setzen Sie α = α_A = 19,2°. Dann ändern Sie nur noch die Breite β.',
      'Am Horizont steht der Satellit, wenn der Sehstrahl von P die Erdkugel nur berührt: Er steht dann senkrecht auf dem Radius zu P.',
      'Im rechtwinkligen Dreieck aus Erdmittelpunkt, P und Satellit (rechter Winkel bei P) ist β der Winkel am Erdmittelpunkt.',
    ],
    solution: () => [
      'Auf dem Meridian des Satelliten (α = α_A) liegen Erdmittelpunkt O, P und Astra in einer Ebene; der Winkel bei O zwischen OP und der Richtung zum Satelliten ist die Breite β.',
      'Astra steht am Horizont, wenn der Sehstrahl die Erde in P berührt, also senkrecht auf OP steht. Im rechtwinkligen Dreieck O, P, Astra gilt dann',
      `cos β = r_E / r = ${R_EARTH} / ${R_ASTRA} = ${show(R_EARTH / R_ASTRA, 4)}, also β = ${show(LIMIT_BETA, 2)}°.`,
      `In der Abbildung: Länge α = ${show(ALPHA_A, 1)}°, Breite β = ${show(LIMIT_BETA, 2)}°; die Elevation zeigt dann ${show(lookAtSatellite(ortsMatrix(ALPHA_A, Math.round(LIMIT_BETA * 100) / 100), astra).elevation, 2)}°. Nördlich davon ist Astra nirgends mehr zu sehen.`,
    ],
  },

  // 5.3: the same final pose with relative steps as with absolute ones (the state of fig-absolut-relativ)
  'gleiche-endlage': {
    kind: 'figure',
    figure: 'fig-absolut-relativ',
    check: (state: FigureState) => {
      const mode = state.get('schritte-ausfuehren');
      const text = state.get('schritte') ?? '';
      const steps = parseSteps(text, parseStep);
      if (!steps) throw new Error(`exercise gleiche-endlage: the figure's steps '${text}' cannot be read`);
      if (mode !== 'relativ' && mode !== 'absolut') throw new Error(`exercise gleiche-endlage: unknown mode '${String(mode)}'`);
      const M = compose(steps, mode);
      if (mode === 'absolut') {
        return M.equals(targetM)
          ? { status: 'wrong', hint: 'Diese Lage stimmt, aber mit absoluten Schritten. Gesucht ist dieselbe Lage in der Lesart relativ: Stellen Sie «relativ» ein und bauen Sie die Folge neu.' }
          : { status: 'wrong', hint: 'Stellen Sie zuerst die Lesart «relativ» ein (M = M · R): Gesucht sind relative Schritte.' };
      }
      if (M.equals(targetM)) return { status: 'right', text: `${productLabel(steps, 'relativ')}: dieselbe Lage wie die absolute Folge.` };
      if (text === targetText) {
        return { status: 'wrong', hint: 'Das sind die Schritte in derselben Reihenfolge, relativ gelesen. Sie ergeben eine andere Lage: Der Geist zeigt jetzt die gesuchte, absolute.' };
      }
      if (origin(M).equals(origin(targetM))) {
        return { status: 'wrong', hint: 'Der Ursprung von S′ liegt richtig, aber die Achsen zeigen noch in andere Richtungen. Prüfen Sie die Drehungen und ihre Reihenfolge.' };
      }
      return { status: 'wrong', hint: 'Schreiben Sie beide Produkte auf: absolute Schritte S₁, S₂, S₃ ergeben M = S₃ · S₂ · S₁, relative ergeben M = S₁ · S₂ · S₃. Wann stimmen sie überein?' };
    },
    hints: [
      'Notieren Sie sich zuerst die Lage-Matrix M der absoluten Folge: Fügen Sie in der Lesart «absolut» den dritten Schritt an.',
      'Nach Satz 5.3.1 kommt ein absoluter Schritt links an M, ein relativer rechts. Absolut ergibt die Folge M = R₂(90°) · T(2; 0; 0) · R₃(90°).',
      'Relative Schritte S₁, S₂, S₃ ergeben M = S₁ · S₂ · S₃: Dasselbe Produkt entsteht, wenn man die Schritte in umgekehrter Reihenfolge nimmt.',
    ],
    solution: () => [
      `Absolut: ${productLabel(TARGET, 'absolut')}; der Ursprung von S′ landet bei ${vec(origin(targetM), 0)}.`,
      `Relativ wird jeder neue Schritt rechts angefügt. Dasselbe Produkt entsteht also mit den Schritten in umgekehrter Reihenfolge: ${relativeAnswer.map((s, i) => `${i + 1}. ${formatStepGerman(s)}`).join(', ')}.`,
      `Relativ gelesen ergibt diese Folge ${productLabel(relativeAnswer, 'relativ')}: dasselbe Produkt wie die absolute Folge, also dieselbe Lage-Matrix`,
      { name: 'M', matrix: shownRows(targetM), decimals: 0 },
      `In derselben Reihenfolge relativ gelesen (${productLabel(TARGET, 'relativ')}) landet S′ dagegen bei ${vec(origin(compose(TARGET, 'relativ')), 0)}.`,
    ],
  },

  // 5.4.1: the View-Matrix of a camera by the LookAt principle
  'lookat-view': {
    kind: 'matrix',
    label: 'V',
    rows: 4,
    cols: 4,
    figure: 'fig-view-matrix',
    check: (value) => checkMatrix(value, {
      accept: [rowsOf(laV)],
      decimals: 2,
      mistakes: [
        { value: rowsOf(laV.inverse()), hint: 'Das ist die Lage-Matrix M der Kamera: In ihren Spalten stehen die Basisvektoren und A. Gesucht ist die View-Matrix V = M⁻¹ = Rᵀ · T(−A).' },
        { value: rowsOf(Mat4.translate(LA_A.negate()).postMultiply(laRT)), hint: 'Die Reihenfolge stimmt nicht: V = Rᵀ · T(−A), erst wird verschoben, dann gedreht. In der letzten Spalte steht deshalb −Rᵀ · A, nicht −A.' },
        { value: rowsOf(laRT), hint: 'Es fehlt die Translation: V = Rᵀ · T(−A), die letzte Spalte ist −Rᵀ · A.' },
        { value: rowsOf(viewOf(laE1, laWrongE3.cross(laE1), laWrongE3, LA_A)), hint: 'e₃′ zeigt von der Blickrichtung weg: e₃′ = −AB/|AB|, denn die Kamera blickt längs ihrer −z′-Achse.' },
        { value: rowsOf(viewOf(laWrongE1, laE3.cross(laWrongE1), laE3, LA_A)), hint: 'Beim Kreuzprodukt kommt es auf die Reihenfolge an: e₁′ = AB × up, nicht up × AB. Sonst zeigt x′ nach links.' },
      ],
      otherwise: 'Bestimmen Sie zuerst die drei normierten Basisvektoren e₁′, e₂′, e₃′; sie bilden die Zeilen von Rᵀ. Dann ist V = Rᵀ · T(−A).',
    }),
    hints: [
      'Die Basisvektoren der Kamera sind e₃′ = −AB, e₁′ = AB × up und e₂′ = e₃′ × e₁′, jeweils normiert.',
      `Hier ist AB = B − A = ${vec(laAB, 0)} mit der Länge ${show(laAB.length(), 0)}.`,
      'V = Rᵀ · T(−A): In den ersten drei Zeilen stehen e₁′, e₂′, e₃′, in der letzten Spalte −e₁′·A, −e₂′·A, −e₃′·A.',
    ],
    solution: () => [
      `AB = ${vec(laAB, 0)}, |AB| = ${show(laAB.length(), 0)}`,
      `e₃′ = −AB/|AB| = ${vec(laE3)}`,
      `e₁′ = AB × up / |AB × up| = ${vec(laAB.cross(LA_UP), 0)} / ${show(laAB.cross(LA_UP).length(), 0)} = ${vec(laE1)}`,
      `e₂′ = e₃′ × e₁′ = ${vec(laE2)}`,
      `Letzte Spalte −Rᵀ · A: −e₁′·A = ${show(-laE1.dot(LA_A))}, −e₂′·A = ${show(-laE2.dot(LA_A))}, −e₃′·A = ${show(-laE3.dot(LA_A))}`,
      { name: 'V', matrix: shownRows(laV), decimals: 2 },
      `Probe: V bildet A auf den Nullpunkt ab, ${vec(laV.transform(LA_A))}, und B auf die −z′-Achse, ${vec(laV.transform(LA_B))}.`,
    ],
  },

  // 5.4.2: what an absolute yaw does to an aeroplane standing on its tail (prediction)
  'flugzeug-gieren': {
    kind: 'choice',
    figure: 'fig-flugzeug',
    options: [
      { value: 'links', label: 'Die Nase schwenkt nach links, wie beim Gieren im Horizontalflug.' },
      { value: 'rollen', label: 'Die Nase zeigt weiter senkrecht nach oben; das Flugzeug dreht sich um seine eigene Längsachse, es rollt.' },
      { value: 'kippen', label: 'Die Nase kippt nach vorn, zurück in Richtung Horizont.' },
      { value: 'nichts', label: 'Nichts ändert sich: Um die senkrechte Achse lässt sich ein senkrecht stehendes Flugzeug nicht drehen.' },
    ],
    check: (value) => checkChoice(value, 'rollen', {
      rollen: 'Die feste y-Achse ist jetzt die Längsachse des Flugzeugs: Aus dem absoluten Gieren wird ein Rollen.',
      links: 'So giert der Pilot, relativ um die eigene Hochachse y′ (M = M · R). Um die feste y-Achse des Welt-Systems gedreht, bleibt die Nase dagegen, wo sie ist: Sie liegt ja auf dieser Achse.',
      kippen: 'Eine Drehung um die y-Achse lässt jeden Vektor auf der y-Achse fest; die Nase zeigt längs dieser Achse nach oben und bleibt dort.',
      nichts: 'Die Nase bleibt zwar stehen, die Flügel aber drehen sich um die senkrechte Achse mit: Das Flugzeug dreht sich um sich selbst.',
    }),
    hints: [
      'Nach sechs Schritten Nicken um je 15° ist M = R₁(90°); die Nase (im Objekt-System die Richtung −z′) zeigt dann längs der y-Achse nach oben.',
      'Eine absolute Drehung R₂ um die y-Achse lässt jeden Vektor auf der y-Achse fest. Was geschieht mit der Nase, was mit den Flügeln?',
    ],
    solution: () => [
      `Nach dem Nicken: M = R₁(90°), die Nase zeigt in Richtung M · (0; 0; −1) = ${vec(noseUp.transformDirection(NOSE))}.`,
      `Absolut gegiert: M = R₂(15°) · R₁(90°). Die Nase zeigt weiter nach ${vec(yawAbsolute.transformDirection(NOSE))}, der rechte Flügel x′ aber von ${vec(noseUp.transformDirection(Vec3.E1))} nach ${vec(yawAbsolute.transformDirection(Vec3.E1))}: Das Flugzeug rollt um seine Längsachse, die jetzt die y-Achse ist.`,
      `Relativ gegiert, wie ein Pilot: M = R₁(90°) · R₂(15°). Die Nase schwenkt nach ${vec(yawRelative.transformDirection(NOSE))}, zur Seite des linken Flügels.`,
      'In der Abbildung: Lesart «relativ», sechsmal «Nicken (Nase hoch)», dann «absolut» wählen und «Gieren links» drücken. Zum Vergleich dasselbe mit «relativ» am Schluss.',
    ],
  },
};

/** A step in words, for the solution: R₃(90°) about z, T(2; 0; 0). */
function formatStepGerman(s: Step): string {
  if (s.kind === 'rotate') return `Drehung um ${s.axis} um ${show(s.amount, 0)}°`;
  return `Translation in ${s.axis} um ${show(s.amount, 0)}`;
}
