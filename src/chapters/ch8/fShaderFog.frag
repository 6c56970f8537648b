#version 300 es
// fShader1 with fog (notes 8.1): after the lighting, the colour is blended into the fog colour,
// interpolatedColor = s * computedColor + (1 - s) * fogColor, where s falls from 1 to 0 with
// the distance z of the fragment from the camera. Used with vShader1.
precision highp float;

in vec4 fPosition, fNormal, fColor;

uniform vec4 lightPosition;   // light source in the Kamera-System
uniform int shadingLevel;     // 0: no lighting, 1: lighting
uniform float ambient, diffuse, specular, specExp;

uniform int fogMode;          // 0: no fog, 1: s = exp(-(d z)^2), 2: linear, s = 1 - z / fogEnd
uniform float fogDensity;     // d
uniform float fogEnd;         // linear fog: distance where s reaches 0
uniform vec3 fogColor;

out vec4 fragColor;

vec3 lit() {
  if (shadingLevel < 1) return fColor.rgb;
  vec3 toEye = -normalize(fPosition.xyz);
  vec3 normal = normalize(fNormal.xyz);
  vec3 toLight = normalize(lightPosition.xyz - fPosition.xyz);
  float ndotl = dot(normal, toLight);
  float ndote = dot(normal, toEye);
  if (ndotl < 0.0 || ndotl * ndote < 0.0) return ambient * fColor.rgb;
  vec3 color = (ambient + diffuse * ndotl) * fColor.rgb;
  float ndoth = dot(normal, normalize(toLight + toEye));
  if (ndoth > 0.0) color += specular * pow(ndoth, specExp) * vec3(1.0);
  return min(color, vec3(1.0));
}

void main() {
  vec3 computedColor = lit();
  float z = -fPosition.z;     // distance along the line of sight (the camera looks along -z)
  float s = 1.0;
  if (fogMode == 1) {
    float dz = fogDensity * z;
    s = exp(-dz * dz);
  } else if (fogMode == 2) {
    s = clamp(1.0 - z / fogEnd, 0.0, 1.0);
  }
  fragColor = vec4(s * computedColor + (1.0 - s) * fogColor, 1.0);
}
