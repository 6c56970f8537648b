// The viewport transformation (6.3): x_w = x0 + w/2 (x_n + 1), y_w = y0 + h/2 (y_n + 1). The
// canvas stands for a window of 400 x 300 pixels; the bright rectangle is the viewport
// (x0, y0, w, h) set with gl.viewport, and the triangle, given in NDC, fills it.
import { Mat4, Vec3, viewportTransform } from '../../math';
import { Demo, type Dispose, drawVertices, figureHeader, formatNumber, initShaders, Labels, PHONG_SHADERS, Transform, VertexArray } from '../../gl';

const WIN_W = 400, WIN_H = 300;   // the window, in its own pixels
const CORNERS = { A: new Vec3(-0.8, -0.7, 0), B: new Vec3(0.8, -0.7, 0), C: new Vec3(0, 0.8, 0) } as const;

export const header = figureHeader({ aspect: WIN_W / WIN_H, shaders: { phong: PHONG_SHADERS } });

export function mount(figure: HTMLElement): Dispose {
  const demo = new Demo(figure, header);
  const x0 = demo.slider({ label: 'x₀', min: 0, max: 380, step: 5, value: 60 });
  const y0 = demo.slider({ label: 'y₀', min: 0, max: 280, step: 5, value: 40 });
  const w = demo.slider({ label: 'Breite w', min: 20, max: 400, step: 5, value: 240 });
  const h = demo.slider({ label: 'Höhe h', min: 20, max: 300, step: 5, value: 180 });
  const vp = () => ({ x0: x0.value, y0: y0.value, width: w.value, height: h.value });
  const win = (p: Vec3) => viewportTransform(p, vp());
  const fmt = (p: Vec3) => { const q = win(p); return `(${formatNumber(p.x, 1)}; ${formatNumber(p.y, 1)}) → (${formatNumber(q.x, 1)}; ${formatNumber(q.y, 1)})`; };
  demo.readout({ label: 'gl.viewport', value: () => `(${x0.value}, ${y0.value}, ${w.value}, ${h.value})` });
  for (const name of ['A', 'B', 'C'] as const) demo.readout({ label: `${name}: (xₙ; yₙ) → (x_w; y_w)`, value: () => fmt(CORNERS[name]) });
  demo.describe(() => `Viewport mit linker unterer Ecke (${x0.value}; ${y0.value}), Breite ${w.value}, Höhe ${h.value} Pixel; `
    + (['A', 'B', 'C'] as const).map((n) => `${n} ${fmt(CORNERS[n])}`).join(', '));

  let vArray: VertexArray;
  let transform: Transform;
  const labels = new Labels(demo.overlay);

  return demo.start({
    init(gl) {
      const program = initShaders(gl, ...header.shaders.phong);
      vArray = new VertexArray(gl, program, 1024);
      transform = new Transform(gl, program);
    },
    display(gl, frame) {
      const s = frame.width / WIN_W;   // canvas pixels per window pixel
      labels.clear();
      gl.clearColor(0.12, 0.13, 0.17, 1);
      gl.clear(gl.COLOR_BUFFER_BIT);
      // The window in its own pixel coordinates: a grid every 50 pixels.
      transform.setP(gl, Mat4.ortho(0, WIN_W, 0, WIN_H, -1, 1));
      vArray.setColor(0.22, 0.24, 0.3);
      vArray.rewindBuffer(gl);
      for (let x = 50; x < WIN_W; x += 50) { vArray.putVertex(x, 0, 0); vArray.putVertex(x, WIN_H, 0); }
      for (let y = 50; y < WIN_H; y += 50) { vArray.putVertex(0, y, 0); vArray.putVertex(WIN_W, y, 0); }
      vArray.copyBuffer(gl);
      vArray.drawArrays(gl, gl.LINES);
      labels.put(gl, transform, '(0; 0)', new Vec3(2, 4, 0), { color: new Vec3(0.6, 0.6, 0.65) });
      labels.put(gl, transform, `(${x0.value}; ${y0.value})`, new Vec3(x0.value + 2, y0.value + 2, 0), { color: new Vec3(1, 0.85, 0.2) });

      // The viewport: the NDC square [-1, 1]² fills it.
      gl.viewport(Math.round(x0.value * s), Math.round(y0.value * s), Math.round(w.value * s), Math.round(h.value * s));
      transform.setP(gl, Mat4.identity());
      drawVertices(gl, vArray, gl.LINE_LOOP, [new Vec3(-0.995, -0.995, 0), new Vec3(0.995, -0.995, 0), new Vec3(0.995, 0.995, 0), new Vec3(-0.995, 0.995, 0)], [1, 0.85, 0.2]);
      vArray.rewindBuffer(gl);
      vArray.setColor(1, 0, 0);
      vArray.putVertex(CORNERS.A.x, CORNERS.A.y, 0);
      vArray.setColor(0, 1, 0);
      vArray.putVertex(CORNERS.B.x, CORNERS.B.y, 0);
      vArray.setColor(0, 0, 1);
      vArray.putVertex(CORNERS.C.x, CORNERS.C.y, 0);
      vArray.copyBuffer(gl);
      vArray.drawArrays(gl, gl.TRIANGLES);
      for (const name of ['A', 'B', 'C'] as const) labels.put(gl, transform, name, CORNERS[name]);
    },
  });
}
