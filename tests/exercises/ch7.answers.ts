import type { ChapterAnswers } from './answers';

const composition = {
  'r1-um-die': 'x', 'phi-1': '60', 'r2-um-die': 'z', 'phi-2': '45', 'anteil-der-drehung-um-n': '100', 'lage-nach-r1-zeigen': 'an', azimut: '30', elevation: '20',
};

export const answers: ChapterAnswers = {
  'produkt-vertauscht': {
    right: [['-11', '8', '-2', '27'], ['−11', '8,0', '−2', '27.00'], [' -11 ', '8.0', '-2,0', '27']],
    wrong: [
      { input: ['-11', '14', '24', '5'], hint: 'nicht vertauscht' },
      { input: ['-11', '11', '11', '16'], hint: 'Vektorprodukt' },
      { input: ['23', '8', '-2', '27'], hint: 'abgezogen' },
      { input: ['11', '-8', '2', '-27'], hint: 'Vorzeichen' },
      { input: ['-11', '8', '2', '27'], hint: 'Nur die 3. Komponente' },
    ],
  },
  inverses: {
    right: [['0,04', '-0,08', '0,08', '-0,16'], ['1/25', '-2/25', '2/25', '-4/25'], ['0.04', '−0.08', '0.080', '−0.160'], ['0,0400', '-0,0800', '0,0800', '-0,1600']],
    wrong: [
      { input: ['1', '-2', '2', '-4'], hint: 'konjugierte' },
      { input: ['0,2', '-0,4', '0,4', '-0,8'], hint: '|q|²' },
      { input: ['0,04', '0,08', '-0,08', '0,16'], hint: 'Konjugieren' },
      { input: ['-0,04', '0,08', '-0,08', '0,16'], hint: 'Vorzeichen' },
      { input: ['0,04', '-0,08', '0,08', '-0,164'], hint: 'Fast' },
      { input: ['3', '-5', '-2', '-1'], hint: 'Summe der vier Quadrate' },
    ],
  },
  drehmatrix: {
    right: [
      [['0', '0', '1'], ['1', '0', '0'], ['0', '1', '0']],
      [['0,0', '0.0', '1,0'], ['1.00', '0', '0'], ['0', '1', '-0']],
    ],
    wrong: [
      { input: [['0', '1', '0'], ['0', '0', '1'], ['1', '0', '0']], hint: 'transponierte' },
      { input: [['1', '0', '1'], ['1', '1', '0'], ['0', '1', '1']], hint: 'Die −1 fehlt' },
      { input: [['1', '0', '0'], ['0', '1', '0'], ['0', '0', '1']], hint: '¼' },
      { input: [['0', '0', '1'], ['1', '0', '0'], ['0', '0', '0']], hint: 'Element (3, 2)' },
    ],
  },
  'drehmatrix-spalten': {
    right: ['zyklisch-120'],
    wrong: [
      { input: 'zyklisch-60', hint: 'halbe Winkel' },
      { input: 'zyklisch-90', hint: 'R³ = I' },
      { input: 'rueckwaerts', hint: 'Zeilen statt der Spalten' },
      { input: 'spiegelung', hint: 'det R = 1' },
    ],
  },
  'zusammensetzung-winkel': {
    right: ['120', '120°', '120,0', '120.00', ' 120,000 '],
    wrong: [
      { input: '60', hint: 'halbe Winkel' },
      { input: '180', hint: 'dieselbe Achse' },
      { input: '90', hint: 'Vierteldrehung' },
      { input: '2,094', hint: 'Bogenmass' },
      { input: '-120', hint: 'Vorzeichen' },
      { input: '119,96', hint: 'ungerundeten' },
      { input: ' 120,004 ', hint: 'falsch gerundet' },
      { input: '73,72', hint: 'halben Winkel 45°' },
    ],
  },
  'zusammensetzung-achse': {
    right: [['0,5774', '0,5774', '-0,5774'], ['0.57735', '0.57735', '−0.57735'], ['0,57735027', '0,57735027', '-0,57735027']],
    wrong: [
      { input: ['0,5774', '0,5774', '0,5774'], hint: 'q₁·q₂' },
      { input: ['0,5', '0,5', '-0,5'], hint: 'normierte Vektoranteil' },
      { input: ['0,5', '0,5', '0,5'], hint: 'noch nicht normiert' },
      { input: ['-0,5774', '-0,5774', '0,5774'], hint: 'Vorzeichen' },
      { input: ['0,577', '0,577', '-0,577'], hint: 'Fast' },
      { input: ['1', '1', '-1'], hint: 'j⃗·i⃗' },
    ],
  },
  'zusammensetzung-umgekehrt': {
    right: ['andere-achse'],
    wrong: [
      { input: 'gleich', hint: 'vertauschen aber nicht' },
      { input: 'gegenachse', hint: 'inverse Zusammensetzung' },
      { input: 'winkel', hint: 'Skalaranteil q₀' },
    ],
  },
  vierteldrehungen: {
    initial: composition,
    right: [
      { figure: '?fig-composition.phi-1=90&fig-composition.phi-2=90' },
      { figure: '?fig-composition.r1-um-die=y&fig-composition.phi-1=90&fig-composition.r2-um-die=x&fig-composition.phi-2=90' },
      { figure: '?fig-composition.r1-um-die=z&fig-composition.phi-1=90&fig-composition.r2-um-die=y&fig-composition.phi-2=90' },
      { figure: '?fig-composition.phi-1=90.3&fig-composition.phi-2=89.8&fig-composition.anteil-der-drehung-um-n=40' },
    ],
    wrong: [
      { figure: '?fig-composition.phi-1=90&fig-composition.r2-um-die=y&fig-composition.phi-2=90', hint: 'Reihenfolge' },
      { figure: '?fig-composition.azimut=60', hint: 'Ihre Zusammensetzung ist die Drehung um 73,7°' },
      { figure: '?fig-composition.phi-1=90&fig-composition.r2-um-die=x&fig-composition.phi-2=90', hint: 'dieselbe Achse' },
      { figure: '?fig-composition.phi-1=89&fig-composition.phi-2=90', hint: 'Fast' },
      { figure: '?fig-composition.phi-1=-90&fig-composition.phi-2=-90', hint: 'gesucht ist die Drehung um 120°' },
    ].map(({ figure, hint }) => ({ input: { figure }, hint })),
  },
  'slerp-mitte': {
    right: [
      ['0,8165', '0,4082', '0,4082', '0'],
      ['0.816', '0.408', '0.408', '0.000'],
      ['-0,8165', '-0,4082', '-0,4082', '0'],
      ['−0.816', '−0.408', '−0.408', '−0'],
    ],
    wrong: [
      { input: ['0,7071', '0,3536', '0,3536', '0'], hint: 'Sehne' },
      { input: ['1', '0,5', '0,5', '0'], hint: 'Drehachsen' },
      { input: ['0,8536', '0,3536', '0,3536', '-0,1464'], hint: 'Winkel linear' },
      { input: ['0,82', '0,41', '0,41', '0'], hint: 'Fast' },
      { input: ['0,8165', '0,4082', '0', '0,4082'], hint: 'Gewichte' },
    ],
  },
  'kuerzerer-weg': {
    right: ['lang-kurz'],
    wrong: [
      { input: 'kurz-lang', hint: 'Umgekehrt' },
      { input: 'gleich', hint: 'Die Endlage ist dieselbe' },
      { input: 'endlage', hint: 'dieselbe Drehung' },
    ],
  },
};
