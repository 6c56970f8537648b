import type { ChapterAnswers } from './answers';

const fog = {
  nebel: 'exp2', 'nebeldichte-d': '0.015', 'linear-s-0-bei-z': '120', 'nebelfarbe-rot': '0', gruen: '0', blau: '0.8',
};

const texture = {
  textur: 'checker', koerper: 'square', 'wrap-modus': 'REPEAT', 'vergroesserung-mag-filter': 'NEAREST', 'verkleinerung-min-filter': 'LINEAR_MIPMAP_LINEAR',
  zoom: '1', neigung: '0', drehung: '0',
  'a-s': '0', 'a-t': '0', 'b-s': '3', 'b-t': '0', 'c-s': '3', 'c-t': '3', 'd-s': '0', 'd-t': '3',
};

/** A query of fig-texture setting the corners A, B, C, D to (s, t) and more. */
const corners = (st: readonly (readonly [number, number])[], extra = ''): { figure: string } => ({
  figure: `?${st.flatMap(([s, t], i) => [`fig-texture.${'abcd'[i]}-s=${s}`, `fig-texture.${'abcd'[i]}-t=${t}`]).join('&')}${extra}`,
});

export const answers: ChapterAnswers = {
  nebelfaktor: {
    right: ['0,445', '0.445', '0,4449', ' 0.44486 ', '0,4450'],
    wrong: [
      { input: '0,407', hint: 'Quadrat' },
      { input: '0', hint: 'nicht nur z' },
      { input: '0,555', hint: '1 − s' },
      { input: '2,248', hint: 'negativ' },
      { input: '-0,445', hint: 'Vorzeichen' },
      { input: '0,44', hint: 'ungerundeten' },
      { input: '0,105', hint: 'der Reihe nach' },
    ],
  },
  nebelfarbe: {
    right: [['0,513', '0,142', '0,458'], ['0.513', '0.142', '0.458'], ['0,5128', '0,1424', '0,4581']],
    wrong: [
      { input: ['0,387', '0,108', '0,542'], hint: 'vertauscht' },
      { input: ['0,513', '0,142', '0,114'], hint: 'Es fehlt der Anteil' },
      { input: ['0,513', '0,142', '0,914'], hint: 'Gewicht 1 − s' },
      { input: ['0,51', '0,14', '0,46'], hint: 'Fast' },
      { input: ['0,5128', '0,1424', '0,4582'], hint: 'falsch gerundet' },
      { input: ['0,9', '0,25', '0,2'], hint: 'Berechnen Sie zuerst s' },
      { input: ['0,513', '0,142', '0,8'], hint: 'Nur die 3. Komponente' },
    ],
  },
  'nebel-haelfte': {
    initial: fog,
    right: [
      { figure: '?fig-fog.nebeldichte-d=0.0083&fig-fog.linear-s-0-bei-z=200' },
      { figure: '?fig-fog.nebeldichte-d=0.0083&fig-fog.linear-s-0-bei-z=200&fig-fog.nebel=linear' },
      { figure: '?fig-fog.nebeldichte-d=0.00833&fig-fog.linear-s-0-bei-z=200&fig-fog.blau=0.5' },
    ],
    wrong: [
      { input: { figure: '?fig-fog.nebeldichte-d=0.008&fig-fog.linear-s-0-bei-z=200' }, hint: 'z ≈ 118,2' },
      { input: { figure: '?fig-fog.nebeldichte-d=0.00832&fig-fog.linear-s-0-bei-z=200' }, hint: 'falsch gerundet' },
      { input: { figure: '?fig-fog.nebeldichte-d=0.0083&fig-fog.linear-s-0-bei-z=201' }, hint: 'Die Dichte stimmt' },
      { input: { figure: '?fig-fog.nebeldichte-d=0.007&fig-fog.linear-s-0-bei-z=200' }, hint: 'e^(−d·z)' },
      { input: { figure: '?fig-fog.linear-s-0-bei-z=200' }, hint: 'noch auf d = 0,015' },
      { input: { figure: '?fig-fog.nebeldichte-d=0.0083&fig-fog.linear-s-0-bei-z=100' }, hint: 'Die Dichte stimmt' },
      { input: { figure: '?fig-fog.nebeldichte-d=0.0083' }, hint: 's = 1 − z / Grenzdistanz' },
      { input: { figure: '?fig-fog.nebeldichte-d=0.005&fig-fog.linear-s-0-bei-z=200' }, hint: 'nicht d·z' },
      { input: { figure: '?fig-fog.nebeldichte-d=0.012&fig-fog.linear-s-0-bei-z=200' }, hint: 'zu dicht' },
      { input: { figure: '?fig-fog.nebeldichte-d=0.003&fig-fog.linear-s-0-bei-z=150' }, hint: 'zu dünn' },
    ],
  },
  'textur-spiegeln': {
    initial: texture,
    right: [
      corners([[0, 1], [1, 1], [1, 0], [0, 0]]),
      corners([[0, 1], [1, 1], [1, 0], [0, 0]], '&fig-texture.textur=photo'),
      corners([[0, 2], [1, 2], [1, 1], [0, 1]], '&fig-texture.textur=photo'),
      corners([[0, 1], [1, 1], [1, 0], [0, 0]], '&fig-texture.wrap-modus=CLAMP_TO_EDGE'),
      corners([[2, -1], [3, -1], [3, -2], [2, -2]]),
    ],
    wrong: [
      { input: corners([[1, 1], [0, 1], [0, 0], [1, 0]], '&fig-texture.textur=photo'), hint: '180°' },
      { input: corners([[0, 0], [1, 0], [1, 1], [0, 1]]), hint: 'aufrecht' },
      { input: corners([[1, 0], [0, 0], [0, 1], [1, 1]]), hint: 'links und rechts gespiegelt' },
      { input: { figure: '?fig-texture.textur=photo' }, hint: 'Genau einmal' },
      { input: corners([[0, 3], [3, 3], [3, 0], [0, 0]]), hint: 'drei Kopien' },
      { input: corners([[0, 2], [1, 2], [1, 1], [0, 1]], '&fig-texture.wrap-modus=CLAMP_TO_EDGE'), hint: 'Überlegen Sie für jede Ecke' },
      { input: corners([[0, 1], [1, 1], [1, 0], [0.25, 0]]), hint: 'Überlegen Sie für jede Ecke' },
    ],
  },
  'clamp-randtexel': {
    right: ['randstreifen'],
    wrong: [
      { input: 'drei-kopien', hint: 'REPEAT' },
      { input: 'gestreckt', hint: 'beschnitten' },
      { input: 'schwarz', hint: 'unvollständige Textur' },
      { input: 'gespiegelt', hint: 'MIRRORED_REPEAT' },
    ],
  },
};
