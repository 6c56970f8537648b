// A linear map of the plane given by the images of the basis vectors (4.2, Satz 4.2.1): the
// columns of A are T(e1) and T(e2) (4.3). Grid, letter F and a segment AB with a division point
// X are mapped by y = A x (4.2): the origin stays, lines stay lines, X' divides A'B' as X divides AB.
import { Mat4, Vec3 } from '../../math';
import {
  Demo, type Dispose, drawArrow, drawDot, drawSegment, drawVertices, embed2, figureHeader, formatNumber, initShaders, LETTER_F, LETTER_F_TRIANGLES, MAP_COLORS, mappedGridLines, MatrixView, PHONG_SHADERS, planeView, PointerHandles, slot, thinArrow, Transform, VertexArray,
} from '../../gl';
import { block2, lerp } from './draw';

export const header = figureHeader({ aspect: 4 / 3, shaders: { phong: PHONG_SHADERS } });

export function mount(figure: HTMLElement): Dispose {
  const demo = new Demo(figure, header);
  const coord = (label: string, value: number) => demo.slider({ label, min: -3, max: 3, step: 0.05, value });
  // The example of 4.2: T(e1) = (2, 1), T(e2) = (-1, 1).
  const e1x = coord('T(e₁) x', 2), e1y = coord('T(e₁) y', 1);
  const e2x = coord('T(e₂) x', -1), e2y = coord('T(e₂) y', 1);
  const t = demo.slider({ label: 'Teilungsverhältnis t', min: 0, max: 1, step: 0.05, value: 0.35 });
  const A = () => embed2([[e1x.value, e2x.value], [e1y.value, e2y.value]]);   // columns T(e1), T(e2)
  const P = new Vec3(-2.2, -0.6, 0), Q = new Vec3(-0.6, -2.2, 0);            // the segment AB
  const view = new MatrixView('A', 2, () => block2(A()));
  slot(figure, 'readouts').prepend(view.element);
  demo.addReadout(view);
  const pt = (v: Vec3) => `(${formatNumber(v.x, 2)}; ${formatNumber(v.y, 2)})`;
  demo.readout({ label: "X' = A·X", value: () => pt(A().transform(lerp(P, Q, t.value))) });
  demo.readout({ label: "(1−t)·A' + t·B'", value: () => pt(lerp(A().transform(P), A().transform(Q), t.value)) });
  demo.readout({ label: 'det A', value: () => formatNumber(A().determinant(), 2) });
  demo.describe(() => `Lineare Abbildung mit T(e1) = ${pt(new Vec3(e1x.value, e1y.value, 0))} und T(e2) = ${pt(new Vec3(e2x.value, e2y.value, 0))}`);

  // Drag the tip of T(e1) or T(e2): a press within 0.5 of a tip grabs it, the tip follows the pointer.
  let bounds = planeView(4, 3, 3.2);
  const handles = new PointerHandles(demo, {
    view: () => ({ matrix: Mat4.ortho(bounds.left, bounds.right, bounds.bottom, bounds.top, -1, 1) }),
    radius: { units: 0.5 },
    drag: 'absolute',
  });
  for (const [sx, sy] of [[e1x, e1y], [e2x, e2y]] as const) {
    handles.add({
      get: () => new Vec3(sx.value, sy.value, 0),
      set: (p) => {
        sx.value = Math.round(p.x * 20) / 20;
        sy.value = Math.round(p.y * 20) / 20;
      },
    });
  }

  let vArray: VertexArray;
  let transform: Transform;
  const O = new Vec3(0, 0, 0);

  return demo.start({
    init(gl) {
      const program = initShaders(gl, ...header.shaders.phong);
      vArray = new VertexArray(gl, program, 512);
      transform = new Transform(gl, program);
    },
    display(gl, frame) {
      const M = A();
      bounds = planeView(frame.width, frame.height, 3.2);
      transform.ortho(gl, bounds.left, bounds.right, bounds.bottom, bounds.top, -1, 1);
      gl.clearColor(0, 0, 0, 1);
      gl.clear(gl.COLOR_BUFFER_BIT);
      gl.enable(gl.BLEND);
      gl.blendFunc(gl.SRC_ALPHA, gl.ONE_MINUS_SRC_ALPHA);
      drawVertices(gl, vArray, gl.LINES, mappedGridLines(embed2([[1, 0], [0, 1]]), 6), MAP_COLORS.grid);   // the original grid
      drawVertices(gl, vArray, gl.LINES, mappedGridLines(M, 6), MAP_COLORS.gridImage);   // its image
      drawVertices(gl, vArray, gl.LINE_LOOP, LETTER_F, MAP_COLORS.original);
      drawVertices(gl, vArray, gl.TRIANGLES, LETTER_F_TRIANGLES.map((p) => M.transform(p)), MAP_COLORS.image, 0.6);
      // The segment AB with X, and its image A'B' with X' = A X.
      drawSegment(gl, vArray, P, Q, MAP_COLORS.original);
      drawDot(gl, vArray, lerp(P, Q, t.value), MAP_COLORS.accent, 0.07);
      const P1 = M.transform(P), Q1 = M.transform(Q);
      drawSegment(gl, vArray, P1, Q1, MAP_COLORS.image);
      drawDot(gl, vArray, M.transform(lerp(P, Q, t.value)), MAP_COLORS.accent, 0.09);
      drawDot(gl, vArray, O, MAP_COLORS.point, 0.06);   // the origin stays fixed
      drawArrow(gl, vArray, O, M.transform(new Vec3(1, 0, 0)), thinArrow(MAP_COLORS.e1));
      drawArrow(gl, vArray, O, M.transform(new Vec3(0, 1, 0)), thinArrow(MAP_COLORS.e2));
    },
  });
}
