// Homogeneous coordinates (1.11): the translation T(a1, a2, a3) as a 4x4 matrix. A point has
// w = 1 and is moved: T·(x, y, z, 1) = (x + a1, y + a2, z + a3, 1). A normal is a direction with
// w = 0 and stays as it is: T·(nx, ny, nz, 0) = (nx, ny, nz, 0). Switch the normal to w = 1 to see
// what would go wrong.
import { Mat4, Vec3, Vec4 } from '../../math';
import {
  Demo, type Dispose, drawArrow, drawPoint, figureHeader, formatNumber, initShaders, Labels, perpendicularBasis, PHONG_SHADERS, Transform, VertexArray,
} from '../../gl';
import { drawWorld, observerProjection, observerView } from './scene';

export const header = figureHeader({ aspect: 4 / 3, shaders: { phong: PHONG_SHADERS } });

export function mount(figure: HTMLElement): Dispose {
  const demo = new Demo(figure, header);
  const a1 = demo.slider({ label: 'a₁', min: -3, max: 3, step: 0.1, value: 2 });
  const a2 = demo.slider({ label: 'a₂', min: -3, max: 3, step: 0.1, value: 1 });
  const a3 = demo.slider({ label: 'a₃', min: -3, max: 3, step: 0.1, value: -1 });
  const wrong = demo.toggle({ label: 'Normale fälschlich mit w = 1', value: false });
  const labels = new Labels(demo.overlay);

  const P = new Vec4(-1, 0.5, 1, 1);          // a point of the surface: w = 1
  const n = new Vec4(0.6, 0.8, 0, 0);          // its normal, a direction: w = 0
  const T = () => Mat4.translate(a1.value, a2.value, a3.value);
  const nUsed = () => (wrong.value ? new Vec4(n.x, n.y, n.z, 1) : n);
  const f = (v: number) => formatNumber(v, 1);
  const vec = (v: Vec4) => `(${[v.x, v.y, v.z, v.w].map(f).join('; ')})`;
  // The arithmetic of T·v: each row is v's coordinate plus w times the translation.
  const product = (v: Vec4) => {
    const a = [a1.value, a2.value, a3.value];
    const factor = (x: number) => (x < 0 ? `(${f(x)})` : f(x));
    const rows = [v.x, v.y, v.z].map((c, i) => `${f(c)} + ${f(v.w)}·${factor(a[i]!)}`);
    return `T · ${vec(v)} = (${rows.join('; ')}; ${f(v.w)}) = ${vec(T().transform(v))}`;
  };
  demo.matrix({ label: 'T', value: T, decimals: 1 });
  demo.readout({ label: 'Punkt', value: () => product(P) });
  demo.readout({ label: 'Normale', value: () => product(nUsed()) });
  demo.describe(() => {
    const n2 = T().transform(nUsed());
    return `Fläche mit Punkt P und Normale n um (${[a1, a2, a3].map((a) => f(a.value)).join('; ')}) verschoben; `
      + (wrong.value ? `die Normale mit w = 1 wird fälschlich zu ${vec(n2)} verschoben und zeigt nicht mehr senkrecht von der Fläche weg` : 'die Normale bleibt unverändert');
  });

  let vArray: VertexArray;
  let transform: Transform;

  /** The square surface patch around p perpendicular to n, and n as an arrow from p. */
  function zeichneFlaeche(gl: WebGL2RenderingContext, p: Vec3, normal: Vec3, arrow: Vec3, bright: boolean) {
    const [u, w] = perpendicularBasis(normal);
    const c = [u.add(w), u.negate().add(w), u.negate().subtract(w), u.subtract(w)].map((d) => p.add(d.scale(0.6)));
    transform.setShadingLevel(gl, 1);
    vArray.setColor(bright ? 0.3 : 0.2, bright ? 0.6 : 0.3, bright ? 0.95 : 0.45);
    vArray.setNormal(normal.x, normal.y, normal.z);
    vArray.rewindBuffer(gl);
    for (const i of [0, 1, 2, 0, 2, 3]) vArray.putVertex(c[i]!.x, c[i]!.y, c[i]!.z);
    vArray.copyBuffer(gl);
    vArray.drawArrays(gl, gl.TRIANGLES);
    transform.setShadingLevel(gl, 0);
    vArray.setColor(bright ? 1 : 0.5, bright ? 0.85 : 0.42, bright ? 0.25 : 0.15);
    drawArrow(gl, vArray, p, p.add(arrow.scale(1.2)));
  }

  return demo.start({
    init(gl) {
      const program = initShaders(gl, ...header.shaders.phong);
      vArray = new VertexArray(gl, program, 2048);
      transform = new Transform(gl, program);
    },
    reshape(gl, width, height) {
      transform.setP(gl, observerProjection({ width, height }));
    },
    display(gl) {
      gl.clearColor(0.05, 0.05, 0.08, 1);
      gl.enable(gl.DEPTH_TEST);
      gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
      labels.clear();
      transform.setV(gl, observerView(30, 25, 11));
      transform.resetM(gl);
      transform.setLightPosition(gl, 4, 8, 6);
      drawWorld(gl, vArray, transform, labels, 2);

      const p = new Vec3(P.x, P.y, P.z), normal = new Vec3(n.x, n.y, n.z);
      const moved = T().transform(P), n2 = T().transform(nUsed());
      const p2 = new Vec3(moved.x, moved.y, moved.z);
      zeichneFlaeche(gl, p, normal, normal, false);                                  // before
      // After: the surface moved with the point; the normal arrow is what T makes of (n, w).
      zeichneFlaeche(gl, p2, normal, new Vec3(n2.x, n2.y, n2.z).normalize(), true);
      vArray.setColor(0.85, 0.85, 0.85);
      drawPoint(gl, vArray, p, 0.06);
      drawPoint(gl, vArray, p2, 0.06);
      if (p2.distance(p) > 0.2) drawArrow(gl, vArray, p, p2, { headLength: 0.25, shaftRadius: 0 });   // the translation
      labels.put(gl, transform, 'P', p, { color: new Vec3(0.85, 0.85, 0.85) });
      labels.put(gl, transform, "P'", p2, { color: new Vec3(0.85, 0.85, 0.85) });
      labels.put(gl, transform, 'n', p.add(normal.scale(1.3)), { color: new Vec3(0.8, 0.6, 0.3) });
      labels.put(gl, transform, "n'", p2.add(new Vec3(n2.x, n2.y, n2.z).normalize().scale(1.3)), { color: new Vec3(1, 0.85, 0.25) });
    },
  });
}
