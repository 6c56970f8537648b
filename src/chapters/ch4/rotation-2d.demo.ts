// The rotation of the plane by phi about the origin (4.2, example 1): R(phi) of (4.5), whose
// columns are the rotated basis vectors e1' = (cos phi, sin phi), e2' = (-sin phi, cos phi).
import { Mat3, Vec3 } from '../../math';
import {
  Demo, type Dispose, drawArrow, drawVertices, figureHeader, formatNumber, initShaders, LETTER_F, LETTER_F_TRIANGLES, MAP_COLORS, mappedGridLines, MatrixView, PHONG_SHADERS, planeView, shade, slot, thinArrow, Transform, VertexArray,
} from '../../gl';
import { block2, circlePoints } from './draw';

export const header = figureHeader({ aspect: 4 / 3, shaders: { phong: PHONG_SHADERS } });

export function mount(figure: HTMLElement): Dispose {
  const demo = new Demo(figure, header);
  const phi = demo.slider({ label: 'Drehwinkel φ', min: -180, max: 180, value: 30, unit: '°', keys: ['ArrowLeft', 'ArrowRight'] });
  const R = () => Mat3.rotateZ(phi.value);   // (4.5) as the upper left block
  const view = new MatrixView('R(φ)', 4, () => block2(R()));
  slot(figure, 'readouts').prepend(view.element);
  demo.addReadout(view);
  const pt = (v: Vec3) => `(${formatNumber(v.x, 4)}; ${formatNumber(v.y, 4)})`;
  demo.readout({ label: "e₁' = 1. Spalte", value: () => pt(R().column(0)) });
  demo.readout({ label: "e₂' = 2. Spalte", value: () => pt(R().column(1)) });
  demo.describe(() => `Drehung der Ebene um ${formatNumber(phi.value, 0)}°, gegen den Uhrzeigersinn für positive Winkel`);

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
      const M = R();
      const v = planeView(frame.width, frame.height, 1.8);
      transform.ortho(gl, v.left, v.right, v.bottom, v.top, -1, 1);
      gl.clearColor(0, 0, 0, 1);
      gl.clear(gl.COLOR_BUFFER_BIT);
      gl.enable(gl.BLEND);
      gl.blendFunc(gl.SRC_ALPHA, gl.ONE_MINUS_SRC_ALPHA);
      drawVertices(gl, vArray, gl.LINES, mappedGridLines(Mat3.identity(), 3), MAP_COLORS.grid);
      drawVertices(gl, vArray, gl.LINE_STRIP, circlePoints(O, new Vec3(1, 0, 0), new Vec3(0, 1, 0)), MAP_COLORS.gridImage);   // the unit circle
      drawVertices(gl, vArray, gl.LINE_LOOP, LETTER_F, MAP_COLORS.original);
      drawVertices(gl, vArray, gl.TRIANGLES, LETTER_F_TRIANGLES.map((p) => M.transform(p)), MAP_COLORS.image, 0.55);
      drawArrow(gl, vArray, O, new Vec3(1, 0, 0), thinArrow(shade(MAP_COLORS.e1, 0.45), 0.1));
      drawArrow(gl, vArray, O, new Vec3(0, 1, 0), thinArrow(shade(MAP_COLORS.e2, 0.45), 0.1));
      // The angle phi as an arc of radius 0.35 from e1 to e1'.
      const arc = circlePoints(O, new Vec3(0.35, 0, 0), new Vec3(0, 0.35, 0), 0, phi.value, 40);
      drawVertices(gl, vArray, gl.LINE_STRIP, arc, MAP_COLORS.accent);
      if (Math.abs(phi.value) > 15) {
        // Arrow head on the arc: from 12° before its end to its end.
        const back = circlePoints(O, new Vec3(0.35, 0, 0), new Vec3(0, 0.35, 0), phi.value - Math.sign(phi.value) * 12, phi.value, 1);
        drawArrow(gl, vArray, back[0]!, back[1]!, thinArrow(MAP_COLORS.accent, 0.07));
      }
      drawArrow(gl, vArray, O, M.column(0), thinArrow(MAP_COLORS.e1, 0.1));
      drawArrow(gl, vArray, O, M.column(1), thinArrow(MAP_COLORS.e2, 0.1));
    },
  });
}
