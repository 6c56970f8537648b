// The rendering pipeline (1.7): the marked corner A of a triangle followed through every stage,
// with its numbers: vertex shader (M, V, P) -> clip coordinates -> clipping -> perspective
// division -> NDC -> viewport transformation -> fragment. The crosshair is drawn at the computed
// window position: it meets the corner the GPU drew, so the computation is the GPU's.
import { Mat4, Vec3, type Vec4 } from '../../math';
import {
  beginView, Demo, type Dispose, drawLines, drawPoint, figureHeader, formatNumber, formatVector, initShaders, PHONG_SHADERS, Transform, VertexArray,
} from '../../gl';
import { followVertex } from './pipeline';

const STEPS = 7;

export const header = figureHeader({ aspect: 4 / 3, shaders: { phong: PHONG_SHADERS } });

export function mount(figure: HTMLElement): Dispose {
  const demo = new Demo(figure, header);
  const ax = demo.slider({ label: 'A: x', min: -3, max: 3, step: 0.1, value: 1 });
  const ay = demo.slider({ label: 'A: y', min: -3, max: 3, step: 0.1, value: 1.2 });
  const az = demo.slider({ label: 'A: z', min: -3, max: 3, step: 0.1, value: 0.5 });
  const vx = demo.slider({ label: 'Viewport x0', min: 0, max: 80, value: 10, unit: '%' });
  const vy = demo.slider({ label: 'Viewport y0', min: 0, max: 80, value: 10, unit: '%' });
  const vw = demo.slider({ label: 'Viewport-Breite', min: 10, max: 100, value: 80, unit: '%' });
  const vh = demo.slider({ label: 'Viewport-Höhe', min: 10, max: 100, value: 80, unit: '%' });
  const step = demo.slider({ label: 'Schritt', min: 1, max: STEPS, value: 1 });
  demo.button({ label: '◀ Schritt zurück', onClick: () => (step.value -= 1) });
  demo.button({ label: 'Nächster Schritt ▶', onClick: () => (step.value += 1) });
  demo.button({ label: 'Alle Schritte', onClick: () => (step.value = STEPS) });

  const M = Mat4.translate(0.5, 0, 0).postMultiply(Mat4.rotate(30, 0, 1, 0));
  const V = Mat4.lookAt2(6, 25, 20);
  const P = Mat4.perspective(-1, 1, -0.75, 0.75, 2, 20);   // central projection: w varies
  let size = { width: 640, height: 480 };                    // canvas in device pixels
  const viewport = () => ({
    x0: Math.round((vx.value / 100) * size.width), y0: Math.round((vy.value / 100) * size.height),
    width: Math.round((vw.value / 100) * size.width), height: Math.round((vh.value / 100) * size.height),
  });
  const A = () => new Vec3(ax.value, ay.value, az.value);
  const stages = () => followVertex(A(), M, V, P, viewport());

  const v4 = (v: Vec4) => formatVector(v, 3);
  const shown = (k: number, text: () => string) => () => (step.value >= k ? text() : '…');
  const clipped = 'entfällt: A liegt ausserhalb des Sichtbereichs';
  demo.readout({ label: '1. Vertex A, Objekt-Koordinaten x', value: shown(1, () => v4(stages().object)) });
  demo.readout({ label: "2. Vertex-Shader: x' = V · M · x", value: shown(2, () => v4(stages().eye)) });
  demo.readout({ label: "3. Clip-Koordinaten P · x'", value: shown(3, () => v4(stages().clip)) });
  demo.readout({ label: '4. Clipping: −w ≤ x, y, z ≤ w', value: shown(4, () => (stages().inside ? 'innerhalb, A bleibt' : 'ausserhalb, A wird abgeschnitten')) });
  demo.readout({
    label: '5. Perspektivische Division (x, y, z) / w = NDC',
    value: shown(5, () => { const n = stages().ndc; return n ? formatVector(n, 3) : clipped; }),
  });
  demo.readout({
    label: '6. Viewport-Transformation',
    value: shown(6, () => {
      const s = stages().window, vp = viewport();
      const rect = `Viewport (${vp.x0}; ${vp.y0}), ${vp.width} × ${vp.height} Pixel`;
      return s ? `${rect}: x = ${formatNumber(s.x, 1)}, y = ${formatNumber(s.y, 1)}, Tiefe ${formatNumber(s.depth, 3)}` : `${rect}: ${clipped}`;
    }),
  });
  demo.readout({
    label: '7. Fragment',
    value: shown(7, () => { const p = stages().pixel; return p ? `Pixel (col ${p.col}, line ${p.line}) von unten links` : clipped; }),
  });
  demo.matrix({ label: 'M', value: () => M });
  demo.matrix({ label: 'V', value: () => V });
  demo.matrix({ label: 'P', value: () => P, decimals: 3 });
  demo.describe(() => {
    const s = stages();
    return `Schritt ${step.value} von ${STEPS}. Ecke A bei ${formatVector([ax.value, ay.value, az.value], 1)}; `
      + (s.pixel ? `sie landet im Pixel ${s.pixel.col}, ${s.pixel.line}` : 'sie liegt ausserhalb des Sichtbereichs');
  });

  let vArray: VertexArray;
  let transform: Transform;

  return demo.start({
    init(gl) {
      const program = initShaders(gl, ...header.shaders.phong);
      vArray = new VertexArray(gl, program, 1024);
      transform = new Transform(gl, program);
    },
    reshape(_gl, width, height) {
      size = { width, height };
    },
    display(gl, frame) {
      gl.clearColor(0.18, 0.18, 0.2, 1);                  // the window outside the viewport
      gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
      const vp = viewport();                              // (6) the viewport transformation
      beginView(gl, { x: vp.x0, y: vp.y0, width: vp.width, height: vp.height }, [0, 0, 0], { depth: false, clip: false });

      gl.enable(gl.DEPTH_TEST);
      transform.setP(gl, P);
      transform.setV(gl, V);
      transform.resetM(gl);
      vArray.setColor(0.7, 0.7, 0.7);
      vArray.drawAxis(gl, 2, 2, 2);
      transform.setM(gl, M);
      const a = A(), b = new Vec3(-1.5, -0.5, 0), c = new Vec3(0.6, -1, 0);
      vArray.rewindBuffer(gl);
      vArray.setColor(1, 0.35, 0.8);
      vArray.putVertex(a.x, a.y, a.z);
      vArray.setColor(0.3, 0.8, 0.4);
      vArray.putVertex(b.x, b.y, b.z);
      vArray.setColor(0.3, 0.5, 1);
      vArray.putVertex(c.x, c.y, c.z);
      vArray.copyBuffer(gl);
      vArray.drawArrays(gl, gl.TRIANGLES);
      vArray.setColor(1, 0.35, 0.8);
      drawPoint(gl, vArray, a, 0.06);

      // The computed window position, drawn in pixel coordinates over the whole canvas.
      const s = stages();
      if (step.value >= 6 && s.window) {
        gl.disable(gl.DEPTH_TEST);
        gl.viewport(0, 0, frame.width, frame.height);
        transform.setP(gl, Mat4.ortho(0, frame.width, 0, frame.height, -1, 1));
        transform.setV(gl, Mat4.identity());
        transform.resetM(gl);
        const { x, y } = s.window, r = 14;
        vArray.setColor(1, 1, 0.3);
        drawLines(gl, vArray, [new Vec3(x - r, y, 0), new Vec3(x - 4, y, 0), new Vec3(x + 4, y, 0), new Vec3(x + r, y, 0),
          new Vec3(x, y - r, 0), new Vec3(x, y - 4, 0), new Vec3(x, y + 4, 0), new Vec3(x, y + r, 0)]);
      }
    },
  });
}
