// A 3 x 3 system A x = b (3.3, 3.4) as three planes: row i of A with b_i is the plane
// a_i1 x1 + a_i2 x2 + a_i3 x3 = b_i. If A is invertible they meet in the one point x = A^-1 b
// (3.8); if A is singular they do not meet in one point.
import { Mat3, Vec3 } from '../../math';
import {
  Demo, type Dispose, drawArrow, drawDot, drawOutline, drawPolygon, drawSegment, figureHeader, fitOrtho, formatNumber, formatVector, initShaders, MAP_COLORS, MatrixView, note, orbitSliders, PHONG_SHADERS, type RGB, shade, slot, thinArrow, Transform, VertexArray,
} from '../../gl';
import { planeInCube, planeLineInCube, solve } from './planes';

// The coefficient matrix of 3.3 with a right-hand side chosen so that x = (1, 2, -1).
const A0 = [[3, 2, 1], [2, 4, 1], [7, 2, 4]];
const b0 = [[6], [9], [7]];
// Third row = first + second, but b3 != b1 + b2: no common point.
const A_SINGULAR = [[1, 0, 1], [0, 1, 1], [1, 1, 2]];
const b_SINGULAR = [[1], [1], [3]];
const PLANE_COLORS: RGB[] = [[1, 0.3, 0.3], [0.3, 0.9, 0.3], [0.4, 0.6, 1]];
const H = 3;   // the planes are drawn inside the cube [-H, H]^3

export const header = figureHeader({ aspect: 4 / 3, shaders: { phong: PHONG_SHADERS } });

export function mount(figure: HTMLElement): Dispose {
  const demo = new Demo(figure, header);
  // The readouts are updated at once, not only with the next frame: they may be in view while the canvas is not.
  const changed = () => {
    showSolution();
    demo.redraw();
  };
  const editA = demo.matrixEditor({ label: 'A', value: A0, onChange: changed });
  const editb = demo.matrixEditor({ label: 'b', value: b0, onChange: changed });
  const editors = document.createElement('div');
  editors.className = 'ch-row';
  editors.append(editA.element, editb.element);
  slot(figure, 'controls').prepend(editors);
  demo.button({ label: 'singuläres Beispiel', onClick: () => { editA.value = A_SINGULAR; editb.value = b_SINGULAR; } });
  const { azimuth, elevation } = orbitSliders(demo, { azimuth: 35, elevation: 20 });

  const system = () => {
    const [r0, r1, r2] = editA.value as [number[], number[], number[]];
    const A = Mat3.fromRows(...r0, ...r1, ...r2);
    const b = new Vec3(editb.value[0]![0]!, editb.value[1]![0]!, editb.value[2]![0]!);
    return { A, b, solution: solve(A, b) };
  };
  const inverseView = new MatrixView('A⁻¹', 3);
  const verdict = note();
  slot(figure, 'readouts').append(inverseView.element, verdict);
  demo.readout({ label: 'det A', value: () => formatNumber(system().A.determinant(), 3) });
  const view = () => `gesehen unter Azimut ${formatNumber(azimuth.value, 0)}° und Elevation ${formatNumber(elevation.value, 0)}°`;
  demo.describe(() => {
    const s = system().solution;
    return s.kind === 'unique'
      ? `Drei Ebenen schneiden sich im Punkt x = ${formatVector(s.x, 2)}, ${view()}`
      : `Die Matrix A ist singulär: die drei Ebenen schneiden sich nicht in einem Punkt, ${view()}`;
  });

  function showSolution() {
    const { solution } = system();
    if (solution.kind === 'unique') {
      inverseView.set([0, 1, 2].map((i) => [0, 1, 2].map((j) => solution.inverse.get(i, j))));
      verdict.className = 'ch-note';
      verdict.textContent = `Lösung x = A⁻¹ b = ${formatVector(solution.x, 3)}`;
    } else {
      inverseView.clear('existiert nicht');
      verdict.className = 'ch-note ch-error';
      verdict.textContent = 'A ist singulär (det A = 0): es gibt keine Inverse, und die drei Ebenen schneiden sich nicht in genau einem Punkt.';
    }
  }

  demo.addReadout({ update: showSolution });

  let vArray: VertexArray;
  let transform: Transform;

  return demo.start({
    init(gl) {
      const program = initShaders(gl, ...header.shaders.phong);
      vArray = new VertexArray(gl, program, 512);
      transform = new Transform(gl, program);
    },
    reshape(gl, width, height) {
      transform.setP(gl, fitOrtho({ width, height }, 5.5, -20, 20));   // y in the canvas's proportions
    },
    display(gl) {
      const { A, b, solution } = system();
      gl.clearColor(0, 0, 0, 1);
      gl.enable(gl.DEPTH_TEST);
      gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
      transform.lookAt2(gl, 10, azimuth.value, elevation.value);
      for (const [e, color] of [[new Vec3(4, 0, 0), MAP_COLORS.e1], [new Vec3(0, 4, 0), MAP_COLORS.e2], [new Vec3(0, 0, 4), MAP_COLORS.e3]] as const) {
        drawArrow(gl, vArray, new Vec3(0, 0, 0), e, thinArrow(shade(color, 0.6)));
      }
      const rows = [0, 1, 2].map((i) => new Vec3(A.get(i, 0), A.get(i, 1), A.get(i, 2)));
      const rhs = [b.x, b.y, b.z];
      // Where two planes meet: for a regular A the three lines run through the solution.
      for (const [i, j] of [[0, 1], [1, 2], [2, 0]] as const) {
        const seg = planeLineInCube(rows[i]!, rhs[i]!, rows[j]!, rhs[j]!, H);
        if (seg) drawSegment(gl, vArray, seg[0], seg[1], MAP_COLORS.accent);
      }
      if (solution.kind === 'unique') drawDot(gl, vArray, solution.x, MAP_COLORS.point, 0.2);
      // Translucent planes last, without writing depth, so that each shows through the others.
      gl.enable(gl.BLEND);
      gl.blendFunc(gl.SRC_ALPHA, gl.ONE_MINUS_SRC_ALPHA);
      gl.depthMask(false);
      for (let i = 0; i < 3; i++) {
        const polygon = planeInCube(rows[i]!, rhs[i]!, H);
        drawPolygon(gl, vArray, polygon, PLANE_COLORS[i]!, 0.3);
        drawOutline(gl, vArray, polygon, PLANE_COLORS[i]!);
      }
      gl.depthMask(true);
    },
  });
}
