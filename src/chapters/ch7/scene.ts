// Shared drawing of chapter 7: a body whose orientation is easy to read (a flat box with six
// differently coloured faces), the chapter's arrow style and grey world axes, and rotation arcs.
import { type Mat4, Vec3 } from '../../math';
import { type ArrowOptions, drawAxes, type Labels, type RGB, type Transform, type VertexArray } from '../../gl';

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

/** Options for drawArrow: the chapter's solid arrow (drawn unlit) in one colour, head about 1.6 * headSize long, at most 0.4 of the arrow. */
export function arrowStyle(color: RGB, headSize = 0.15): ArrowOptions {
  return { color, headLength: 1.6 * headSize, maxHead: 0.4, headWidth: 0.32, shaftWidth: 0.06, segments: 12 };
}

/** The three coordinate axes of the Welt-System, length `a`, in grey, named x, y, z when labels are given. */
export function drawWorldAxes(gl: WebGL2RenderingContext, vArray: VertexArray, a: number, labels?: Labels, transform?: Transform): void {
  const named = labels && transform ? { names: ['x', 'y', 'z'] as const, labels, transform } : {};
  drawAxes(gl, vArray, { length: a, colors: new Vec3(...GREY), shaftRadius: 0, headLength: 0.06 * a, headRadius: 0.02 * a, segments: 8, ...named });
}

/** The arc of the circle about `axis` through the point `p`, from p over the angle angleDeg (7.12 traced). */
export function rotationArc(rotate: (angleDeg: number) => Mat4, p: Vec3, angleDeg: number, steps = 48): Vec3[] {
  const points: Vec3[] = [];
  for (let i = 0; i <= steps; i++) points.push(rotate((angleDeg * i) / steps).transform(p));
  return points;
}
