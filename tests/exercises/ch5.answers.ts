import type { ChapterAnswers } from './answers';

const erde = {
  'laenge-alpha-von-p-ost': '8.55',
  'breite-beta-von-p-nord': '47.38',
  'laenge-alpha-a-von-astra': '19.2',
  'azimut-ansicht': '60',
  'elevation-ansicht': '20',
};

const absolutRelativ = {
  'schritte-ausfuehren': 'absolut',
  drehwinkel: '90',
  strecke: '2',
  'azimut-ansicht': '35',
  'elevation-ansicht': '25',
  schritte: 'dz90_tx2',
};

export const answers: ChapterAnswers = {
  'ortsbasis-koordinaten': {
    right: [['1', '2', '1'], ['1,0', '2,00', '1.0'], [' 1.000 ', '2', '1'], ['2/2', '4/2', '1']],
    wrong: [
      { input: ['2', '2', '-2'], hint: 'M · x' },
      { input: ['-1', '2', '-1'], hint: 'falsche Richtung' },
      { input: ['-2', '2', '2'], hint: 'Reihenfolge' },
      { input: ['0', '2', '3'], hint: 'Translation' },
      { input: ['1', '2', '-1'], hint: 'x − A' },
      { input: ['-1', '-2', '-1'], hint: 'Negative' },
      { input: ['3', '2', '0'], hint: 'homogenen' },
      { input: ['1', '2', '2'], hint: '3. Komponente' },
    ],
  },
  'astra-azimut': {
    right: ['17,82', '17.82', '17,82°', ' 17,817 ', '17.8172'],
    wrong: [
      { input: '72,18', hint: '90° − φ' },
      { input: '14,34', hint: 'Zürich' },
      { input: '13,06', hint: 'Längenunterschied' },
      { input: '71,13', hint: 'Sinus und Cosinus' },
      { input: '18,53', hint: '90° − β' },
      { input: '33,27', hint: 'Vorzeichen bekommen' },
      { input: '17,8', hint: 'ungerundeten' },
      { input: '0,311', hint: 'Bogenmass' },
      { input: '-17,82', hint: 'Vorzeichen stimmt nicht' },
      { input: '20', hint: 'lokalen Koordinaten' },
    ],
  },
  'astra-elevation': {
    right: ['35,29', '35.29', '35,29°', '35,293'],
    wrong: [
      { input: '42,40', hint: 'Erdmittelpunkt aus' },
      { input: '33,87', hint: 'nicht die Höhe' },
      { input: '54,71', hint: 'Senkrechten' },
      { input: '34,55', hint: 'Zürich' },
      { input: '8,62', hint: 'Sinus und Cosinus' },
      { input: '37,80', hint: '90° − β' },
      { input: '31,28', hint: 'Vorzeichen bekommen' },
      { input: '35,3', hint: 'ungerundeten' },
      { input: '0,616', hint: 'Bogenmass' },
      { input: '30', hint: 'horizontalen Ebene' },
    ],
  },
  'astra-horizont': {
    initial: erde,
    right: [
      { figure: '?fig-erde.laenge-alpha-von-p-ost=19.2&fig-erde.breite-beta-von-p-nord=81.29' },
      { figure: '?fig-erde.laenge-alpha-von-p-ost=19.2&fig-erde.breite-beta-von-p-nord=81.3' },
      { figure: '?fig-erde.laenge-alpha-von-p-ost=19.2&fig-erde.breite-beta-von-p-nord=81.27&fig-erde.azimut-ansicht=100' },
      { figure: '?fig-erde.laenge-alpha-a-von-astra=8.55&fig-erde.breite-beta-von-p-nord=81.28' },
    ],
    wrong: [
      { input: { figure: '' }, hint: 'Meridian' },
      { input: { figure: '?fig-erde.breite-beta-von-p-nord=81.29' }, hint: 'Meridian' },
      { input: { figure: '?fig-erde.laenge-alpha-von-p-ost=19.2&fig-erde.breite-beta-von-p-nord=70' }, hint: 'über dem Horizont' },
      { input: { figure: '?fig-erde.laenge-alpha-von-p-ost=19.2&fig-erde.breite-beta-von-p-nord=85' }, hint: 'unter dem Horizont' },
      { input: { figure: '?fig-erde.laenge-alpha-von-p-ost=19.2&fig-erde.breite-beta-von-p-nord=-81.29' }, hint: 'Süden' },
    ],
  },
  'gleiche-endlage': {
    initial: absolutRelativ,
    right: [
      { figure: '?fig-absolut-relativ.schritte-ausfuehren=relativ&fig-absolut-relativ.schritte=dy90_tx2_dz90' },
      { figure: '?fig-absolut-relativ.schritte-ausfuehren=relativ&fig-absolut-relativ.schritte=dy90_tx1_tx1_dz90' },
      { figure: '?fig-absolut-relativ.schritte-ausfuehren=relativ&fig-absolut-relativ.schritte=dy90_dz90_ty-2' },
      { figure: '?fig-absolut-relativ.schritte-ausfuehren=relativ&fig-absolut-relativ.schritte=dy-270_tx2_dz90&fig-absolut-relativ.drehwinkel=-90' },
    ],
    wrong: [
      { input: { figure: '?fig-absolut-relativ.schritte=dz90_tx2_dy90' }, hint: 'mit absoluten Schritten' },
      { input: { figure: '' }, hint: 'zuerst die Lesart' },
      { input: { figure: '?fig-absolut-relativ.schritte-ausfuehren=relativ&fig-absolut-relativ.schritte=dz90_tx2_dy90' }, hint: 'derselben Reihenfolge' },
      { input: { figure: '?fig-absolut-relativ.schritte-ausfuehren=relativ&fig-absolut-relativ.schritte=dy90_tx2' }, hint: 'Ursprung' },
      { input: { figure: '?fig-absolut-relativ.schritte-ausfuehren=relativ&fig-absolut-relativ.schritte=keine' }, hint: 'beide Produkte' },
    ],
  },
  'lookat-view': {
    right: [
      [['-0,8', '0', '0,6', '1'], ['0', '1', '0', '0'], ['-0,6', '0', '-0,8', '2'], ['0', '0', '0', '1']],
      [['-0.80', '0.00', '0.60', '1.00'], ['0', '1', '0', '0'], ['-0.60', '0', '-0.80', '2.0'], ['0', '0', '0', '1']],
      [['-4/5', '0', '3/5', '1'], ['0', '1', '0', '0'], ['-3/5', '0', '-4/5', '2'], ['0', '0', '0', '1']],
    ],
    wrong: [
      { input: [['-0,8', '0', '-0,6', '2'], ['0', '1', '0', '0'], ['0,6', '0', '-0,8', '1'], ['0', '0', '0', '1']], hint: 'Lage-Matrix M' },
      { input: [['-0,8', '0', '0,6', '-2'], ['0', '1', '0', '0'], ['-0,6', '0', '-0,8', '-1'], ['0', '0', '0', '1']], hint: 'Reihenfolge' },
      { input: [['-0,8', '0', '0,6', '0'], ['0', '1', '0', '0'], ['-0,6', '0', '-0,8', '0'], ['0', '0', '0', '1']], hint: 'fehlt die Translation' },
      { input: [['-0,8', '0', '0,6', '1'], ['0', '-1', '0', '0'], ['0,6', '0', '0,8', '-2'], ['0', '0', '0', '1']], hint: 'e₃′ zeigt' },
      { input: [['0,8', '0', '-0,6', '-1'], ['0', '-1', '0', '0'], ['-0,6', '0', '-0,8', '2'], ['0', '0', '0', '1']], hint: 'Kreuzprodukt' },
      { input: [['-0,8', '0', '-0,6', '0'], ['0', '1', '0', '0'], ['0,6', '0', '-0,8', '0'], ['1', '0', '2', '1']], hint: 'transponierte' },
      { input: [['-0,8', '0', '0,6', '1'], ['0', '1', '0', '0'], ['-0,6', '0', '-0,8', '-2'], ['0', '0', '0', '1']], hint: 'Element (3, 4)' },
    ],
  },
  'flugzeug-gieren': {
    right: ['rollen'],
    wrong: [
      { input: 'links', hint: 'So giert der Pilot' },
      { input: 'kippen', hint: 'lässt jeden Vektor' },
      { input: 'nichts', hint: 'Flügel' },
    ],
  },
};
