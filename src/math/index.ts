// The math library: pure functions and immutable values, no DOM, no WebGL. See README.md here.
export { DEGENERATE, EPSILON, UNIT_TOLERANCE, approxEqual, isNegligible, isRoughlyUnit, toDegrees, toRadians } from './common';
export { Vec3 } from './vec3';
export { Vec4 } from './vec4';
export { Mat3 } from './mat3';
export { Mat4 } from './mat4';
export { Quaternion } from './quaternion';
/** m x n matrices as rows (chapter 3): `MatrixMN.multiply(A, B)`, `MatrixMN.inverse(A)`, type `MatrixMN.Matrix`. */
export * as MatrixMN from './matrix-mn';
export {
  azimuthElevation,
  crossProductMatrix,
  eulerYZY,
  midpoint,
  orthogonalDecomposition,
  pointOnLine,
  projectionMatrix,
  rotationAboutPoint,
  tracePoint,
  triangleNormal,
  type CoordinatePlane,
} from './geometry';
export { SHADING_DEFAULTS, diffuseIntensity, halfway, reflect, specularIntensity } from './lighting';
export {
  centralProjection,
  perspectiveDivide,
  stereoFrustumBounds,
  viewportTransform,
  type Eye,
  type Viewport,
} from './projection';
