#version 300 es
// Fragment shader of the Gouraud variant: the colours lit per vertex, interpolated.
precision highp float;

in vec4 fColor;
out vec4 fragColor;

void main() {
  fragColor = fColor;
}
