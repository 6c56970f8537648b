import type { ChapterAnswers } from './answers';

const kamera = (q: string) => ({ figure: q.replace(/(^|&)/g, '$1fig-azimuth-elevation.').replace(/^/, '?') });
const drehen = (q: string) => ({ figure: q.replace(/(^|&)/g, '$1fig-transform-order.').replace(/^/, '?') });

export const answers: ChapterAnswers = {
  'reihenfolge-pvm': {
    right: ['p-v-m'],
    wrong: [
      { input: 'm-v-p', hint: 'unmittelbar links vom Vektor' },
      { input: 'p-m-v', hint: 'Welt-Koordinaten' },
      { input: 'v-m-p', hint: 'Kamera-System' },
    ],
  },
  'kamera-position': {
    initial: { azimut: '40', elevation: '30', 'distanz-r': '4' },
    right: [
      kamera('azimut=-63&elevation=42&distanz-r=3'),
      kamera('azimut=-63.4&elevation=41.8&distanz-r=3'),
      kamera('azimut=-63.43&elevation=41.81&distanz-r=3'),
    ],
    wrong: [
      { input: kamera('azimut=-63&elevation=42'), hint: 'Distanz' },
      { input: kamera('azimut=-63&elevation=42&distanz-r=2.2'), hint: 'allen drei Koordinaten' },
      { input: kamera('azimut=-63&elevation=48&distanz-r=3'), hint: 'xz-Ebene' },
      { input: kamera('azimut=-63&elevation=-42&distanz-r=3'), hint: 'Vorzeichen' },
      { input: kamera('azimut=63&elevation=42&distanz-r=3'), hint: 'sin φ < 0' },
      { input: kamera('azimut=-27&elevation=42&distanz-r=3'), hint: 'tan φ = x / z' },
      { input: kamera('azimut=153&elevation=42&distanz-r=3'), hint: 'z-Achse' },
      { input: kamera('azimut=117&elevation=42&distanz-r=3'), hint: '180°' },
      { input: kamera('azimut=40&elevation=42&distanz-r=3'), hint: 'tan φ' },
    ],
  },
  'default-wuerfel': {
    right: ['gestaucht-abgeschnitten'],
    wrong: [
      { input: 'gleich', hint: 'über z = 1' },
      { input: 'gestaucht', hint: 'Spitze' },
      { input: 'kleiner', hint: 'Orthogonalprojektion' },
      { input: 'weg', hint: 'unteren Ecken' },
    ],
  },
  'viewport-pixel': {
    right: [['700', '275'], ['700,0', '275,0'], [' 700 ', '275.0'], ['700,00', '275,000']],
    wrong: [
      { input: ['500', '-100'], hint: '(x + 1) / 2' },
      { input: ['700.04', '274.96'], hint: 'falsch gerundet' },
      { input: ['1300', '500'], hint: 'Faktor 1/2' },
      { input: ['600', '225'], hint: 'linke untere Ecke' },
      { input: ['700', '425'], hint: 'von unten nach oben' },
      { input: ['550', '350'], hint: 'vertauscht' },
      { input: ['-700', '-275'], hint: 'Vorzeichen' },
      { input: ['700', '300'], hint: '2. Komponente' },
      { input: ['640', '360'], hint: 'Formeln der Viewport-Transformation' },
    ],
  },
  'drehen-verschieben': {
    initial: { 'drehwinkel-phi': '40', 'verschiebung-d': '1.2' },
    right: [
      drehen('drehwinkel-phi=135&verschiebung-d=1.4'),
      drehen('drehwinkel-phi=135&verschiebung-d=1.41'),
      drehen('drehwinkel-phi=134&verschiebung-d=1.4'),
      drehen('drehwinkel-phi=-45&verschiebung-d=-1.4'),
    ],
    wrong: [
      { input: drehen('drehwinkel-phi=45&verschiebung-d=1.4'), hint: 'zweiten Quadranten' },
      { input: drehen('drehwinkel-phi=-135&verschiebung-d=1.4'), hint: 'unter der x-Achse' },
      { input: drehen('drehwinkel-phi=-45&verschiebung-d=1.4'), hint: 'Richtung noch nicht' },
      { input: drehen('drehwinkel-phi=135&verschiebung-d=1'), hint: 'Abstand noch nicht' },
      { input: drehen('drehwinkel-phi=135&verschiebung-d=2'), hint: '√2' },
      { input: drehen('drehwinkel-phi=90&verschiebung-d=1'), hint: 'noch nicht im Punkt' },
      { input: drehen(''), hint: 'noch nicht im Punkt' },
    ],
  },
  seitenverhaeltnis: {
    right: ['1,875', '1.875', '1,88', ' 1.88 ', '15/8'],
    wrong: [
      { input: '4,8', hint: 'Höhe durch Breite' },
      { input: '0,625', hint: 'aspect · xright' },
      { input: '3,75', hint: 'ganze Höhe' },
      { input: '-1,875', hint: 'Vorzeichen' },
      { input: '1,9', hint: 'Fast' },
      { input: '3', hint: 'Verhältnis' },
    ],
  },
  'normale-verschieben': {
    right: ['verschoben'],
    wrong: [
      { input: 'unveraendert', hint: 'w = 0' },
      { input: 'umgekehrt', hint: 'negativen Faktor' },
      { input: 'laenger', hint: 'Vielfaches' },
    ],
  },
};
