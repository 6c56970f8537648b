// The exercises of chapter 8 (src/gl/exercise.ts): the fog factor at a distance and the blended
// colour (8.1), density and end distance for half the colour at z = 100 set in the fog figure
// (where its two curves then cross),
// a texture upside down set by its corners' coordinates, and CLAMP_TO_EDGE predicted (8.2). The
// fog values are computed with the chapter's ./fog, the formulas of fShaderFog.frag.
import {
  checkChoice, checkNumber, checkVector, closeTo, type Exercise, type FigureState, type ListCheck, roundedRight, show, stateNumber, type Verdict,
} from '../../gl';
import { fogBlend, fogDistance, fogFactor } from './fog';

// ---- formatting for hints and solutions ----

/** At most `decimals` decimals, trailing zeros dropped, German comma: 0.50 -> '0,5', 3 -> '3'. */
function short(value: number, decimals = 3): string {
  const s = show(value, decimals);
  return s.includes(',') ? s.replace(/0+$/, '').replace(/,$/, '') : s;
}

const list = (values: readonly number[], decimals = 3): string => `(${values.map((v) => short(v, decimals)).join('; ')})`;

/**
 * checkVector, and when nothing known matches but the answer is right to one decimal fewer, the
 * hint to round more finely (as checkNumber gives it for numbers).
 */
function checkRounded(typed: readonly number[], c: ListCheck<readonly number[]>): Verdict {
  const verdict = checkVector(typed, c);
  if (verdict.status !== 'wrong' || !verdict.hint.startsWith(c.otherwise)) return verdict;
  const coarse = 0.5 * 10 ** -(c.decimals - 1) * (1 + 1e-9);
  if (c.accept.some((v) => v.every((x, i) => Math.abs(typed[i]! - x) <= coarse))) {
    return { status: 'wrong', hint: `Fast, aber auf ${c.decimals} Nachkommastellen gerundet stimmt es noch nicht. Rechnen Sie mit ungerundeten Zwischenergebnissen und runden Sie erst am Schluss.` };
  }
  return verdict;
}

// ---- 8.1: the notes' fog, d = 0.015 and the colour (0, 0, 0.8) ----

const D = 0.015;
const FOG_COLOR = [0, 0, 0.8] as const;
const exp2 = (z: number, d = D): number => fogFactor('exp2', z, d, 1);

// The factor at z = 60.
const Z_FACTOR = 60;
const sAt60 = exp2(Z_FACTOR);

// The colour of a red pillar at z = 50.
const PILLAR = [0.9, 0.25, 0.2] as const;
const Z_COLOR = 50;
const sAt50 = exp2(Z_COLOR);
const blended = fogBlend(sAt50, PILLAR, FOG_COLOR);

// Half the colour left at z = 100, for exponential and for linear fog (fig-fog).
const Z_HALF = 100;
const S_HALF = 0.5;
const dHalf = fogDistance(S_HALF, 1) / Z_HALF;                 // e^(-(d z)^2) = s  <=>  d = sqrt(-ln s) / z
const dWithoutSquare = -Math.log(S_HALF) / Z_HALF;             // the mistake e^(-d z) = s
const endHalf = Z_HALF / (1 - S_HALF);                         // s = 1 - z / z_end
/**
 * Decimals of d the task asks for. Near z = 100 the two curves run almost parallel, so where they
 * cross moves far with d: d = 0,008 (three decimals, a step of the slider) crosses the line of
 * end 200 only near z = 118. Four decimals, typed into the slider's field, cross within 3 of z = 100.
 */
const D_DECIMALS = 4;
const D_DECIMALS_WORD = 'vier';
/** The end of linear fog is a whole number: 200; one slider step off (195, 205) moves the crossing by 7. */
const END_DECIMALS = 0;

/** The first z > 0 where the exponential curve falls below the linear one (their crossing in the plot), or null. */
export function fogCrossing(d: number, end: number): { z: number; s: number } | null {
  const above = (z: number) => fogFactor('exp2', z, d, end) > fogFactor('linear', z, d, end);
  for (let z = 1; z < Math.max(end, 1); z++) {
    if (!above(z) || above(z + 1)) continue;
    let [lo, hi] = [z, z + 1];
    for (let i = 0; i < 50; i++) [lo, hi] = above((lo + hi) / 2) ? [(lo + hi) / 2, hi] : [lo, (lo + hi) / 2];
    return { z: lo, s: fogFactor('exp2', lo, d, end) };
  }
  return null;
}
const crossingText = (d: number, end: number): string => {
  const c = fogCrossing(d, end);
  return c ? `die beiden Kurven schneiden sich bei z ≈ ${short(c.z, 1)}, s ≈ ${short(c.s, 3)}` : 'die beiden Kurven schneiden sich nicht';
};

// ---- 8.2: texture coordinates of the square's corners A (bottom left), B, C, D (top left) ----

type Wrap = 'REPEAT' | 'MIRRORED_REPEAT' | 'CLAMP_TO_EDGE';
type Point = readonly [number, number];
const CORNERS = ['a', 'b', 'c', 'd'] as const;

/** What the sampler reads for a coordinate outside [0, 1], by wrap mode (8.2). */
function wrap(mode: Wrap, x: number): number {
  if (mode === 'REPEAT') return x - Math.floor(x);
  if (mode === 'MIRRORED_REPEAT') {
    const m = x - 2 * Math.floor(x / 2);
    return m <= 1 ? m : 2 - m;
  }
  return Math.min(1, Math.max(0, x));
}

/**
 * The texture coordinates at the point (u, v) of the square (u to the right, v upwards, both in
 * [0, 1]), interpolated as the rasterizer does it in the two triangles A B C and A C D of putSquare.
 */
function interpolate([A, B, C, D]: readonly Point[], u: number, v: number): Point {
  const at = (k: 0 | 1) => (v <= u ? A![k] + u * (B![k] - A![k]) + v * (C![k] - B![k]) : A![k] + u * (C![k] - D![k]) + v * (D![k] - A![k]));
  return [at(0), at(1)];
}

/** The place of the image seen at (u, v) of the square: an image turned as asked, or as a mistake turns it. */
type Look = (u: number, v: number) => Point;
const UPSIDE_DOWN: Look = (u, v) => [u, 1 - v];
const UPRIGHT: Look = (u, v) => [u, v];
const TURNED: Look = (u, v) => [1 - u, 1 - v];
const MIRRORED: Look = (u, v) => [1 - u, v];

/** Sample points inside the square, off its edges and off the integer lines of the coordinates. */
const SAMPLES = Array.from({ length: 8 }, (_, i) => (i + 0.5) / 8);

/** True when the square, with these corners and this wrap mode, shows the image exactly as `look`. */
function shows(corners: readonly Point[], mode: Wrap, look: Look): boolean {
  return SAMPLES.every((u) => SAMPLES.every((v) => {
    const [s, t] = interpolate(corners, u, v);
    const [s0, t0] = look(u, v);
    return Math.abs(wrap(mode, s) - s0) <= 0.05 && Math.abs(wrap(mode, t) - t0) <= 0.05;
  }));
}

const cornersOf = (state: FigureState): Point[] => CORNERS.map((c) => [stateNumber(state, `${c}-s`), stateNumber(state, `${c}-t`)] as const);
const RIGHT_CORNERS: readonly Point[] = [[0, 1], [1, 1], [1, 0], [0, 0]];
const showPoint = ([s, t]: Point): string => `(${short(s, 2)}; ${short(t, 2)})`;

// ---- 8.2: CLAMP_TO_EDGE with the coordinates [-1, 2]^2 ----

const CLAMP_FROM = -1;
const CLAMP_TO = 2;
const copyStart = (0 - CLAMP_FROM) / (CLAMP_TO - CLAMP_FROM);   // where s = 0 lies along an edge, as a share of it
const copyEnd = (1 - CLAMP_FROM) / (CLAMP_TO - CLAMP_FROM);

export const exercises: Record<string, Exercise> = {
  // 8.1: the fog factor s = e^(-(d z)^2) at z = 60
  nebelfaktor: {
    kind: 'number',
    label: 's',
    figure: 'fig-fog',
    check: (value) => checkNumber(value, {
      exact: sAt60,
      decimals: 3,
      mistakes: [
        { value: Math.exp(-D * Z_FACTOR), hint: 'Im Exponenten steht das Quadrat (d·z)²; Sie haben e^(−d·z) gerechnet.' },
        { value: Math.exp(-D * Z_FACTOR * Z_FACTOR), hint: 'Quadriert wird das Produkt d·z, nicht nur z: (d·z)² = d²·z².' },
        { value: 1 - sAt60, hint: 'Das ist 1 − s, der Anteil der Nebelfarbe. Gefragt ist s, der Anteil der eigenen Farbe.' },
        { value: Math.exp((D * Z_FACTOR) ** 2), hint: 'Der Exponent ist negativ: s = e^(−(d·z)²) liegt zwischen 0 und 1.' },
      ],
      otherwise: 'Rechnen Sie der Reihe nach: erst das Produkt d·z, dann sein Quadrat, dann s = e hoch minus dieses Quadrat.',
    }),
    hints: [
      's = e^(−(d·z)²): Bilden Sie zuerst das Produkt aus Nebeldichte und Abstand.',
      `Hier ist d·z = ${short(D, 3)} · ${Z_FACTOR} = ${short(D * Z_FACTOR, 3)}; quadrieren Sie es, bevor es in den Exponenten kommt.`,
    ],
    solution: () => [
      `d·z = ${short(D, 3)} · ${Z_FACTOR} = ${short(D * Z_FACTOR, 3)}, (d·z)² = ${short((D * Z_FACTOR) ** 2, 4)}`,
      `s = e^(−${short((D * Z_FACTOR) ** 2, 4)}) = ${show(sAt60, 3)}`,
      `In ${Z_FACTOR} Einheiten Entfernung bleiben also ${short(100 * sAt60, 1)} % der eigenen Farbe, ${short(100 * (1 - sAt60), 1)} % sind Nebelfarbe. Bei z = 100 sind es nur noch ${short(100 * exp2(100), 1)} %.`,
    ],
  },

  // 8.1: interpolatedColor = s · computedColor + (1 − s) · fogColor at z = 50
  nebelfarbe: {
    kind: 'vector',
    label: 'interpolatedColor',
    components: ['Rot', 'Grün', 'Blau'],
    figure: 'fig-fog',
    check: (value) => checkRounded(value, {
      accept: [blended],
      decimals: 3,
      mistakes: [
        { value: fogBlend(1 - sAt50, PILLAR, FOG_COLOR), hint: 'Die Gewichte sind vertauscht: s gehört zur eigenen Farbe (computedColor), 1 − s zur Nebelfarbe.' },
        { value: PILLAR.map((c) => sAt50 * c), hint: 'Es fehlt der Anteil (1 − s) · fogColor der Nebelfarbe.' },
        { value: PILLAR.map((c, i) => sAt50 * c + FOG_COLOR[i]!), hint: 'Die Nebelfarbe geht nur mit dem Gewicht 1 − s ein, nicht ganz.' },
      ],
      otherwise: 'Berechnen Sie zuerst s für z = 50 und mischen Sie dann jede Komponente einzeln: s · eigene Farbe + (1 − s) · Nebelfarbe.',
    }),
    hints: [
      `Zuerst der Nebelfaktor: s = e^(−(${short(D, 3)} · ${Z_COLOR})²).`,
      `Mit s = ${show(sAt50, 4)} wird jede Komponente einzeln gemischt: s · computedColor + (1 − s) · fogColor.`,
    ],
    solution: () => [
      `s = e^(−(${short(D, 3)} · ${Z_COLOR})²) = e^(−${short((D * Z_COLOR) ** 2, 4)}) = ${show(sAt50, 4)}, 1 − s = ${show(1 - sAt50, 4)}`,
      `Rot: ${show(sAt50, 4)} · ${short(PILLAR[0])} + ${show(1 - sAt50, 4)} · ${short(FOG_COLOR[0])} = ${show(blended[0]!, 3)}`,
      `Grün: ${show(sAt50, 4)} · ${short(PILLAR[1])} + ${show(1 - sAt50, 4)} · ${short(FOG_COLOR[1])} = ${show(blended[1]!, 3)}`,
      `Blau: ${show(sAt50, 4)} · ${short(PILLAR[2])} + ${show(1 - sAt50, 4)} · ${short(FOG_COLOR[2])} = ${show(blended[2]!, 3)}`,
      `interpolatedColor = ${list(blended)}: Das Rot ist fast auf die Hälfte verblasst, und das Blau des Nebels ist schon deutlich beigemischt.`,
    ],
  },

  // 8.1, fig-fog: density d and end of linear fog such that s = 0.5 at z = 100 for both
  'nebel-haelfte': {
    kind: 'figure',
    figure: 'fig-fog',
    check: (state: FigureState): Verdict => {
      const d = stateNumber(state, 'nebeldichte-d');
      const end = stateNumber(state, 'linear-s-0-bei-z');
      const dOk = roundedRight(d, dHalf, D_DECIMALS);
      const endOk = roundedRight(end, endHalf, END_DECIMALS);
      const sExp = exp2(Z_HALF, d);
      const sLin = fogFactor('linear', Z_HALF, d, end);
      if (dOk && endOk) {
        return { status: 'right', text: `Richtig: Bei z = ${Z_HALF} ist s = ${show(sExp, 3)} (exponentiell) und s = ${show(sLin, 3)} (linear); ${crossingText(d, end)}, auf halber Höhe.` };
      }
      const near = (x: number) => closeTo(d, x, 3);
      let dHint: string;
      if (closeTo(d, dHalf, D_DECIMALS)) dHint = `Die Dichte stimmt auf ${D_DECIMALS_WORD} Nachkommastellen, aber die letzte der Stellen, die Sie angeben, ist falsch gerundet: d = √(ln 2) / ${Z_HALF} = ${show(dHalf, 7)}.`;
      else if (closeTo(d, Number(dHalf.toFixed(3)), 6)) dHint = `d = ${short(d)} ist die Dichte auf drei Nachkommastellen. Damit ist s bei z = ${Z_HALF} noch ${show(sExp, 3)}, und ${crossingText(d, endHalf)}: Nahe z = ${Z_HALF} laufen die Kurven fast parallel, so verschiebt schon die dritte Stelle von d ihren Schnittpunkt weit. Tippen Sie d auf ${D_DECIMALS_WORD} Nachkommastellen in sein Zahlenfeld; der Regler rückt nur in Tausendsteln vor.`;
      else if (near(D)) dHint = `Die Dichte steht noch auf d = ${short(D)} der Notizen; damit ist s bei z = ${Z_HALF} erst ${show(sExp, 3)}.`;
      else if (near(dWithoutSquare)) dHint = `Sie haben e^(−d·z) = ${short(S_HALF)} gelöst. Im Exponenten steht aber (d·z)², also (${Z_HALF} d)² = ln 2.`;
      else if (near(S_HALF / Z_HALF)) dHint = `Mit d = ${short(S_HALF / Z_HALF)} wird d·z = ${short(S_HALF)}, aber s ist e^(−(d·z)²) = ${show(sExp, 3)}, nicht d·z. Lösen Sie e^(−(${Z_HALF} d)²) = ${short(S_HALF)} nach d auf.`;
      else dHint = `Mit d = ${short(d, 5)} ist beim exponentiellen Nebel s bei z = ${Z_HALF} gleich ${show(sExp, 3)}, ${sExp < S_HALF ? 'der Nebel ist zu dicht' : 'der Nebel ist zu dünn'}. Lösen Sie e^(−(${Z_HALF} d)²) = ${short(S_HALF)} nach d auf.`;
      const endHint = Math.abs(end - Z_HALF) <= 2.5
        ? `Beim linearen Nebel ist s an der Grenzdistanz schon 0; bei z = ${Z_HALF} soll erst die Hälfte verschwunden sein.`
        : `Beim linearen Nebel ist bei z = ${Z_HALF} jetzt s = ${show(sLin, 3)}. Es gilt s = 1 − z / Grenzdistanz.`;
      if (dOk) return { status: 'wrong', hint: `Die Dichte stimmt. ${endHint}` };
      if (endOk) return { status: 'wrong', hint: `Der lineare Nebel stimmt. ${dHint}` };
      return { status: 'wrong', hint: `${dHint} ${endHint}` };
    },
    hints: [
      `Setzen Sie beide Formeln für z = ${Z_HALF} gleich ${short(S_HALF)} und lösen Sie nach der Unbekannten auf.`,
      `Exponentiell: e^(−(${Z_HALF} d)²) = ${short(S_HALF)} heisst (${Z_HALF} d)² = ln 2. Linear: 1 − ${Z_HALF} / Grenzdistanz = ${short(S_HALF)}.`,
    ],
    solution: () => {
      const typed = Number(dHalf.toFixed(D_DECIMALS));
      const coarse = Number(dHalf.toFixed(3));
      return [
        `Exponentiell: e^(−(${Z_HALF} d)²) = ${short(S_HALF)}, also (${Z_HALF} d)² = ln 2 = ${show(Math.LN2, 4)} und d = √(ln 2) / ${Z_HALF} = ${show(dHalf, 7)}, auf ${D_DECIMALS_WORD} Nachkommastellen ${show(typed, D_DECIMALS)}.`,
        `Linear: 1 − ${Z_HALF} / Grenzdistanz = ${short(S_HALF)}, also Grenzdistanz = ${short(endHalf)}.`,
        `Mit d = ${show(typed, D_DECIMALS)} zeigt die Abbildung bei z = ${Z_HALF} den Wert s = ${show(exp2(Z_HALF, typed), 3)}, und ${crossingText(typed, endHalf)}.`,
        `Mit d = ${short(coarse)}, auf drei Stellen gerundet, ist s bei z = ${Z_HALF} noch ${show(exp2(Z_HALF, coarse), 3)}, und ${crossingText(coarse, endHalf)}: Nahe z = ${Z_HALF} laufen die Kurven fast parallel, darum wandert ihr Schnittpunkt schon mit kleinen Änderungen von d weit.`,
        `Obwohl beide Nebel bei z = ${Z_HALF} gleich stark sind, verlaufen sie verschieden: Bei z = 50 lässt der exponentielle noch s = ${show(exp2(50, dHalf), 3)} übrig, der lineare nur noch ${show(fogFactor('linear', 50, dHalf, endHalf), 3)}.`,
      ];
    },
  },

  // 8.2, fig-texture: the picture once, upside down as without flipping it on loading
  'textur-spiegeln': {
    kind: 'figure',
    figure: 'fig-texture',
    check: (state: FigureState): Verdict => {
      const corners = cornersOf(state);
      const mode = state.get('wrap-modus');
      if (mode !== 'REPEAT' && mode !== 'MIRRORED_REPEAT' && mode !== 'CLAMP_TO_EDGE') throw new Error(`exercise: fig-texture has no wrap mode 'wrap-modus' (${[...state.keys()].join(', ')})`);
      if (shows(corners, mode, UPSIDE_DOWN)) {
        return { status: 'right', text: state.get('textur') === 'photo'
          ? 'Richtig: Die Sonne steht jetzt unten links, das Gras oben; links und rechts sind wie im Bild.'
          : 'Richtig. Wählen Sie als Textur das Bild des Hauses: Die Sonne steht dann unten links, das Gras oben.' };
      }
      if (shows(corners, mode, UPRIGHT)) return { status: 'wrong', hint: 'So steht das Bild aufrecht, wie nach dem Umdrehen beim Laden. Gesucht ist es ohne das Umdrehen: t muss oben 0 und unten 1 sein.' };
      if (shows(corners, mode, TURNED)) return { status: 'wrong', hint: 'Jetzt ist das Bild um 180° gedreht: Die Sonne steht unten rechts. Vertauscht werden nur oben und unten; s bleibt links 0 und rechts 1.' };
      if (shows(corners, mode, MIRRORED)) return { status: 'wrong', hint: 'Das ist links und rechts gespiegelt. Gesucht ist oben und unten vertauscht: s bleibt, wie es ist, nur t wird umgedreht.' };
      const extent = (k: 0 | 1) => Math.max(...corners.map((p) => p[k])) - Math.min(...corners.map((p) => p[k]));
      if (Math.abs(extent(0) - 1) > 0.01 || Math.abs(extent(1) - 1) > 0.01) {
        return { status: 'wrong', hint: 'Genau einmal heisst: s und t überstreichen von einer Ecke zur anderen je ein Intervall der Länge 1. Bei [0, 3] erscheinen drei Kopien in jeder Richtung.' };
      }
      return { status: 'wrong', hint: 'A ist die Ecke unten links, B unten rechts, C oben rechts, D oben links. Überlegen Sie für jede Ecke, welche Ecke des Bildes dort erscheinen soll, und geben Sie ihr deren Koordinaten.' };
    },
    hints: [
      'In der Textur liegt die linke untere Ecke des Bildes bei (0; 0), die rechte obere bei (1; 1). Jede Ecke des Quadrats zeigt die Stelle des Bildes, deren Koordinaten sie trägt.',
      'Ohne das Umdrehen beim Laden erschiene die oberste Bildzeile unten. Die unteren Ecken A und B brauchen also t = 1, die oberen C und D t = 0; s bleibt links 0 und rechts 1.',
    ],
    solution: () => [
      `A (unten links) = ${showPoint(RIGHT_CORNERS[0]!)}, B (unten rechts) = ${showPoint(RIGHT_CORNERS[1]!)}, C (oben rechts) = ${showPoint(RIGHT_CORNERS[2]!)}, D (oben links) = ${showPoint(RIGHT_CORNERS[3]!)}`,
      'Die untere Kante des Quadrats zeigt jetzt die oberste Zeile des Bildes (t = 1), die obere Kante die unterste (t = 0): Das Bild steht auf dem Kopf, die Sonne unten links.',
      'Mit REPEAT dürfen alle s oder alle t um dieselbe ganze Zahl verschoben sein, etwa t = 2 unten und t = 1 oben: Das Bild sieht dann gleich aus.',
      'Ein um 180° gedrehtes Bild sähe anders aus: Dort wären auch links und rechts vertauscht, die Sonne stünde unten rechts.',
    ],
  },

  // 8.2, fig-texture: CLAMP_TO_EDGE with the coordinates running from -1 to 2 (choice: predict, then look)
  'clamp-randtexel': {
    kind: 'choice',
    figure: 'fig-texture',
    options: [
      { value: 'drei-kopien', label: 'Drei Kopien der Textur in jeder Richtung, wie bei REPEAT.' },
      { value: 'gestreckt', label: 'Eine einzige Kopie, über das ganze Quadrat gestreckt.' },
      { value: 'randstreifen', label: 'Eine Kopie im mittleren Neuntel des Quadrats; rundherum setzen sich die Randtexel als Streifen fort, in den vier Ecken als einfarbige Flächen.' },
      { value: 'schwarz', label: 'Eine Kopie im mittleren Neuntel, rundherum Schwarz, weil es dort keine Texel gibt.' },
      { value: 'gespiegelt', label: 'Eine Kopie in der Mitte, rundherum gespiegelte Kopien.' },
    ],
    check: (value) => checkChoice(value, 'randstreifen', {
      randstreifen: 'Richtig: Nur wo s und t zwischen 0 und 1 liegen, erscheint die Textur; ausserhalb wird jede Koordinate auf 0 oder 1 beschnitten, und das Randtexel wiederholt sich.',
      'drei-kopien': 'So sieht es bei REPEAT aus. CLAMP_TO_EDGE wiederholt nichts: Jede Koordinate ausserhalb von [0, 1] wird auf 0 oder 1 beschnitten.',
      gestreckt: 'Die Koordinaten werden nicht umgerechnet, sondern beschnitten: Die Textur liegt dort, wo s und t zwischen 0 und 1 liegen, im mittleren Drittel jeder Richtung.',
      schwarz: 'Schwarz liefert nur eine unvollständige Textur. CLAMP_TO_EDGE liest ausserhalb von [0, 1] das nächste Randtexel.',
      gespiegelt: 'Das beschreibt MIRRORED_REPEAT. Bei CLAMP_TO_EDGE wird die Koordinate beschnitten, nicht gespiegelt.',
    }),
    hints: [
      'Überlegen Sie, wo auf dem Quadrat s und t zwischen 0 und 1 liegen: Nur dort erscheint die Textur unverändert.',
      'Links von dieser Stelle ist s < 0 und wird zu 0. Welche Texel werden dort gelesen, und wovon hängt ihre Farbe noch ab?',
    ],
    solution: () => [
      `s läuft längs der unteren Kante von ${short(CLAMP_FROM)} bis ${short(CLAMP_TO)}; zwischen 0 und 1 liegt es von ${short(copyStart * 100, 1)} % bis ${short(copyEnd * 100, 1)} % der Kante, also im mittleren Drittel. Ebenso t. Die Textur erscheint genau einmal, im mittleren Neuntel.`,
      'Links davon ist s < 0 und wird zu 0: In jeder Höhe wiederholt sich das Texel vom linken Rand der Textur, es entstehen waagrechte Streifen. Rechts ebenso mit dem rechten Rand; oben und unten wird t beschnitten, dort entstehen senkrechte Streifen.',
      'In den vier Ecken sind s und t beide beschnitten: Dort steht überall die Farbe eines Eckentexels, beim Schachbrett abwechselnd hell und rot.',
      'In der Texturabbildung: Knopf «Koordinaten [−1, 2]²» und Wrap-Modus CLAMP_TO_EDGE.',
    ],
  },
};
