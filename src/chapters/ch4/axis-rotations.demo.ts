// Rotations about the coordinate axes (4.2, example 2): R1, R2, R3 with the right-hand rule.
// The rotated basis vectors are the columns of the matrix; an arc around the axis shows the
// sense of a positive angle.
import { Mat3, Vec3 } from '../../math';
import {
  Demo, type Dispose, drawArrow, drawVertices, figureHeader, fitOrtho, formatNumber, initShaders, MAP_COLORS, orbitSliders, PHONG_SHADERS, shade, thinArrow, Transform, VertexArray,
} from '../../gl';
import { circlePoints } from './draw';

const AXES = { x1: 'x₁-Achse (R₁)', x2: 'x₂-Achse (R₂)', x3: 'x₃-Achse (R₃)' } as const;
type Axis = keyof typeof AXES;
const UNIT: Record<Axis, Vec3> = { x1: new Vec3(1, 0, 0), x2: new Vec3(0, 1, 0), x3: new Vec3(0, 0, 1) };

export const header = figureHeader({ aspect: 4 / 3, shaders: { phong: PHONG_SHADERS } });

export function mount(figure: HTMLElement): Dispose {
  const demo = new Demo(figure, header);
  const axis = demo.radio<Axis>({ label: 'Drehachse', options: AXES, value: 'x2' });
  const phi = demo.slider({ label: 'Drehwinkel φ', min: -180, max: 180, value: 50, unit: '°' });
  const { azimuth, elevation } = orbitSliders(demo, { azimuth: 30, elevation: 20 });
  const R = () => ({ x1: Mat3.rotateX, x2: Mat3.rotateY, x3: Mat3.rotateZ })[axis.value](phi.value);
  demo.matrix({ label: 'R', size: 3, decimals: 3, value: () => R() });
  demo.describe(() => `Drehung um die ${AXES[axis.value]} um ${formatNumber(phi.value, 0)}°`);

  let vArray: VertexArray;
  let transform: Transform;
  const O = new Vec3(0, 0, 0);

  return demo.start({
    init(gl) {
      const program = initShaders(gl, ...header.shaders.phong);
      vArray = new VertexArray(gl, program, 512);
      transform = new Transform(gl, program);
    },
    reshape(gl, width, height) {
      transform.setP(gl, fitOrtho({ width, height }, 2.2, -10, 10));   // y in the canvas's proportions
    },
    display(gl) {
      gl.clearColor(0, 0, 0, 1);
      gl.enable(gl.DEPTH_TEST);
      gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
      transform.lookAt2(gl, 5, azimuth.value, elevation.value);
      const M = R();
      const colors = [MAP_COLORS.e1, MAP_COLORS.e2, MAP_COLORS.e3];
      for (let j = 0; j < 3; j++) {
        drawArrow(gl, vArray, O, [UNIT.x1, UNIT.x2, UNIT.x3][j]!.scale(1.5), thinArrow(shade(colors[j]!, 0.4), 0.12));   // e_j
        drawArrow(gl, vArray, O, M.column(j).scale(1.5), thinArrow(colors[j]!, 0.14));                                   // e_j' = column j
      }
      // Right-hand rule: thumb along the axis, fingers along the arc (positive sense).
      const a = UNIT[axis.value];
      const u = axis.value === 'x1' ? UNIT.x2 : axis.value === 'x2' ? UNIT.x3 : UNIT.x1;
      const v = a.cross(u);
      const c = a.scale(1.2);
      const arc = circlePoints(c, u.scale(0.35), v.scale(0.35), 0, 300, 60);
      drawVertices(gl, vArray, gl.LINE_STRIP, arc, MAP_COLORS.accent);
      drawArrow(gl, vArray, arc[arc.length - 9]!, arc[arc.length - 1]!, thinArrow(MAP_COLORS.accent, 0.12));
      // The angle phi in the plane of rotation, from e_u to its image.
      const sector = circlePoints(O, u.scale(0.8), v.scale(0.8), 0, phi.value, 40);
      drawVertices(gl, vArray, gl.LINE_STRIP, sector, shade(MAP_COLORS.accent, 0.7));
      drawVertices(gl, vArray, gl.LINE_STRIP, circlePoints(O, u.scale(1.5), v.scale(1.5)), MAP_COLORS.gridImage);
    },
  });
}
