// Small geometric helpers of chapters 2 to 5: points and lines, the orthogonal decomposition,
// the matrices of 4.2, Euler angles, rotations about an axis off the origin, azimuth/elevation.

import { isNegligible, requireFinite, requireFiniteResult, squaresInRange, toDegrees } from './common';
import { Mat3 } from './mat3';
import { Mat4 } from './mat4';
import { Vec3 } from './vec3';

/** Midpoint (a + b) / 2 of the segment AB (2.1, example 1). */
export function midpoint(a: Vec3, b: Vec3): Vec3 {
  return a.add(b).scale(0.5);
}

/** The point x = a + t (b - a) of the line through A and B (2.1, example 3); t = 0.5 is the midpoint. */
export function pointOnLine(a: Vec3, b: Vec3, t: number): Vec3 {
  return a.add(b.subtract(a).scale(t));
}

/** Which coordinate plane a trace point lies in: 'x1x2' means x3 = 0, and so on. */
export type CoordinatePlane = 'x2x3' | 'x1x3' | 'x1x2';

/**
 * Trace point (Spurpunkt) of the line x = a + t d with a coordinate plane (2.1, example 3),
 * with its parameter t. A line parallel to the plane (the component of d across it zero against
 * |d|) has none and throws; so does a trace point too far away to be represented.
 */
export function tracePoint(a: Vec3, d: Vec3, plane: CoordinatePlane): { point: Vec3; t: number } {
  const key = plane === 'x2x3' ? 'x' : plane === 'x1x3' ? 'y' : 'z';
  if (isNegligible(d[key], d.length())) throw new RangeError(`tracePoint: the line is parallel to the ${plane} plane`);
  const t = -a[key] / d[key];
  const hit = [a.x + t * d.x, a.y + t * d.y, a.z + t * d.z];
  requireFiniteResult('tracePoint', [t, ...hit], `the line is nearly parallel to the ${plane} plane`);
  const p = a.add(d.scale(t));
  // Set the vanishing coordinate exactly, so rounding does not leave 1e-16 behind.
  const point = new Vec3(key === 'x' ? 0 : p.x, key === 'y' ? 0 : p.y, key === 'z' ? 0 : p.z);
  return { point, t };
}

/**
 * Orthogonal decomposition a = a1 + a2 with a1 parallel and a2 perpendicular to b (2.11):
 * a1 = (a.b / b.b) b, a2 = a - a1; t = a.b / b.b is the orthogonal component.
 */
export function orthogonalDecomposition(a: Vec3, b: Vec3): { parallel: Vec3; perpendicular: Vec3; t: number } {
  if (b.length() === 0) throw new RangeError('orthogonalDecomposition: cannot decompose along the zero vector');
  const bb = b.dot(b);
  // t = a.b / b.b; when b.b underflows or overflows, the same quotient as (a.u / |b|) with u = b / |b|.
  const t = squaresInRange(bb) ? a.dot(b) / bb : a.dot(b.normalize()) / b.length();
  requireFiniteResult('orthogonalDecomposition', [t], 'b is too short against a');
  const parallel = b.scale(t);
  return { parallel, perpendicular: a.subtract(parallel), t };
}

/**
 * A normal vector AB x AC of the triangle ABC (2.3). A degenerate triangle, |AB x AC| zero against
 * |AB| |AC| (the three points on one line up to rounding), throws.
 */
export function triangleNormal(a: Vec3, b: Vec3, c: Vec3): Vec3 {
  const ab = b.subtract(a);
  const ac = c.subtract(a);
  const n = ab.cross(ac);
  const lab = ab.length();
  const lac = ac.length();
  // Compared for the unit vectors, so tiny triangles do not underflow: |AB x AC| / (|AB| |AC|) = sin(angle A).
  if (lab === 0 || lac === 0 || isNegligible(ab.normalize().cross(ac.normalize()).length(), 1)) {
    throw new RangeError('triangleNormal: the three points lie on one line');
  }
  return n;
}

/** The cross-product matrix A with a x x = A x for all x (4.2, example 3, equation 4.6). */
export function crossProductMatrix(a: Vec3): Mat3 {
  return Mat3.fromRows(
    0, -a.z, a.y,
    a.z, 0, -a.x,
    -a.y, a.x, 0,
  );
}

/**
 * The matrix B = b b^T of the orthogonal projection onto the direction b (4.2, example 4).
 * The notes take |b| = 1; here b is normalised first, so any nonzero b works.
 */
export function projectionMatrix(b: Vec3): Mat3 {
  const u = b.normalize();
  return Mat3.fromRows(
    u.x * u.x, u.x * u.y, u.x * u.z,
    u.y * u.x, u.y * u.y, u.y * u.z,
    u.z * u.x, u.z * u.y, u.z * u.z,
  );
}

/**
 * Euler angles (4.7): first a rotation by alpha about the y-axis, then beta about the z-axis,
 * then gamma about the y-axis, all about the fixed absolute axes: R = R2(gamma) R3(beta) R2(alpha).
 */
export function eulerYZY(alphaDeg: number, betaDeg: number, gammaDeg: number): Mat3 {
  requireFinite('eulerYZY', alphaDeg, betaDeg, gammaDeg);
  // The first map stands on the right (4.7).
  return Mat3.rotateY(gammaDeg).postMultiply(Mat3.rotateZ(betaDeg)).postMultiply(Mat3.rotateY(alphaDeg));
}

/**
 * Rotation by angleDeg about the axis with direction `axis` through `point` (4.8, example):
 * translate the axis into the origin, rotate, translate back: T(p) R T(-p).
 */
export function rotationAboutPoint(angleDeg: number, axis: Vec3, point: Vec3): Mat4 {
  requireFinite('rotationAboutPoint', angleDeg);
  return Mat4.translate(point).postMultiply(Mat4.rotate(angleDeg, axis)).postMultiply(Mat4.translate(point.negate()));
}

/**
 * Azimuth and elevation (degrees) of a direction in a local system whose y-axis points up and whose
 * z-axis points to azimuth 0 (5.2, example 3): tan(azimuth) = x / z, tan(elevation) = y / sqrt(x^2 + z^2).
 * Azimuth is in (-180, 180], elevation in [-90, 90]; the zero vector throws.
 */
export function azimuthElevation(d: Vec3): { azimuth: number; elevation: number } {
  if (d.length() === 0) throw new RangeError('azimuthElevation: the zero vector has no direction');
  const horizontal = Math.hypot(d.x, d.z);
  return {
    azimuth: horizontal === 0 ? 0 : toDegrees(Math.atan2(d.x, d.z)),
    elevation: toDegrees(Math.atan2(d.y, horizontal)),
  };
}
