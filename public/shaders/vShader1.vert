#version 300 es
// Standard vertex shader (notes 1.9, vShader1): ModelView transformation with M and V,
// projection with P; position and normal in the Kamera-System go on to the fragment
// shader, which does the lighting per fragment (Phong shading).
uniform mat4 M, V, P;
uniform mat4 normalMatrix;   // (M^-1)^T of M's upper-left 3x3 (Transform): normals stay normal

layout(location = 0) in vec4 vPosition;
layout(location = 1) in vec4 vColor;
layout(location = 2) in vec3 vNormal;

out vec4 fPosition;   // vertex in the Kamera-System
out vec4 fNormal;     // normal in the Kamera-System
out vec4 fColor;

void main() {
  vec4 vEyeCoord = V * M * vPosition;
  fPosition = vEyeCoord;
  gl_Position = P * vEyeCoord;
  // A normal is a direction (w = 0): translations do not move it. The camera moves rigidly,
  // V turns it as it turns points; M's stretching is undone by the normal matrix.
  fNormal = V * normalMatrix * vec4(vNormal, 0.0);
  fColor = vColor;
}
