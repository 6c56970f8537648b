#version 300 es
// Standard fragment shader (notes 1.9 and 2.4, fShader1): lighting per fragment
// (Phong shading) with ambient light, diffuse reflection (Lambert, 2.15) and specular
// reflection with the halfway vector (Phong approximation, 2.17).
precision highp float;

in vec4 fPosition, fNormal, fColor;

uniform vec4 lightPosition;   // light source in the Kamera-System
uniform int shadingLevel;     // 0: no lighting, 1: lighting
uniform float ambient;        // ambient light I_ambient
uniform float diffuse;        // diffuse reflection constant a
uniform float specular;       // specular reflection constant b
uniform float specExp;        // specular exponent p (shininess)

out vec4 fragColor;

void main() {
  if (shadingLevel < 1) {
    fragColor = fColor;
    return;
  }
  vec3 toEye = -normalize(fPosition.xyz);   // the camera sits at the origin
  vec3 normal = normalize(fNormal.xyz);
  vec3 toLight = normalize(lightPosition.xyz - fPosition.xyz);

  float ndotl = dot(normal, toLight);
  float ndote = dot(normal, toEye);
  // Light behind the surface (l.n < 0), or light and eye on different sides of it (2.18):
  // only the ambient part remains.
  if (ndotl < 0.0 || ndotl * ndote < 0.0) {
    fragColor = vec4(ambient * fColor.rgb, 1.0);
    return;
  }
  vec3 color = (ambient + diffuse * ndotl) * fColor.rgb;          // (2.15)
  vec3 halfway = normalize(toLight + toEye);
  float ndoth = dot(normal, halfway);
  if (ndoth > 0.0) {
    color += specular * pow(ndoth, specExp) * vec3(1.0);          // (2.17), white highlight
  }
  fragColor = vec4(min(color, vec3(1.0)), 1.0);
}
