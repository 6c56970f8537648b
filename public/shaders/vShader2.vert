#version 300 es
// Gouraud variant of vShader1 (notes 1.9, 2.4.4): the same lighting model as fShader1, but
// evaluated once per vertex; the rasteriser then interpolates the resulting colours.
uniform mat4 M, V, P;
uniform mat4 normalMatrix;   // (M^-1)^T of M's upper-left 3x3 (Transform), as in vShader1

uniform vec4 lightPosition;   // light source in the Kamera-System
uniform int shadingLevel;     // 0: no lighting, 1: lighting
uniform float ambient, diffuse, specular, specExp;   // I_ambient, a, b, p (2.4.3)

layout(location = 0) in vec4 vPosition;
layout(location = 1) in vec4 vColor;
layout(location = 2) in vec3 vNormal;

out vec4 fColor;

vec3 lit(vec3 position, vec3 normal, vec3 color) {
  vec3 toEye = -normalize(position);
  vec3 toLight = normalize(lightPosition.xyz - position);
  float ndotl = dot(normal, toLight);
  float ndote = dot(normal, toEye);
  if (ndotl < 0.0 || ndotl * ndote < 0.0) return ambient * color;   // (2.18)
  vec3 result = (ambient + diffuse * ndotl) * color;                 // (2.15)
  float ndoth = dot(normal, normalize(toLight + toEye));
  if (ndoth > 0.0) result += specular * pow(ndoth, specExp) * vec3(1.0);   // (2.17)
  return min(result, vec3(1.0));
}

void main() {
  vec4 vEyeCoord = V * M * vPosition;
  gl_Position = P * vEyeCoord;
  if (shadingLevel < 1) {
    fColor = vColor;
  } else {
    vec3 normal = normalize((V * normalMatrix * vec4(vNormal, 0.0)).xyz);
    fColor = vec4(lit(vEyeCoord.xyz, normal, vColor.rgb), 1.0);
  }
}
