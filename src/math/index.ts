// The math library: pure functions and immutable values, no DOM, no WebGL. See README.md here.
export { EPSILON, approxEqual, toDegrees, toRadians } from './common';
export { Vec3 } from './vec3';
export { Vec4 } from './vec4';
export { Mat3 } from './mat3';
export { Mat4 } from './mat4';
export { Quaternion } from './quaternion';
