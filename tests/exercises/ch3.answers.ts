import type { ChapterAnswers } from './answers';

export const answers: ChapterAnswers = {
  'falk-reihenfolge': {
    right: ['undefiniert'],
    wrong: [
      { input: 'gleich', hint: 'Kommutativgesetz' },
      { input: 'transponiert', hint: 'Bᵀ · Aᵀ' },
      { input: 'drei', hint: '3×n' },
    ],
  },
  'diagonal-inverse': {
    right: [
      [['0,25', '0', '0'], ['0', '-0,5', '0'], ['0', '0', '2']],
      [['0.25', '0', '0'], ['0', '-0.5', '0'], ['0', '0', '2']],
      [['1/4', '0', '0'], ['0', '-1/2', '0'], ['0', '0', '2,0']],
      [['0,250', '0', '0'], ['0', '−0,50', '0'], ['0', '0', '2.00']],
    ],
    wrong: [
      { input: [['-4', '0', '0'], ['0', '2', '0'], ['0', '0', '-0,5']], hint: 'Gegenzahlen' },
      { input: [['0,25', '0', '0'], ['0', '0,5', '0'], ['0', '0', '2']], hint: 'negativ' },
      { input: [['0,25', '0', '0'], ['0', '-0,5', '0'], ['0', '0', '-0,5']], hint: 'a₃' },
      { input: [['4', '0', '0'], ['0', '-2', '0'], ['0', '0', '0,5']], hint: 'D selbst' },
      { input: [['0,25', '0', '0'], ['0', '-0,5', '0'], ['0', '0', '0,5']], hint: '(3, 3)' },
      { input: [['1', '0', '0'], ['0', '1', '0'], ['0', '0', '1']], hint: 'Probe' },
    ],
  },
  'diagonal-null': {
    right: ['keine'],
    wrong: [
      { input: 'null', hint: '0 · 0' },
      { input: 'gross', hint: '1/0' },
      { input: 'rechts', hint: 'dritte Zeile' },
    ],
  },
  'vertauschung-inverse': {
    right: [
      [['0', '0', '1', '0'], ['1', '0', '0', '0'], ['0', '1', '0', '0'], ['0', '0', '0', '1']],
      [['0', '0', '1,0', '0'], ['1.0', '0', '0', '0'], ['0', '1', '0', '0'], ['0', '0', '0', '1']],
    ],
    wrong: [
      { input: [['0', '1', '0', '0'], ['0', '0', '1', '0'], ['1', '0', '0', '0'], ['0', '0', '0', '1']], hint: 'Reihenfolge' },
      { input: [['1', '0', '0', '0'], ['0', '0', '1', '0'], ['0', '1', '0', '0'], ['0', '0', '0', '1']], hint: 'Das ist A' },
      { input: [['0', '1', '0', '0'], ['1', '0', '0', '0'], ['0', '0', '1', '0'], ['0', '0', '0', '1']], hint: 'Das ist S' },
      { input: [['1', '0', '0', '0'], ['0', '1', '0', '0'], ['0', '0', '1', '0'], ['0', '0', '0', '1']], hint: 'Einheitsmatrix' },
      { input: [['0', '0', '1', '0'], ['1', '0', '0', '0'], ['0', '1', '0', '0'], ['0', '0', '0', '2']], hint: '(3.7)' },
    ],
  },
  gleichungssystem: {
    right: [['2', '-1', '1'], ['2,0', '−1,0', '1,00'], ['32/16', '-16/16', '16/16']],
    wrong: [
      { input: ['33', '30', '101'], hint: 'A · b' },
      { input: ['2.001', '-0.999', '1'], hint: 'falsch gerundet' },
      { input: ['-19,69', '6,44', '7,31'], hint: 'Spalten von A⁻¹' },
      { input: ['32', '-16', '16'], hint: '1/16' },
      { input: ['-2', '1', '-1'], hint: 'Vorzeichen' },
      { input: ['2', '1', '1'], hint: '2. Komponente' },
    ],
  },
  'ebenen-gerade': {
    initial: { a: '3_2_1~2_4_1~7_2_4', b: '6~9~7', azimut: '35', elevation: '20' },
    right: [
      { figure: '?fig-ebenen.a=1_0_1~0_1_1~1_1_2&fig-ebenen.b=1~1~2' },
      { figure: '?fig-ebenen.a=1_0_1~0_1_1~1_1_2&fig-ebenen.b=2~1~3' },
      { figure: '?fig-ebenen.a=1_0_1~0_1_1~1_1_2&fig-ebenen.b=1~2~3&fig-ebenen.azimut=-60' },
      { figure: '?fig-ebenen.a=1_0_1~0_1_1~2_3_5&fig-ebenen.b=1~1~5' },
    ],
    wrong: [
      { input: { figure: '?fig-ebenen.elevation=40' }, hint: 'genau einem Punkt' },
      { input: { figure: '?fig-ebenen.a=1_0_1~0_1_1~1_1_2&fig-ebenen.b=1~1~3' }, hint: 'keinen gemeinsamen Punkt' },
      { input: { figure: '?fig-ebenen.a=1_1_1~2_2_2~3_3_3&fig-ebenen.b=1~2~3' }, hint: 'dieselbe Ebene' },
      { input: { figure: '?fig-ebenen.a=1_1_1~2_2_2~3_3_3&fig-ebenen.b=1~1~1' }, hint: 'parallel' },
      { input: { figure: '?fig-ebenen.a=1_0_1~0_1_1~0_0_0&fig-ebenen.b=1~1~0' }, hint: 'lauter Nullen' },
    ],
  },
};
