import type { ChapterAnswers } from './answers';

const spur = (q: string) => ({ figure: `?${q.split('&').map((p) => `fig-trace-points.${p}`).join('&')}` });

export const answers: ChapterAnswers = {
  spurpunkt: {
    initial: { azimut: '40', elevation: '25', 'a-x1': '2', 'a-x2': '5', 'a-x3': '10', 'b-x1': '6', 'b-x2': '1', 'b-x3': '4' },
    right: [
      spur('b-x3=5'),
      spur('b-x3=5.01'),
      spur('b-x1=4&b-x2=3&b-x3=7.5'),
      spur('b-x1=10&b-x2=-3&b-x3=0'),
      spur('b-x3=5&azimut=-20&elevation=60'),
    ],
    wrong: [
      { input: spur('b-x3=-5'), hint: 'B − A' },
      { input: spur('b-x3=0'), hint: 'B selbst' },
      { input: spur('b-x3=10'), hint: 'parallel' },
      { input: spur('a-x1=3&b-x3=5'), hint: 'Lassen Sie A' },
      { input: spur('b-x1=2&b-x2=5&b-x3=10'), hint: 'fällt mit A zusammen' },
      { input: spur('b-x3=4'), hint: 'Parameter t' },
      { input: spur('b-x3=6'), hint: 'Spurpunkt liegt jetzt bei' },
    ],
  },
  cheops: {
    right: ['63,5', '63.5', '63,5°', ' 63.50 ', '63,496', '63,4961'],
    wrong: [
      { input: '116,5', hint: 'Nebenwinkel' },
      { input: '1,108', hint: 'Bogenmass' },
      { input: '63,4', hint: 'ungerundeten' },
      { input: '63.45', hint: 'falsch gerundet' },
      { input: '-63,5', hint: 'Vorzeichen' },
      { input: '60', hint: 'Nullpunkt' },
    ],
  },
  orthogonalzerlegung: {
    right: [['10/3', '-10/3', '5/3'], ['3,33', '-3,33', '1,67'], ['3.333', '−3.333', '1.667'], ['3,3333', '-3,3333', '1,6667']],
    wrong: [
      { input: ['2/3', '4/3', '4/3'], hint: 'a₁' },
      { input: ['2', '-6', '-1'], hint: '|b|²' },
      { input: ['-2', '-14', '-9'], hint: 'kein Einheitsvektor' },
      { input: ['-10/3', '10/3', '-5/3'], hint: 'Vorzeichen' },
      { input: ['3,33', '-3,33', '2'], hint: '3. Komponente' },
      { input: ['3', '-3', '2'], hint: 'senkrecht' },
    ],
  },
  dreiecksnormale: {
    right: [['2', '-4', '5'], ['2,0', '−4,0', '5,0'], [' 2 ', '-4.00', '5']],
    wrong: [
      { input: ['-2', '4', '1'], hint: 'Ortsvektoren' },
      { input: ['2', '4', '5'], hint: 'zweite Komponente' },
      { input: ['0,298', '-0,596', '0,745'], hint: 'Normierung' },
      { input: ['-2', '4', '-5'], hint: 'Vorzeichen' },
      { input: ['2', '-4', '3'], hint: '3. Komponente' },
      { input: ['1', '2', '3'], hint: 'Kanten' },
    ],
  },
  'lookat-achse': {
    right: [['-0,2357', '0,9428', '-0,2357'], ['-0,24', '0,94', '-0,24'], ['-0.236', '0.943', '-0.236']],
    wrong: [
      { input: ['0,7071', '0', '-0,7071'], hint: 'x′-Achse' },
      { input: ['0,667', '0,333', '0,667'], hint: 'z′-Achse' },
      { input: ['0', '1', '0'], hint: 'up-Vektor' },
      { input: ['-2', '8', '-2'], hint: 'Länge 1' },
      { input: ['-0,222', '0,889', '-0,222'], hint: 'Länge 1' },
      { input: ['0,2357', '-0,9428', '0,2357'], hint: 'Vorzeichen' },
      { input: ['0,5', '0,5', '0,5'], hint: 'Tabelle' },
    ],
  },
  'diffuse-helligkeit': {
    right: ['0,33', '0.33', '0,327', '0,3266', ' 0.32660 '],
    wrong: [
      { input: '1,6', hint: 'Einheitsvektor' },
      { input: ' 0.326 ', hint: 'falsch gerundet' },
      { input: '0,82', hint: 'cos α' },
      { input: '0', hint: 'L − D' },
      { input: '0,23', hint: 'Sinus' },
      { input: '0,07', hint: '|ℓ|²' },
      { input: '-0,33', hint: 'Vorzeichen' },
      { input: '0,3', hint: 'Fast' },
      { input: '0,4', hint: 'normieren' },
    ],
  },
  glanzlicht: {
    right: ['kleiner'],
    wrong: [
      { input: 'groesser', hint: 'Umgekehrt' },
      { input: 'kleiner-heller', hint: 'heller nicht' },
      { input: 'wandert', hint: 'Richtungen' },
    ],
  },
};
