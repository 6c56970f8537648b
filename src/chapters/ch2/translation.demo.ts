// Translation (2.1, example 4): T(x) = x' = x + v moves every point by the same Verschiebungsvektor v.
// The arrows from the corners of a house to their images are all parallel and equally long: they are
// representatives of the free vector v, and the one starting at O is its Ortsvektor.
import { Vec3 } from '../../math';
import { Demo, type Dispose, figureHeader, formatNumber, formatVector, PHONG_SHADERS } from '../../gl';
import { COLORS, Scene } from './scene';

/** The outline of the house, corner by corner; the roof's ridge is the marked point X. */
const HOUSE = [new Vec3(-4, -3.5, 0), new Vec3(-2.4, -3.5, 0), new Vec3(-2.4, -2.3, 0), new Vec3(-3.2, -1.5, 0), new Vec3(-4, -2.3, 0)];
const X = HOUSE[3]!;

export const header = figureHeader({ aspect: 4 / 3, shaders: { phong: PHONG_SHADERS } });

export function mount(figure: HTMLElement): Dispose {
  const demo = new Demo(figure, header);
  const scene = new Scene(demo, { mode: '2d', extent: 5, snap: 0.1, limit: 4.5 });
  const v = scene.handle('v', new Vec3(4.5, 1.5, 0));

  const T = (x: Vec3) => x.add(v.value);                 // x' = x + v
  demo.readout({ label: 'v', value: () => `${formatVector(v.value, 1, 'fixed', 2)}, Länge ${formatNumber(v.value.length(), 2)}` });
  demo.readout({ label: 'x', value: () => formatVector(X, 1, 'fixed', 2) });
  demo.readout({ label: 'x′ = x + v', value: () => `${formatVector(X, 1, 'fixed', 2)} + ${formatVector(v.value, 1, 'fixed', 2)} = ${formatVector(T(X), 1, 'fixed', 2)}` });
  demo.describe(() => `Ein Haus und sein Bild unter der Translation um v = ${formatVector(v.value, 1, 'fixed', 2)}; `
    + `der Giebelpunkt X ${formatVector(X, 1, 'fixed', 2)} geht nach X′ ${formatVector(T(X), 1, 'fixed', 2)}`);

  return demo.start({
    init(gl) {
      scene.init(gl, header.shaders.phong);
    },
    display(gl, frame) {
      scene.begin(gl, frame.width, frame.height);
      const image = HOUSE.map(T);
      // In the plane everything lies at the same depth: what is drawn first stays in front.
      scene.arrow(gl, Vec3.ZERO, v.value, COLORS.a, 3);       // the representative at O: the Ortsvektor of v
      scene.dot(gl, X, COLORS.white, 5);
      scene.dot(gl, T(X), COLORS.white, 5);
      scene.arrow(gl, X, T(X), COLORS.a, 3);
      scene.polyBand(gl, [...image, image[0]!], COLORS.c, 3);
      scene.polyBand(gl, [...HOUSE, HOUSE[0]!], COLORS.b, 3);
      for (const p of HOUSE) if (p !== X) scene.arrow(gl, p, T(p), [...COLORS.a, 0.55], 2);
      scene.axes(gl, 5);
      scene.handleMarks(gl);
      scene.polygon(gl, image, [...COLORS.c, 0.15]);
      scene.polygon(gl, HOUSE, [...COLORS.b, 0.15]);
      scene.label(gl, v.value, 'v', COLORS.a);
      scene.label(gl, X, 'X', COLORS.b);
      scene.label(gl, T(X), 'X′', COLORS.c);
    },
  });
}
