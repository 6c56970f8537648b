#version 300 es
// Pass-through vertex shader (notes 1.8.1, vShader0): no transformation at all,
// the vertex coordinates are already clip coordinates.
layout(location = 0) in vec4 vPosition;
layout(location = 1) in vec4 vColor;

out vec4 fColor;

void main() {
  gl_Position = vPosition;
  fColor = vColor;
}
