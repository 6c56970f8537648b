// Fog and haze (8.1): an avenue of pillars receding into the distance, drawn with fShader1 plus
// the fog code (fShaderFog.frag). Each fragment's colour is blended into the fog colour with
// the factor s(z) = exp(-(d z)^2), or with linear fog s = 1 - z / z_end. The right half plots
// s over the distance z; the background is the fog colour, so far objects dissolve into it.
import { Vec3 } from '../../math';
import {
  beginView, Demo, type Dispose, figureHeader, fitPerspective, formatShort, initShaders, Labels, MyShaders, sideBySide, Transform, VertexArray,
} from '../../gl';
import fShaderFog from './fShaderFog.frag?raw';
import { type FogMode, fogFactor } from './fog';
import { putCube } from './geometry';

const MODES: Record<FogMode, string> = { none: 'kein Nebel', exp2: 's = exp(−(d·z)²)', linear: 'linear' };
const Z_MAX = 160;   // the plot shows s for 0 <= z <= Z_MAX

export const header = figureHeader({ aspect: 2, shaders: { fog: [MyShaders.vShader1, fShaderFog] } });

export function mount(figure: HTMLElement): Dispose {
  const demo = new Demo(figure, header);
  const mode = demo.radio({ label: 'Nebel', options: MODES, value: 'exp2' });
  const d = demo.slider({ label: 'Nebeldichte d', min: 0, max: 0.05, step: 0.001, value: 0.015 });
  const end = demo.slider({ label: 'linear: s = 0 bei z', min: 10, max: 300, step: 5, value: 120 });
  const r = demo.slider({ label: 'Nebelfarbe Rot', min: 0, max: 1, step: 0.05, value: 0 });
  const g = demo.slider({ label: 'Grün', min: 0, max: 1, step: 0.05, value: 0 });
  const b = demo.slider({ label: 'Blau', min: 0, max: 1, step: 0.05, value: 0.8 });

  const s = (z: number) => fogFactor(mode.value, z, d.value, end.value);
  for (const z of [10, 50, 100]) demo.readout({ label: `s bei z = ${z}`, value: () => formatShort(s(z), 3) });
  demo.readout({ label: 'Nebelfarbe', value: () => `(${[r, g, b].map((c) => formatShort(c.value, 2)).join('; ')})` });
  demo.describe(() => `Allee aus Säulen im Nebel (${MODES[mode.value]}, d = ${formatShort(d.value, 3)}); s bei z = 50: ${formatShort(s(50), 2)}, bei z = 100: ${formatShort(s(100), 2)}`);

  const labels = new Labels(demo.overlay);
  let vArray: VertexArray;
  let transform: Transform;
  let program: WebGLProgram;
  let size = { width: 2, height: 1 };

  function setFog(gl: WebGL2RenderingContext, on: boolean) {
    const u = (name: string) => gl.getUniformLocation(program, name);
    gl.useProgram(program);
    gl.uniform1i(u('fogMode'), on ? { none: 0, exp2: 1, linear: 2 }[mode.value] : 0);
    gl.uniform1f(u('fogDensity'), d.value);
    gl.uniform1f(u('fogEnd'), end.value);
    gl.uniform3f(u('fogColor'), r.value, g.value, b.value);
  }

  function drawScene(gl: WebGL2RenderingContext, width: number, height: number) {
    transform.setP(gl, fitPerspective({ width, height }, 0.5, 1, 400));
    transform.lookAt(gl, new Vec3(0, 4, 8), new Vec3(0, 2, -60), new Vec3(0, 1, 0));
    transform.resetM(gl);
    transform.setLightPosition(gl, 30, 60, 40);
    transform.setShadingLevel(gl, 1);
    setFog(gl, true);
    transform.pushM();
    transform.translateM(gl, 0, -0.5, -150);
    transform.scaleM(gl, 14, 0.5, 160);
    vArray.rewindBuffer(gl);
    vArray.setColor(0.35, 0.55, 0.3);                  // the ground: one flat box
    putCube(vArray);
    vArray.copyBuffer(gl);
    vArray.drawArrays(gl, gl.TRIANGLES);
    transform.popM(gl);
    for (let i = 0; i < 16; i++) {                     // pillars every 10 units, left and right
      for (const x of [-6, 6]) {
        vArray.rewindBuffer(gl);
        if (i % 2 === 0) vArray.setColor(0.9, 0.25, 0.2);
        else vArray.setColor(0.95, 0.9, 0.8);
        putCube(vArray);
        vArray.copyBuffer(gl);
        transform.pushM();
        transform.translateM(gl, x, 3, -10 * i);
        transform.scaleM(gl, 0.8, 3, 0.8);
        vArray.drawArrays(gl, gl.TRIANGLES);
        transform.popM(gl);
      }
    }
  }

  function drawPlot(gl: WebGL2RenderingContext) {
    // Plot window: z from 0 to Z_MAX to the right, s from 0 to 1 upwards, with a margin.
    transform.ortho(gl, -0.08 * Z_MAX, 1.05 * Z_MAX, -0.12, 1.12, -1, 1);
    transform.resetV(gl);
    transform.resetM(gl);
    transform.setShadingLevel(gl, 0);
    setFog(gl, false);
    const line = (points: [number, number][], color: [number, number, number], primitive: GLenum = gl.LINE_STRIP) => {
      vArray.rewindBuffer(gl);
      vArray.setColor(...color);
      for (const [x, y] of points) vArray.putVertex(x, y, 0);
      vArray.copyBuffer(gl);
      vArray.drawArrays(gl, primitive);
    };
    line([[0, 0], [Z_MAX, 0], [0, 0], [0, 1.05]], [0.8, 0.8, 0.8], gl.LINES);                 // axes z and s
    const ticks: [number, number][] = [];
    for (let z = 50; z <= Z_MAX; z += 50) ticks.push([z, 0], [z, -0.04]);
    ticks.push([0, 1], [-3, 1], [0, 0.5], [-3, 0.5]);
    line(ticks, [0.8, 0.8, 0.8], gl.LINES);
    const zs = Array.from({ length: 161 }, (_, i) => (i * Z_MAX) / 160);
    const curve = (m: FogMode) => zs.map((z): [number, number] => [z, fogFactor(m, z, d.value, end.value)]);
    line(curve('exp2'), mode.value === 'exp2' ? [1, 0.85, 0.2] : [0.45, 0.4, 0.2]);
    line(curve('linear'), mode.value === 'linear' ? [0.3, 0.9, 1] : [0.2, 0.4, 0.45]);
    // The pillars' distances from the camera, as marks on the z-axis.
    const marks: [number, number][] = [];
    for (let i = 0; i < 16; i++) {
      const z = 8 + 10 * i;
      if (z <= Z_MAX) marks.push([z, 0], [z, s(z)]);
    }
    line(marks, [0.5, 0.5, 0.5], gl.LINES);
    const at = (text: string, x: number, y: number) => labels.put(gl, transform, text, new Vec3(x, y, 0), { align: 'center' });
    for (let z = 50; z <= Z_MAX; z += 50) at(String(z), z, -0.08);
    at('z', 1.02 * Z_MAX, 0.05);
    at('s', -0.045 * Z_MAX, 1.08);
    at('1', -0.045 * Z_MAX, 1);
    at('0,5', -0.05 * Z_MAX, 0.5);
  }

  return demo.start({
    init(gl) {
      program = initShaders(gl, ...header.shaders.fog);
      vArray = new VertexArray(gl, program, 512);
      transform = new Transform(gl, program);
    },
    reshape(_gl, width, height) {
      size = { width, height };
    },
    display(gl) {
      const [scene, plot] = sideBySide(size.width, size.height, 0);
      labels.clear();
      gl.enable(gl.DEPTH_TEST);
      gl.clearColor(r.value, g.value, b.value, 1);      // the sky is the fog colour
      gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
      gl.viewport(scene.x, scene.y, scene.width, scene.height);
      drawScene(gl, scene.width, scene.height);
      beginView(gl, plot, [0.08, 0.08, 0.1], { clip: false });
      drawPlot(gl);
    },
  });
}
