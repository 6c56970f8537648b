// The window model of the central projection (6.1). Left, from outside: the eye in O, the window
// (image plane z = -n), a cube, the rays from its corners to the eye, and the picture they paint
// on the window: x' = -n x / z, y' = -n y / z (6.1). Right: the window seen from the front. Edges
// of the cube that are parallel in space meet in a vanishing point, the image of their common
// direction d: (-n d_x / d_z, -n d_y / d_z); edges parallel to the window stay parallel.
import { centralProjection, EPSILON, isNegligible, Mat4, Vec3 } from '../../math';
import {
  beginView, Demo, type Dispose, drawVertices, figureHeader, fitPerspective, formatNumber, initShaders, Labels, PHONG_SHADERS, sideBySide, Transform, VertexArray, viewTitle,
} from '../../gl';

const [WX, WY] = [1.2, 0.9];                     // half width and half height of the window
const EDGE_COLORS = [[0.95, 0.35, 0.3], [0.3, 0.85, 0.4], [0.35, 0.6, 1]] as const;

export const header = figureHeader({ aspect: 2, shaders: { phong: PHONG_SHADERS } });

export function mount(figure: HTMLElement): Dispose {
  const demo = new Demo(figure, header);
  const cx = demo.slider({ label: 'Würfel: x', min: -3, max: 3, step: 0.1, value: 0.7 });
  const cy = demo.slider({ label: 'Würfel: y', min: -2, max: 2, step: 0.1, value: -0.6 });
  const cz = demo.slider({ label: 'Würfel: z', min: -12, max: -3, step: 0.1, value: -5 });
  const yaw = demo.slider({ label: 'Drehung um y', min: -90, max: 90, value: 35, unit: '°' });
  const tilt = demo.slider({ label: 'Kippen um x', min: -60, max: 60, value: 0, unit: '°' });
  const n = demo.slider({ label: 'near n', min: 0.5, max: 2.5, step: 0.1, value: 1.5 });

  const rot = () => Mat4.rotateY(yaw.value).postMultiply(Mat4.rotateX(tilt.value));
  const corners = () => {
    const r = rot(), c = new Vec3(cx.value, cy.value, cz.value);
    const out: Vec3[] = [];
    for (let i = 0; i < 8; i++) out.push(c.add(r.transformDirection(new Vec3(i & 1 ? 0.7 : -0.7, i & 2 ? 0.7 : -0.7, i & 4 ? 0.7 : -0.7))));
    return out;
  };
  // The three edge directions of the cube and their vanishing points (none if parallel to the window).
  const vanishing = () => [Vec3.E1, Vec3.E2, Vec3.E3].map((e) => {
    const d = rot().transformDirection(e);
    return isNegligible(d.z, d.length(), EPSILON) ? null : new Vec3((-n.value * d.x) / d.z, (-n.value * d.y) / d.z, -n.value);
  });
  const fmt = (p: Vec3 | null) => (p ? `(${formatNumber(p.x, 2)}; ${formatNumber(p.y, 2)})` : 'keiner (Kanten parallel zum Fenster)');
  demo.readout({ label: 'Fluchtpunkte F₁ / F₂ / F₃ der roten, grünen, blauen Kanten', value: () => vanishing().map(fmt).join(' / ') });
  demo.describe(() => `Würfel bei (${formatNumber(cx.value, 1)}; ${formatNumber(cy.value, 1)}; ${formatNumber(cz.value, 1)}), um ${formatNumber(yaw.value, 0)}° gedreht; `
    + `Fluchtpunkte ${vanishing().map(fmt).join(', ')}`);

  let vArray: VertexArray;
  let transform: Transform;
  const labels = new Labels(demo.overlay);

  /** The cube's edges, coloured by direction: bit k of the corner index is the k-th axis. */
  function edges(pts: Vec3[], draw: (a: Vec3, b: Vec3, axis: number) => void) {
    for (let i = 0; i < 8; i++) for (let k = 0; k < 3; k++) if (!(i & (1 << k))) draw(pts[i]!, pts[i | (1 << k)]!, k);
  }

  return demo.start({
    init(gl) {
      const program = initShaders(gl, ...header.shaders.phong);
      vArray = new VertexArray(gl, program, 1024);
      transform = new Transform(gl, program);
    },
    display(gl, frame) {
      const [outside, front] = sideBySide(frame.width, frame.height);
      labels.clear();
      const pts = corners();
      const img = pts.map((p) => centralProjection(p, n.value));   // (6.1)
      const N = n.value;
      const windowRect = [new Vec3(-WX, -WY, -N), new Vec3(WX, -WY, -N), new Vec3(WX, WY, -N), new Vec3(-WX, WY, -N)];

      // Left: from outside.
      beginView(gl, outside, [0.08, 0.09, 0.12]);
      transform.resetM(gl);
      transform.setP(gl, fitPerspective(outside, 0.28, 0.5, 60));
      transform.setV(gl, Mat4.lookAt2(8, 50, 18).postMultiply(Mat4.translate(-0.3, 0.2, 2.7)));
      drawVertices(gl, vArray, gl.LINE_LOOP, windowRect, [0.85, 0.85, 0.85]);
      drawVertices(gl, vArray, gl.LINES, pts.flatMap((p) => [p, Vec3.ZERO]), [0.45, 0.45, 0.5]);            // rays to the eye
      edges(pts, (a, b, k) => drawVertices(gl, vArray, gl.LINES, [a, b], EDGE_COLORS[k]!));
      edges(img, (a, b, k) => drawVertices(gl, vArray, gl.LINES, [a, b], EDGE_COLORS[k]!));               // the painted picture
      labels.put(gl, transform, 'Auge', Vec3.ZERO);
      labels.put(gl, transform, 'Fenster', windowRect[2]!);
      viewTitle(gl, labels, transform, 'von aussen');

      // Right: the window from the front, in its own coordinates x', y'.
      beginView(gl, front, [0.08, 0.09, 0.12]);
      const a = front.height / front.width, s = 2.8;
      transform.setV(gl, Mat4.translate(0, 0, N));   // the image plane z = -n into z = 0
      transform.setP(gl, Mat4.ortho(-s, s, -s * a, s * a, -1, 1));
      drawVertices(gl, vArray, gl.LINES, [new Vec3(-s, 0, -N), new Vec3(s, 0, -N)], [0.25, 0.27, 0.32]);
      vanishing().forEach((F, k) => {
        if (!F) return;
        // Extend every edge of direction k to its vanishing point.
        const c = EDGE_COLORS[k]!;
        edges(img, (p, q, kk) => kk === k && drawVertices(gl, vArray, gl.LINES, [p, F, q, F], [c[0] * 0.45, c[1] * 0.45, c[2] * 0.45]));
        labels.put(gl, transform, `F${'₁₂₃'[k]}`, F, { color: new Vec3(c[0], c[1], c[2]) });
      });
      drawVertices(gl, vArray, gl.LINE_LOOP, windowRect, [0.85, 0.85, 0.85]);
      edges(img, (p, q, k) => drawVertices(gl, vArray, gl.LINES, [p, q], EDGE_COLORS[k]!));
      viewTitle(gl, labels, transform, 'das Fenster von vorn');
    },
  });
}
