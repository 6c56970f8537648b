// Worked examples of chapter 2 (Vektoren), with the notes' numbers. Section numbers in the titles.
import { describe, expect, it } from 'vitest';
import {
  Mat4,
  Vec3,
  diffuseIntensity,
  halfway,
  midpoint,
  orthogonalDecomposition,
  pointOnLine,
  reflect,
  specularIntensity,
  tracePoint,
  triangleNormal,
} from '../../../../src/math';

const v = (x: number, y: number, z: number) => new Vec3(x, y, z);

describe('2.1 Der Vektorraum R^n', () => {
  it('linear combination in the standard basis: (2, -5, 3) = 2 e1 - 5 e2 + 3 e3', () => {
    expect(Vec3.E1.scale(2).subtract(Vec3.E2.scale(5)).add(Vec3.E3.scale(3))).toBeCloseToVec([2, -5, 3]);
  });

  it('vector algebra: 3 (a - 4b) + 5 (a + c) = 8a - 12b + 5c', () => {
    const a = v(1.5, -2, 4);
    const b = v(0.25, 3, -1);
    const c = v(-7, 0.5, 2);
    const left = a.subtract(b.scale(4)).scale(3).add(a.add(c).scale(5));
    expect(left).toBeCloseToVec(a.scale(8).subtract(b.scale(12)).add(c.scale(5)));
  });

  it('example 1: midpoint of A(2, -1, 5) and B(5, 2, -1) is M(3.5, 0.5, 2)', () => {
    const a = v(2, -1, 5);
    const b = v(5, 2, -1);
    expect(midpoint(a, b)).toBeCloseToVec([3.5, 0.5, 2]);
    expect(pointOnLine(a, b, 0.5)).toBeCloseToVec([3.5, 0.5, 2]);
  });

  it('example 2: distance of the same A and B is sqrt(54) (2.3)', () => {
    expect(v(2, -1, 5).distance(v(5, 2, -1))).toBeCloseTo(Math.sqrt(54), 12);
    expect(v(5, 2, -1).subtract(v(2, -1, 5))).toBeCloseToVec([3, 3, -6]); // AB = b - a (2.2)
  });

  it('example 3: the line through A(2, 5, 10) and B(6, 1, 4) and its trace point S(26/3, -5/3, 0)', () => {
    const a = v(2, 5, 10);
    const b = v(6, 1, 4);
    expect(b.subtract(a)).toBeCloseToVec([4, -4, -6]);
    expect(pointOnLine(a, b, 2)).toBeCloseToVec([2 + 8, 5 - 8, 10 - 12]); // x1 = 2 + 4t, ...
    const { point, t } = tracePoint(a, b.subtract(a), 'x1x2');
    expect(t).toBeCloseTo(5 / 3, 12);
    expect(point).toBeCloseToVec([26 / 3, -5 / 3, 0]);
  });

  it('example 4: a translation maps x to x + v, as T(v) on homogeneous coordinates', () => {
    expect(Mat4.translate(v(1, -2, 0.5)).transform(v(3, 3, 3))).toBeCloseToVec([4, 1, 3.5]);
  });
});

describe('2.2 Das Skalarprodukt', () => {
  it('2.2.1 example: (3, -2, 3) . (2, 1, 5) = 19', () => {
    expect(v(3, -2, 3).dot(v(2, 1, 5))).toBe(19);
  });

  it('norm and dot product: |a|^2 = a . a (2.5)', () => {
    const a = v(3, -2, 1);
    expect(a.length() ** 2).toBeCloseTo(a.dot(a), 12);
  });

  it('2.2.2 example: a = (3, -2, 1), b = (2, 5, 1) enclose 98.42 degrees', () => {
    const a = v(3, -2, 1);
    const b = v(2, 5, 1);
    expect(a.dot(b)).toBe(-3);
    expect(a.length()).toBeCloseTo(Math.sqrt(14), 12);
    expect(b.length()).toBeCloseTo(Math.sqrt(30), 12);
    expect(a.angle(b)).toBeCloseTo(98.42, 2);
  });

  it('orthogonality condition a . b = 0 <=> 90 degrees (2.7)', () => {
    expect(v(1, 2, 3).dot(v(3, 0, -1))).toBe(0);
    expect(v(1, 2, 3).angle(v(3, 0, -1))).toBeCloseTo(90, 12);
  });

  it('2.2.2 Cheops: height 146 m, base edge 230 m, the angle at the apex between two edges is 63.5 degrees', () => {
    // Base centred in the origin, apex S on the vertical axis; A and B neighbouring base corners.
    const s = v(0, 0, 146);
    const a = v(115, -115, 0);
    const b = v(115, 115, 0);
    expect(a.subtract(s).angle(b.subtract(s))).toBeCloseTo(63.5, 1);
  });

  it('2.2.3 example: decomposition of a = (5, 1, -3) along b = (2, 3, 1): a1 = 10/14 b, a2 = 2/14 (25, -8, -26) (2.11)', () => {
    const a = v(5, 1, -3);
    const b = v(2, 3, 1);
    const { parallel, perpendicular, t } = orthogonalDecomposition(a, b);
    expect(t).toBeCloseTo(10 / 14, 12);
    expect(parallel).toBeCloseToVec(b.scale(10 / 14));
    expect(perpendicular).toBeCloseToVec(v(25, -8, -26).scale(2 / 14));
    expect(perpendicular.dot(b)).toBeCloseTo(0, 12);
    expect(a.projectOnto(b)).toBeCloseToVec(parallel);
  });

  it('decomposition along a unit vector needs no denominator (2.12)', () => {
    const a = v(5, 1, -3);
    const b = v(2, 3, 1).normalize();
    expect(orthogonalDecomposition(a, b).parallel).toBeCloseToVec(b.scale(a.dot(b)));
  });
});

describe('2.3 Das Vektorprodukt', () => {
  it('example: (1, -2, 3) x (3, -2, 4) = (-2, 5, 4), perpendicular to both factors', () => {
    const a = v(1, -2, 3);
    const b = v(3, -2, 4);
    const c = a.cross(b);
    expect(c).toBeCloseToVec([-2, 5, 4]);
    expect(c.dot(a)).toBe(0);
    expect(c.dot(b)).toBe(0);
  });

  it('basis vectors: e1 x e2 = e3, e2 x e3 = e1, e3 x e1 = e2', () => {
    expect(Vec3.E1.cross(Vec3.E2)).toBeCloseToVec(Vec3.E3);
    expect(Vec3.E2.cross(Vec3.E3)).toBeCloseToVec(Vec3.E1);
    expect(Vec3.E3.cross(Vec3.E1)).toBeCloseToVec(Vec3.E2);
  });

  it('example: a x (b - a) - b x (b + a) = 2 a x b', () => {
    const a = v(2, -1, 0.5);
    const b = v(-3, 4, 1);
    const left = a.cross(b.subtract(a)).subtract(b.cross(b.add(a)));
    expect(left).toBeCloseToVec(a.cross(b).scale(2));
  });

  it('example: double cross product a x (b x c) = -17 b - 25 c for a = (3, 1, 8), b = (-3, 2, 4), c = (7, -6, -4) (2.13)', () => {
    const a = v(3, 1, 8);
    const b = v(-3, 2, 4);
    const c = v(7, -6, -4);
    expect(a.dot(c)).toBe(-17);
    expect(a.dot(b)).toBe(25);
    expect(a.cross(b.cross(c))).toBeCloseToVec(b.scale(-17).subtract(c.scale(25)));
  });

  it('|a x b| = |a| |b| sin(phi), the area of the parallelogram', () => {
    const a = v(1, -2, 3);
    const b = v(3, -2, 4);
    const phi = (a.angle(b) * Math.PI) / 180;
    expect(a.cross(b).length()).toBeCloseTo(a.length() * b.length() * Math.sin(phi), 12);
  });

  it('normal vector of a triangle: n = AB x AC', () => {
    const n = triangleNormal(v(1, 0, 0), v(0, 1, 0), v(0, 0, 1));
    expect(n).toBeCloseToVec([1, 1, 1]);
  });

  it('LookAt basis: e3 = -AB, e1 = up x e3, e2 = e3 x e1 form a right-handed system', () => {
    const ab = v(4, 3, 0);
    const e3 = ab.negate().normalize();
    const e1 = Vec3.E3.cross(e3).normalize();
    const e2 = e3.cross(e1);
    expect(e1.cross(e2)).toBeCloseToVec(e3);
    expect(e1).toBeCloseToVec(ab.cross(Vec3.E3).normalize()); // the same as AB x up (5.4.1)
  });
});

describe('2.4 Das Beleuchtungsmodell (hand-computed values)', () => {
  const n = Vec3.E2;
  const toLight = v(1, 1, 0).normalize();

  it('2.4.2 mirrored ray r = 2 (l.n) n - l (2.16): the incidence angle equals the reflection angle', () => {
    const r = reflect(toLight, n);
    expect(r).toBeCloseToVec(v(-1, 1, 0).normalize());
    expect(r.angle(n)).toBeCloseTo(toLight.angle(n), 12);
  });

  it('2.4.1 Lambert I = a (l.n) (2.15): 45 degrees gives a / sqrt(2), light from behind gives 0', () => {
    expect(diffuseIntensity(0.4, toLight, n)).toBeCloseTo(0.4 / Math.SQRT2, 12);
    expect(diffuseIntensity(0.4, toLight.negate(), n)).toBe(0);
  });

  it('2.4.2 halfway vector: for the eye on the mirrored ray h equals n, so the highlight is b', () => {
    const toEye = reflect(toLight, n);
    expect(halfway(toLight, toEye)).toBeCloseToVec(n);
    expect(specularIntensity(0.4, 20, toLight, toEye, n)).toBeCloseTo(0.4, 12);
  });

  it('2.4.2 specular falloff (n.h)^p and the side condition (l.n)(e.n) >= 0 (2.18)', () => {
    const toEye = v(0, 1, 1).normalize();
    const h = toLight.add(toEye).normalize();
    expect(specularIntensity(0.4, 20, toLight, toEye, n)).toBeCloseTo(0.4 * n.dot(h) ** 20, 12);
    // Eye below the surface, light above: no highlight.
    expect(specularIntensity(0.4, 20, toLight, v(0, -1, 1), n)).toBe(0);
  });
});
