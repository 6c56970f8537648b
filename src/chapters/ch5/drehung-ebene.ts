// Example 2 of 5.2, the rotation in the plane: the system S' is S turned by phi about the origin,
// its Lage-Matrix is M = R(phi) (4.5), so by (5.1) a fixed point has the coordinates
// x' = M⁻¹ · x = R(-phi) · x in S'. Points of the plane are Vec3 with z = 0.
import { Mat3, Vec3 } from '../../math';

/** The Lage-Matrix of S' turned by phi: M = R(phi), the plane rotation (4.5) as a Mat3 about z. */
export function lageMatrix(phiDeg: number): Mat3 {
  return Mat3.rotateZ(phiDeg);
}

/** The axes e1', e2' of S' in S: the columns of R(phi), (cos phi, sin phi) and (-sin phi, cos phi). */
export function axesOf(phiDeg: number): [Vec3, Vec3] {
  const M = lageMatrix(phiDeg);
  return [M.column(0), M.column(1)];
}

/** The coordinates x' in S' of the fixed point with coordinates x in S: x' = R(-phi) · x (5.1). */
export function inRotatedSystem(phiDeg: number, x: Vec3): Vec3 {
  return lageMatrix(-phiDeg).transform(x);
}

/** The coordinates x in S of the point with coordinates x' in S': x = R(phi) · x' (5.1). */
export function fromRotatedSystem(phiDeg: number, xPrime: Vec3): Vec3 {
  return lageMatrix(phiDeg).transform(xPrime);
}

/** R(-phi) as the 2 x 2 matrix of the plane, rows as written on paper. */
export function inverseRows(phiDeg: number): number[][] {
  const R = lageMatrix(-phiDeg);
  return [[R.get(0, 0), R.get(0, 1)], [R.get(1, 0), R.get(1, 1)]];
}
