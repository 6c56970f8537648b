#version 300 es
// vShader1 with texture coordinates (notes 8.2): besides position, colour and normal, every
// vertex carries its texture coordinates (s, t) at location 3; the rasteriser interpolates
// them across the triangle for the fragment shader.
uniform mat4 M, V, P;

layout(location = 0) in vec4 vPosition;
layout(location = 1) in vec4 vColor;
layout(location = 2) in vec3 vNormal;
layout(location = 3) in vec2 vTexCoord;

out vec4 fPosition;
out vec4 fNormal;
out vec4 fColor;
out vec2 fTexCoord;

void main() {
  vec4 vEyeCoord = V * M * vPosition;
  fPosition = vEyeCoord;
  gl_Position = P * vEyeCoord;
  fNormal = V * M * vec4(vNormal, 0.0);
  fColor = vColor;
  fTexCoord = vTexCoord;
}
