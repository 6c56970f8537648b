// The normal matrix (1.9): a sphere stretched along y by s, M = S(1, s, 1), lit twice by the same
// light. Left its normals are turned with M itself (what vShader1 of the notes does), right
// with the normal matrix N = (M0^-1)^T that Transform computes. The yellow strokes are the
// transformed normals along the outline: only N keeps them perpendicular to the surface, and
// only N shades the stretched sphere right. At s = 1 both pictures are the same.
import { Mat3, Mat4, Vec3 } from '../../math';
import {
  beginView, Demo, type Dispose, drawSphere, drawVertices, figureHeader, fitWindow, formatNumber, initShaders, Labels, PHONG_SHADERS, sideBySide, Transform, VertexArray,
} from '../../gl';

export const header = figureHeader({ aspect: 2, shaders: { phong: PHONG_SHADERS } });

const STROKES = 16;          // normals drawn along the outline (the meridian z = 0)
const STROKE = 0.55;         // their length
const HALF_WIDTH = 2.7;      // each picture shows x from -2.7 to 2.7: room for s up to 2.5

export function mount(figure: HTMLElement): Dispose {
  const demo = new Demo(figure, header);
  const s = demo.slider({ label: 'Streckung s in y-Richtung', min: 0.25, max: 2.5, step: 0.05, value: 2, keys: ['ArrowDown', 'ArrowUp'] });
  const strokes = demo.toggle({ label: 'Normalen zeigen', value: true });
  const labels = new Labels(demo.overlay);

  const M = () => Mat4.scale(1, s.value, 1);
  const M0 = (): Mat3 => M().toMat3();
  const N0 = (): Mat3 => M0().inverse().transpose();
  // At the point 45° up the outline: the surface tangent t' = M0 t and the normal, turned both ways.
  const c = Math.SQRT1_2;
  const tangent = () => M0().transform(new Vec3(-c, c, 0));
  const normalBy = (A: Mat3) => A.transform(new Vec3(c, c, 0));
  demo.matrix({ label: 'M₀', size: 3, value: M0 });
  demo.matrix({ label: '(M₀⁻¹)ᵀ', size: 3, value: N0 });
  demo.readout({ label: 'Winkel Normale – Fläche bei 45°, mit M', value: () => `${formatNumber(normalBy(M0()).angle(tangent()), 1)}°` });
  demo.readout({ label: 'Winkel Normale – Fläche bei 45°, mit (M₀⁻¹)ᵀ', value: () => `${formatNumber(normalBy(N0()).angle(tangent()), 1)}°` });
  demo.describe(() => `Kugel in y-Richtung um ${formatNumber(s.value, 2)} gestreckt; links Normalen mit M transformiert (${formatNumber(normalBy(M0()).angle(tangent()), 1)}° zur Fläche bei 45°), rechts mit der Normalenmatrix (90°)`);

  const V = Mat4.lookAt2(6, 0, 0);
  const light = new Vec3(-3, 4, 6);   // upper left, in front: given in the Welt-System (M = I when it is set)
  let vArray: VertexArray;
  let transform: Transform;

  /** The normals along the outline z = 0, from the surface point M p outwards along the normalised A n. */
  function normalStrokes(A: Mat3): Vec3[] {
    const points: Vec3[] = [];
    for (let k = 0; k < STROKES; k++) {
      const phi = (2 * Math.PI * k) / STROKES;
      const p = new Vec3(Math.cos(phi), Math.sin(phi), 0);    // on the unit sphere, n = p
      const foot = M().transform(p);
      points.push(foot, foot.add(A.transform(p).normalize().scale(STROKE)));
    }
    return points;
  }

  return demo.start({
    init(gl) {
      const program = initShaders(gl, ...header.shaders.phong);
      vArray = new VertexArray(gl, program, 6 * 48 * 32);
      transform = new Transform(gl, program);
    },
    display(gl, frame) {
      gl.enable(gl.DEPTH_TEST);
      labels.clear();
      const views = sideBySide(frame.width, frame.height);
      for (const side of ['M', 'N'] as const) {
        const view = views[side === 'M' ? 0 : 1];
        beginView(gl, view, [0.3, 0.3, 0.33], { clip: false });
        const b = fitWindow(view, HALF_WIDTH);
        transform.ortho(gl, b.left, b.right, b.bottom, b.top, 1, 20);
        transform.setV(gl, V);
        transform.resetM(gl);
        transform.setLightPosition(gl, light.x, light.y, light.z);
        transform.setShadingParam2(gl, 0.5, 30);
        transform.setShadingLevel(gl, 1);
        transform.scaleM(gl, 1, s.value, 1);          // Transform sets the normal matrix of M with it
        if (side === 'M') transform.setNormalMatrix(gl, transform.getM());   // on purpose: the normals turned by M
        vArray.setColor(0.25, 0.45, 0.85);
        drawSphere(gl, vArray, Vec3.ZERO, 1, 48, 32);
        transform.resetM(gl);
        transform.setShadingLevel(gl, 0);
        if (strokes.value) drawVertices(gl, vArray, gl.LINES, normalStrokes(side === 'M' ? M0() : N0()), [1, 0.85, 0.2]);
        labels.put(gl, transform, side === 'M' ? 'Normalen mit M' : 'Normalen mit (M₀⁻¹)ᵀ', new Vec3(b.left + 0.15, b.top - 0.35, 0), { color: new Vec3(0.9, 0.9, 0.9) });
      }
    },
  });
}
