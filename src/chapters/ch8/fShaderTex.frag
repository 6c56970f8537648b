#version 300 es
// Fragment shader with a texture (notes 8.2): the texel colour at the interpolated texture
// coordinates (s, t) is the colour of the fragment; the wrap mode and the filters set on the
// texture decide what happens outside [0, 1] and between texels. A little ambient and diffuse
// light keeps the faces of a body apart.
precision highp float;

in vec4 fPosition, fNormal, fColor;
in vec2 fTexCoord;

uniform sampler2D tex;
uniform vec4 lightPosition;   // light source in the Kamera-System
uniform int shadingLevel;     // 0: the texel colour as it is, 1: with diffuse light

out vec4 fragColor;

void main() {
  vec3 color = texture(tex, fTexCoord).rgb;
  if (shadingLevel > 0) {
    vec3 normal = normalize(fNormal.xyz);
    vec3 toLight = normalize(lightPosition.xyz - fPosition.xyz);
    color *= 0.45 + 0.55 * max(dot(normal, toLight), 0.0);
  }
  fragColor = vec4(color, 1.0);
}
