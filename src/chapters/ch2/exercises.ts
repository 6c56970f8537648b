// The exercises of chapter 2 (src/gl/exercise.ts): a trace point (2.1, figure), Cheops (2.2.2),
// an orthogonal decomposition (2.2.3), a triangle's normal and the LookAt y'-axis (2.3), Lambert's
// diffuse brightness (2.4.1) and the specular exponent (2.4.3, choice). Every expected value is
// computed with src/math and the chapter's modules.
import { checkChoice, checkNumber, checkVector, type Exercise, type FigureState, formatVector, show, stateNumber, type Verdict } from '../../gl';
import { diffuseIntensity, orthogonalDecomposition, SHADING_DEFAULTS, toDegrees, toRadians, tracePoint, triangleNormal, Vec3 } from '../../math';
import { apexAngle, CHEOPS, pyramid } from './cheops';

const right: Verdict = { status: 'right' };
const wrong = (hint: string): Verdict => ({ status: 'wrong', hint });
const xyz = (v: Vec3): number[] => [v.x, v.y, v.z];
const vec = (v: Vec3, decimals = 2): string => formatVector(v, decimals);
const COMPONENTS = ['1. Komponente', '2. Komponente', '3. Komponente'];
/** A whole number as the solutions write it (German minus sign). */
const int = (x: number): string => show(x, 0);

// --- 2.1: a trace point, B chosen in the figure ---------------------------------------------------
/** fig-trace-points starts with the notes' A and B (2.1, example 3). */
const TRACE_A = new Vec3(2, 5, 10);
const TRACE_B = new Vec3(6, 1, 4);
const TRACE_S = new Vec3(10, -3, 0);
/** S's first coordinate fixes t (the first two coordinates of B stay); x₃ = 0 then fixes b₃. */
const traceT = (TRACE_S.x - TRACE_A.x) / (TRACE_B.x - TRACE_A.x);
const traceB3 = TRACE_A.z - TRACE_A.z / traceT;
/** b₃ from a₃ + t b₃ = 0: the direction taken as b instead of b − a. */
const traceB3Wrong = -TRACE_A.z / traceT;
/** The sliders of fig-trace-points step by 0.5; a trace point on that grid is exact, typed values nearly. */
const TRACE_TOLERANCE = 0.05;

// --- 2.2.2: Cheops ---------------------------------------------------------------------------------
const { S, A, B } = pyramid(CHEOPS.h, CHEOPS.a);
const SA = A.subtract(S), SB = B.subtract(S);
const phi = apexAngle(CHEOPS.h, CHEOPS.a);

// --- 2.2.3: orthogonal decomposition ---------------------------------------------------------------
const DEC_A = new Vec3(4, -2, 3);
const DEC_B = new Vec3(1, 2, 2);
const dec = orthogonalDecomposition(DEC_A, DEC_B);
/** Typical slips: a₁ with |b| or with no denominator at all, as if b were a unit vector (2.12). */
const decByLength = DEC_A.subtract(DEC_B.scale(DEC_A.dot(DEC_B) / DEC_B.length()));
const decNoDenominator = DEC_A.subtract(DEC_B.scale(DEC_A.dot(DEC_B)));

// --- 2.3: normal of a triangle -----------------------------------------------------------------------
const TRI_A = new Vec3(1, 0, 2);
const TRI_B = new Vec3(3, 1, 2);
const TRI_C = new Vec3(0, 2, 4);
const AB = TRI_B.subtract(TRI_A), AC = TRI_C.subtract(TRI_A);
const normal = triangleNormal(TRI_A, TRI_B, TRI_C);

// --- 2.3: LookAt ---------------------------------------------------------------------------------
const EYE = new Vec3(2, 1, 2);
const TARGET = Vec3.ZERO;
const UP = Vec3.E2;
const e3 = EYE.subtract(TARGET).normalize();          // e3' = −AB, normalised
const e1raw = UP.cross(e3);
const e1 = e1raw.normalize();                          // e1' = up × e3'
const e2 = e3.cross(e1);                               // e2' = e3' × e1'

// --- 2.4.1: Lambert --------------------------------------------------------------------------------
const POINT_D = new Vec3(1, 0, 2);
const FLOOR_N = Vec3.E2;
const LIGHT = new Vec3(3, 4, 0);
const A_DIFFUSE = SHADING_DEFAULTS.diffuse;
const toLight = LIGHT.subtract(POINT_D);
const cosAlpha = toLight.normalize().dot(FLOOR_N);
const diffuse = diffuseIntensity(A_DIFFUSE, toLight, FLOOR_N);
const alphaDeg = toDegrees(Math.acos(cosAlpha));

// --- 2.4.3: the specular exponent ----------------------------------------------------------------
const P_FROM = SHADING_DEFAULTS.specExp;
const P_TO = 200;
/** The angle β at which (cos β)^p has fallen to one half: the radius of the highlight. */
const halfAngle = (p: number): number => toDegrees(Math.acos(0.5 ** (1 / p)));
const at10 = (p: number): number => Math.cos(toRadians(10)) ** p;

export const exercises: Record<string, Exercise> = {
  // 2.1: B so that the line pierces the x1x2-plane at a given point (figure state)
  spurpunkt: {
    kind: 'figure',
    figure: 'fig-trace-points',
    check: (state: FigureState) => {
      const a = new Vec3(stateNumber(state, 'a-x1'), stateNumber(state, 'a-x2'), stateNumber(state, 'a-x3'));
      const b = new Vec3(stateNumber(state, 'b-x1'), stateNumber(state, 'b-x2'), stateNumber(state, 'b-x3'));
      if (!a.equals(TRACE_A, 1e-9)) return wrong(`Lassen Sie A = ${vec(TRACE_A, 0)} stehen und verändern Sie nur B.`);
      if (b.equals(a, 0)) return wrong('B fällt mit A zusammen; durch einen einzigen Punkt ist keine Gerade bestimmt.');
      let hit: Vec3;
      try {
        hit = tracePoint(a, b.subtract(a), 'x1x2').point;
      } catch {
        return wrong('Jetzt hat B dieselbe dritte Koordinate wie A: Die Gerade ist parallel zur x₁x₂-Ebene und durchstösst sie nirgends.');
      }
      if (hit.distance(TRACE_S) <= TRACE_TOLERANCE) return right;
      const onlyB3 = Math.abs(b.x - TRACE_B.x) < 1e-9 && Math.abs(b.y - TRACE_B.y) < 1e-9;
      if (onlyB3 && Math.abs(b.z - traceB3Wrong) <= TRACE_TOLERANCE) {
        return wrong(`Sie haben x₃ = ${int(TRACE_A.z)} + t · b₃ = 0 gelöst. Der Richtungsvektor der Geraden ist aber B − A; seine dritte Komponente ist b₃ − ${int(TRACE_A.z)}.`);
      }
      if (onlyB3 && Math.abs(b.z) <= TRACE_TOLERANCE) {
        return wrong(`Jetzt liegt B selbst in der x₁x₂-Ebene und ist der Spurpunkt: S = B = ${vec(b, 0)}. Gesucht ist aber S = ${vec(TRACE_S, 0)}, der Punkt mit t = ${show(traceT, 0)}.`);
      }
      return wrong(`Der Spurpunkt liegt jetzt bei ${vec(hit, 2)}. Bestimmen Sie zuerst aus der ersten Koordinate von S den Parameter t und dann b₃ aus der Bedingung x₃ = 0.`);
    },
    hints: [
      `Mit B = (${int(TRACE_B.x)}; ${int(TRACE_B.y)}; b₃) ist b − a = (${int(TRACE_B.x - TRACE_A.x)}; ${int(TRACE_B.y - TRACE_A.y)}; b₃ − ${int(TRACE_A.z)}); die Parametergleichung (2.4) gibt x₁, x₂ und x₃ in Abhängigkeit von t.`,
      `Aus der ersten Koordinate, ${int(TRACE_A.x)} + ${int(TRACE_B.x - TRACE_A.x)}t = ${int(TRACE_S.x)}, folgt t. Prüfen Sie damit auch x₂ = ${int(TRACE_S.y)}.`,
      `Der Spurpunkt in der x₁x₂-Ebene hat x₃ = 0: ${int(TRACE_A.z)} + t · (b₃ − ${int(TRACE_A.z)}) = 0.`,
    ],
    solution: () => [
      `Gerade: x = ${vec(TRACE_A, 0)} + t · (${int(TRACE_B.x - TRACE_A.x)}; ${int(TRACE_B.y - TRACE_A.y)}; b₃ − ${int(TRACE_A.z)})`,
      `x₁ = ${int(TRACE_A.x)} + ${int(TRACE_B.x - TRACE_A.x)}t = ${int(TRACE_S.x)} ergibt t = ${int(traceT)}; zur Kontrolle x₂ = ${int(TRACE_A.y)} − ${int(TRACE_A.y - TRACE_B.y)} · ${int(traceT)} = ${int(TRACE_S.y)}.`,
      `x₃ = ${int(TRACE_A.z)} + ${int(traceT)} · (b₃ − ${int(TRACE_A.z)}) = 0 ergibt b₃ − ${int(TRACE_A.z)} = ${int(-TRACE_A.z / traceT)}, also b₃ = ${int(traceB3)}.`,
      `Stellen Sie «B: x₃» auf ${show(traceB3, 0)}: Die Abbildung nennt für die x₁x₂-Ebene t = ${show(traceT, 0)} und S = ${vec(TRACE_S, 0)}. Jeder andere Punkt B auf der Geraden durch A und S, etwa S selbst, gibt denselben Spurpunkt.`,
    ],
  },

  // 2.2.2: the angle at the apex of a side face (2.9)
  cheops: {
    kind: 'number',
    label: 'φ',
    unit: '°',
    figure: 'fig-cheops',
    check: (value) => checkNumber(value, {
      exact: phi,
      decimals: 1,
      angle: 'deg',
      mistakes: [
        { value: 180 - phi, hint: 'Das ist der Nebenwinkel 180° − φ: einer Ihrer beiden Vektoren zeigt zur Spitze hin. Beide Kanten müssen von S ausgehen, also A − S und B − S.' },
        { value: apexAngle(CHEOPS.h, 2 * CHEOPS.a), hint: 'Die Ecken liegen eine halbe Kantenlänge von der Mitte entfernt: A = (a/2, 0, a/2), nicht (a, 0, a).' },
      ],
      otherwise: 'Legen Sie den Nullpunkt in die Mitte der Grundfläche; dann ist S = (0, h, 0), und A, B liegen bei (±a/2, 0, ±a/2).',
    }),
    hints: [
      `Mit dem Nullpunkt in der Mitte der Grundfläche ist S = (0; ${CHEOPS.h}; 0), A = (${CHEOPS.a / 2}; 0; ${CHEOPS.a / 2}) und B = (${CHEOPS.a / 2}; 0; −${CHEOPS.a / 2}).`,
      'Die beiden Kanten sind SA = A − S und SB = B − S; φ ist der Winkel zwischen ihnen nach (2.9): cos φ = SA·SB / (|SA| |SB|).',
    ],
    solution: () => [
      `S = (0; ${CHEOPS.h}; 0), A = (${CHEOPS.a / 2}; 0; ${CHEOPS.a / 2}), B = (${CHEOPS.a / 2}; 0; −${CHEOPS.a / 2})`,
      `SA = A − S = (${show(SA.x, 0)}; ${show(SA.y, 0)}; ${show(SA.z, 0)}), SB = B − S = (${show(SB.x, 0)}; ${show(SB.y, 0)}; ${show(SB.z, 0)})`,
      `SA·SB = ${show(SA.dot(SB), 0)}, |SA| |SB| = ${show(SA.length() * SB.length(), 0)}`,
      `cos φ = ${show(SA.dot(SB), 0)} / ${show(SA.length() * SB.length(), 0)} = ${show(SA.dot(SB) / (SA.length() * SB.length()), 4)}, also φ = ${show(phi, 1)}°`,
    ],
  },

  // 2.2.3: the part of a perpendicular to b (2.11), b not a unit vector (vector)
  orthogonalzerlegung: {
    kind: 'vector',
    label: 'a₂',
    components: COMPONENTS,
    figure: 'fig-orthogonal-decomposition',
    check: (value) => checkVector(value, {
      accept: [xyz(dec.perpendicular)],
      decimals: 2,
      mistakes: [
        { value: xyz(dec.parallel), hint: 'Das ist a₁, die Orthogonalprojektion auf b. Gesucht ist der Teil senkrecht zu b: a₂ = a − a₁.' },
        { value: xyz(decByLength), hint: `Im Nenner von (2.11) steht b · b = |b|² = ${show(DEC_B.dot(DEC_B), 0)}, nicht |b| = ${show(DEC_B.length(), 0)}.` },
        { value: xyz(decNoDenominator), hint: 'b ist kein Einheitsvektor, die kurze Form (2.12) gilt hier nicht: Teilen Sie a · b durch b · b.' },
      ],
      otherwise: 'Prüfen Sie Ihr Ergebnis: a₂ muss senkrecht auf b stehen (a₂ · b = 0), und a₁ + a₂ muss a ergeben.',
    }),
    hints: [
      'Zerlegen Sie nach (2.11): zuerst die Orthogonalkomponente t = a · b / b · b, dann a₁ = t b und a₂ = a − a₁.',
      `Hier ist a · b = ${show(DEC_A.dot(DEC_B), 0)} und b · b = ${show(DEC_B.dot(DEC_B), 0)}.`,
    ],
    solution: () => [
      `a · b = ${show(DEC_A.dot(DEC_B), 0)}, b · b = ${show(DEC_B.dot(DEC_B), 0)}, also t = ${show(DEC_A.dot(DEC_B), 0)}/${show(DEC_B.dot(DEC_B), 0)} = ${show(dec.t, 4)}`,
      `a₁ = t b = ${vec(dec.parallel, 4)}`,
      `a₂ = a − a₁ = ${vec(dec.perpendicular, 4)}, das ist (10/3; −10/3; 5/3).`,
      `Kontrolle: a₂ · b = ${show(dec.perpendicular.dot(DEC_B), 4)}. In der Abbildung zur Orthogonalzerlegung können Sie die Spitzen von a und b auf diese Vektoren ziehen (oder sie als Zahlen eingeben) und a₂ ablesen.`,
    ],
  },

  // 2.3: a normal vector n = AB × AC of a triangle (vector)
  dreiecksnormale: {
    kind: 'vector',
    label: 'n',
    components: COMPONENTS,
    figure: 'fig-triangle-normal',
    check: (value) => checkVector(value, {
      accept: [xyz(normal)],
      decimals: 2,
      mistakes: [
        { value: xyz(TRI_A.cross(TRI_B)), hint: 'Das ist a × b, das Produkt der Ortsvektoren. Der Normalenvektor ist das Produkt der Kanten: AB = b − a und AC = c − a.' },
        { value: [normal.x, -normal.y, normal.z], hint: 'Die zweite Komponente hat das falsche Vorzeichen. Im Produkt u × v lautet sie u₃v₁ − u₁v₃: Im ersten Produkt laufen die Indizes zyklisch 3 → 1, nicht 1 → 3.' },
        { value: xyz(normal.normalize()), hint: 'Das ist die Normierung von AB × AC. Gefragt ist das Vektorprodukt selbst, ohne durch seine Länge zu teilen.' },
      ],
      otherwise: 'Bilden Sie zuerst die Kanten AB und AC und setzen Sie sie in die Formel des Vektorproduktes ein.',
    }),
    hints: [
      'Der Normalenvektor ist n = AB × AC, mit den Kanten AB = b − a und AC = c − a (2.2).',
      `AB = ${vec(AB, 0)}, AC = ${vec(AC, 0)}. Merkregel für u × v: Im ersten Produkt jeder Komponente laufen die Indizes zyklisch, u₂v₃, u₃v₁, u₁v₂.`,
    ],
    solution: () => [
      `AB = b − a = ${vec(AB, 0)}, AC = c − a = ${vec(AC, 0)}`,
      `n₁ = ${int(AB.y)} · ${int(AC.z)} − ${int(AB.z)} · ${int(AC.y)} = ${int(normal.x)}`,
      `n₂ = ${int(AB.z)} · (${int(AC.x)}) − ${int(AB.x)} · ${int(AC.z)} = ${int(normal.y)}`,
      `n₃ = ${int(AB.x)} · ${int(AC.y)} − ${int(AB.y)} · (${int(AC.x)}) = ${int(normal.z)}`,
      `n = ${vec(normal, 0)}. Kontrolle: n · AB = ${show(normal.dot(AB), 0)} und n · AC = ${show(normal.dot(AC), 0)}. In der Abbildung zum Normalenvektor zeigt die Anzeige «n = AB × AC» dasselbe, wenn Sie A, B und C auf diese Punkte setzen.`,
    ],
  },

  // 2.3: the y'-axis of a camera placed by LookAt (vector)
  'lookat-achse': {
    kind: 'vector',
    label: 'e₂′',
    components: COMPONENTS,
    figure: 'fig-lookat',
    check: (value) => {
      const verdict = checkVector(value, {
        accept: [xyz(e2)],
        decimals: 2,
        mistakes: [
          { value: xyz(e1), hint: 'Das ist e₁′, die x′-Achse. Die y′-Achse folgt erst aus dem zweiten Vektorprodukt: e₂′ = e₃′ × e₁′.' },
          { value: xyz(e3), hint: 'Das ist e₃′, die z′-Achse, die der Blickrichtung entgegen zeigt. Gesucht ist die y′-Achse e₂′ = e₃′ × e₁′.' },
          { value: xyz(UP), hint: 'Der up-Vektor liegt zwar in der y′z′-Ebene, steht aber nicht senkrecht auf der Blickrichtung. Die y′-Achse ist e₂′ = e₃′ × e₁′.' },
        ],
        otherwise: 'Gehen Sie die Tabelle der Reihe nach durch: e₃′ = −AB, dann e₁′ = up × e₃′, dann e₂′ = e₃′ × e₁′, und normieren Sie jeden Vektor.',
      });
      if (verdict.status === 'right' || value.length !== 3) return verdict;
      const v = new Vec3(value[0]!, value[1]!, value[2]!);
      if (v.length() > 0 && Math.abs(v.length() - 1) > 0.01 && v.normalize().distance(e2) < 0.01) {
        return wrong('Die Richtung stimmt, aber der Vektor hat nicht die Länge 1. Normieren Sie e₃′ und e₁′, bevor Sie weiterrechnen (oder zuletzt e₂′).');
      }
      return verdict;
    },
    hints: [
      'Die Achsen entstehen der Reihe nach: e₃′ = −AB, e₁′ = up × e₃′, e₂′ = e₃′ × e₁′. Normieren Sie jeden Vektor.',
      `−AB = a − b = ${vec(EYE.subtract(TARGET), 0)} hat die Länge ${show(EYE.subtract(TARGET).length(), 0)}.`,
      `up × e₃′ = ${vec(e1raw, 4)}; normiert ist das e₁′.`,
    ],
    solution: () => [
      `e₃′ = −AB / |AB| = ${vec(EYE.subtract(TARGET), 0)} / ${show(EYE.subtract(TARGET).length(), 0)} = ${vec(e3, 4)}`,
      `up × e₃′ = ${vec(e1raw, 4)}, normiert e₁′ = ${vec(e1, 4)}`,
      `e₂′ = e₃′ × e₁′ = ${vec(e2, 4)}. Weil e₃′ und e₁′ senkrecht aufeinander stehende Einheitsvektoren sind, hat e₂′ schon die Länge 1.`,
      `Kontrolle: e₂′ · e₁′ = ${show(e2.dot(e1), 4)}, e₂′ · e₃′ = ${show(e2.dot(e3), 4)}. Die y′-Achse ist gegen den up-Vektor nach hinten geneigt, weil die Kamera schräg von oben auf den Nullpunkt blickt. Setzen Sie in der LookAt-Abbildung A und B auf diese Punkte: Die Anzeige nennt dasselbe e₂′.`,
    ],
  },

  // 2.4.1: Lambert's law for a point on the floor (number)
  'diffuse-helligkeit': {
    kind: 'number',
    label: 'I',
    figure: 'fig-lambert',
    check: (value) => checkNumber(value, {
      exact: diffuse,
      decimals: 2,
      mistakes: [
        { value: A_DIFFUSE * toLight.dot(FLOOR_N), hint: `ℓ muss ein Einheitsvektor sein, sonst gilt (2.15) nicht: Teilen Sie ℓ durch seine Länge |ℓ| = √${show(toLight.dot(toLight), 0)}.` },
        { value: cosAlpha, hint: `Das ist cos α. Die Helligkeit ist erst I = a cos α mit a = ${show(A_DIFFUSE, 1)}.` },
        { value: 0, hint: 'Null wäre richtig, wenn das Licht von hinten käme. ℓ zeigt vom Punkt D zur Lichtquelle: ℓ = L − D, nicht D − L.' },
        { value: A_DIFFUSE * Math.sqrt(1 - cosAlpha ** 2), hint: 'α ist der Winkel zwischen ℓ und der Normalen, nicht der zur Oberfläche. Es zählt cos α = ℓ · n, nicht der Sinus.' },
        { value: A_DIFFUSE * toLight.dot(FLOOR_N) / toLight.dot(toLight), hint: `Normiert wird mit |ℓ| = √${show(toLight.dot(toLight), 0)}, nicht mit |ℓ|².` },
      ],
      otherwise: 'Bilden Sie ℓ = L − D, normieren Sie ℓ, und setzen Sie in (2.15) ein.',
    }),
    hints: [
      'Die Richtung zur Lichtquelle ist ℓ = L − D; für (2.15) müssen ℓ und n Einheitsvektoren sein.',
      `ℓ = ${vec(toLight, 0)}, |ℓ| = √${show(toLight.dot(toLight), 0)}; n ist schon normiert.`,
    ],
    solution: () => [
      `ℓ = L − D = ${vec(toLight, 0)}, |ℓ| = √${show(toLight.dot(toLight), 0)} = ${show(toLight.length(), 3)}`,
      `ℓ · n / |ℓ| = ${show(toLight.dot(FLOOR_N), 0)} / ${show(toLight.length(), 3)} = ${show(cosAlpha, 4)} = cos α, also α = ${show(alphaDeg, 1)}°`,
      `I = a · ℓ · n = ${show(A_DIFFUSE, 1)} · ${show(cosAlpha, 4)} = ${show(diffuse, 3)}`,
      `In der Abbildung zum Gesetz von Lambert: Einfallswinkel ${show(Math.round(alphaDeg), 0)}° und a = ${show(A_DIFFUSE, 2)} zeigen I = ${show(diffuseIntensity(A_DIFFUSE, new Vec3(Math.sin(toRadians(Math.round(alphaDeg))), Math.cos(toRadians(Math.round(alphaDeg))), 0), Vec3.E2), 3)}, fast denselben Wert.`,
    ],
  },

  // 2.4.3: what a larger specular exponent does (choice, then the figure)
  glanzlicht: {
    kind: 'choice',
    figure: 'fig-total-brightness',
    options: [
      { value: 'groesser', label: 'Der Glanzfleck wird grösser.' },
      { value: 'kleiner', label: 'Der Glanzfleck wird kleiner; in seiner Mitte ist er so hell wie vorher.' },
      { value: 'kleiner-heller', label: 'Der Glanzfleck wird kleiner und in seiner Mitte viel heller.' },
      { value: 'wandert', label: 'Der Glanzfleck wandert an eine andere Stelle der Kugel.' },
    ],
    check: (value) => checkChoice(value, 'kleiner', {
      kleiner: `In der Mitte ist n · h = 1 und 1^p = 1 für jedes p: Dort bleibt I_specular = b. Daneben ist n · h < 1, und eine Zahl unter 1 wird mit grösserem Exponenten kleiner: Die Helligkeit fällt schon bei β = ${show(halfAngle(P_TO), 1)}° statt bei β = ${show(halfAngle(P_FROM), 1)}° auf die Hälfte.`,
      groesser: `Umgekehrt: (cos β)^p ist für β > 0 eine Zahl unter 1, und mit grösserem p wird sie kleiner. Bei β = 10° etwa sinkt sie von ${show(at10(P_FROM), 2)} auf ${show(at10(P_TO), 2)}.`,
      'kleiner-heller': 'Kleiner ja, heller nicht: In der Mitte ist n · h = 1, und 1^p bleibt 1. Die grösste spiegelnde Helligkeit ist immer b.',
      wandert: 'Wo der Glanzfleck sitzt, hängt nur von den Richtungen ab: Seine Mitte liegt dort, wo n mit h zusammenfällt. Der Exponent ändert daran nichts.',
    }),
    hints: [
      'In der Mitte des Glanzflecks ist β = 0, also n · h = cos β = 1. Was ist 1^p?',
      `Daneben ist cos β < 1. Vergleichen Sie etwa (cos 10°)^${P_FROM} mit (cos 10°)^${P_TO}.`,
    ],
    solution: () => [
      `I_specular = b (n · h)^p = b (cos β)^p (2.17). In der Mitte ist β = 0 und I_specular = b = ${show(SHADING_DEFAULTS.specular, 1)}, für jedes p.`,
      `Bei β = 10°: (cos 10°)^${P_FROM} = ${show(at10(P_FROM), 3)}, (cos 10°)^${P_TO} = ${show(at10(P_TO), 3)}.`,
      `Auf die Hälfte fällt die spiegelnde Helligkeit bei β = ${show(halfAngle(P_FROM), 1)}° für p = ${P_FROM}, bei β = ${show(halfAngle(P_TO), 1)}° für p = ${P_TO}: Der Glanzfleck schrumpft, wird aber nicht heller.`,
      `Ziehen Sie in der Abbildung der beleuchteten Kugel den Regler «Exponent p» von ${P_FROM} auf ${P_TO} und zeigen Sie mit der Maus auf die Mitte des Glanzflecks: Der spiegelnde Anteil bleibt nahe ${show(SHADING_DEFAULTS.specular, 1)}, der helle Fleck wird klein und scharf.`,
    ],
  },
};
