// The LookAt principle (2.3): eye A, target B and a vector up fix the Kamera-System:
// e3' = -AB (negative view direction), e1' = up x e3', e2' = e3' x e1' (right-handed), all normalised.
// Beside the outside view, an inset shows what this camera sees (V = Mat4.lookAt(A, B, up)).
import { Mat4, Vec3 } from '../../math';
import { beginView, Demo, type Dispose, figureHeader, fitPerspective, formatVector, PHONG_SHADERS } from '../../gl';
import { COLORS, Scene } from './scene';

/** The camera basis of 2.3, or null when up is parallel to the view direction (or A = B). */
function cameraBasis(A: Vec3, B: Vec3, up: Vec3): { e1: Vec3; e2: Vec3; e3: Vec3 } | null {
  const e3 = A.subtract(B);                       // -AB
  const e1 = up.cross(e3);
  if (e3.length() < 1e-9 || e1.length() < 1e-9 * e3.length() * Math.max(up.length(), 1e-9)) return null;
  return { e1: e1.normalize(), e2: e3.cross(e1).normalize(), e3: e3.normalize() };
}

export const header = figureHeader({ aspect: 4 / 3, shaders: { phong: PHONG_SHADERS } });

export function mount(figure: HTMLElement): Dispose {
  const demo = new Demo(figure, header);
  const scene = new Scene(demo, { mode: '3d', extent: 6, center: new Vec3(1.5, 1.5, 1.5), azimuth: 60, elevation: 25, snap: 0.25, limit: 6 });
  const A = scene.handle('A', new Vec3(3, 3, 5));
  const B = scene.handle('B', new Vec3(0, 0.5, 0));
  const ux = demo.slider({ label: 'up: x₁', min: -1, max: 1, step: 0.1, value: 0 });
  const uy = demo.slider({ label: 'up: x₂', min: -1, max: 1, step: 0.1, value: 1 });
  const uz = demo.slider({ label: 'up: x₃', min: -1, max: 1, step: 0.1, value: 0 });
  const up = () => new Vec3(ux.value, uy.value, uz.value);
  const basis = () => cameraBasis(A.value, B.value, up());
  let lastV = Mat4.lookAt(A.value, B.value, up());
  const V = () => {
    if (basis()) lastV = Mat4.lookAt(A.value, B.value, up());
    return lastV;
  };
  const failure = () => (A.value.equals(B.value, 0) ? 'A = B: keine Blickrichtung'
    : 'up ist parallel zur Blickrichtung: die x′-Achse ist nicht bestimmt');
  demo.readout({ label: 'e₃′ = −AB / |AB|', value: () => (basis() ? formatVector(basis()!.e3, 3) : failure()) });
  demo.readout({ label: 'e₁′ = up × e₃′ (normiert)', value: () => (basis() ? formatVector(basis()!.e1, 3) : failure()) });
  demo.readout({ label: 'e₂′ = e₃′ × e₁′', value: () => (basis() ? formatVector(basis()!.e2, 3) : failure()) });
  demo.matrix({ label: 'V', value: V, decimals: 2 });
  demo.describe(() => (basis()
    ? `Kamera in A ${formatVector(A.value, 2)} mit Blick auf B ${formatVector(B.value, 2)}, up ${formatVector(up(), 1)}; x′-Achse ${formatVector(basis()!.e1, 2)}, y′-Achse ${formatVector(basis()!.e2, 2)}, z′-Achse ${formatVector(basis()!.e3, 2)}`
    : failure()));

  const inset = document.createElement('div');
  Object.assign(inset.style, {
    position: 'absolute', right: '0', top: '0', width: '40%', height: '40%', boxSizing: 'border-box',
    border: '1px solid #bbb', pointerEvents: 'none', color: '#ddd', font: '13px sans-serif', padding: '2px 4px',
  });
  inset.textContent = 'Bild der Kamera';
  inset.setAttribute('aria-hidden', 'true');
  demo.overlay.append(inset);
  demo.addReadout({
    update() {
      const text = basis() ? 'Bild der Kamera' : `Bild der Kamera: ${failure()}`;
      if (inset.textContent !== text) inset.textContent = text;
      inset.style.color = basis() ? '#ddd' : '#ff8a80';
    },
  });

  function world(gl: WebGL2RenderingContext): void {
    scene.box(gl, new Vec3(0, 0.5, 0), 1);
    scene.line(gl, Vec3.ZERO, new Vec3(4, 0, 0), COLORS.a);
    scene.line(gl, Vec3.ZERO, new Vec3(0, 4, 0), COLORS.green);
    scene.line(gl, Vec3.ZERO, new Vec3(0, 0, 4), COLORS.b);
  }

  return demo.start({
    init(gl) {
      scene.init(gl, header.shaders.phong);
    },
    display(gl, frame) {
      scene.begin(gl, frame.width, frame.height);
      scene.transform.setLightPosition(gl, 5, 8, 6);
      world(gl);
      scene.label(gl, new Vec3(4, 0, 0), 'x₁', COLORS.a);
      scene.label(gl, new Vec3(0, 4, 0), 'x₂', COLORS.green);
      scene.label(gl, new Vec3(0, 0, 4), 'x₃', COLORS.b);
      const a = A.value, b = B.value, e = basis();
      scene.dashed(gl, a, b, COLORS.grey);
      scene.arrow(gl, a, a.add(up().scale(1.5)), COLORS.white, 2);
      scene.label(gl, a.add(up().scale(1.5)), 'up');
      if (e) {
        scene.arrow(gl, a, a.add(e.e1.scale(1.5)), COLORS.a, 4);
        scene.arrow(gl, a, a.add(e.e2.scale(1.5)), COLORS.green, 4);
        scene.arrow(gl, a, a.add(e.e3.scale(1.5)), COLORS.b, 4);
        scene.label(gl, a.add(e.e1.scale(1.5)), 'e₁′', COLORS.a);
        scene.label(gl, a.add(e.e2.scale(1.5)), 'e₂′', COLORS.green);
        scene.label(gl, a.add(e.e3.scale(1.5)), 'e₃′', COLORS.b);
      }
      scene.dot(gl, b, COLORS.white, 5);
      scene.handleMarks(gl);
      scene.label(gl, a, 'A (Auge)');
      scene.label(gl, b, 'B (Ziel)');

      // The inset: the same world seen by the camera (A, B, up), with a perspective projection.
      const w = Math.round(frame.width * 0.4), h = Math.round(frame.height * 0.4);
      const view = { x: frame.width - w, y: frame.height - h, width: w, height: h };
      beginView(gl, view, [0.12, 0.13, 0.18]);
      if (e) {
        scene.transform.setV(gl, Mat4.lookAt(a, b, up()));
        scene.transform.setP(gl, fitPerspective(view, 0.5, 1, 100, 'height'));
        scene.transform.setLightPosition(gl, 5, 8, 6);
        world(gl);
      }
      gl.disable(gl.SCISSOR_TEST);
    },
  });
}
