// Worked examples of chapter 4 (Lineare Abbildungen).
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  Mat3,
  Mat4,
  Vec3,
  Vec4,
  crossProductMatrix,
  eulerYZY,
  pointOnLine,
  projectionMatrix,
  rotationAboutPoint,
} from '../../../../src/math';
import { vec3 } from '../arbitraries';

const v = (x: number, y: number, z: number) => new Vec3(x, y, z);
const deg = Math.PI / 180;

describe('4.1 Definition einer linearen Abbildung', () => {
  it('example: the stretch x -> c x is linear (4.1); every linear map sends 0 to 0', () => {
    const c = 2.5;
    const stretch = Mat3.scale(c, c, c);
    fc.assert(
      fc.property(vec3, vec3, fc.double({ min: -5, max: 5, noNaN: true }), (a, b, t) => {
        expect(stretch.transform(a.add(b))).toBeCloseToVec(stretch.transform(a).add(stretch.transform(b)), 1e-12);
        expect(stretch.transform(a.scale(t))).toBeCloseToVec(stretch.transform(a).scale(t), 1e-12);
      }),
    );
    expect(stretch.transform(Vec3.ZERO)).toBeCloseToVec([0, 0, 0]);
  });

  it('consequence 2: a translation by v != 0 is not linear, it moves the origin to v', () => {
    expect(Mat4.translate(1, 2, 3).transform(Vec3.ZERO)).toBeCloseToVec([1, 2, 3]);
  });

  it('consequences 3 and 4: images of linear combinations and of division points of a segment', () => {
    const a = Mat3.fromRows(2, 4, 3, -1, 3, 2, 4, -2, 1);
    fc.assert(
      fc.property(vec3, vec3, fc.double({ min: -2, max: 2, noNaN: true }), (p, q, t) => {
        expect(a.transform(p.scale(3).add(q.scale(t)))).toBeCloseToVec(a.transform(p).scale(3).add(a.transform(q).scale(t)), 1e-9);
        expect(a.transform(pointOnLine(p, q, t))).toBeCloseToVec(pointOnLine(a.transform(p), a.transform(q), t), 1e-9);
      }),
    );
  });
});

describe('4.2 Die Matrix einer linearen Abbildung', () => {
  const a = Mat3.fromRows(2, 4, 3, -1, 3, 2, 4, -2, 1);

  it('the images of the basis vectors are the columns: A e2 = (4, 3, -2) (4.3)', () => {
    expect(a.transform(Vec3.E2)).toBeCloseToVec([4, 3, -2]);
    expect(a.column(1)).toBeCloseToVec([4, 3, -2]);
  });

  it('the map is linear: A (x + y) = A x + A y', () => {
    const x = v(1, -2, 0.5);
    const y = v(3, 1, -4);
    expect(a.transform(x.add(y))).toBeCloseToVec(a.transform(x).add(a.transform(y)));
  });

  it('the plane example: T(e1) = (2, 1), T(e2) = (-1, 1) give A = (2 -1; 1 1)', () => {
    const m = Mat3.fromColumns(v(2, 1, 0), v(-1, 1, 0), Vec3.E3);
    expect(m).toBeCloseToMat([[2, -1, 0], [1, 1, 0], [0, 0, 1]]);
  });

  it('example 1: rotation in the plane (4.5), counter-clockwise for positive angles (30 degrees by hand)', () => {
    const h = Math.sqrt(3) / 2; // cos 30 = sin 60
    expect(Mat3.rotateZ(30)).toBeCloseToMat([
      [h, -0.5, 0],
      [0.5, h, 0],
      [0, 0, 1],
    ], 1e-15);
    expect(Mat3.rotateZ(90).transform(Vec3.E1)).toBeCloseToVec(Vec3.E2);
  });

  it('example 2: R2 maps e1 to (cos, 0, -sin) and e3 to (sin, 0, cos); right-hand rule about every axis', () => {
    const h = Math.sqrt(3) / 2; // 60 degrees: cos = 1/2, sin = sqrt(3)/2
    expect(Mat3.rotateY(60).transform(Vec3.E1)).toBeCloseToVec([0.5, 0, -h], 1e-15);
    expect(Mat3.rotateY(60).transform(Vec3.E3)).toBeCloseToVec([h, 0, 0.5], 1e-15);
    expect(Mat3.rotateX(90).transform(Vec3.E2)).toBeCloseToVec(Vec3.E3);
    expect(Mat3.rotateY(90).transform(Vec3.E3)).toBeCloseToVec(Vec3.E1);
    expect(Mat3.rotateZ(90).transform(Vec3.E1)).toBeCloseToVec(Vec3.E2);
  });

  it('example 3: the cross product as a linear map, a x x = A x (4.6)', () => {
    const aVec = v(1, -2, 3);
    const x = v(3, -2, 4);
    expect(crossProductMatrix(aVec).transform(x)).toBeCloseToVec(aVec.cross(x)); // (-2, 5, 4) of 2.3
    expect(crossProductMatrix(aVec)).toBeCloseToMat([[0, -3, -2], [3, 0, -1], [2, 1, 0]]);
    expect(crossProductMatrix(aVec).transpose()).toBeCloseToMat(crossProductMatrix(aVec).multiplyScalar(-1));
  });

  it('example 4: the orthogonal projection onto b is B = b b^T ("Probe!")', () => {
    const b = v(2, 3, 1).normalize();
    const x = v(5, 1, -3);
    const bMat = projectionMatrix(b);
    expect(bMat.transform(x)).toBeCloseToVec(x.projectOnto(b)); // 10/14 (2, 3, 1) as in 2.2.3
    expect(bMat.postMultiply(bMat)).toBeCloseToMat(bMat); // projecting twice changes nothing
    expect(bMat.transpose()).toBeCloseToMat(bMat);
  });
});

describe('4.3 Zusammensetzungen', () => {
  it('example: first (1 3; 2 7), then (2 0; 1 1) is (2 6; 3 10), the first map on the right (4.7)', () => {
    const first = Mat3.fromRows(1, 3, 0, 2, 7, 0, 0, 0, 1);
    const second = Mat3.fromRows(2, 0, 0, 1, 1, 0, 0, 0, 1);
    expect(first.preMultiply(second)).toBeCloseToMat([[2, 6, 0], [3, 10, 0], [0, 0, 1]]);
    const x = v(1, -1, 0);
    expect(second.transform(first.transform(x))).toBeCloseToVec(Mat3.multiply(second, first).transform(x));
  });
});

describe('4.4 Inverse und Umkehrabbildung', () => {
  it('R(phi)^-1 = R(-phi) = R(phi)^T', () => {
    expect(Mat3.rotateZ(35).postMultiply(Mat3.rotateZ(-35))).toBeCloseToMat(Mat3.identity());
    expect(Mat3.rotateZ(35).inverse()).toBeCloseToMat(Mat3.rotateZ(-35));
    expect(Mat3.rotateZ(35).transpose()).toBeCloseToMat(Mat3.rotateZ(-35));
  });
});

describe('4.5 Allgemeine Drehung im Raum', () => {
  it('example: R(30 deg, (1, 1, 1)/sqrt 3) (4.11)', () => {
    const expected = [
      [0.9107, -0.244, 0.3333],
      [0.3333, 0.9107, -0.244],
      [-0.244, 0.3333, 0.9107],
    ];
    // The notes print 4 decimals.
    expect(Mat3.rotate(30, v(1, 1, 1))).toBeCloseToMat(expected, 5e-5);
    expect(Mat4.rotate(30, 1, 1, 1).toMat3()).toBeCloseToMat(expected, 5e-5);
  });

  it('the geometry behind (4.9): x0 = (x.a) a stays, u = x - x0 turns by phi about a, right-handed', () => {
    const a = v(1, 1, 1).normalize();
    const x = v(2, -1, 0.5);
    const rx = Mat3.rotate(30, a).transform(x);
    const x0 = a.scale(x.dot(a)); // the part along the axis, (0.5, 0.5, 0.5)
    expect(x0).toBeCloseToVec([0.5, 0.5, 0.5], 1e-15);
    const u = x.subtract(x0);
    const ru = rx.subtract(x0);
    expect(ru.dot(a)).toBeCloseTo(0, 14); //             still perpendicular to the axis
    expect(ru.length()).toBeCloseTo(u.length(), 14); //  same length
    expect(u.angle(ru)).toBeCloseTo(30, 12); //          turned by phi
    expect(u.cross(ru).dot(a)).toBeGreaterThan(0); //     counter-clockwise seen from the tip of a
  });

  it('remark 1: the trace of a rotation is 1 + 2 cos(phi) (4.12), so the angle can be read off', () => {
    const r = Mat3.rotate(30, v(1, 1, 1));
    expect(r.trace()).toBeCloseTo(1 + 2 * Math.cos(30 * deg), 12);
    expect(Math.acos((r.trace() - 1) / 2) / deg).toBeCloseTo(30, 10);
  });

  it('remark 2: R^T R = I, the inverse of a rotation is its transpose (4.13)', () => {
    const r = Mat3.rotate(30, v(1, 1, 1));
    expect(r.transpose().postMultiply(r)).toBeCloseToMat(Mat3.identity());
    expect(r.inverse()).toBeCloseToMat(r.transpose());
  });
});

describe('4.6 Links- statt Rechtsmultiplikationen', () => {
  it('y = x A for a row vector is y^T = A^T x^T', () => {
    const a = Mat3.fromRows(2, 4, 3, -1, 3, 2, 4, -2, 1);
    const x = v(1, 2, 3);
    // Row vector times matrix: y_j = sum_i x_i a_ij.
    const rowTimesA = v(
      x.x * a.get(0, 0) + x.y * a.get(1, 0) + x.z * a.get(2, 0),
      x.x * a.get(0, 1) + x.y * a.get(1, 1) + x.z * a.get(2, 1),
      x.x * a.get(0, 2) + x.y * a.get(1, 2) + x.z * a.get(2, 2),
    );
    expect(a.transpose().transform(x)).toBeCloseToVec(rowTimesA);
  });
});

describe('4.7 Die Eulerschen Winkel', () => {
  it('y-z-y angles about the fixed axes compose as R2(gamma) R3(beta) R2(alpha), undone in reverse order', () => {
    const [alpha, beta, gamma] = [30, 50, -20];
    const r = eulerYZY(alpha, beta, gamma);
    const x = v(1, 2, 3);
    const stepByStep = Mat3.rotateY(gamma).transform(Mat3.rotateZ(beta).transform(Mat3.rotateY(alpha).transform(x)));
    expect(r.transform(x)).toBeCloseToVec(stepByStep);
    const undo = Mat3.rotateY(-alpha).postMultiply(Mat3.rotateZ(-beta)).postMultiply(Mat3.rotateY(-gamma));
    expect(undo.postMultiply(r)).toBeCloseToMat(Mat3.identity());
    expect(r.determinant()).toBeCloseTo(1, 12);
  });
});

describe('4.8 Affine Abbildungen', () => {
  it('translation on homogeneous coordinates: y = x + v, y4 = 1', () => {
    expect(Mat4.translate(1, 2, 3).transform(new Vec4(4, 5, 6, 1))).toBeCloseToVec([5, 7, 9, 1]);
  });

  it('a direction (w = 0) is not translated, only the linear part acts (remark)', () => {
    const a = Mat4.affine(Mat3.rotateZ(90), v(10, 20, 30));
    expect(a.transform(new Vec4(1, 0, 0, 0))).toBeCloseToVec([0, 1, 0, 0]);
    expect(a.transformDirection(Vec3.E1)).toBeCloseToVec(Vec3.E2);
    expect(a.transform(Vec3.E1)).toBeCloseToVec([10, 21, 30]);
  });

  it('the matrix of y = A0 x + v (4.15) has A0 top left and v in the last column', () => {
    const a0 = Mat3.fromRows(2, 4, 3, -1, 3, 2, 4, -2, 1);
    const t = v(1, 2, 3);
    const x = v(-1, 0.5, 2);
    expect(Mat4.affine(a0, t).transform(x)).toBeCloseToVec(a0.transform(x).add(t));
    expect(Mat4.affine(a0, t).toMat3()).toBeCloseToMat(a0);
  });

  it('composition: first A, then B is B A', () => {
    const a = Mat4.rotateZ(90);
    const b = Mat4.translate(1, 0, 0);
    expect(b.postMultiply(a).transform(Vec3.E1)).toBeCloseToVec([1, 1, 0]); // rotate, then shift
    expect(a.postMultiply(b).transform(Vec3.E1)).toBeCloseToVec([0, 2, 0]); // shift, then rotate
  });

  it('example: rotation about an axis not through the origin is T R T^-1', () => {
    // Axis parallel to z through P(1, 1, 0): P stays fixed, P + e1 turns to P + e2.
    const m = rotationAboutPoint(90, Vec3.E3, v(1, 1, 0));
    expect(m.transform(v(1, 1, 0))).toBeCloseToVec([1, 1, 0]);
    expect(m.transform(v(2, 1, 0))).toBeCloseToVec([1, 2, 0]);
    expect(m.transform(v(1, 1, 5))).toBeCloseToVec([1, 1, 5]);
  });

  it('standard matrices T, S, R1, R2, R3 and R(phi, a) as printed', () => {
    expect(Mat4.translate(1, 2, 3)).toBeCloseToMat([[1, 0, 0, 1], [0, 1, 0, 2], [0, 0, 1, 3], [0, 0, 0, 1]]);
    expect(Mat4.scale(2, 3, 4)).toBeCloseToMat([[2, 0, 0, 0], [0, 3, 0, 0], [0, 0, 4, 0], [0, 0, 0, 1]]);
    const c = 0.5; //          cos 60, by hand
    const s = Math.sqrt(3) / 2; // sin 60
    expect(Mat4.rotateX(60)).toBeCloseToMat([[1, 0, 0, 0], [0, c, -s, 0], [0, s, c, 0], [0, 0, 0, 1]], 1e-15);
    expect(Mat4.rotateY(60)).toBeCloseToMat([[c, 0, s, 0], [0, 1, 0, 0], [-s, 0, c, 0], [0, 0, 0, 1]], 1e-15);
    expect(Mat4.rotateZ(60)).toBeCloseToMat([[c, -s, 0, 0], [s, c, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]], 1e-15);
    expect(Mat4.rotate(60, Vec3.E1)).toBeCloseToMat(Mat4.rotateX(60), 1e-15);
    expect(Mat4.rotate(60, 0, 2, 0)).toBeCloseToMat(Mat4.rotateY(60), 1e-15); // axis need not be unit length
    expect(Mat4.rotate(60, v(0, 0, 1))).toBeCloseToMat(Mat4.rotateZ(60), 1e-15);
  });
});
