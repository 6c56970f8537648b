import type { ChapterAnswers } from './answers';

const frustumClipping = {
  left: '-1',
  right: '1',
  bottom: '-0.75',
  top: '0.75',
  near: '2',
  far: '10',
  'azimut-ansicht': '55',
  'elevation-ansicht': '22',
};

export const answers: ChapterAnswers = {
  projektionsmatrix: {
    right: [
      [['1', '0', '0,5', '0'], ['0', '1', '0', '0'], ['0', '0', '-1,25', '-2,25'], ['0', '0', '-1', '0']],
      [['1.00', '0', '0.50', '0'], ['0', '1.0', '0', '0'], ['0', '0', '-1.25', '-2.25'], ['0', '0', '-1', '0']],
      [['2/2', '0', '1/2', '0'], ['0', '2/2', '0', '0'], ['0', '0', '-10/8', '-18/8'], ['0', '0', '-1', '0']],
    ],
    wrong: [
      { input: [['1', '0', '0', '-0,5'], ['0', '1', '0', '0'], ['0', '0', '-0,25', '-1,25'], ['0', '0', '0', '1']], hint: 'Normalprojektion' },
      { input: [['1', '0', '-0,5', '0'], ['0', '1', '0', '0'], ['0', '0', '-1,25', '-2,25'], ['0', '0', '-1', '0']], hint: 'Vorzeichen von (r + ℓ)/(r − ℓ)' },
      { input: [['1', '0', '0,5', '0'], ['0', '1', '0', '0'], ['0', '0', '-1,25', '-2,25'], ['0', '0', '1', '0']], hint: 'letzten Zeile steht −1' },
      { input: [['1', '0', '0,5', '0'], ['0', '1', '0', '0'], ['0', '0', '-2,25', '-1,25'], ['0', '0', '-1', '0']], hint: 'vertauscht' },
      { input: [['0,5', '0', '0,5', '0'], ['0', '0,5', '0', '0'], ['0', '0', '-1,25', '-2,25'], ['0', '0', '-1', '0']], hint: '2n/(r − ℓ)' },
      { input: [['1', '0', '0', '0'], ['0', '1', '0', '0'], ['0,5', '0', '-1,25', '-1'], ['0', '0', '-2,25', '0']], hint: 'transponierte' },
      { input: [['1', '0', '0,5', '0'], ['0', '1', '0', '0'], ['0', '0', '-1,25', '-2'], ['0', '0', '-1', '0']], hint: 'Element (3, 4)' },
      { input: [['1', '0', '0', '0'], ['0', '1', '0', '0'], ['0', '0', '1', '0'], ['0', '0', '0', '1']], hint: 'sechs Brüche' },
    ],
  },
  'ndc-punkt': {
    right: [['0,5', '-0,4', '0,25'], ['0.50', '-0.40', '0.25'], ['1/2', '-2/5', '1/4'], ['0.5', '−0.4', '0.250']],
    wrong: [
      { input: ['2', '-1,6', '1'], hint: 'Clip-Koordinaten' },
      { input: ['-0,5', '0,4', '-0,25'], hint: 'durch z geteilt' },
      { input: ['0,5', '-0,3', '-2'], hint: 'Zentralprojektion' },
      { input: ['0,5', '-0,4', '0,5'], hint: '3. Komponente' },
      { input: ['1', '1', '1'], hint: 'zwei Schritten' },
    ],
  },
  'platte-far': {
    initial: frustumClipping,
    right: [
      { figure: '?fig-frustum-clipping.far=10.8' },
      { figure: '?fig-frustum-clipping.far=10.8&fig-frustum-clipping.azimut-ansicht=90' },
      { figure: '?fig-frustum-clipping.far=10.82' },
    ],
    wrong: [
      { input: { figure: '' }, hint: 'noch von der far-Ebene geschnitten' },
      { input: { figure: '?fig-frustum-clipping.far=10.7' }, hint: 'noch von der far-Ebene geschnitten' },
      { input: { figure: '?fig-frustum-clipping.far=12' }, hint: 'kleinste Wert' },
      { input: { figure: '?fig-frustum-clipping.far=10.9' }, hint: 'kleinste Wert' },
      { input: { figure: '?fig-frustum-clipping.far=10.8&fig-frustum-clipping.near=1.5' }, hint: 'Ändern Sie nur far' },
    ],
  },
  'tiefe-mitte': {
    right: ['0,8', '0.8', '0,80', '4/5', ' 0.800 '],
    wrong: [
      { input: '0', hint: 'linear' },
      { input: '1,7', hint: 'negativem z' },
      { input: '0,69', hint: '(n + f)/2' },
      { input: '-0,8', hint: 'Vorzeichen' },
      { input: '0,5', hint: 'Setzen Sie' },
    ],
  },
  'viewport-ecke': {
    right: [['200', '194'], ['200,0', '194,0'], ['200.00', '194']],
    wrong: [
      { input: ['100', '114'], hint: '+1' },
      { input: ['200.2', '193.8'], hint: 'falsch gerundet' },
      { input: ['100', '144'], hint: 'linke untere Ecke' },
      { input: ['300', '338'], hint: 'w/2 und h/2' },
      { input: ['180', '230'], hint: 'vertauscht' },
      { input: ['200', '180'], hint: '2. Komponente' },
      { input: ['0', '0'], hint: 'Setzen Sie' },
    ],
  },
  'stereo-left': {
    right: ['-0,5', '-0.5', '−0,50', '-1/2'],
    wrong: [
      { input: '-0,3', hint: 'linken Kamera' },
      { input: '0,3', hint: 'rechte Grenze' },
      { input: '-2,5', hint: 'Strahlensatz' },
      { input: '-0,9', hint: 'halbe Leinwandbreite' },
      { input: '0,5', hint: 'Vorzeichen' },
      { input: '-0,2', hint: 'near-Ebene' },
    ],
  },
  'parallaxe-ferne': {
    right: ['grenze'],
    wrong: [
      { input: 'unbegrenzt', hint: 'fast parallel' },
      { input: 'null', hint: 'Abstand der Kameras' },
      { input: 'negativ', hint: 'vor die Leinwand' },
    ],
  },
};
