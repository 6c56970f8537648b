#version 300 es
// Pass-through fragment shader (notes 1.8.1, fShader0): the interpolated vertex colour.
precision highp float;

in vec4 fColor;
out vec4 fragColor;

void main() {
  fragColor = fColor;
}
