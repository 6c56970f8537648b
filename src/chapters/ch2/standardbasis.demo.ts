// The standard basis of the R³ (2.1): every vector is the linear combination x = x1 e1 + x2 e2 + x3 e3
// of the unit vectors e1, e2, e3 with its components as coefficients. Drawn tip to tail, the arrows
// x1 e1, x2 e2 and x3 e3 end at the tip of x. Initial state: the notes' x = (2, −5, 3) = 2 e1 − 5 e2 + 3 e3.
import { Vec3 } from '../../math';
import { Demo, type Dispose, figureHeader, formatShort, formatVector, PHONG_SHADERS } from '../../gl';
import { COLORS, Scene } from './scene';

const BASIS = [Vec3.E1, Vec3.E2, Vec3.E3];
const NAMES = ['e₁', 'e₂', 'e₃'];
const BASIS_COLORS = [COLORS.a, COLORS.green, COLORS.b];

/** "2 e₁ − 5 e₂ + 3 e₃": the coefficients x1, x2, x3 of x in the standard basis, with their signs. */
export function linearCombination(x: Vec3): string {
  return [x.x, x.y, x.z].map((c, n) => {
    const text = formatShort(c, 3);                     // no sign when c rounds to zero
    const negative = text.startsWith('−');
    const size = negative ? text.slice(1) : text;
    if (n === 0) return `${negative ? '−' : ''}${size} ${NAMES[n]}`;
    return `${negative ? '−' : '+'} ${size} ${NAMES[n]}`;
  }).join(' ');
}

export const header = figureHeader({ aspect: 4 / 3, shaders: { phong: PHONG_SHADERS } });

export function mount(figure: HTMLElement): Dispose {
  const demo = new Demo(figure, header);
  const scene = new Scene(demo, { mode: '3d', extent: 6.5, center: new Vec3(1, -2, 1.5), azimuth: 50, elevation: 20 });
  const x1 = demo.slider({ label: 'x₁', min: -6, max: 6, step: 0.5, value: 2 });
  const x2 = demo.slider({ label: 'x₂', min: -6, max: 6, step: 0.5, value: -5 });
  const x3 = demo.slider({ label: 'x₃', min: -6, max: 6, step: 0.5, value: 3 });

  const x = () => new Vec3(x1.value, x2.value, x3.value);
  const coefficients = () => [x1.value, x2.value, x3.value];
  demo.readout({ label: 'x', value: () => formatVector(x(), 3, 'short') });
  demo.readout({ label: 'x₁e₁ + x₂e₂ + x₃e₃', value: () => `x = ${linearCombination(x())}` });
  demo.describe(() => `Der Vektor x = ${formatVector(x(), 3, 'short')} = ${linearCombination(x())}, `
    + 'gezeichnet als Pfeil vom Nullpunkt und als Weg aus den drei Vielfachen der Basisvektoren');

  return demo.start({
    init(gl) {
      scene.init(gl, header.shaders.phong);
    },
    display(gl, frame) {
      scene.begin(gl, frame.width, frame.height);
      scene.axes(gl, 6.5);
      // The basis vectors e1, e2, e3: unit arrows at O.
      BASIS.forEach((e, n) => {
        scene.arrow(gl, Vec3.ZERO, e, BASIS_COLORS[n]!, 6);
        scene.label(gl, e, NAMES[n]!, BASIS_COLORS[n]!);
      });
      // The path x1 e1 → + x2 e2 → + x3 e3, each arrow hung onto the tip of the one before.
      let tail = Vec3.ZERO;
      coefficients().forEach((c, n) => {
        const tip = tail.add(BASIS[n]!.scale(c));
        scene.arrow(gl, tail, tip, BASIS_COLORS[n]!, 3);
        // Labelled three quarters along, so that "2 e₁" stays clear of the label of e₁ at its tip.
        if (c !== 0) scene.label(gl, tail.add(tip.subtract(tail).scale(0.75)), `${formatShort(c, 3)} ${NAMES[n]}`, BASIS_COLORS[n]!);
        tail = tip;
      });
      scene.arrow(gl, Vec3.ZERO, x(), COLORS.c, 4);
      scene.label(gl, x(), 'x', COLORS.c);
      // The edges of the box with the corners O and x, for the depth of the picture.
      const corner = (i: number) => new Vec3(i & 1 ? x1.value : 0, i & 2 ? x2.value : 0, i & 4 ? x3.value : 0);
      for (let i = 0; i < 8; i++) {
        for (const bit of [1, 2, 4]) if (!(i & bit)) scene.dashed(gl, corner(i), corner(i | bit), [...COLORS.grey, 0.6]);
      }
    },
  });
}
