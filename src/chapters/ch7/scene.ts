// Shared drawing of chapter 7: a body whose orientation is easy to read (a flat box with six
// differently coloured faces), arrows for vectors and axes, and the camera set-up of the
// chapter's demos (lookAt2 + orthographic projection in the canvas's proportions).
import { type Mat4, Vec3 } from '../../math';
import { drawArrow as arrow, drawAxes as tripod, type Demo, type Labels, type Slider, type Transform, type VertexArray } from '../../gl';

export type RGB = readonly [number, number, number];

export const RED: RGB = [0.9, 0.2, 0.2];
export const GREEN: RGB = [0.2, 0.75, 0.3];
export const BLUE: RGB = [0.3, 0.5, 1];
export const YELLOW: RGB = [1, 0.85, 0.2];
export const GREY: RGB = [0.6, 0.6, 0.6];
export const WHITE: RGB = [1, 1, 1];

/** Half the edges of the body: long in x, medium in y, flat in z. */
const HALF = new Vec3(0.85, 0.5, 0.2);

// The six faces: outward normal and colour (+x red, -x dark red, +y green, -y dark green, +z blue, -z dark blue).
const FACES: { n: Vec3; color: RGB }[] = [
  { n: Vec3.E1, color: [0.9, 0.25, 0.2] },
  { n: Vec3.E1.negate(), color: [0.5, 0.15, 0.12] },
  { n: Vec3.E2, color: [0.25, 0.8, 0.3] },
  { n: Vec3.E2.negate(), color: [0.12, 0.45, 0.15] },
  { n: Vec3.E3, color: [0.3, 0.5, 1] },
  { n: Vec3.E3.negate(), color: [0.15, 0.25, 0.55] },
];

/** The body in its Objekt-System: 36 vertices (lit triangles). `alpha` < 1 draws it as a pale ghost. */
export function drawBody(gl: WebGL2RenderingContext, vArray: VertexArray, alpha = 1): void {
  vArray.rewindBuffer(gl);
  for (const { n, color } of FACES) {
    // Two in-face directions u, w with u x w = n, scaled to the half edges.
    const u = n.x !== 0 ? Vec3.E2 : Vec3.E1;
    const w = n.cross(u);   // u x (n x u) = n: the corners below run counter-clockwise seen from outside
    const c = mul(n, HALF);
    const du = mul(u, HALF);
    const dw = mul(w, HALF);
    const corner = (a: number, b: number) => c.add(du.scale(a)).add(dw.scale(b));
    const quad = [corner(-1, -1), corner(1, -1), corner(1, 1), corner(-1, -1), corner(1, 1), corner(-1, 1)];
    // A ghost keeps a hint of its colours in a pale grey.
    const mix = (c: number) => alpha * c + (1 - alpha) * 0.5;
    vArray.setColor(mix(color[0]), mix(color[1]), mix(color[2]));
    vArray.setNormal(n.x, n.y, n.z);
    for (const p of quad) vArray.putVertex(p.x, p.y, p.z);
  }
  vArray.copyBuffer(gl);
  vArray.drawArrays(gl, gl.TRIANGLES);
}

/** Componentwise product (the box's half edges along a direction). */
function mul(a: Vec3, b: Vec3): Vec3 {
  return new Vec3(a.x * b.x, a.y * b.y, a.z * b.z);
}

/** An arrow from `from` to `to` in one colour (the runtime's solid arrow, drawn unlit), head about `headSize` long. */
export function drawArrow(gl: WebGL2RenderingContext, vArray: VertexArray, from: Vec3, to: Vec3, color: RGB, headSize = 0.15): void {
  const len = to.distance(from);
  if (len === 0) return;
  const headLength = Math.min(1.6 * headSize, 0.4 * len);
  vArray.setColor(...color);
  arrow(gl, vArray, from, to, { headLength, headRadius: 0.32 * headLength, shaftRadius: 0.06 * headLength, segments: 12 });
}

/** A polyline through `points` (gl.LINE_STRIP), e.g. a traced path. */
export function drawPath(gl: WebGL2RenderingContext, vArray: VertexArray, points: readonly Vec3[], color: RGB, mode?: GLenum): void {
  if (points.length < 1) return;
  vArray.rewindBuffer(gl);
  vArray.setColor(...color);
  for (const p of points) vArray.putVertex(p.x, p.y, p.z);
  vArray.copyBuffer(gl);
  vArray.drawArrays(gl, mode ?? gl.LINE_STRIP);
}

/** The three coordinate axes of the Welt-System, length `a`, in grey, named x, y, z when labels are given. */
export function drawAxes(gl: WebGL2RenderingContext, vArray: VertexArray, a: number, labels?: Labels, transform?: Transform): void {
  const named = labels && transform ? { names: ['x', 'y', 'z'] as const, labels, transform } : {};
  tripod(gl, vArray, { length: a, colors: new Vec3(...GREY), shaftRadius: 0, headLength: 0.06 * a, headRadius: 0.02 * a, segments: 8, ...named });
}

/** The arc of the circle about `axis` through the point `p`, from p over the angle angleDeg (7.12 traced). */
export function arcPoints(rotate: (angleDeg: number) => Mat4, p: Vec3, angleDeg: number, steps = 48): Vec3[] {
  const points: Vec3[] = [];
  for (let i = 0; i <= steps; i++) points.push(rotate((angleDeg * i) / steps).transform(p));
  return points;
}

/**
 * Orthographic projection of the cube [-r, r]^2 x [near, far] in the canvas's proportions
 * (circles stay round). The default slab [-100, 100] holds every scene of this chapter seen
 * from the usual camera distance 8; a scene that grows passes its own near and far.
 */
export function fitOrtho(gl: WebGL2RenderingContext, transform: Transform, width: number, height: number, r: number, near = -100, far = 100): void {
  const aspect = height / width;
  if (aspect >= 1) transform.ortho(gl, -r, r, -r * aspect, r * aspect, near, far);
  else transform.ortho(gl, -r / aspect, r / aspect, -r, r, near, far);
}

/** Azimuth and elevation sliders (arrow keys, drag on the canvas) for the camera of a demo. */
export function cameraSliders(demo: Demo, azimuth = 30, elevation = 20): { azimut: Slider; elevation: Slider } {
  const azimut = demo.slider({ label: 'Azimut', min: -180, max: 180, value: azimuth, unit: '°', keys: ['ArrowLeft', 'ArrowRight'] });
  const elev = demo.slider({ label: 'Elevation', min: -90, max: 90, value: elevation, unit: '°', keys: ['ArrowDown', 'ArrowUp'] });
  demo.dragOrbit({ azimuth: azimut, elevation: elev });
  return { azimut, elevation: elev };
}
