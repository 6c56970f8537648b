// A point on its way through the projection (6.1): eye coordinates x, clip coordinates P · x =
// (x', y', z', w') with the frustum matrix (6.2), the clipping test -w' <= x', y', z' <= w', and the
// perspective division to normalised device coordinates. Left the point in the frustum with its
// ray from the eye, right in the standard cube, where the ray has become parallel to the z_n-axis.
import { Mat4, perspectiveDivide, Vec3, Vec4 } from '../../math';
import {
  beginView, Demo, type Dispose, drawPoint, drawVertices, drawViewingVolume, drawWireBox, figureHeader, fitPerspective, formatVector, initShaders, Labels, PHONG_SHADERS, sideBySide, Transform, VertexArray, viewTitle,
} from '../../gl';

const [L, R, B, T, N, F] = [-1, 1, -0.75, 0.75, 2, 10];

/** Which of the six inequalities -w <= x, y, z <= w a point in clip coordinates violates. */
function violated(c: Vec4): string[] {
  const out: string[] = [];
  if (c.x < -c.w) out.push('x′ < −w′ (links)');
  if (c.x > c.w) out.push('x′ > w′ (rechts)');
  if (c.y < -c.w) out.push('y′ < −w′ (unten)');
  if (c.y > c.w) out.push('y′ > w′ (oben)');
  if (c.z < -c.w) out.push('z′ < −w′ (vor near)');
  if (c.z > c.w) out.push('z′ > w′ (hinter far)');
  return out;
}

export const header = figureHeader({ aspect: 2, shaders: { phong: PHONG_SHADERS } });

export function mount(figure: HTMLElement): Dispose {
  const demo = new Demo(figure, header);
  const px = demo.slider({ label: 'P: x', min: -6, max: 6, step: 0.1, value: 0.8 });
  const py = demo.slider({ label: 'P: y', min: -4, max: 4, step: 0.1, value: 0.5 });
  const pz = demo.slider({ label: 'P: z', min: -14, max: -0.5, step: 0.1, value: -5 });

  const P = Mat4.perspective(L, R, B, T, N, F);
  const x = () => new Vec4(px.value, py.value, pz.value, 1);
  const clip = () => P.transform(x());                                  // x' = P · x
  const ndc = () => perspectiveDivide(clip());                          // division by w'
  const v4 = (v: Vec4) => formatVector(v, 3);
  const v3 = (v: Vec3) => formatVector(v, 3);
  const lage = () => {
    const bad = violated(clip());
    return bad.length ? `nein: ${bad.join(', ')}` : 'ja: −w′ ≤ x′, y′, z′ ≤ w′';
  };
  demo.matrix({ label: 'P', value: () => P, decimals: 3 });
  demo.readout({ label: '1. Kamera-Koordinaten x', value: () => v4(x()) });
  demo.readout({ label: '2. Clip-Koordinaten P·x = (x′; y′; z′; w′)', value: () => v4(clip()) });
  demo.readout({ label: '3. Im Sichtbereich', value: lage });
  demo.readout({ label: '4. Normierte Device-Koordinaten (x′/w′; y′/w′; z′/w′)', value: () => v3(ndc()) });
  demo.describe(() => `Punkt mit Kamera-Koordinaten ${v4(x())}, Clip-Koordinaten ${v4(clip())}, NDC ${v3(ndc())}; im Sichtbereich ${lage()}`);

  let vArray: VertexArray;
  let transform: Transform;
  const labels = new Labels(demo.overlay);

  return demo.start({
    init(gl) {
      const program = initShaders(gl, ...header.shaders.phong);
      vArray = new VertexArray(gl, program, 2048);
      transform = new Transform(gl, program);
    },
    display(gl, frame) {
      const [outside, cube] = sideBySide(frame.width, frame.height);
      gl.enable(gl.DEPTH_TEST);
      labels.clear();
      const p = new Vec3(px.value, py.value, pz.value);
      const inside = violated(clip()).length === 0;
      const color = inside ? ([1, 0.85, 0.2] as const) : ([1, 0.35, 0.3] as const);

      // Left: the frustum in the Kamera-System, the eye, the ray from the eye through P.
      beginView(gl, outside, [0.08, 0.09, 0.12]);
      transform.resetM(gl);
      transform.setP(gl, fitPerspective(outside, 0.3, 0.5, 60));
      transform.setV(gl, Mat4.lookAt2(15, 50, 20).postMultiply(Mat4.translate(0, 0, 5)));
      transform.setLightPosition(gl, 4, 10, 6);
      vArray.setColor(0.6, 0.6, 0.65);
      drawViewingVolume(gl, vArray, P);
      drawVertices(gl, vArray, gl.LINES, [Vec3.ZERO, p.scale(F / Math.max(-p.z, 0.5))], [0.5, 0.5, 0.55]);
      transform.setShadingLevel(gl, 1);
      vArray.setColor(color[0], color[1], color[2]);
      drawPoint(gl, vArray, p, 0.22);
      transform.setShadingLevel(gl, 0);
      labels.put(gl, transform, 'Auge', Vec3.ZERO);
      labels.put(gl, transform, 'P', p);
      viewTitle(gl, labels, transform, 'Kamera-System');

      // Right: the standard cube [-1, 1]^3 (z_n pointing away, as in the frustum), P in NDC.
      beginView(gl, cube, [0.08, 0.09, 0.12]);
      transform.setP(gl, fitPerspective(cube, 0.3, 0.5, 60));
      transform.setV(gl, Mat4.lookAt2(5.5, 50, 20).postMultiply(Mat4.scale(1, 1, -1)));
      vArray.setColor(0.6, 0.6, 0.65);
      drawWireBox(gl, vArray, new Vec3(-1, -1, -1), new Vec3(1, 1, 1));
      const q = ndc();
      const shown = new Vec3(Math.max(-3, Math.min(3, q.x)), Math.max(-3, Math.min(3, q.y)), Math.max(-3, Math.min(3, q.z)));
      drawVertices(gl, vArray, gl.LINES, [new Vec3(shown.x, shown.y, -1), new Vec3(shown.x, shown.y, 1)], [0.5, 0.5, 0.55]);   // the ray, now parallel to z_n
      transform.setShadingLevel(gl, 1);
      vArray.setColor(color[0], color[1], color[2]);
      drawPoint(gl, vArray, shown, 0.09);
      transform.setShadingLevel(gl, 0);
      labels.put(gl, transform, 'Pₙ', shown);
      viewTitle(gl, labels, transform, 'NDC: Standardwürfel');
    },
  });
}
