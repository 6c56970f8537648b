// fast-check generators shared by the property tests.
import fc from 'fast-check';
import { Mat4, Quaternion, Vec3 } from '../../../src/math';

const coord = fc.double({ min: -10, max: 10, noNaN: true, noDefaultInfinity: true });

/** Any vector with components in [-10, 10]. */
export const vec3 = fc.tuple(coord, coord, coord).map(([x, y, z]) => new Vec3(x, y, z));

/** A vector of length at least 0.1, usable as an axis or a direction. */
export const nonZeroVec3 = vec3.filter((v) => v.length() >= 0.1);

/** An angle in degrees in [-360, 360]. */
export const angleDeg = fc.double({ min: -360, max: 360, noNaN: true, noDefaultInfinity: true });

/** A unit quaternion, built as a normalised random 4-vector away from 0. */
export const unitQuaternion = fc
  .tuple(coord, coord, coord, coord)
  .filter(([a, b, c, d]) => Math.hypot(a, b, c, d) >= 0.1)
  .map(([a, b, c, d]) => new Quaternion(a, b, c, d).normalize());

/** A well-conditioned affine matrix: rotation, scaling (factors 0.2..5 in size) and translation. */
export const invertibleMat4 = fc
  .tuple(
    angleDeg,
    nonZeroVec3,
    fc.tuple(fc.double({ min: 0.2, max: 5, noNaN: true }), fc.double({ min: 0.2, max: 5, noNaN: true }), fc.double({ min: 0.2, max: 5, noNaN: true })),
    fc.boolean(),
    vec3,
  )
  .map(([angle, axis, [sx, sy, sz], flip, t]) =>
    Mat4.translate(t).postMultiply(Mat4.rotate(angle, axis)).postMultiply(Mat4.scale(flip ? -sx : sx, sy, sz)),
  );

/** A 4x4 matrix with arbitrary entries in [-10, 10] (usually invertible, not always well-conditioned). */
export const anyMat4 = fc.array(coord, { minLength: 16, maxLength: 16 }).map((e) => Mat4.fromRows(...e));
