// Demos that test the runtime itself, shown only by the gallery (demos.html?demo=test/...).
import { Vec3 } from '../math';
import { Demo } from './demo';
import { type DemoModule, figureHeader } from './figure';
import { initShaders, MyShaders, PHONG_SHADERS } from './shaders';
import { Transform } from './transform';
import { VertexArray } from './vertex-array';

/** A vertex shader with an error on line 6: the demo frame must show the compiler's message. */
export const BROKEN_VERTEX_SHADER = `#version 300 es
layout(location = 0) in vec4 vPosition;
out vec4 fColor;
void main() {
  gl_Position = vPosition;
  fColor = undeclaredColour;
}
`;

// The broken pair is not in the header: linked ahead, it would fail before the demo shows why.
const brokenShaderHeader = figureHeader({ aspect: 1, shaders: {} });
const brokenShader: DemoModule = {
  header: brokenShaderHeader,
  mount(figure) {
    const demo = new Demo(figure, brokenShaderHeader);
    return demo.start({
      init(gl) {
        initShaders(gl, BROKEN_VERTEX_SHADER, MyShaders.fShader0);
      },
      display() {},
    });
  },
};

const shaderPairsHeader = figureHeader({
  aspect: 3,
  shaders: { passThrough: [MyShaders.vShader0, MyShaders.fShader0], phong: PHONG_SHADERS, gouraud: [MyShaders.vShader2, MyShaders.fShader2] },
});

/**
 * The three standard shader pairs side by side on the same coarse lit quad (two triangles,
 * specular highlight between the vertices): pass-through, Phong (1), Gouraud (2). Gouraud
 * loses the highlight that Phong shows (2.4.4).
 */
const shaderPairs: DemoModule = {
  header: shaderPairsHeader,
  mount(figure) {
    const demo = new Demo(figure, shaderPairsHeader);
    const { passThrough, phong, gouraud } = shaderPairsHeader.shaders;
    const pairs = [passThrough, phong, gouraud];
    let parts: { vArray: VertexArray; transform: Transform }[] = [];
    return demo.start({
      init(gl) {
        parts = pairs.map(([vs, fs]) => {
          const program = initShaders(gl, vs, fs);
          return { vArray: new VertexArray(gl, program, 6), transform: new Transform(gl, program) };
        });
      },
      display(gl, frame) {
        gl.clearColor(0.1, 0.1, 0.1, 1);
        gl.clear(gl.COLOR_BUFFER_BIT);
        const w = Math.floor(frame.width / 3);
        parts.forEach(({ vArray, transform }, i) => {
          gl.viewport(i * w, 0, w, frame.height);
          transform.ortho(gl, -1.2, 1.2, -1.2, 1.2, -10, 10);
          transform.lookAt(gl, new Vec3(0, 0, 3), new Vec3(0, 0, 0), new Vec3(0, 1, 0));
          transform.setLightPosition(gl, 0, 0, 2);
          transform.setShadingLevel(gl, 1);
          transform.setShadingParam2(gl, 0.6, 40);
          vArray.rewindBuffer(gl);
          vArray.setColor(0.2, 0.4, 0.9);
          vArray.setNormal(0, 0, 1);
          for (const [x, y] of [[-1, -1], [1, -1], [1, 1], [-1, -1], [1, 1], [-1, 1]] as const) vArray.putVertex(x * 0.9, y * 0.9, 0);
          vArray.copyBuffer(gl);
          vArray.drawArrays(gl, gl.TRIANGLES);
        });
      },
    });
  },
};

/** Every control type driving the clear colour: toggle (red), select (green), radio (blue), button (all). */
const controlsHeader = figureHeader({ aspect: 2, shaders: {} });
const controls: DemoModule = {
  header: controlsHeader,
  mount(figure) {
    const demo = new Demo(figure, controlsHeader);
    const red = demo.toggle({ label: 'Rot', value: false });
    const green = demo.select({ label: 'Grün', options: { off: 'aus', half: 'halb', on: 'an' }, value: 'off' });
    const blue = demo.radio({ label: 'Blau', options: { off: 'aus', on: 'an' }, value: 'on' });
    demo.button({
      label: 'Weiss',
      onClick: () => {
        red.value = true;
        green.value = 'on';
        blue.value = 'on';
      },
    });
    const level = { off: 0, half: 0.5, on: 1 } as const;
    demo.readout({ label: 'Farbe', value: () => `${Number(red.value)} ${level[green.value]} ${level[blue.value]}` });
    return demo.start({
      init() {},
      display(gl) {
        gl.clearColor(Number(red.value), level[green.value], level[blue.value], 1);
        gl.clear(gl.COLOR_BUFFER_BIT);
      },
    });
  },
};

export const selfTestDemos: Record<string, () => Promise<DemoModule>> = {
  'test/broken-shader': () => Promise.resolve(brokenShader),
  'test/shader-pairs': () => Promise.resolve(shaderPairs),
  'test/controls': () => Promise.resolve(controls),
};
