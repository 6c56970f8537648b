// Demos that test the runtime itself, shown only by the gallery (demos.html?demo=test/...).
import { Demo, type DemoModule } from './demo';
import { initShaders, MyShaders } from './shaders';

/** A vertex shader with an error on line 6: the demo frame must show the compiler's message. */
export const BROKEN_VERTEX_SHADER = `#version 300 es
layout(location = 0) in vec4 vPosition;
out vec4 fColor;
void main() {
  gl_Position = vPosition;
  fColor = undeclaredColour;
}
`;

const brokenShader: DemoModule = {
  mount(figure) {
    const demo = new Demo(figure, { aspect: 1 });
    return demo.start({
      init(gl) {
        initShaders(gl, BROKEN_VERTEX_SHADER, MyShaders.fShader0);
      },
      display() {},
    });
  },
};

export const selfTestDemos: Record<string, () => Promise<DemoModule>> = {
  'test/broken-shader': () => Promise.resolve(brokenShader),
};
