// Normal (orthographic) vs central projection of the same scene (6.2). The box of Mat4.ortho is
// as wide as the frustum of Mat4.perspective at the scene's distance D, so both pictures show the
// scene's centre at the same size: the farther away the scene, the more alike they look.
import { Mat4, Vec3 } from '../../math';
import {
  beginView, Demo, type Dispose, drawCube, drawViewingVolume, figureHeader, fitPerspective, formatNumber, initShaders, Labels, letterbox, PHONG_SHADERS, sideBySide, Transform, VertexArray, viewTitle,
} from '../../gl';

type Art = 'zentral' | 'normal';
const [N, HW, HH] = [2, 0.8, 0.6];   // near plane and half window of the central projection

export const header = figureHeader({ aspect: 2, shaders: { phong: PHONG_SHADERS } });

export function mount(figure: HTMLElement): Dispose {
  const demo = new Demo(figure, header);
  const art = demo.radio<Art>({ label: 'Projektion', options: { zentral: 'Zentralprojektion (perspective)', normal: 'Normalprojektion (ortho)' }, value: 'zentral' });
  const dist = demo.slider({ label: 'Abstand D der Szene', min: 5, max: 40, step: 0.5, value: 8 });
  const far = () => dist.value + 8;
  const k = () => dist.value / N;   // the frustum's cross-section at distance D is k times the window
  const zentral = () => Mat4.perspective(-HW, HW, -HH, HH, N, far());
  const normal = () => Mat4.ortho(-HW * k(), HW * k(), -HH * k(), HH * k(), N, far());
  const P = () => (art.value === 'zentral' ? zentral() : normal());
  demo.matrix({ label: 'P', value: P, decimals: 3 });
  demo.describe(() => `${art.value === 'zentral' ? 'Zentralprojektion' : 'Normalprojektion'} einer Würfelgruppe im Abstand ${formatNumber(dist.value, 1)}`);

  let vArray: VertexArray;
  let transform: Transform;
  const labels = new Labels(demo.overlay);

  function zeichneSzene(gl: WebGL2RenderingContext) {
    transform.setShadingLevel(gl, 1);
    const colors = [[0.9, 0.45, 0.3], [0.35, 0.6, 0.95], [0.4, 0.8, 0.45]] as const;
    for (let i = -1; i <= 1; i++) {
      for (let j = -1; j <= 1; j++) drawCube(gl, vArray, new Vec3(1.6 * i, -0.6, -dist.value + 1.6 * j), 0.45, colors[j + 1]!);
    }
    transform.setShadingLevel(gl, 0);
  }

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
      beginView(gl, outside, [0.08, 0.09, 0.12]);
      transform.resetM(gl);
      transform.setP(gl, fitPerspective(outside, 0.3, 0.5, 60));
      transform.setV(gl, Mat4.lookAt2(far() * 1.05, 60, 25).postMultiply(Mat4.translate(0, 0, far() / 2)));
      transform.setLightPosition(gl, 4, 10, 6);
      zeichneSzene(gl);
      for (const a of ['zentral', 'normal'] as const) {
        const on = a === art.value;
        vArray.setColor(on ? 1 : 0.4, on ? 0.85 : 0.4, on ? 0.2 : 0.45);
        drawViewingVolume(gl, vArray, a === 'zentral' ? zentral() : normal());
      }
      labels.put(gl, transform, 'Kamera', Vec3.ZERO);
      viewTitle(gl, labels, transform, 'von aussen');

      beginView(gl, camera, [0.03, 0.03, 0.04]);
      beginView(gl, letterbox(camera, HW / HH), [0.08, 0.09, 0.12]);
      transform.setV(gl, Mat4.identity());
      transform.setP(gl, P());
      transform.setLightPosition(gl, 4, 10, 6);
      zeichneSzene(gl);
      gl.viewport(camera.x, camera.y, camera.width, camera.height);
      viewTitle(gl, labels, transform, art.value === 'zentral' ? 'Bild: Zentralprojektion' : 'Bild: Normalprojektion');
    },
  });
}
