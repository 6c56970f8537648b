// The notes' class Transform (1.8.4): the model matrix M (Objekt-System), the view matrix V
// (Kamera-System), the projection matrix P, the light source and the shading parameters.
// Every method updates the CPU-side value and uploads it to the program's uniforms at once,
// as the notes' methods do. Uniform names are those of vShader1/fShader1 (and vShader2); with M
// goes its normal matrix (1.9), the matrix the vertex shader turns normals with.
import { Mat4, SHADING_DEFAULTS, type Vec3, Vec4 } from '../math';

type MatrixUniform = 'M' | 'V' | 'P' | 'normalMatrix';

/**
 * The normal matrix of M (1.9): the inverse transpose of its upper-left 3 x 3, N = (M₃⁻¹)ᵀ. A
 * normal n is perpendicular to every tangent t of the surface, and N n stays perpendicular to
 * M t, since (N n)·(M₃ t) = n·(M₃⁻¹ M₃ t) = n·t = 0; M n itself does not under a non-uniform
 * scaling. Where M₃ is a rotation times a uniform scaling s (M₃ᵀ M₃ = s² I), N = M₃ / s² points
 * every normal the way M does, and the shader normalises: M itself is returned, the very numbers
 * the shader used before. A singular M₃ (a body flattened into a plane) has no inverse: M too.
 */
export function normalMatrixOf(M: Mat4): Mat4 {
  const A = M.toMat3();
  const AtA = A.transpose().postMultiply(A);
  const s2 = AtA.trace() / 3;
  const similarity = [0, 1, 2].every((r) => [0, 1, 2].every((c) => Math.abs(AtA.get(r, c) - (r === c ? s2 : 0)) <= 1e-9 * s2));
  if (similarity || !A.isInvertible()) return M;
  return Mat4.affine(A.inverse().transpose());
}

export class Transform {
  private readonly program: WebGLProgram;
  private readonly loc: Record<MatrixUniform | 'lightPosition' | 'shadingLevel' | 'ambient' | 'diffuse' | 'specular' | 'specExp', WebGLUniformLocation | null>;
  private M = Mat4.identity();
  private N = Mat4.identity();
  private V = Mat4.identity();
  private P = Mat4.identity();
  private readonly stack: Mat4[] = [];

  /** @param program - the program whose uniforms this Transform sets (result of initShaders) */
  constructor(gl: WebGL2RenderingContext, program: WebGLProgram) {
    this.program = program;
    const u = (name: string) => gl.getUniformLocation(program, name);
    this.loc = {
      M: u('M'), V: u('V'), P: u('P'), normalMatrix: u('normalMatrix'), lightPosition: u('lightPosition'), shadingLevel: u('shadingLevel'),
      ambient: u('ambient'), diffuse: u('diffuse'), specular: u('specular'), specExp: u('specExp'),
    };
    this.upload(gl, 'M', this.M);
    this.upload(gl, 'normalMatrix', this.N);
    this.upload(gl, 'V', this.V);
    this.upload(gl, 'P', this.P);
    this.setLightPosition(gl, 0, 0, 10);
    this.setShadingLevel(gl, 0);
    // The notes' defaults (2.4.3): ambient 0.2, diffuse 0.4, specular 0.4, specExp 20.
    this.setShadingParam(gl, SHADING_DEFAULTS.ambient, SHADING_DEFAULTS.diffuse);
    this.setShadingParam2(gl, SHADING_DEFAULTS.specular, SHADING_DEFAULTS.specExp);
  }

  // ---------------------------------------------------------------- M, the Objekt-System

  /** M = I: the Objekt-System back in its initial position. */
  resetM(gl: WebGL2RenderingContext): void {
    this.setM(gl, Mat4.identity());
  }

  /** M = M · R(angle, axis): turns the Objekt-System relative to its current position. */
  rotateM(gl: WebGL2RenderingContext, angleDeg: number, x: number, y: number, z: number): void {
    this.setM(gl, this.M.postMultiply(Mat4.rotate(angleDeg, x, y, z)));
  }

  /** M = M · T(x, y, z): moves the Objekt-System along its own axes. */
  translateM(gl: WebGL2RenderingContext, x: number, y: number, z: number): void {
    this.setM(gl, this.M.postMultiply(Mat4.translate(x, y, z)));
  }

  /** M = M · S(sx, sy, sz): scales the axes of the Objekt-System. */
  scaleM(gl: WebGL2RenderingContext, sx: number, sy: number, sz: number): void {
    this.setM(gl, this.M.postMultiply(Mat4.scale(sx, sy, sz)));
  }

  /** M = M · A. */
  multM(gl: WebGL2RenderingContext, A: Mat4): void {
    this.setM(gl, this.M.postMultiply(A));
  }

  /** Saves M on the stack. */
  pushM(): void {
    this.stack.push(this.M);
  }

  /** M = the matrix last pushed; throws on an empty stack. */
  popM(gl: WebGL2RenderingContext): Mat4 {
    const top = this.stack.pop();
    if (!top) throw new RangeError('popM: the matrix stack is empty (more popM than pushM)');
    this.setM(gl, top);
    return top;
  }

  /** Sets M directly, and with it the normal matrix N of M. */
  setM(gl: WebGL2RenderingContext, M: Mat4): void {
    this.M = M;
    this.upload(gl, 'M', M);
    this.setNormalMatrix(gl, normalMatrixOf(M));
  }

  getM(): Mat4 {
    return this.M;
  }

  /** The matrix the shaders turn normals with: the normal matrix of M (normalMatrixOf), unless set otherwise since. */
  getNormalMatrix(): Mat4 {
    return this.N;
  }

  /** Sets the normal matrix directly, until M changes: to show what another matrix does to the normals. */
  setNormalMatrix(gl: WebGL2RenderingContext, N: Mat4): void {
    this.N = N;
    this.upload(gl, 'normalMatrix', N);
  }

  // ---------------------------------------------------------------- V, the Kamera-System

  /** V = I: the Kamera-System coincides with the Welt-System. */
  resetV(gl: WebGL2RenderingContext): void {
    this.setV(gl, Mat4.identity());
  }

  /** V for a camera at `eye` looking at `target`, `up` pointing upwards in the image (LookAt principle). */
  lookAt(gl: WebGL2RenderingContext, eye: Vec3, target: Vec3, up: Vec3): void {
    this.setV(gl, Mat4.lookAt(eye, target, up));
  }

  /** V for a camera at distance `dist` from the origin, seen under azimuth and elevation in degrees (1.4, 5.4.1). */
  lookAt2(gl: WebGL2RenderingContext, dist: number, azimuthDeg: number, elevationDeg: number): void {
    this.setV(gl, Mat4.lookAt2(dist, azimuthDeg, elevationDeg));
  }

  /** Sets V directly. */
  setV(gl: WebGL2RenderingContext, V: Mat4): void {
    this.V = V;
    this.upload(gl, 'V', V);
  }

  getV(): Mat4 {
    return this.V;
  }

  // ---------------------------------------------------------------- P, the projection

  /** P = orthographic projection of the viewing volume [left, right] x [bottom, top] x [near, far]. */
  ortho(gl: WebGL2RenderingContext, left: number, right: number, bottom: number, top: number, near: number, far: number): void {
    this.setP(gl, Mat4.ortho(left, right, bottom, top, near, far));
  }

  /** P = central projection (perspective) of the viewing frustum (6.2). */
  perspective(gl: WebGL2RenderingContext, left: number, right: number, bottom: number, top: number, near: number, far: number): void {
    this.setP(gl, Mat4.perspective(left, right, bottom, top, near, far));
  }

  /** Sets P directly. */
  setP(gl: WebGL2RenderingContext, P: Mat4): void {
    this.P = P;
    this.upload(gl, 'P', P);
  }

  getP(): Mat4 {
    return this.P;
  }

  // ---------------------------------------------------------------- light

  /**
   * Position of the light source, given in the current Objekt-System: it is transformed with
   * the current V · M into the Kamera-System, where the fragment shader lights.
   */
  setLightPosition(gl: WebGL2RenderingContext, x: number, y: number, z: number): void {
    const p = this.V.postMultiply(this.M).transform(new Vec4(x, y, z, 1));
    gl.useProgram(this.program);
    gl.uniform4f(this.loc.lightPosition, p.x, p.y, p.z, p.w);
  }

  /** 0: no lighting (the vertex colours as they are), 1: lighting. */
  setShadingLevel(gl: WebGL2RenderingContext, level: 0 | 1): void {
    gl.useProgram(this.program);
    gl.uniform1i(this.loc.shadingLevel, level);
  }

  /** Ambient light and diffuse reflection constant (defaults 0.2, 0.4). */
  setShadingParam(gl: WebGL2RenderingContext, ambient: number, diffuse: number): void {
    gl.useProgram(this.program);
    gl.uniform1f(this.loc.ambient, ambient);
    gl.uniform1f(this.loc.diffuse, diffuse);
  }

  /** Specular reflection constant and exponent (defaults 0.4, 20). */
  setShadingParam2(gl: WebGL2RenderingContext, specular: number, specExp: number): void {
    gl.useProgram(this.program);
    gl.uniform1f(this.loc.specular, specular);
    gl.uniform1f(this.loc.specExp, specExp);
  }

  private upload(gl: WebGL2RenderingContext, name: MatrixUniform, m: Mat4): void {
    gl.useProgram(this.program);
    gl.uniformMatrix4fv(this.loc[name], false, m.toArray());
  }
}
