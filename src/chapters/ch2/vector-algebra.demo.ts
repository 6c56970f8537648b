// Vector algebra in the plane (2.1): a + b by the parallelogram rule and tip to tail,
// the difference b - a = AB (2.2), the multiple t a, and free vectors as sets of arrows.
import { Vec3 } from '../../math';
import { Demo, type Dispose, figureHeader, formatNumber, formatVector, PHONG_SHADERS } from '../../gl';
import { COLORS, Scene } from './scene';

type Mode = 'parallelogram' | 'tip-to-tail' | 'difference' | 'multiple';

export const header = figureHeader({ aspect: 4 / 3, shaders: { phong: PHONG_SHADERS } });

export function mount(figure: HTMLElement): Dispose {
  const demo = new Demo(figure, header);
  const scene = new Scene(demo, { mode: '2d', extent: 5, snap: 0.1, limit: 4.5 });
  const a = scene.handle('a', new Vec3(3, 1, 0));
  const b = scene.handle('b', new Vec3(1, 2.5, 0));
  const mode = demo.radio<Mode>({
    label: 'Zeigen',
    options: { parallelogram: 'a + b (Parallelogramm)', 'tip-to-tail': 'a + b (aneinander)', difference: 'b − a', multiple: 't · a' },
    value: 'parallelogram',
  });
  const t = demo.slider({ label: 'Faktor t', min: -2, max: 2, step: 0.1, value: 1.5 });
  const free = demo.toggle({ label: 'freie Vektoren', value: false });

  const result = () => {
    switch (mode.value) {
      case 'difference': return b.value.subtract(a.value);    // (2.2)
      case 'multiple': return a.value.scale(t.value);
      default: return a.value.add(b.value);
    }
  };
  const resultName = () => ({ parallelogram: 'a + b', 'tip-to-tail': 'a + b', difference: 'b − a', multiple: 't · a' })[mode.value];
  demo.readout({ label: 'a', value: () => formatVector(a.value, 1, 'fixed', 2) });
  demo.readout({ label: 'b', value: () => formatVector(b.value, 1, 'fixed', 2) });
  demo.readout({ label: 'Ergebnis', value: () => `${resultName()} = ${formatVector(result(), 2, 'fixed', 2)}, Länge ${formatNumber(result().length(), 2)}` });
  demo.describe(() => `Vektor a = ${formatVector(a.value, 1, 'fixed', 2)}, b = ${formatVector(b.value, 1, 'fixed', 2)}; ${resultName()} = ${formatVector(result(), 2, 'fixed', 2)}`);

  return demo.start({
    init(gl) {
      scene.init(gl, header.shaders.phong);
    },
    display(gl, frame) {
      scene.begin(gl, frame.width, frame.height);
      scene.axes(gl, 5);
      const O = Vec3.ZERO, A = a.value, B = b.value;
      if (free.value) {
        // Representatives of the free vector a: the same arrow moved parallel.
        for (const p of [new Vec3(-4, -3, 0), new Vec3(-4, 1.5, 0), new Vec3(0.5, -3.5, 0)]) {
          scene.arrow(gl, p, p.add(A), [...COLORS.a, 0.45] as const, 2);
        }
      }
      switch (mode.value) {
        case 'parallelogram':
          scene.polygon(gl, [O, A, A.add(B), B], [...COLORS.c, 0.12] as const);
          scene.dashed(gl, A, A.add(B), COLORS.b);
          scene.dashed(gl, B, A.add(B), COLORS.a);
          scene.arrow(gl, O, A.add(B), COLORS.c);
          scene.label(gl, A.add(B), 'a + b', COLORS.c);
          break;
        case 'tip-to-tail':
          scene.arrow(gl, A, A.add(B), COLORS.b);    // b hung onto the tip of a
          scene.dashed(gl, O, B, COLORS.b);
          scene.arrow(gl, O, A.add(B), COLORS.c);
          scene.label(gl, A.add(B), 'a + b', COLORS.c);
          break;
        case 'difference':
          scene.arrow(gl, A, B, COLORS.c);           // from the tip of a to the tip of b
          scene.dashed(gl, O, B.subtract(A), COLORS.c);
          scene.label(gl, A.add(B).scale(0.5), 'b − a', COLORS.c);
          break;
        case 'multiple':
          scene.arrow(gl, O, A.scale(t.value), COLORS.c, 5);
          scene.label(gl, A.scale(t.value), `${formatNumber(t.value, 1)} a`, COLORS.c);
          break;
      }
      scene.arrow(gl, O, A, COLORS.a);
      scene.arrow(gl, O, B, COLORS.b);
      scene.handleMarks(gl);
      scene.label(gl, A, 'a', COLORS.a);
      scene.label(gl, B, 'b', COLORS.b);
    },
  });
}
