// 3D stereo (6.4). Left: the top view (Grundriss) of the two cameras at half distance e, the
// virtual screen of width w at distance d, the two asymmetric viewing volumes with
// left/right = (n/d)(-w/2 ∓ e), (n/d)(w/2 ∓ e), and a point P (drag it) with its images P' (right
// camera) and P'' (left camera) on the screen. Right: the pictures of both cameras side by side,
// and below them both in one as a red/cyan anaglyph.
import { Mat4, stereoFrustumBounds, Vec3 } from '../../math';
import {
  beginView, Demo, type Dispose, drawBox, drawVertices, figureHeader, formatNumber, initShaders, Labels, letterbox, PHONG_SHADERS, PointerHandles, type Rect, sideBySide, Transform, VertexArray, viewTitle,
} from '../../gl';
import { parallax } from './stereo';

const BG = [0.08, 0.09, 0.12] as const;
const LEFT = [1, 0.35, 0.3] as const;   // left camera: red (the red filter of the glasses)
const RIGHT = [0.3, 0.9, 1] as const;   // right camera: cyan
const ASPECT = 4 / 3;                   // width : height of the virtual screen
const FAR = 16;
const VERDICT = { hinter: 'hinter der Leinwand (Δx > 0)', auf: 'auf der Leinwand (Δx = 0)', vor: 'vor der Leinwand (Δx < 0)' };

export const header = figureHeader({ aspect: 16 / 9, shaders: { phong: PHONG_SHADERS } });

export function mount(figure: HTMLElement): Dispose {
  const demo = new Demo(figure, header);
  const px = demo.slider({ label: 'P: x', min: -3, max: 3, step: 0.05, value: 0.6 });
  const pz = demo.slider({ label: 'P: z', min: -12, max: -0.5, step: 0.05, value: -7 });
  const e = demo.slider({ label: 'halber Kameraabstand e', min: 0.05, max: 1, step: 0.05, value: 0.4 });
  const d = demo.slider({ label: 'Leinwandabstand d', min: 3, max: 8, step: 0.1, value: 4 });
  const w = demo.slider({ label: 'Leinwandbreite w', min: 1, max: 8, step: 0.1, value: 4 });
  const n = demo.slider({ label: 'near n', min: 0.2, max: 2.9, step: 0.1, value: 1 });

  const P = () => new Vec3(px.value, 0, pz.value);
  const par = () => parallax(P(), e.value, d.value);
  const bounds = (eye: 'left' | 'right') => stereoFrustumBounds(eye, e.value, d.value, w.value, n.value);
  const top = () => (n.value / d.value) * (w.value / ASPECT / 2);   // the screen's half height, scaled to the near plane
  const f2 = (v: number) => formatNumber(v, 3);
  demo.readout({ label: 'x_P′ (rechte Kamera) / x_P″ (linke Kamera)', value: () => `${f2(par().xRight)} / ${f2(par().xLeft)}` });
  demo.readout({ label: 'Parallaxe Δx = x_P′ − x_P″', value: () => f2(par().dx) });
  demo.readout({ label: 'P liegt', value: () => VERDICT[par().verdict] });
  demo.readout({ label: 'rechte Kamera: left / right', value: () => `${f2(bounds('right').left)} / ${f2(bounds('right').right)}` });
  demo.readout({ label: 'linke Kamera: left / right', value: () => `${f2(bounds('left').left)} / ${f2(bounds('left').right)}` });
  demo.describe(() => `Punkt P bei x ${formatNumber(px.value)}, z ${formatNumber(pz.value)}; Parallaxe ${f2(par().dx)}, P liegt ${VERDICT[par().verdict]}`);

  let vArray: VertexArray;
  let transform: Transform;
  const labels = new Labels(demo.overlay);
  let plan: Rect = { x: 0, y: 0, width: 1, height: 1 };
  let planBox = { l: -1, r: 1, b: -1, t: 1 };   // the ortho bounds of the top view: x and -z

  // Drag P in the top view: a mouse press anywhere there puts P under the pointer; a finger must touch P.
  const TOP = Mat4.lookAt(new Vec3(0, 20, 0), new Vec3(0, 0, 0), new Vec3(0, 0, -1));   // V of the top view in display: x to the right, -z up
  const handles = new PointerHandles(demo, {
    view: () => ({ matrix: Mat4.ortho(planBox.l, planBox.r, planBox.b, planBox.t, 1, 40).postMultiply(TOP), viewport: plan }),
  });
  handles.add({
    get: P,
    set: (p) => {
      px.value = p.x;
      pz.value = p.z;
    },
    anywhere: true,
  });

  // The scene in the central Kamera-System: P (yellow), three posts in front of, on and behind the screen.
  function zeichneSzene(gl: WebGL2RenderingContext) {
    const p = P();
    transform.setShadingLevel(gl, 1);
    drawBox(gl, vArray, p.add(new Vec3(-0.2, -0.2, -0.2)), p.add(new Vec3(0.2, 0.2, 0.2)), [1, 0.9, 0.2]);
    const post = (x: number, z: number, c: [number, number, number]) => drawBox(gl, vArray, new Vec3(x - 0.12, -0.9, z - 0.12), new Vec3(x + 0.12, 0.5, z + 0.12), c);
    post(-1.1, -0.7 * d.value, [0.9, 0.9, 0.95]);
    post(-0.3, -d.value, [0.8, 0.8, 0.85]);
    post(1.3, -1.8 * d.value, [0.7, 0.7, 0.75]);
    transform.setShadingLevel(gl, 0);
    // The frame of the virtual screen.
    const hw = w.value / 2, hh = hw / ASPECT, z = -d.value;
    drawVertices(gl, vArray, gl.LINE_LOOP, [new Vec3(-hw, -hh, z), new Vec3(hw, -hh, z), new Vec3(hw, hh, z), new Vec3(-hw, hh, z)], [0.9, 0.9, 0.9]);
  }

  /** One camera's picture: the mono camera (here V = I) moved relatively along x by ±e (5.4.3). */
  function kamera(gl: WebGL2RenderingContext, eye: 'left' | 'right') {
    const shift = eye === 'right' ? e.value : -e.value;
    transform.setV(gl, Mat4.translate(-shift, 0, 0));   // V = T(∓e, 0, 0) · V_mono
    const { left, right } = bounds(eye);
    transform.setP(gl, Mat4.perspective(left, right, -top(), top(), n.value, FAR));
    transform.setLightPosition(gl, 3, 6, 4);
    zeichneSzene(gl);
  }

  return demo.start({
    init(gl) {
      const program = initShaders(gl, ...header.shaders.phong);
      vArray = new VertexArray(gl, program, 1024);
      transform = new Transform(gl, program);
    },
    display(gl, frame) {
      const gap = 4;
      const [planView, pictures] = sideBySide(frame.width, frame.height, gap);
      plan = planView;
      const { x: rx, width: rw } = pictures;
      gl.enable(gl.DEPTH_TEST);
      labels.clear();
      transform.resetM(gl);

      // 1. Top view: looking down the y-axis, x to the right, -z upwards in the picture.
      beginView(gl, plan, BG);
      const zMax = 12.5, zMin = -0.8;
      const s = (zMax - zMin) * (plan.width / plan.height) / 2;
      planBox = { l: -s, r: s, b: zMin, t: zMax };
      transform.setV(gl, Mat4.lookAt(new Vec3(0, 20, 0), new Vec3(0, 0, 0), new Vec3(0, 0, -1)));
      transform.setP(gl, Mat4.ortho(planBox.l, planBox.r, planBox.b, planBox.t, 1, 40));
      transform.setLightPosition(gl, 3, 6, 4);
      zeichneSzene(gl);
      gl.disable(gl.DEPTH_TEST);
      const D = d.value, N = n.value, E = e.value;
      drawVertices(gl, vArray, gl.LINES, [new Vec3(-w.value / 2, 1, -D), new Vec3(w.value / 2, 1, -D)], [0.95, 0.95, 0.95]);
      for (const [eye, color] of [['left', LEFT], ['right', RIGHT]] as const) {
        const c = eye === 'right' ? E : -E;
        const { left, right } = bounds(eye);
        const k = FAR / N;
        const cam = new Vec3(c, 1, 0);
        // The viewing volume: the near segment [left, right] at z = -n, its rays out to far.
        drawVertices(gl, vArray, gl.LINES, [
          new Vec3(c + left, 1, -N), new Vec3(c + right, 1, -N),
          cam, new Vec3(c + left * k, 1, -FAR), cam, new Vec3(c + right * k, 1, -FAR),
        ], [color[0] * 0.7, color[1] * 0.7, color[2] * 0.7]);
        // The ray from the camera through P, and the image point on the screen.
        const p = P();
        const xi = eye === 'right' ? par().xRight : par().xLeft;
        drawVertices(gl, vArray, gl.LINES, [cam, new Vec3(p.x, 1, p.z), new Vec3(xi, 1, -D - 0.25), new Vec3(xi, 1, -D + 0.25)], color);
        drawBox(gl, vArray, new Vec3(c - 0.12, 0.9, -0.12), new Vec3(c + 0.12, 1.1, 0.12), color);
        labels.put(gl, transform, eye === 'right' ? 'P′' : 'P″', new Vec3(xi + (eye === 'right' ? 0.3 : -0.3), 1, -D - 0.45), { color: new Vec3(color[0], color[1], color[2]), align: 'center' });
      }
      labels.put(gl, transform, 'P', P().add(new Vec3(0.2, 0, 0)));
      labels.put(gl, transform, 'Leinwand', new Vec3(w.value / 2, 1, -D));
      labels.put(gl, transform, 'near', new Vec3(E + bounds('right').right, 1, -N), { color: new Vec3(0.7, 0.7, 0.7) });
      viewTitle(gl, labels, transform, 'Grundriss');
      gl.enable(gl.DEPTH_TEST);

      // 2. The two pictures side by side (left camera left), each with the screen's proportions.
      const iw = Math.floor((rw - gap) / 2);
      const ih = Math.round(iw / ASPECT);
      const topY = frame.height - ih;
      beginView(gl, pictures, [0.03, 0.03, 0.04]);
      beginView(gl, { x: rx, y: topY, width: iw, height: ih }, BG);
      kamera(gl, 'left');
      viewTitle(gl, labels, transform, 'links');
      beginView(gl, { x: rx + iw + gap, y: topY, width: iw, height: ih }, BG);
      kamera(gl, 'right');
      viewTitle(gl, labels, transform, 'rechts');

      // 3. The anaglyph: the left picture into the red channel, the right one into green and blue.
      const anaglyph: Rect = letterbox({ x: rx, y: 0, width: rw, height: topY - gap }, ASPECT);
      beginView(gl, anaglyph, [0, 0, 0]);
      gl.colorMask(true, false, false, true);
      kamera(gl, 'left');
      gl.clear(gl.DEPTH_BUFFER_BIT);
      gl.colorMask(false, true, true, true);
      kamera(gl, 'right');
      gl.colorMask(true, true, true, true);
      viewTitle(gl, labels, transform, 'Anaglyph rot/cyan');
    },
  });
}
