// Specular reflection (2.4.2) in a cross-section: the mirrored ray r = 2 (l.n) n - l (2.16), the
// halfway vector h = normalize(l + e), the angles epsilon (e to r) and beta (n to h), and
// Phong's I = b (n.h)^p (2.17) with the side condition (l.n)(e.n) >= 0 (2.18).
import { halfway, reflect, SHADING_DEFAULTS, specularIntensity, toRadians, Vec3 } from '../../math';
import { Demo, type Dispose, figureHeader, formatNumber, PHONG_SHADERS } from '../../gl';
import { COLORS, Scene } from './scene';

const D = new Vec3(0, -0.5, 0);   // the point on the surface
const LEN = 2.5;                  // length of the drawn unit vectors

export const header = figureHeader({ aspect: 4 / 3, shaders: { phong: PHONG_SHADERS } });

export function mount(figure: HTMLElement): Dispose {
  const demo = new Demo(figure, header);
  const scene = new Scene(demo, { mode: '2d', extent: 5 });
  const lightDeg = demo.slider({ label: 'Licht: Winkel zur Normalen', min: -85, max: 85, value: -45, unit: '°' });
  const eyeDeg = demo.slider({ label: 'Auge: Winkel zur Normalen', min: -180, max: 180, value: 30, unit: '°', keys: ['ArrowLeft', 'ArrowRight'] });
  const p = demo.slider({ label: 'Exponent p', min: 1, max: 200, value: SHADING_DEFAULTS.specExp, keys: ['ArrowDown', 'ArrowUp'] });
  const b = SHADING_DEFAULTS.specular;

  const dir = (deg: number) => new Vec3(Math.sin(toRadians(deg)), Math.cos(toRadians(deg)), 0);
  const n = new Vec3(0, 1, 0);
  const l = () => dir(lightDeg.value);
  const e = () => dir(eyeDeg.value);
  const r = () => reflect(l(), n);                                  // (2.16)
  const h = () => {
    try {
      return halfway(l(), e());
    } catch {
      return null;                                                  // e = -l: no halfway vector
    }
  };
  const sameSide = () => l().dot(n) * e().dot(n) >= 0;             // (2.18)
  const I = () => (h() ? specularIntensity(b, p.value, l(), e(), n) : 0);   // (2.17), 0 when (2.18) fails
  demo.readout({ label: 'ε = ∠(e, r)', value: () => `${formatNumber(e().angle(r()), 1)}°` });
  demo.readout({ label: 'β = ∠(n, h)', value: () => (h() ? `${formatNumber(n.angle(h()!), 1)}°` : 'kein h (e = −ℓ)') });
  demo.readout({ label: '(ℓ·n)(e·n)', value: () => `${formatNumber(l().dot(n) * e().dot(n), 3)} ${sameSide() ? '≥ 0: Licht und Auge auf derselben Seite' : '< 0: Bedingung (2.18) verletzt'}` });
  demo.readout({
    label: `I = b (n·h)^p, b = ${formatNumber(b, 1)}`,
    value: () => (!sameSide() ? '0 (Bedingung verletzt)' : h() ? `${formatNumber(b, 1)} · ${formatNumber(n.dot(h()!), 4)}^${formatNumber(p.value, 0)} = ${formatNumber(I(), 4)}` : '0'),
  });
  demo.describe(() => `Licht unter ${formatNumber(lightDeg.value, 0)}°, Auge unter ${formatNumber(eyeDeg.value, 0)}° zur Normalen, Exponent ${formatNumber(p.value, 0)}: `
    + (sameSide() ? `spiegelnde Helligkeit ${formatNumber(I(), 3)}` : 'Auge und Licht auf verschiedenen Seiten, keine spiegelnde Reflexion'));

  return demo.start({
    init(gl) {
      scene.init(gl, header.shaders.phong);
    },
    display(gl, frame) {
      scene.begin(gl, frame.width, frame.height);
      scene.polygon(gl, [new Vec3(-5, D.y, 0), new Vec3(5, D.y, 0), new Vec3(5, -3.75, 0), new Vec3(-5, -3.75, 0)], [0.22, 0.22, 0.27, 0.7]);
      scene.band(gl, new Vec3(-5, D.y, 0), new Vec3(5, D.y, 0), COLORS.grey, 2);
      // The specular lobe: how bright the surface looks from each direction above it.
      const lobe: Vec3[] = [];
      for (let deg = -90; deg <= 90; deg += 1) {
        const v = dir(deg);
        const k = l().add(v).length() < 1e-9 ? 0 : specularIntensity(b, p.value, l(), v, n) / b;
        lobe.push(D.add(v.scale(LEN * 1.15 * k)));
      }
      const fan: Vec3[] = [];
      for (let i = 0; i + 1 < lobe.length; i++) fan.push(D, lobe[i]!, lobe[i + 1]!);
      scene.triangles(gl, fan, [...COLORS.d, 0.25]);

      const L = l(), E = e(), R = r(), H = h();
      scene.arc(gl, D, E, R, 1.0, COLORS.e);
      if (H) scene.arc(gl, D, n, H, 1.45, COLORS.magenta);
      scene.arrow(gl, D, D.add(n.scale(LEN)), COLORS.white);
      scene.arrow(gl, D, D.add(L.scale(LEN)), COLORS.c);
      scene.arrow(gl, D, D.add(R.scale(LEN)), COLORS.d);
      scene.arrow(gl, D, D.add(E.scale(LEN)), COLORS.e);
      if (H) scene.arrow(gl, D, D.add(H.scale(LEN * 0.8)), COLORS.magenta);
      scene.label(gl, D.add(n.scale(LEN)), 'n');
      scene.label(gl, D.add(L.scale(LEN)), 'ℓ', COLORS.c);
      scene.label(gl, D.add(R.scale(LEN)), 'r', COLORS.d);
      scene.label(gl, D.add(E.scale(LEN)), 'e', COLORS.e);
      if (H) scene.label(gl, D.add(H.scale(LEN * 0.8)), 'h', COLORS.magenta);
      scene.label(gl, D.add(E.add(R).length() > 1e-6 ? E.add(R).normalize().scale(1.0) : E), 'ε', COLORS.e);
      if (H) scene.label(gl, D.add(n.add(H).normalize().scale(1.5)), 'β', COLORS.magenta);

      // The brightness bar at the bottom: I relative to its maximum b.
      const x0 = -4.6, y0 = -3.4, w = 3;
      const g = I() / b;
      scene.polygon(gl, [new Vec3(x0, y0, 0), new Vec3(x0 + w * g, y0, 0), new Vec3(x0 + w * g, y0 + 0.35, 0), new Vec3(x0, y0 + 0.35, 0)], [g, g, g]);
      scene.polyBand(gl, [new Vec3(x0, y0, 0), new Vec3(x0 + w, y0, 0), new Vec3(x0 + w, y0 + 0.35, 0), new Vec3(x0, y0 + 0.35, 0), new Vec3(x0, y0, 0)], COLORS.grey, 1.5);
      scene.label(gl, new Vec3(x0 + w + 0.1, y0, 0), `I = ${formatNumber(I(), 3)}`);
      if (!sameSide()) scene.label(gl, new Vec3(-4.8, 3.4, 0), '(ℓ·n)(e·n) < 0: keine spiegelnde Reflexion', COLORS.a);
    },
  });
}
