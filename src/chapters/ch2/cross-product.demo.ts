// The cross product (2.3): c = a x b is perpendicular to a and b, |c| = |a| |b| sin(phi) is the area
// of their parallelogram, and a, b, c form a right-handed system (screw rule). Swapping the factors
// gives b x a = -(a x b). Initial state: the notes' (1, -2, 3) x (3, -2, 4) = (-2, 5, 4).
import { EPSILON, isNegligible, Vec3 } from '../../math';
import { Demo, type Dispose, figureHeader, formatNumber, formatVector, PHONG_SHADERS } from '../../gl';
import { COLORS, Scene } from './scene';

export const header = figureHeader({ aspect: 4 / 3, shaders: { phong: PHONG_SHADERS } });

export function mount(figure: HTMLElement): Dispose {
  const demo = new Demo(figure, header);
  const scene = new Scene(demo, { mode: '3d', extent: 6.5, center: new Vec3(1.2, 0, 4.2), azimuth: -58, elevation: 8, snap: 0.5, limit: 7 });
  const a = scene.handle('a', new Vec3(1, -2, 3));
  const b = scene.handle('b', new Vec3(3, -2, 4));
  let swapped = false;
  const setSwapped = (on: boolean) => {
    swapped = on;
    swap.setAttribute('aria-pressed', String(on));
    return true;
  };
  const swap = demo.button({ label: 'Faktoren tauschen', onClick: () => setSwapped(!swapped) });
  setSwapped(false);
  demo.onReset(() => setSwapped(false));
  demo.state({ name: 'Faktoren getauscht', save: () => swapped, load: setSwapped });

  // The first and second factor as the product is written now.
  const first = () => (swapped ? b.value : a.value);
  const second = () => (swapped ? a.value : b.value);
  const c = () => first().cross(second());
  const name = () => (swapped ? 'b × a' : 'a × b');
  const sinPhi = () => {
    const la = a.value.length(), lb = b.value.length();
    return la === 0 || lb === 0 ? 0 : Math.sin((a.value.angle(b.value) * Math.PI) / 180);
  };
  demo.readout({ label: 'a', value: () => formatVector(a.value, 1) });
  demo.readout({ label: 'b', value: () => formatVector(b.value, 1) });
  demo.readout({ label: 'c', value: () => `${name()} = ${formatVector(c(), 2)}` });
  demo.readout({
    label: 'Fläche |c| = |a| |b| sin φ',
    value: () => `${formatNumber(c().length(), 3)} = ${formatNumber(a.value.length(), 3)} · ${formatNumber(b.value.length(), 3)} · ${formatNumber(sinPhi(), 3)}`,
  });
  demo.readout({ label: 'c · a, c · b', value: () => `${formatNumber(c().dot(a.value), 4)}, ${formatNumber(c().dot(b.value), 4)}` });
  demo.describe(() => `a = ${formatVector(a.value, 1)}, b = ${formatVector(b.value, 1)}, ${name()} = ${formatVector(c(), 2)}, `
    + `Fläche des Parallelogramms ${formatNumber(c().length(), 2)}`);

  return demo.start({
    init(gl) {
      scene.init(gl, header.shaders.phong);
    },
    display(gl, frame) {
      scene.begin(gl, frame.width, frame.height);
      scene.axes(gl, 5);
      const A = a.value, B = b.value, C = c();
      const collinear = isNegligible(C.length(), A.length() * B.length(), EPSILON);   // sin phi = 0
      scene.dashed(gl, A, A.add(B), COLORS.b);
      scene.dashed(gl, B, A.add(B), COLORS.a);
      // The turn from the first factor to the second, the shorter way (screw rule).
      if (!collinear) {
        const r = 0.45 * Math.min(first().length(), second().length());
        scene.arc(gl, Vec3.ZERO, first(), second(), r, COLORS.white, { head: true, widthPx: 2 });
        // c is scaled down for the picture when it is long; its true length is in the readout.
        const shown = C.length() > 6 ? C.normalize().scale(6) : C;
        scene.arrow(gl, Vec3.ZERO, shown, COLORS.c, 4);
        scene.label(gl, shown, swapped ? 'b × a' : 'a × b', COLORS.c);
      }
      scene.arrow(gl, Vec3.ZERO, A, COLORS.a, 3);
      scene.arrow(gl, Vec3.ZERO, B, COLORS.b, 3);
      scene.handleMarks(gl);
      scene.label(gl, A, 'a', COLORS.a);
      scene.label(gl, B, 'b', COLORS.b);
      scene.polygon(gl, [Vec3.ZERO, A, A.add(B), B], [...COLORS.c, 0.18]);
    },
  });
}
