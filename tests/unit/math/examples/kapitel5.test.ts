// Worked examples of chapter 5 (Koordinatentransformationen).
import { describe, expect, it } from 'vitest';
import { Mat3, Mat4, Vec3, azimuthElevation, rotationAboutPoint } from '../../../../src/math';

const v = (x: number, y: number, z: number) => new Vec3(x, y, z);
const deg = Math.PI / 180;

describe('5.1 Ortsbasen', () => {
  it('the Lage-Matrix M = (R a; 0 1) moves the absolute system into S\': R e_j = e_j\', origin to A', () => {
    const r = Mat3.rotateY(90);
    const a = v(1, 2, 3);
    const m = Mat4.affine(r, a);
    expect(m.transform(Vec3.ZERO)).toBeCloseToVec(a);
    expect(m.transformDirection(Vec3.E1)).toBeCloseToVec(r.column(0));
    expect(m.transformDirection(Vec3.E3)).toBeCloseToVec([1, 0, 0]);
  });
});

describe('5.2 Die Transformationsgleichungen', () => {
  it('x = M x\' and x\' = M^-1 x (5.1)', () => {
    const m = Mat4.affine(Mat3.rotate(40, v(1, 2, 2)), v(3, -1, 2));
    const xPrime = v(0.5, 1, -2);
    const x = m.transform(xPrime);
    expect(m.inverse().transform(x)).toBeCloseToVec(xPrime);
  });

  it('example 1: after a pure translation by a the absolute origin has coordinates -a', () => {
    const a = v(2, -3, 5);
    expect(Mat4.translate(a).inverse().transform(Vec3.ZERO)).toBeCloseToVec([-2, 3, -5]);
    expect(Mat4.translate(a).inverse()).toBeCloseToMat(Mat4.translate(a.negate()));
  });

  it('example 2: a system rotated by phi in the plane sees points rotated by -phi', () => {
    const m = Mat4.rotateZ(30);
    const x = v(1, 0, 0);
    expect(m.inverse().transform(x)).toBeCloseToVec(Mat4.rotateZ(-30).transform(x));
    expect(m.inverse().transform(x)).toBeCloseToVec([Math.cos(30 * deg), -Math.sin(30 * deg), 0]);
  });

  describe('example 3: local system in Zurich and the direction to the Astra satellite', () => {
    const rEarth = 6370;
    const alpha = 8.55; // east longitude of Zurich
    const beta = 47.38; // north latitude of Zurich
    // (a) T to the north pole, (b) R1 down to latitude beta, (c) R2 to longitude alpha: M = R2 R1 T.
    const m = Mat4.rotateY(alpha).postMultiply(Mat4.rotateX(90 - beta)).postMultiply(Mat4.translate(0, rEarth, 0));
    const r = 42050; // distance of Astra from the centre of the earth
    const alphaA = 19.2 * deg; // its east longitude
    const astra = v(r * Math.sin(alphaA), 0, r * Math.cos(alphaA));
    const local = m.inverse().transform(astra);

    it('M^-1 = T^-1 R1^-1 R2^-1', () => {
      const mInv = Mat4.translate(0, -rEarth, 0).postMultiply(Mat4.rotateX(beta - 90)).postMultiply(Mat4.rotateY(-alpha));
      expect(m.inverse()).toBeCloseToMat(mInv);
    });

    it('local coordinates x\' = 7771, y\' = 21613, z\' = 30410 km (rounded to km)', () => {
      expect(local).toBeCloseToVec([7771, 21613, 30410], 5e-5);
    });

    it('elevation 34.55 degrees and azimuth 14.34 degrees, not the 14.24 the notes print (erratum)', () => {
      const { azimuth, elevation } = azimuthElevation(local);
      expect(elevation).toBeCloseTo(34.55, 2);
      // Erratum: tan(phi) = x'/z' gives 14.335 degrees (14.3351 from the unrounded coordinates,
      // 14.3346 from the printed 7771 / 30410), i.e. 14.34; the notes' 14.24 is a slip.
      expect(azimuth).toBeCloseTo(14.3351, 4);
      expect(Math.atan(7771 / 30410) / deg).toBeCloseTo(14.3346, 4);
      expect(Math.abs(azimuth - 14.24)).toBeGreaterThan(0.09);
    });
  });
});

describe('5.3 Bewegungen eines Koordinatensystems', () => {
  const m = Mat4.affine(Mat3.rotateZ(30), v(4, 0, 0));
  const r = Mat4.rotateY(90);

  it('absolute rotation M\' = R M (5.2) turns the origin of S\' about O', () => {
    expect(m.preMultiply(r).transform(Vec3.ZERO)).toBeCloseToVec([0, 0, -4]);
  });

  it('relative rotation M\' = M R (5.3) keeps the origin of S\' and equals (M R M^-1) M', () => {
    const relative = m.postMultiply(r);
    expect(relative.transform(Vec3.ZERO)).toBeCloseToVec([4, 0, 0]);
    expect(relative).toBeCloseToMat(m.postMultiply(r).postMultiply(m.inverse()).postMultiply(m));
  });

  it('relative translation moves along the axes of S\', absolute along the absolute axes', () => {
    const t = Mat4.translate(1, 0, 0);
    expect(m.postMultiply(t).transform(Vec3.ZERO)).toBeCloseToVec([4 + Math.cos(30 * deg), Math.sin(30 * deg), 0]);
    expect(m.preMultiply(t).transform(Vec3.ZERO)).toBeCloseToVec([5, 0, 0]);
  });
});

describe('5.4 Die ModelView-Transformation', () => {
  it('x\' = V M x with V the inverse of the camera Lage-Matrix (5.4)', () => {
    const model = Mat4.affine(Mat3.rotateX(20), v(0, 1, 0));
    const camera = Mat4.affine(Mat3.rotateY(45), v(3, 0, 3));
    const view = camera.inverse();
    const x = v(1, 2, 3);
    const eye = view.postMultiply(model).transform(x);
    expect(camera.transform(eye)).toBeCloseToVec(model.transform(x));
  });

  it('5.4.1 azimuth/elevation: V = T(0, 0, -r) R1(theta) R2(-phi) is the inverse of M = R2(phi) R1(-theta) T(0, 0, r)', () => {
    const [rr, phi, theta] = [10, 30, 20];
    const mCam = Mat4.rotateY(phi).postMultiply(Mat4.rotateX(-theta)).postMultiply(Mat4.translate(0, 0, rr));
    const view = Mat4.lookAt2(rr, phi, theta);
    expect(view).toBeCloseToMat(mCam.inverse());
    // The camera sits at distance r in the direction (azimuth, elevation) and looks at O.
    const eye = v(rr * Math.cos(theta * deg) * Math.sin(phi * deg), rr * Math.sin(theta * deg), rr * Math.cos(theta * deg) * Math.cos(phi * deg));
    expect(mCam.transform(Vec3.ZERO)).toBeCloseToVec(eye);
    expect(view.transform(eye)).toBeCloseToVec([0, 0, 0]);
    expect(view.transform(Vec3.ZERO)).toBeCloseToVec([0, 0, -rr]);
    expect(azimuthElevation(eye)).toEqual({ azimuth: expect.closeTo(phi, 10), elevation: expect.closeTo(theta, 10) });
  });

  it('5.4.1 numeric LookAt example: A(1, 1, 1), B(5, 4, 1), up = e3', () => {
    const view = Mat4.lookAt(v(1, 1, 1), v(5, 4, 1), Vec3.E3);
    expect(view).toBeCloseToMat([
      [3 / 5, -4 / 5, 0, 0.2],
      [0, 0, 1, -1],
      [-4 / 5, -3 / 5, 0, 1.4],
      [0, 0, 0, 1],
    ]);
    expect(view.inverse()).toBeCloseToMat([
      [3 / 5, 0, -4 / 5, 1],
      [-4 / 5, 0, -3 / 5, 1],
      [0, 1, 0, 1],
      [0, 0, 0, 1],
    ]);
  });

  it('5.4.2 table: absolute motions multiply M from the left, relative ones from the right', () => {
    const model = Mat4.affine(Mat3.rotateZ(90), v(2, 0, 0));
    const r = Mat4.rotateZ(90);
    // Relative: about the object's own origin, which stays at (2, 0, 0).
    expect(model.postMultiply(r).transform(Vec3.ZERO)).toBeCloseToVec([2, 0, 0]);
    // Absolute: about O, the origin moves to (0, 2, 0).
    expect(model.preMultiply(r).transform(Vec3.ZERO)).toBeCloseToVec([0, 2, 0]);
  });

  it('5.4.2 example (roll): a relative rotation M = M R about the aircraft\'s own axis keeps that axis and the origin', () => {
    const aircraft = Mat4.affine(Mat3.rotate(35, v(1, 2, 0)), v(100, 50, -20));
    const ownAxis = aircraft.transformDirection(Vec3.E2);
    const rolled = aircraft.postMultiply(Mat4.rotateY(15));
    expect(rolled.transform(Vec3.ZERO)).toBeCloseToVec([100, 50, -20]);
    expect(rolled.transformDirection(Vec3.E2)).toBeCloseToVec(ownAxis);
    expect(rolled.transformDirection(Vec3.E1).angle(aircraft.transformDirection(Vec3.E1))).toBeCloseTo(15, 10);
  });

  it('5.4.3 table: for the camera, V = V R^-1 is absolute, V = R^-1 V relative, the same for T', () => {
    const camera = Mat4.affine(Mat3.rotateY(30), v(0, 1, 5));
    const view = camera.inverse();
    const r = Mat4.rotate(25, v(1, 2, 0));
    const t = Mat4.translate(1, -2, 3);
    expect(view.postMultiply(r.inverse())).toBeCloseToMat(camera.preMultiply(r).inverse());
    expect(view.preMultiply(r.inverse())).toBeCloseToMat(camera.postMultiply(r).inverse());
    expect(view.postMultiply(t.inverse())).toBeCloseToMat(camera.preMultiply(t).inverse());
    expect(view.preMultiply(t.inverse())).toBeCloseToMat(camera.postMultiply(t).inverse());
  });

  it('camera example 1: V = R2(-phi) V turns the camera about its own y\'-axis; V = T(0, 0, -a) V moves it by a along z\'', () => {
    const view = Mat4.lookAt(v(0, 0, 5), Vec3.ZERO, Vec3.E2);
    const turned = Mat4.rotateY(-90).postMultiply(view);
    // Turning left by 90 degrees: the point that was ahead (the origin) is now on the camera's right.
    expect(turned.transform(Vec3.ZERO)).toBeCloseToVec([5, 0, 0]);
    const moved = Mat4.translate(0, 0, -2).postMultiply(view); // a = 2 > 0: backwards (positive z')
    expect(moved.inverse().transform(Vec3.ZERO)).toBeCloseToVec([0, 0, 7]);
  });

  it('camera example 2 (telescope): elevation relative about x\', azimuth absolute about the vertical through the telescope', () => {
    const p = v(3, 1, 2);
    const camera = Mat4.translate(p); // telescope at P looking along -z
    const elevated = camera.postMultiply(Mat4.rotateX(30));
    const turn = rotationAboutPoint(90, Vec3.E2, p); // T R T^-1
    const result = elevated.preMultiply(turn);
    // The telescope stays at P, the view direction is raised by 30 degrees and turned by 90 about y.
    expect(result.transform(Vec3.ZERO)).toBeCloseToVec(p);
    const dir = result.transformDirection(v(0, 0, -1));
    expect(dir).toBeCloseToVec([-Math.cos(30 * deg), Math.sin(30 * deg), 0]);
    expect(result.inverse()).toBeCloseToMat(camera.inverse().preMultiply(Mat4.rotateX(-30)).postMultiply(turn.inverse()));
  });
});
