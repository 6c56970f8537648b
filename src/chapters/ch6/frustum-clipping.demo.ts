// The viewing volume of the central projection and the clipping (6.1): one scene in three views.
// Left, from outside: the frustum given by left, right, bottom, top, near, far; what lies outside
// it is faded. Top right: the camera's picture, where the GPU has cut the bodies at the faces.
// Bottom right: the same scene in normalised device coordinates, where the frustum has become
// the cube [-1, 1]³ (W = P·V applied to the scene, then looked at from outside).
import { Mat4, Vec3 } from '../../math';
import {
  beginView, Demo, type Dispose, drawAxes, drawBox, drawVertices, drawWireBox, figureHeader, formatNumber, initShaders, Labels, letterbox, orbitSliders, type Rect, Transform, VertexArray, viewingVolumeEdges, viewTitle,
} from '../../gl';
import { ClipUniforms, fClip, vClip } from './clip-shader';
import { classifyBox, type Lage, SCENE } from './frustum';

const BG = [0.08, 0.09, 0.12] as const;
const I = Mat4.identity().toArray();
const LAGE: Record<Lage, string> = { innen: 'ganz im Sichtbereich', geschnitten: 'wird geschnitten', aussen: 'ausserhalb' };

export const header = figureHeader({ aspect: 16 / 9, shaders: { clip: [vClip, fClip] } });

export function mount(figure: HTMLElement): Dispose {
  const demo = new Demo(figure, header);
  const left = demo.slider({ label: 'left', min: -3, max: -0.2, step: 0.05, value: -1 });
  const right = demo.slider({ label: 'right', min: 0.2, max: 3, step: 0.05, value: 1 });
  const bottom = demo.slider({ label: 'bottom', min: -2, max: -0.2, step: 0.05, value: -0.75 });
  const top = demo.slider({ label: 'top', min: 0.2, max: 2, step: 0.05, value: 0.75 });
  const near = demo.slider({ label: 'near', min: 0.5, max: 6, step: 0.1, value: 2 });
  const far = demo.slider({ label: 'far', min: 6.5, max: 20, step: 0.1, value: 10 });
  const { azimuth, elevation } = orbitSliders(demo, { azimuth: 55, elevation: 22, elevationRange: [-60, 89], labels: ['Azimut (Ansicht)', 'Elevation (Ansicht)'] });

  // The camera sits in the origin of the Welt-System looking along -z: V = I, and its clip matrix is P (6.2).
  const P = () => Mat4.perspective(left.value, right.value, bottom.value, top.value, near.value, far.value);
  const lagen = () => SCENE.map((b) => `${b.name}: ${LAGE[classifyBox(P(), b.min, b.max)]}`);
  demo.matrix({ label: 'P', value: P, decimals: 3 });
  demo.readout({ label: 'Körper', value: () => lagen().join(' · ') });
  demo.describe(() => `Sichtbereich left ${formatNumber(left.value)}, right ${formatNumber(right.value)}, bottom ${formatNumber(bottom.value)}, `
    + `top ${formatNumber(top.value)}, near ${formatNumber(near.value, 1)}, far ${formatNumber(far.value, 1)}. ${lagen().join('; ')}.`);

  let vArray: VertexArray;
  let transform: Transform;
  let clip: ClipUniforms;
  const labels = new Labels(demo.overlay);

  function zeichneSzene(gl: WebGL2RenderingContext) {
    transform.setShadingLevel(gl, 1);
    for (const b of SCENE) drawBox(gl, vArray, b.min, b.max, b.color);
    transform.setShadingLevel(gl, 0);
  }

  return demo.start({
    init(gl) {
      const program = initShaders(gl, ...header.shaders.clip);
      vArray = new VertexArray(gl, program, 4096);
      transform = new Transform(gl, program);
      clip = new ClipUniforms(gl, program);
    },
    display(gl, frame) {
      const Pcam = P();
      const C = Pcam.toArray();
      const gap = 4;
      const wLeft = Math.round(frame.width * 0.58);
      const wRight = frame.width - wLeft - gap;
      const hHalf = Math.floor((frame.height - gap) / 2);
      const outside: Rect = { x: 0, y: 0, width: wLeft, height: frame.height };
      const camera: Rect = { x: wLeft + gap, y: hHalf + gap, width: wRight, height: frame.height - hHalf - gap };
      const ndc: Rect = { x: wLeft + gap, y: 0, width: wRight, height: hHalf };
      const persp = (r: Rect) => {
        const a = r.height / r.width;
        return Mat4.perspective(-0.5, 0.5, -0.5 * a, 0.5 * a, 1, 200);
      };
      gl.enable(gl.DEPTH_TEST);
      labels.clear();
      transform.resetM(gl);

      // 1. Outside view: the frustum, the camera in O, the scene with the parts outside faded.
      beginView(gl, outside, BG);
      transform.setV(gl, Mat4.lookAt2(16, azimuth.value, elevation.value).postMultiply(Mat4.translate(0, 0, 6)));
      transform.setP(gl, persp(outside));
      clip.set(gl, { W: I, C, fade: false, background: BG });
      transform.setShadingLevel(gl, 1);
      drawAxes(gl, vArray, { length: 1.5, names: ['x', 'y', 'z'], labels, transform });   // the Kamera-System
      transform.setShadingLevel(gl, 0);
      const edges = viewingVolumeEdges(Pcam);
      drawVertices(gl, vArray, gl.LINES, edges, [1, 0.85, 0.2]);
      // The rays from the eye through the corners of the window (near rectangle) to the far plane.
      const farCorners = [-1, 1].flatMap((x) => [-1, 1].map((y) => Pcam.inverse().transform(new Vec3(x, y, 1))));
      drawVertices(gl, vArray, gl.LINES, farCorners.flatMap((c) => [Vec3.ZERO, c]), [0.55, 0.5, 0.3]);
      labels.put(gl, transform, 'Auge', Vec3.ZERO);
      labels.put(gl, transform, 'near', Pcam.inverse().transform(new Vec3(1, 1, -1)), { color: new Vec3(1, 0.85, 0.2) });
      labels.put(gl, transform, 'far', Pcam.inverse().transform(new Vec3(1, 1, 1)), { color: new Vec3(1, 0.85, 0.2) });
      viewTitle(gl, labels, transform, 'von aussen');
      clip.set(gl, { W: I, C, fade: true, background: BG });
      zeichneSzene(gl);

      // 2. The camera's picture: P and V of the camera, the GPU clips. The viewport has the
      // proportions of the window rectangle (right - left) : (top - bottom), so nothing is distorted.
      beginView(gl, camera, [0.03, 0.03, 0.04]);
      beginView(gl, letterbox(camera, (right.value - left.value) / (top.value - bottom.value)), BG);
      transform.setV(gl, Mat4.identity());
      transform.setP(gl, Pcam);
      clip.set(gl, { W: I, C, fade: false, background: BG });
      zeichneSzene(gl);
      gl.viewport(camera.x, camera.y, camera.width, camera.height);
      viewTitle(gl, labels, transform, 'Bild der Kamera');

      // 3. NDC: the scene mapped with W = P (then divided by w); the frustum is now the cube.
      // The view mirrors z_n (S(1, 1, -1)) so that the far face lies behind, as in view 1.
      beginView(gl, ndc, BG);
      transform.setV(gl, Mat4.lookAt2(6.5, azimuth.value, elevation.value).postMultiply(Mat4.scale(1, 1, -1)));
      transform.setP(gl, persp(ndc));
      clip.set(gl, { W: C, C, fade: true, background: BG });
      zeichneSzene(gl);
      clip.set(gl, { W: I, C: I, fade: false, background: BG });
      vArray.setColor(1, 0.85, 0.2);
      drawWireBox(gl, vArray, new Vec3(-1, -1, -1), new Vec3(1, 1, 1));
      viewTitle(gl, labels, transform, 'NDC: der Würfel [−1, 1]³');
    },
  });
}
