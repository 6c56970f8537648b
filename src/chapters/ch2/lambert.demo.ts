// Lambert's law (2.4.1): a parallel beam of width 1 falling at the angle alpha to the normal
// lights a strip of width 1 / cos(alpha), so each unit of surface gets cos(alpha) of the energy:
// I = a cos(alpha) (2.14) = a (l.n) for unit vectors (2.15); no light for alpha > 90 degrees.
import { diffuseIntensity, toRadians, Vec3 } from '../../math';
import { Demo, type Dispose, figureHeader, formatNumber, PHONG_SHADERS } from '../../gl';
import { COLORS, Scene } from './scene';

const D = new Vec3(-3, -1.8, 0);          // the lit point on the surface (left half of the picture)
const PLOT = { x0: 0.8, y0: -2.2, w: 4.6, h: 3.8, maxDeg: 135 };   // the diagram I(alpha), right half

export const header = figureHeader({ aspect: 2, shaders: { phong: PHONG_SHADERS } });

export function mount(figure: HTMLElement): Dispose {
  const demo = new Demo(figure, header);
  const scene = new Scene(demo, { mode: '2d', extent: 6 });
  const alpha = demo.slider({ label: 'Einfallswinkel α', min: 0, max: 135, step: 1, value: 40, unit: '°', keys: ['ArrowLeft', 'ArrowRight'] });
  const a = demo.slider({ label: 'Reflexionskonstante a', min: 0, max: 1, step: 0.05, value: 1 });

  const n = new Vec3(0, 1, 0);
  const l = () => new Vec3(Math.sin(toRadians(alpha.value)), Math.cos(toRadians(alpha.value)), 0);   // unit, angle alpha to n
  const lit = () => alpha.value < 90;
  const I = () => diffuseIntensity(a.value, l(), n);        // (2.15), 0 when the light is behind
  demo.readout({ label: 'cos α = ℓ · n', value: () => formatNumber(l().dot(n), 3) });
  demo.readout({ label: 'beleuchtete Breite 1 / cos α', value: () => (lit() ? formatNumber(1 / Math.cos(toRadians(alpha.value)), 3) : '— (kein Licht)') });
  demo.readout({ label: 'I = a cos α', value: () => (lit() ? formatNumber(I(), 3) : `0 (α > 90°: das Licht kommt von hinten)`) });
  demo.describe(() => (lit()
    ? `Einfallswinkel ${formatNumber(alpha.value, 0)}°, beleuchtete Breite ${formatNumber(1 / Math.cos(toRadians(alpha.value)), 2)}, Helligkeit ${formatNumber(I(), 2)}`
    : `Einfallswinkel ${formatNumber(alpha.value, 0)}°: die Lichtquelle steht hinter der Oberfläche, Helligkeit 0`));

  const plotPoint = (deg: number, value: number) => new Vec3(PLOT.x0 + (deg / PLOT.maxDeg) * PLOT.w, PLOT.y0 + value * PLOT.h, 0);

  return demo.start({
    init(gl) {
      scene.init(gl, header.shaders.phong);
    },
    display(gl, frame) {
      scene.begin(gl, frame.width, frame.height);
      // The cross-section: the surface, the body below it, the normal n in D.
      scene.polygon(gl, [new Vec3(-5.8, D.y, 0), new Vec3(-0.2, D.y, 0), new Vec3(-0.2, -3, 0), new Vec3(-5.8, -3, 0)], [0.25, 0.25, 0.3]);
      const L = l();
      if (lit()) {
        // The beam: width 1 across its direction, coming from far along l.
        const halfStrip = 0.5 / Math.cos(toRadians(alpha.value));
        const p = D.add(new Vec3(-halfStrip, 0, 0)), q = D.add(new Vec3(halfStrip, 0, 0));
        const far = L.scale(6);
        scene.polygon(gl, [p, q, q.add(far), p.add(far)], [1, 0.95, 0.5, 0.22]);
        const g = 0.15 + 0.85 * I();
        scene.band(gl, p, q, [g, g, g * 0.8], 7);      // the lit strip, as bright as I
        scene.label(gl, q, `Breite ${formatNumber(2 * halfStrip, 2)}`, COLORS.c);
      } else {
        const far = L.scale(4);
        scene.dashed(gl, D, D.add(far), [1, 0.95, 0.5, 0.7]);
        scene.label(gl, new Vec3(-5.5, 2.4, 0), 'α > 90°: kein Licht', COLORS.a);
      }
      scene.band(gl, new Vec3(-5.8, D.y, 0), new Vec3(-0.2, D.y, 0), COLORS.grey, 2);
      scene.arrow(gl, D, D.add(n.scale(2.2)), COLORS.white, 3);
      scene.arrow(gl, D, D.add(L.scale(2.2)), COLORS.c, 3);
      scene.arc(gl, D, n, L, 1.1, COLORS.c);
      scene.label(gl, D.add(n.scale(2.2)), 'n');
      scene.label(gl, D.add(L.scale(2.2)), 'ℓ', COLORS.c);
      scene.label(gl, D.add(n.add(L).normalize().scale(1.3)), 'α', COLORS.c);

      // The diagram: I = a cos(alpha) for alpha in 0..90, then 0.
      scene.arrow(gl, plotPoint(0, 0), plotPoint(PLOT.maxDeg + 8, 0), COLORS.grey, 1.5);
      scene.arrow(gl, plotPoint(0, 0), plotPoint(0, 1.1), COLORS.grey, 1.5);
      scene.dashed(gl, plotPoint(90, 0), plotPoint(90, 1), COLORS.grid);
      const curve: Vec3[] = [];
      for (let deg = 0; deg <= PLOT.maxDeg; deg += 2.5) curve.push(plotPoint(deg, Math.max(0, a.value * Math.cos(toRadians(deg)))));
      scene.polyBand(gl, curve, COLORS.c, 2.5);
      scene.dot(gl, plotPoint(alpha.value, I()), COLORS.a, 6);
      scene.label(gl, plotPoint(PLOT.maxDeg + 6, 0), 'α');
      scene.label(gl, plotPoint(88, 0), '90°', COLORS.grey);
      scene.label(gl, plotPoint(0, 1.05), 'I');
      scene.label(gl, plotPoint(0, a.value), formatNumber(a.value, 2), COLORS.grey);
    },
  });
}
