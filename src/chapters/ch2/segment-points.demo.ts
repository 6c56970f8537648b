// Points on a segment (2.1, examples 1-3): the point X = a + t (b - a) of the line through A and B
// (2.4), the midpoint M = (a + b) / 2 and the distance d(A, B) = |AB| (2.3), with the notes'
// A = (2, -1, 5) and B = (5, 2, -1) as the initial state.
import { midpoint, pointOnLine, Vec3 } from '../../math';
import { Demo, type Dispose, figureHeader, formatNumber, formatVector, PHONG_SHADERS } from '../../gl';
import { COLORS, Scene } from './scene';

export const header = figureHeader({ aspect: 4 / 3, shaders: { phong: PHONG_SHADERS } });

export function mount(figure: HTMLElement): Dispose {
  const demo = new Demo(figure, header);
  const scene = new Scene(demo, { mode: '3d', extent: 7, center: new Vec3(2.5, 0.5, 2), azimuth: 35, elevation: 20, snap: 0.5, limit: 8 });
  const A = scene.handle('A', new Vec3(2, -1, 5));
  const B = scene.handle('B', new Vec3(5, 2, -1));
  const t = demo.slider({ label: 'Parameter t', min: -1, max: 2, step: 0.05, value: 0.75 });

  const X = () => pointOnLine(A.value, B.value, t.value);    // (2.4)
  const AB = () => B.value.subtract(A.value);                 // (2.2)
  demo.readout({ label: 'A', value: () => formatVector(A.value, 1) });
  demo.readout({ label: 'B', value: () => formatVector(B.value, 1) });
  demo.readout({ label: 'AB = b − a', value: () => formatVector(AB(), 1) });
  demo.readout({ label: 'X = a + t (b − a)', value: () => formatVector(X(), 2) });
  demo.readout({ label: 'M = (a + b) / 2', value: () => formatVector(midpoint(A.value, B.value), 2) });
  demo.readout({
    label: 'd(A, B) = |AB|',
    value: () => `√${formatNumber(AB().dot(AB()), 2)} = ${formatNumber(AB().length(), 3)}`,   // (2.3), |AB|² = AB·AB (2.5)
  });
  demo.describe(() => `Strecke von A ${formatVector(A.value, 1)} nach B ${formatVector(B.value, 1)}, Länge ${formatNumber(AB().length(), 2)}; `
    + `Punkt X bei t = ${formatNumber(t.value, 2)}: ${formatVector(X(), 2)}`);

  return demo.start({
    init(gl) {
      scene.init(gl, header.shaders.phong);
    },
    display(gl, frame) {
      scene.begin(gl, frame.width, frame.height);
      scene.axes(gl, 6);
      const a = A.value, b = B.value;
      if (!a.equals(b, 0)) {
        // The whole line g, then the segment AB on it.
        scene.line(gl, pointOnLine(a, b, -1.5), pointOnLine(a, b, 2.5), COLORS.grey);
        scene.band(gl, a, b, COLORS.white, 3);
      }
      scene.arrow(gl, Vec3.ZERO, a, COLORS.a, 2);
      scene.arrow(gl, Vec3.ZERO, b, COLORS.b, 2);
      scene.arrow(gl, a, X(), COLORS.c, 4);        // t (b - a), hung onto a
      const M = midpoint(a, b);
      scene.dot(gl, M, COLORS.green, 5);
      scene.dot(gl, X(), COLORS.c, 6);
      scene.handleMarks(gl);
      scene.label(gl, a, 'A', COLORS.a);
      scene.label(gl, b, 'B', COLORS.b);
      scene.label(gl, M, 'M', COLORS.green);
      scene.label(gl, X(), 'X', COLORS.c);
    },
  });
}
