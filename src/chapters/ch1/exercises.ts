// The exercises of chapter 1 (src/gl/exercise.ts): the order P·V·M (1.3), the camera by azimuth
// and elevation (1.4, figure), the default configuration's cube (1.4), the viewport
// transformation (1.7), rotation and translation in the current system (1.8.4, figure), the aspect
// ratio of MyFirst3D's view volume (1.8.6) and a normal with the wrong w (1.11).
import { checkChoice, checkNumber, checkVector, type Exercise, type FigureState, formatVector, show, stateNumber, type Verdict } from '../../gl';
import { azimuthElevation, Mat4, toDegrees, toRadians, Vec3, Vec4, viewportTransform } from '../../math';

const right: Verdict = { status: 'right' };
const wrong = (hint: string): Verdict => ({ status: 'wrong', hint });

/** The difference of two angles in degrees, in (−180, 180]. */
function angleDiff(a: number, b: number): number {
  const d = (((a - b) % 360) + 540) % 360 - 180;
  return d === -180 ? 180 : d;
}
/** Within half a slider step (plus a hair for the slider's rounding). */
const onStep = (value: number, target: number, step: number): boolean => Math.abs(value - target) <= step / 2 + 1e-9;
const onAngleStep = (value: number, target: number, step: number): boolean => Math.abs(angleDiff(value, target)) <= step / 2 + 1e-9;
const vec = (v: Vec3 | Vec4, d = 2): string => formatVector(v, d);
const vec4 = vec;

// ---------------------------------------------------------------- 1.4 Kamera nach Azimut und Elevation
/** The camera's place in the exercise: r, θ and φ follow from it. */
const CAMERA = new Vec3(-2, 2, 1);
const camera = (() => {
  const { azimuth, elevation } = azimuthElevation(CAMERA);
  return { r: CAMERA.length(), phi: azimuth, theta: elevation };
})();
/** Where lookAt2 puts the camera: the origin of the Kamera-System in world coordinates, V⁻¹·(0, 0, 0). */
const eyeOf = (r: number, phi: number, theta: number): Vec3 => Mat4.lookAt2(r, phi, theta).inverse().transform(Vec3.ZERO);

// ---------------------------------------------------------------- 1.4 Default-Konfiguration
const DEFAULT_Z = 0.9;
const DEFAULT_TILT = 60;
/** The triangle of MyFirst2D (1.8.3) with s = 1.2, as the figure draws it. */
const TRIANGLE_S = 1.2;
const triangleH = 0.5 * TRIANGLE_S * Math.sqrt(3);
const apex = new Vec3(0, (2 * triangleH) / 3, 0);
const baseCorner = new Vec3(TRIANGLE_S / 2, -triangleH / 3, 0);
const defaultM = Mat4.translate(0, 0, DEFAULT_Z).postMultiply(Mat4.rotate(DEFAULT_TILT, 1, 0, 0));
const apexMoved = defaultM.transform(apex);
const baseMoved = defaultM.transform(baseCorner);
/** Where the tilted figure leaves the cube: the height y (in the figure) at which z reaches 1. */
const cutY = (1 - DEFAULT_Z) / Math.sin(toRadians(DEFAULT_TILT));

// ---------------------------------------------------------------- 1.7 Viewport
const VIEWPORT = { x0: 100, y0: 50, width: 800, height: 600 } as const;
const NDC = new Vec3(0.5, -0.25, 0);
const pixel = viewportTransform(NDC, VIEWPORT);

// ---------------------------------------------------------------- 1.8.4 Drehen, dann verschieben
const TARGET = new Vec3(-1, 1, 0);
/** Where the left picture's M = R(φ)·T(d) puts the origin of the Objekt-System. */
const originOf = (phi: number, d: number): Vec3 => Mat4.rotate(phi, 0, 0, 1).postMultiply(Mat4.translate(d, 0, 0)).transform(Vec3.ZERO);
const targetDistance = TARGET.length();
/** The angle of a point of the xy-plane from the x-axis, in degrees. */
const polarAngle = (p: Vec3): number => toDegrees(Math.atan2(p.y, p.x));
const targetAngle = polarAngle(TARGET);
/** Slider steps of fig-transform-order: 1° and 0.1 give the origin to within this. */
const ORIGIN_TOLERANCE = 0.05;

// ---------------------------------------------------------------- 1.8.6 Seitenverhältnis
const CANVAS = { width: 800, height: 500 } as const;
const X_RIGHT = 3;
const aspect = CANVAS.height / CANVAS.width;
const yTop = aspect * X_RIGHT;

// ---------------------------------------------------------------- 1.11 Normale mit w = 1
const SHIFT = new Vec3(2, 1, -1);
const NORMAL = new Vec4(0.6, 0.8, 0, 0);
const T = Mat4.translate(SHIFT);
const normalRight = T.transform(NORMAL);
const normalWrong = T.transform(new Vec4(NORMAL.x, NORMAL.y, NORMAL.z, 1));
const wrongTurn = NORMAL.xyz().angle(normalWrong.xyz());

export const exercises: Record<string, Exercise> = {
  // 1.3: the three matrices in the order they act on a point
  'reihenfolge-pvm': {
    kind: 'choice',
    figure: 'fig-pipeline',
    options: [
      { value: 'm-v-p', label: 'M · V · P · x' },
      { value: 'p-v-m', label: 'P · V · M · x' },
      { value: 'p-m-v', label: 'P · M · V · x' },
      { value: 'v-m-p', label: 'V · M · P · x' },
    ],
    check: (value) => checkChoice(value, 'p-v-m', {
      'p-v-m': 'M bringt x ins Welt-System, V von dort ins Kamera-System, und erst dann projiziert P. Die Matrix, die zuerst wirkt, steht rechts, direkt beim Vektor.',
      'm-v-p': 'Das ist die Reihenfolge, in der man die Matrizen aufzählt, nicht die, in der sie wirken. Bei Spaltenvektoren wirkt zuerst die Matrix, die unmittelbar links vom Vektor steht; hier wäre das P, angewandt auf Objekt-Koordinaten.',
      'p-m-v': 'Hier wirkt V zuerst, und zwar auf die Objekt-Koordinaten x. V rechnet aber Welt-Koordinaten um (1.2); die liefert erst M nach (1.1).',
      'v-m-p': 'Hier wirkt P zuerst, auf die Objekt-Koordinaten. P gehört aber auf die Koordinaten im Kamera-System, denn die Bildebene liegt in diesem System.',
    }),
    hints: [
      'Bei Spaltenvektoren wirkt die Matrix zuerst, die direkt links vom Vektor steht.',
      'Gehen Sie die Systeme der Reihe nach durch: Objekt-System → Welt-System (1.1) → Kamera-System (1.2) → Projektion.',
    ],
    solution: () => [
      'X = M · x rechnet die Objekt-Koordinaten ins Welt-System um (1.1).',
      'x′ = V · X = V · M · x rechnet weiter ins Kamera-System um (1.2).',
      'Projiziert wird im Kamera-System: P · x′ = P · V · M · x. Gelesen wird das Produkt von rechts nach links.',
      'Die Abbildung «Ein Vertex auf seinem Weg durch die Pipeline» zeigt die Zwischenstufen Schritt für Schritt: zuerst x′ = V · M · x, dann die Clip-Koordinaten P · x′.',
    ],
  },

  // 1.4: azimuth, elevation and distance of a camera at a given point (figure state)
  'kamera-position': {
    kind: 'figure',
    figure: 'fig-azimuth-elevation',
    check: (state: FigureState) => {
      const phi = stateNumber(state, 'azimut');
      const theta = stateNumber(state, 'elevation');
      const r = stateNumber(state, 'distanz-r');
      if (!onStep(r, camera.r, 0.1)) {
        return wrong('Die Distanz stimmt noch nicht. Die Kamera steht im Abstand r = |c| vom Nullpunkt, also r = √(x² + y² + z²) mit allen drei Koordinaten von c.');
      }
      if (!onAngleStep(theta, camera.theta, 1)) {
        if (onAngleStep(theta, 90 - camera.theta, 1)) return wrong('Die Elevation ist der Winkel über der xz-Ebene, nicht der Winkel zur y-Achse: sin θ = y / r.');
        if (onAngleStep(theta, -camera.theta, 1)) return wrong('Die Elevation hat das falsche Vorzeichen: c liegt über der xz-Ebene (y > 0), also ist θ positiv.');
        return wrong('Die Elevation stimmt noch nicht. Die mittlere Komponente von c ist r sin θ.');
      }
      if (!onAngleStep(phi, camera.phi, 1)) {
        if (onAngleStep(phi, -camera.phi, 1)) return wrong('Der Azimut hat das falsche Vorzeichen: Mit diesem Winkel stünde die Kamera bei positivem x. Ein negatives x verlangt sin φ < 0.');
        const swapped = toDegrees(Math.atan2(CAMERA.z, CAMERA.x));     // tan φ = z/x instead of x/z
        if (onAngleStep(phi, swapped, 1) || onAngleStep(phi, swapped + 180, 1)) {
          return wrong('Der Azimut wird von der positiven z-Achse aus gemessen: Zu x gehört sin φ, zu z gehört cos φ, also tan φ = x / z und nicht z / x.');
        }
        if (onAngleStep(phi, camera.phi + 180, 1)) return wrong('Der Tangens legt φ nur bis auf 180° fest. Hier ist z > 0, also cos φ > 0: Die Kamera steht auf der Seite der positiven z-Achse.');
        return wrong('Der Azimut stimmt noch nicht. Teilen Sie die erste Komponente von c durch die dritte: r cos θ fällt heraus, es bleibt tan φ.');
      }
      return right;
    },
    hints: [
      'Vergleichen Sie c Komponente für Komponente mit r · (cos θ sin φ, sin θ, cos θ cos φ).',
      'Die Länge von c ist r, denn die Kamera liegt auf der Kugel mit Radius r. Die mittlere Komponente ergibt dann sin θ = y / r.',
      'Für den Azimut teilen Sie die erste Komponente durch die dritte: tan φ = x / z. Achten Sie auf die Vorzeichen von x und z.',
    ],
    solution: () => {
      const eye = eyeOf(camera.r, camera.phi, camera.theta);
      return [
        `c = ${vec(CAMERA, 0)}, also r = |c| = √(${CAMERA.x ** 2} + ${CAMERA.y ** 2} + ${CAMERA.z ** 2}) = ${show(camera.r, 0)}.`,
        `sin θ = y / r = ${show(CAMERA.y, 0)} / ${show(camera.r, 0)}, θ = ${show(camera.theta, 1)}°.`,
        `tan φ = x / z = ${show(CAMERA.x, 0)} / ${show(CAMERA.z, 0)} mit z > 0, also φ = ${show(camera.phi, 1)}° (wegen x < 0 steht die Kamera auf der Seite der negativen x-Achse).`,
        `In der Abbildung: Azimut ${show(Math.round(camera.phi), 0)}°, Elevation ${show(Math.round(camera.theta), 0)}°, Distanz r = ${show(camera.r, 1)}. Die Anzeige «Kamera-Position» nennt dann ${vec(eyeOf(camera.r, Math.round(camera.phi), Math.round(camera.theta)))}; genau ist es ${vec(eye)}.`,
      ];
    },
  },

  // 1.4: the default configuration: a figure partly outside the cube (choice, then the figure)
  'default-wuerfel': {
    kind: 'choice',
    figure: 'fig-default-config',
    options: [
      { value: 'gleich', label: 'Das Bild bleibt, wie es ist: Die z-Koordinaten haben in der Default-Konfiguration keinen Einfluss.' },
      { value: 'gestaucht', label: 'Das Dreieck erscheint in der Höhe gestaucht, aber vollständig.' },
      { value: 'gestaucht-abgeschnitten', label: 'Das Dreieck erscheint in der Höhe gestaucht, und sein oberer Teil fehlt.' },
      { value: 'kleiner', label: 'Das ganze Dreieck erscheint kleiner, weil es weiter von der Kamera weg ist.' },
      { value: 'weg', label: 'Das Dreieck verschwindet ganz, weil es den Würfel verlässt.' },
    ],
    check: (value) => checkChoice(value, 'gestaucht-abgeschnitten', {
      'gestaucht-abgeschnitten': `Die Neigung verkürzt die Höhe auf cos ${DEFAULT_TILT}° = ${show(Math.cos(toRadians(DEFAULT_TILT)), 1)} ihrer Länge, und die Spitze kommt nach z = ${show(apexMoved.z, 2)} > 1: Dieser Teil liegt ausserhalb des Würfels und wird abgeschnitten.`,
      gleich: 'Die Verschiebung in z allein änderte das Bild tatsächlich nicht. Aber das geneigte Dreieck reicht mit seiner Spitze über z = 1 hinaus, und die Neigung verkürzt seine Höhe.',
      gestaucht: `Die Stauchung stimmt. Aber rechnen Sie nach, wo die Spitze hinkommt: z = ${show(DEFAULT_Z, 1)} + y · sin ${DEFAULT_TILT}°. Der Sichtbereich endet bei z = 1.`,
      kleiner: 'Bei der Orthogonalprojektion hängt die Grösse des Bildes nicht vom Abstand ab; erst die Zentralprojektion verkleinert entfernte Figuren.',
      weg: `Nicht das ganze Dreieck: Seine unteren Ecken kommen nur nach z = ${show(baseMoved.z, 2)}, sie liegen im Würfel.`,
    }),
    hints: [
      'Die Default-Konfiguration projiziert orthogonal auf die xy-Ebene; sichtbar ist nur, was im Würfel von −1 bis 1 liegt.',
      `Die Neigung um die x-Achse bringt einen Punkt (x, y, 0) des Dreiecks nach (x, y · cos ${DEFAULT_TILT}°, y · sin ${DEFAULT_TILT}°), die Verschiebung addiert ${show(DEFAULT_Z, 1)} zu z.`,
    ],
    solution: () => [
      `Das Dreieck (Seitenlänge ${show(TRIANGLE_S, 1)}) hat die Spitze C = ${vec(apex)} und unten die Ecken mit y = ${show(baseCorner.y, 2)}.`,
      `Geneigt und verschoben: C kommt nach ${vec(apexMoved)}, die unteren Ecken nach z = ${show(baseMoved.z, 2)}.`,
      `Im Bild zählen nur x und y: Alle Höhen werden mit cos ${DEFAULT_TILT}° = ${show(Math.cos(toRadians(DEFAULT_TILT)), 1)} multipliziert, das Dreieck erscheint halb so hoch.`,
      `Wo z > 1 wird, wird abgeschnitten: für y > (1 − ${show(DEFAULT_Z, 1)}) / sin ${DEFAULT_TILT}° = ${show(cutY, 2)}. Der obere Teil des Dreiecks fehlt also im Bild.`,
      `Stellen Sie in der Abbildung «z der Figur» auf ${show(DEFAULT_Z, 2)} und die Neigung auf ${DEFAULT_TILT}°: Links ragt die Spitze oben aus dem Würfel, rechts fehlt sie.`,
    ],
  },

  // 1.7: the viewport transformation of a point in normalised coordinates (vector)
  'viewport-pixel': {
    kind: 'vector',
    label: 'Pixel',
    components: ['x', 'y'],
    figure: 'fig-pipeline',
    check: (value) => checkVector(value, {
      accept: [[pixel.x, pixel.y]],
      decimals: 1,
      mistakes: [
        { value: [VIEWPORT.x0 + NDC.x * VIEWPORT.width, VIEWPORT.y0 + NDC.y * VIEWPORT.height], hint: 'Die normierten Koordinaten laufen von −1 bis 1. Erst (x + 1) / 2 läuft von 0 bis 1 und gibt den Anteil der Breite.' },
        { value: [VIEWPORT.x0 + (NDC.x + 1) * VIEWPORT.width, VIEWPORT.y0 + (NDC.y + 1) * VIEWPORT.height], hint: 'x + 1 läuft von 0 bis 2; für den Anteil der Breite fehlt noch der Faktor 1/2.' },
        { value: [pixel.x - VIEWPORT.x0, pixel.y - VIEWPORT.y0], hint: 'Die Anteile stimmen, aber der Viewport beginnt nicht in der Ecke des Fensters: Es fehlt die linke untere Ecke (x₀, y₀).' },
        { value: [pixel.x, VIEWPORT.y0 + ((1 - NDC.y) / 2) * VIEWPORT.height], hint: 'In OpenGL zählen die Zeilen von unten nach oben: y = −1 ist der untere Rand des Viewports.' },
        { value: [VIEWPORT.x0 + ((NDC.x + 1) / 2) * VIEWPORT.height, VIEWPORT.y0 + ((NDC.y + 1) / 2) * VIEWPORT.width], hint: 'Breite und Höhe sind vertauscht: x gehört zur Breite w, y zur Höhe h.' },
      ],
      otherwise: 'Setzen Sie die normierten Koordinaten in die beiden Formeln der Viewport-Transformation ein.',
    }),
    hints: [
      'x = −1 ist der linke, x = 1 der rechte Rand des Viewports; (x + 1) / 2 ist der Anteil der Breite, der links vom Punkt liegt.',
      'x_pixel = x₀ + (x + 1)/2 · w und y_pixel = y₀ + (y + 1)/2 · h.',
    ],
    solution: () => [
      `x_pixel = ${VIEWPORT.x0} + (${show(NDC.x, 1)} + 1)/2 · ${VIEWPORT.width} = ${VIEWPORT.x0} + ${show((NDC.x + 1) / 2, 2)} · ${VIEWPORT.width} = ${show(pixel.x, 0)}`,
      `y_pixel = ${VIEWPORT.y0} + (${show(NDC.y, 2)} + 1)/2 · ${VIEWPORT.height} = ${VIEWPORT.y0} + ${show((NDC.y + 1) / 2, 3)} · ${VIEWPORT.height} = ${show(pixel.y, 0)}`,
      `Der Punkt kommt ins Pixel (${show(pixel.x, 0)}; ${show(pixel.y, 0)}), gezählt von der linken unteren Ecke des Fensters. In der Abbildung zur Pipeline ist das der Schritt «Viewport-Transformation».`,
    ],
  },

  // 1.8.4: first rotate, then translate along the turned x-axis (figure state)
  'drehen-verschieben': {
    kind: 'figure',
    figure: 'fig-transform-order',
    check: (state: FigureState) => {
      const phi = stateNumber(state, 'drehwinkel-phi');
      const d = stateNumber(state, 'verschiebung-d');
      const O = originOf(phi, d);
      if (O.distance(TARGET) <= ORIGIN_TOLERANCE) return right;
      const distanceRight = Math.abs(O.length() - targetDistance) <= ORIGIN_TOLERANCE;
      if (distanceRight && O.distance(new Vec3(-TARGET.x, TARGET.y, 0)) <= ORIGIN_TOLERANCE) {
        return wrong('Der Nullpunkt liegt rechts der y-Achse statt links. Für x < 0 und y > 0 muss die gedrehte x-Achse in den zweiten Quadranten zeigen: φ zwischen 90° und 180°.');
      }
      if (distanceRight && O.distance(new Vec3(TARGET.x, -TARGET.y, 0)) <= ORIGIN_TOLERANCE) {
        return wrong('Der Nullpunkt liegt unter der x-Achse statt darüber. Ein negativer Drehwinkel dreht im Uhrzeigersinn.');
      }
      if (distanceRight) return wrong(`Der Abstand vom Nullpunkt stimmt, die Richtung noch nicht. Die Verschiebung geht längs der um φ gedrehten x-Achse, der Nullpunkt landet also bei (d cos φ, d sin φ).`);
      if (O.length() > 1e-9 && Math.abs(angleDiff(polarAngle(O), targetAngle)) <= 2) {
        return wrong('Die Richtung stimmt, der Abstand noch nicht. Der Nullpunkt kommt um |d| vom Ursprung weg; der Punkt (−1, 1) ist √2 vom Ursprung entfernt.');
      }
      return wrong('Der Nullpunkt des Objekt-Systems ist noch nicht im Punkt (−1, 1). Überlegen Sie, wohin die Drehung die x-Achse zeigen lassen muss und wie weit dann verschoben wird.');
    },
    hints: [
      'Im linken Bild wird die Translation im gedrehten System ausgeführt: Sie geht längs der um φ gedrehten x-Achse.',
      'Der Nullpunkt des Objekt-Systems landet bei (d cos φ, d sin φ). Das ist die vierte Spalte der Matrix M = R · T.',
      'Der Punkt (−1, 1) hat vom Ursprung den Abstand √2 und liegt im zweiten Quadranten.',
    ],
    solution: () => {
      const step = originOf(Math.round(targetAngle), Math.round(targetDistance * 10) / 10);
      return [
        'Erst drehen, dann verschieben: M = R(φ) · T(d, 0, 0), der Nullpunkt des Objekt-Systems kommt nach (d cos φ, d sin φ).',
        `Gesucht ist d cos φ = ${show(TARGET.x, 0)}, d sin φ = ${show(TARGET.y, 0)}: also d = √2 ≈ ${show(targetDistance, 2)} und φ = ${show(targetAngle, 0)}°.`,
        `Mit den Schritten der Regler: φ = ${show(Math.round(targetAngle), 0)}°, d = ${show(Math.round(targetDistance * 10) / 10, 1)} ergibt (${show(step.x, 2)}; ${show(step.y, 2)}). Ebenso gut geht d = −${show(Math.round(targetDistance * 10) / 10, 1)} mit φ = ${show(Math.round(targetAngle) - 180, 0)}°: Die Achse zeigt dann in die Gegenrichtung, und man verschiebt rückwärts.`,
        'Im rechten Bild lässt sich das nicht erreichen: Dort wird zuerst längs der ursprünglichen x-Achse verschoben, der Nullpunkt liegt immer bei (d, 0), und die Drehung dreht nur das Dreieck um diesen Punkt.',
      ];
    },
  },

  // 1.8.6: ytop for an undistorted picture (number)
  seitenverhaeltnis: {
    kind: 'number',
    label: 'ytop',
    figure: 'fig-my-first-3d',
    check: (value) => checkNumber(value, {
      exact: yTop,
      decimals: 2,
      mistakes: [
        { value: X_RIGHT / aspect, hint: 'aspect ist Höhe durch Breite, hier also kleiner als 1: Die Zeichenfläche ist breiter als hoch, also muss auch der Sichtbereich weniger hoch als breit sein.' },
        { value: aspect, hint: 'aspect ist nur das Verhältnis. Die Grenze selbst ist ytop = aspect · xright.' },
        { value: 2 * yTop, hint: 'Das ist die ganze Höhe ytop − ybottom des Sichtbereiches. Er liegt symmetrisch zum Nullpunkt, ytop ist die Hälfte davon.' },
      ],
      otherwise: 'Der Sichtbereich muss dasselbe Verhältnis von Höhe zu Breite haben wie die Zeichenfläche.',
    }),
    hints: [
      'Unverzerrt ist das Bild, wenn (ytop − ybottom) / (xright − xleft) = height / width ist.',
      'Mit aspect = height / width setzt man ybottom = aspect · xleft und ytop = aspect · xright.',
    ],
    solution: () => [
      `aspect = height / width = ${CANVAS.height} / ${CANVAS.width} = ${show(aspect, 3)}`,
      `ytop = aspect · xright = ${show(aspect, 3)} · ${X_RIGHT} = ${show(yTop, 3)}, ebenso ybottom = aspect · xleft = −${show(yTop, 3)}.`,
      `Kontrolle: (ytop − ybottom) / (xright − xleft) = ${show(2 * yTop, 2)} / ${2 * X_RIGHT} = ${show(aspect, 3)}.`,
    ],
  },

  // 1.11: a normal translated with w = 1 by mistake (choice, then the figure)
  'normale-verschieben': {
    kind: 'choice',
    figure: 'fig-homogeneous',
    options: [
      { value: 'unveraendert', label: 'Nichts: Eine Translation ändert Richtungen nie, die Normale bleibt (0,6; 0,8; 0).' },
      { value: 'verschoben', label: 'Die Normale wird wie ein Punkt um a verschoben und zeigt danach schräg von der Fläche weg.' },
      { value: 'umgekehrt', label: 'Die Normale kehrt ihre Richtung um.' },
      { value: 'laenger', label: 'Die Normale behält ihre Richtung und wird nur länger.' },
    ],
    check: (value) => checkChoice(value, 'verschoben', {
      verschoben: `Mit w = 1 holt die vierte Spalte die Verschiebung in die Summe: T · (0,6; 0,8; 0; 1) = ${vec4(normalWrong, 1)}. Diese Richtung ist um ${show(wrongTurn, 0)}° gegen die richtige Normale verdreht.`,
      unveraendert: 'Das gilt nur, solange die Normale w = 0 hat. Mit w = 1 rechnet die Matrix sie wie einen Punkt.',
      umgekehrt: 'Umkehren liesse sich die Normale nur durch einen negativen Faktor. Die Translation addiert dagegen zu jeder Komponente etwas: mit w = 1 die Einträge a₁, a₂, a₃ der vierten Spalte.',
      laenger: `Dazu müsste a ein Vielfaches der Normalen sein. Hier wird a = ${vec(SHIFT, 0)} addiert, und das zeigt in eine ganz andere Richtung.`,
    }),
    hints: [
      'Rechnen Sie T · (n₁, n₂, n₃, w) mit w = 1 aus: Jede Zeile ergibt eine Komponente plus w mal einen Eintrag der vierten Spalte.',
      'Vergleichen Sie das Ergebnis mit der Rechnung für einen Punkt.',
    ],
    solution: () => [
      `Richtig, mit w = 0: T · (0,6; 0,8; 0; 0) = ${vec4(normalRight, 1)}, die Normale bleibt.`,
      `Falsch, mit w = 1: T · (0,6; 0,8; 0; 1) = ${vec4(normalWrong, 1)}. Die Normale wird behandelt wie ein Punkt und um a = ${vec(SHIFT, 0)} verschoben.`,
      `Die neue Richtung ${vec(normalWrong.xyz(), 1)} weicht um ${show(wrongTurn, 0)}° von der Normalen ab; eine damit berechnete Beleuchtung wäre falsch.`,
      'Schalten Sie in der Abbildung «Normale fälschlich mit w = 1» ein: Der Pfeil der Normalen kippt von der Fläche weg, und die Anzeige «Normale» zeigt dieselbe Rechnung.',
    ],
  },
};
