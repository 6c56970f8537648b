// The shader pair of the frustum figures of chapter 6. Like vShader1 it transforms with M, V, P,
// with two additions:
//  - W, a "warp" between the Welt-System and V: W = P_cam · V_cam draws the scene as it lies in
//    normalised device coordinates (the frustum of the camera becomes the cube [-1, 1]³);
//    W = I draws it as it is.
//  - C = P_cam · V_cam of the camera whose viewing volume is shown: every fragment knows its
//    clip coordinates c = C · X and is inside the viewing volume iff -w <= x, y, z <= w (6.1).
//    With `fadeOutside` the parts outside are drawn faded and see-through, so the clipping shows
//    from outside.
// Lighting is done in the Welt-System with a fixed direction, so a body is shaded the same in
// every view. Back faces (seen only where a body is cut open) are hatched.
export const vClip = `#version 300 es
uniform mat4 M, V, P, W;
layout(location = 0) in vec4 vPosition;
layout(location = 1) in vec4 vColor;
layout(location = 2) in vec3 vNormal;
out vec4 fWorld;
out vec3 fNormal;
out vec4 fColor;
void main() {
  vec4 world = M * vPosition;
  fWorld = world;
  fNormal = mat3(M) * vNormal;
  fColor = vColor;
  gl_Position = P * V * W * world;
}
`;

export const fClip = `#version 300 es
precision highp float;
uniform mat4 C;
uniform int fadeOutside;   // 1: fade what lies outside the viewing volume of C
uniform int shadingLevel;  // 0: the vertex colour as it is, 1: lit
uniform vec3 background;
uniform vec3 lightDir;     // towards the light, in the Welt-System
in vec4 fWorld;
in vec3 fNormal;
in vec4 fColor;
out vec4 fragColor;
void main() {
  vec3 rgb = fColor.rgb;
  if (shadingLevel > 0) {
    vec3 n = normalize(gl_FrontFacing ? fNormal : -fNormal);
    rgb *= 0.45 + 0.6 * max(dot(n, normalize(lightDir)), 0.0);
    // The inside of a body, visible where it is cut open: hatched.
    if (!gl_FrontFacing && mod(gl_FragCoord.x + gl_FragCoord.y, 6.0) < 3.0) rgb *= 0.45;
  }
  vec4 c = C * fWorld;   // clip coordinates in the camera whose frustum is shown
  bool inside = c.w > 0.0 && all(lessThanEqual(abs(c.xyz), vec3(c.w)));
  if (fadeOutside == 1 && !inside) {
    // Screen-door transparency: every other pixel left out, the rest paled.
    if (mod(floor(gl_FragCoord.x) + floor(gl_FragCoord.y), 2.0) < 1.0) discard;
    rgb = mix(rgb, background, 0.45);
  }
  fragColor = vec4(rgb, fColor.a);
}
`;

/** Uniform locations of the clip shader and setters for the extra uniforms (M, V, P go through Transform). */
export class ClipUniforms {
  private readonly loc: Record<'W' | 'C' | 'fadeOutside' | 'background' | 'lightDir', WebGLUniformLocation | null>;

  constructor(gl: WebGL2RenderingContext, private readonly program: WebGLProgram) {
    const u = (name: string) => gl.getUniformLocation(program, name);
    this.loc = { W: u('W'), C: u('C'), fadeOutside: u('fadeOutside'), background: u('background'), lightDir: u('lightDir') };
  }

  set(gl: WebGL2RenderingContext, options: { W: Float32Array; C: Float32Array; fade: boolean; background: readonly number[]; lightDir?: readonly number[] }): void {
    gl.useProgram(this.program);
    gl.uniformMatrix4fv(this.loc.W, false, options.W);
    gl.uniformMatrix4fv(this.loc.C, false, options.C);
    gl.uniform1i(this.loc.fadeOutside, options.fade ? 1 : 0);
    gl.uniform3f(this.loc.background, options.background[0]!, options.background[1]!, options.background[2]!);
    const l = options.lightDir ?? [0.4, 0.8, 0.5];
    gl.uniform3f(this.loc.lightDir, l[0]!, l[1]!, l[2]!);
  }
}
