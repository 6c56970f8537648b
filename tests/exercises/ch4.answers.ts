import type { ChapterAnswers } from './answers';

export const answers: ChapterAnswers = {
  projektionsmatrix: {
    right: [
      [['4/9', '-2/9', '4/9'], ['-2/9', '1/9', '-2/9'], ['4/9', '-2/9', '4/9']],
      [['0,44', '-0,22', '0,44'], ['-0,22', '0,11', '-0,22'], ['0,44', '-0,22', '0,44']],
      [['0.4444', '-0.2222', '0.4444'], ['-0.2222', '0.1111', '-0.2222'], ['0.4444', '-0.2222', '0.4444']],
      [['0,444', '−0,222', '0,444'], ['−0,222', '0,111', '−0,222'], ['0,444', '−0,222', '0,444']],
    ],
    wrong: [
      { input: [['4', '-2', '4'], ['-2', '1', '-2'], ['4', '-2', '4']], hint: 'Länge 3' },
      { input: [['4/3', '-2/3', '4/3'], ['-2/3', '1/3', '-2/3'], ['4/3', '-2/3', '4/3']], hint: '1/|w|²' },
      { input: [['5/9', '2/9', '-4/9'], ['2/9', '8/9', '2/9'], ['-4/9', '2/9', '5/9']], hint: 'Ebene senkrecht' },
      { input: [['0', '-2/3', '-1/3'], ['2/3', '0', '-2/3'], ['1/3', '2/3', '0']], hint: 'Vektorprodukt' },
      { input: [['0,4', '-0,2', '0,4'], ['-0,2', '0,1', '-0,2'], ['0,4', '-0,2', '0,4']], hint: 'gerundet' },
      { input: [['0,44', '-0,22', '0,44'], ['-0,22', '0,11', '-0,22'], ['0,44', '-0,22', '0,11']], hint: '(3, 3)' },
    ],
  },
  'zusammensetzung-reihenfolge': {
    right: [[['0', '-1'], ['-1', '0']], [['0,0', '−1,0'], ['-1.00', '0']]],
    wrong: [
      { input: [['0', '1'], ['1', '0']], hint: 'R · S' },
      { input: [['0', '-1'], ['1', '0']], hint: 'nur die Drehung' },
      { input: [['1', '0'], ['0', '-1']], hint: 'nur die Spiegelung' },
      { input: [['0', '1'], ['-1', '0']], hint: 'Element (1, 2)' },
    ],
  },
  'spur-drehwinkel': {
    right: ['120', '120,0', '120°', ' 120.0 ', '120,000'],
    wrong: [
      { input: '90', hint: 'zuerst die 1 ab' },
      { input: '180', hint: 'durch 2' },
      { input: '60', hint: 'Vorzeichen' },
      { input: '240', hint: 'zwischen 0° und 180°' },
      { input: '2,094', hint: 'Bogenmass' },
      { input: '-120', hint: 'Vorzeichen' },
      { input: '120,4', hint: 'eine Nachkommastelle' },
      { input: '120,04', hint: 'falsch gerundet' },
      { input: '119.96', hint: 'falsch gerundet' },
      { input: '45', hint: 'Spur' },
    ],
  },
  'euler-x-achse': {
    initial: { 'alpha-y-achse': '40', 'beta-z-achse': '35', 'gamma-y-achse': '60', schritt: '3', azimut: '35', elevation: '25' },
    right: [
      { figure: '?fig-euler.alpha-y-achse=-90&fig-euler.beta-z-achse=90&fig-euler.gamma-y-achse=90' },
      { figure: '?fig-euler.alpha-y-achse=90&fig-euler.beta-z-achse=-90&fig-euler.gamma-y-achse=-90' },
      { figure: '?fig-euler.alpha-y-achse=-90&fig-euler.beta-z-achse=90&fig-euler.gamma-y-achse=90&fig-euler.schritt=6&fig-euler.azimut=-20' },
      { figure: '?fig-euler.alpha-y-achse=-90.3&fig-euler.beta-z-achse=89.6&fig-euler.gamma-y-achse=90' },
    ],
    wrong: [
      { input: { figure: '?fig-euler.schritt=0' }, hint: 'soll fest bleiben' },
      { input: { figure: '?fig-euler.alpha-y-achse=90&fig-euler.beta-z-achse=90&fig-euler.gamma-y-achse=-90' }, hint: 'falschen Sinn' },
      { input: { figure: '?fig-euler.alpha-y-achse=-90&fig-euler.beta-z-achse=180&fig-euler.gamma-y-achse=90' }, hint: 'bleibt schon fest' },
      { input: { figure: '?fig-euler.alpha-y-achse=0&fig-euler.beta-z-achse=0&fig-euler.gamma-y-achse=0' }, hint: 'bleibt schon fest' },
      { input: { figure: '?fig-euler.alpha-y-achse=-90&fig-euler.beta-z-achse=90&fig-euler.gamma-y-achse=93' }, hint: 'weichen noch um 3°' },
    ],
  },
  'affin-homogen': {
    right: [['2', '-1', '7', '1'], ['2,0', '−1', '7,00', '1'], ['2.000', '-1', '7', '1.0']],
    wrong: [
      { input: ['3', '-3', '11', '0'], hint: 'homogene Koordinate 1' },
      { input: ['2.001', '-1', '7', '1.0'], hint: 'falsch gerundet' },
      { input: ['3', '-3', '11', '1'], hint: 'Translation fehlt' },
      { input: ['-3', '-4', '-1', '1'], hint: 'zuerst verschoben' },
      { input: ['3', '-3', '11', '-7'], hint: 'vierte Spalte' },
      { input: ['9', '3', '5', '-7'], hint: 'Zeilen und Spalten' },
      { input: ['2', '-1', '7', '0'], hint: '4. Komponente' },
      { input: ['-2', '1', '-7', '-1'], hint: 'Vorzeichen' },
    ],
  },
  'normale-translation': {
    right: ['unveraendert'],
    wrong: [
      { input: 'verschoben', hint: 'vierten Spalte' },
      { input: 'punkt', hint: 'vierte Zeile' },
      { input: 'null', hint: 'Einheitsmatrix' },
    ],
  },
};
