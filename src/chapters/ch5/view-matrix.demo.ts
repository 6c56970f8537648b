// The two constructions of the View-Matrix (5.4.1). Azimuth/elevation: the camera on a swivel
// arm, M = R2(φ) · R1(-θ) · T(0, 0, r) and V = M⁻¹ = T(0, 0, -r) · R1(θ) · R2(-φ). LookAt: the
// camera in A looking at B, M = T · R with the basis vectors in the columns of R, V = Rᵀ · T⁻¹.
// Left: the camera from outside; right: its picture.
import { Mat4, Vec3 } from '../../math';
import {
  beginView, Demo, type Dispose, drawCameraGlyph, drawCube, drawVertices, figureHeader, fitPerspective, formatNumber, formatVector, initShaders, Labels, orbitSliders, PHONG_SHADERS, sideBySide, Transform, VertexArray, viewTitle,
} from '../../gl';
import { drawTown } from './scene';

type Art = 'azel' | 'lookat';

export const header = figureHeader({ aspect: 2, shaders: { phong: PHONG_SHADERS } });

export function mount(figure: HTMLElement): Dispose {
  const demo = new Demo(figure, header);
  const art = demo.radio<Art>({
    label: 'Kamera platzieren mit', options: { lookat: 'LookAt (A, B, up)', azel: 'Azimut und Elevation' }, value: 'lookat', onChange: () => showControls(),
  });
  const ax = demo.slider({ label: 'A: x', min: -6, max: 6, step: 0.5, value: 1 });
  const ay = demo.slider({ label: 'A: y', min: -6, max: 6, step: 0.5, value: 1 });
  const az = demo.slider({ label: 'A: z', min: -6, max: 6, step: 0.5, value: 1 });
  const bx = demo.slider({ label: 'B: x', min: -6, max: 6, step: 0.5, value: 5 });
  const by = demo.slider({ label: 'B: y', min: -6, max: 6, step: 0.5, value: 4 });
  const bz = demo.slider({ label: 'B: z', min: -6, max: 6, step: 0.5, value: 1 });
  const up = demo.radio<'e2' | 'e3'>({ label: 'up', options: { e3: 'e₃ (wie im Zahlenbeispiel)', e2: 'e₂' }, value: 'e3' });
  const { azimuth: phi, elevation: theta } = orbitSliders(demo, { azimuth: 30, elevation: 25, elevationRange: [-89, 89], labels: ['Azimut φ', 'Elevation θ'], drag: false });
  const r = demo.slider({ label: 'Abstand r', min: 2, max: 12, step: 0.5, value: 8 });

  // Only the controls of the chosen construction are shown.
  const showControls = () => {
    for (const c of [ax, ay, az, bx, by, bz, up]) c.element.style.display = art.value === 'lookat' ? '' : 'none';
    for (const c of [phi, theta, r]) c.element.style.display = art.value === 'azel' ? '' : 'none';
  };
  showControls();
  demo.onReset(showControls);

  const A = () => new Vec3(ax.value, ay.value, az.value);
  const B = () => new Vec3(bx.value, by.value, bz.value);
  // V from the construction; lookAt refuses A = B and up parallel to AB with a RangeError.
  const viewMatrix = (): Mat4 | string => {
    if (art.value === 'azel') return Mat4.lookAt2(r.value, phi.value, theta.value);   // V = T(0,0,-r) R1(θ) R2(-φ)
    try {
      return Mat4.lookAt(A(), B(), up.value === 'e3' ? Vec3.E3 : Vec3.E2);             // V = Rᵀ T(-A)
    } catch {
      return A().equals(B()) ? 'A und B fallen zusammen: keine Blickrichtung.' : 'up ist parallel zur Blickrichtung AB: die Kamera lässt sich nicht ausrichten.';
    }
  };
  const V = () => {
    const v = viewMatrix();
    return typeof v === 'string' ? Mat4.identity() : v;
  };
  demo.readout({ label: 'Hinweis', value: () => { const v = viewMatrix(); return typeof v === 'string' ? v : 'keiner'; } });
  demo.matrix({ label: 'M (Lage der Kamera)', value: () => V().inverse() });
  demo.matrix({ label: 'V = M⁻¹', value: V });
  demo.describe(() => (art.value === 'azel'
    ? `Kamera mit Azimut ${formatNumber(phi.value, 0)}°, Elevation ${formatNumber(theta.value, 0)}°, Abstand ${formatNumber(r.value, 1)}`
    : `Kamera in A ${formatVector([ax.value, ay.value, az.value], 1)} mit Blick nach B ${formatVector([bx.value, by.value, bz.value], 1)}`));

  let vArray: VertexArray;
  let transform: Transform;
  const labels = new Labels(demo.overlay);

  return demo.start({
    init(gl) {
      const program = initShaders(gl, ...header.shaders.phong);
      vArray = new VertexArray(gl, program, 4096);
      transform = new Transform(gl, program);
    },
    display(gl, frame) {
      const [outside, camera] = sideBySide(frame.width, frame.height);
      gl.enable(gl.DEPTH_TEST);
      labels.clear();
      const ok = typeof viewMatrix() !== 'string';
      for (const [view, rect] of [['outside', outside], ['camera', camera]] as const) {
        beginView(gl, rect, [0.08, 0.09, 0.12]);
        transform.resetM(gl);
        transform.setP(gl, fitPerspective(rect, 0.3, 0.5, 60));
        transform.setV(gl, view === 'outside' ? Mat4.lookAt2(15, 50, 30).postMultiply(Mat4.translate(-1, -1, 0)) : V());
        transform.setLightPosition(gl, 4, 10, 6);
        if (view === 'camera' && !ok) continue;
        drawTown(gl, vArray, transform, view === 'outside' ? labels : undefined);
        if (art.value === 'lookat') {
          // The target B (in the camera's picture it lies in the centre) and the line of sight AB.
          transform.setShadingLevel(gl, 1);
          drawCube(gl, vArray, B(), 0.15, [1, 1, 1]);
          transform.setShadingLevel(gl, 0);
          drawVertices(gl, vArray, gl.LINES, [A(), B()], [1, 1, 1]);
          labels.put(gl, transform, 'B', B());
          if (view === 'outside') labels.put(gl, transform, 'A', A());
        }
        if (view === 'outside' && ok) drawCameraGlyph(gl, vArray, transform, V().inverse(), { labels: labels });
        viewTitle(gl, labels, transform, view === 'outside' ? 'von aussen' : 'Bild der Kamera');
      }
    },
  });
}
