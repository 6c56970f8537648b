// The Cheops exercise (2.2.2): the pyramid whose apex angle phi the reader finds (exercises.ts);
// once solved, the figure shows the construction: A, B, S, the vectors SA and SB and phi by (2.9).
import { Vec3 } from '../../math';
import { Demo, type Dispose, exerciseSolvedEvent, figureHeader, formatNumber, formatVector, PHONG_SHADERS } from '../../gl';
import { CHEOPS, pyramid } from './cheops';
import { COLORS, Scene } from './scene';

const SCALE = 0.01;   // metres -> drawing units

export const header = figureHeader({ aspect: 4 / 3, shaders: { phong: PHONG_SHADERS } });

export function mount(figure: HTMLElement): Dispose {
  const demo = new Demo(figure, header);
  const scene = new Scene(demo, { mode: '3d', extent: 2, center: new Vec3(0, 0.6, 0), azimuth: 30, elevation: 15 });
  const { S, A, B } = pyramid(CHEOPS.h, CHEOPS.a);
  const SA = A.subtract(S), SB = B.subtract(S);

  // Solved in the exercise above the figure (exercises.ts): the figure shows the construction.
  let solved = figure.dataset.exerciseSolved === 'true';
  const onSolved = (): void => {
    solved = true;
    demo.redraw();
  };
  figure.addEventListener(exerciseSolvedEvent, onSolved);

  const hidden = 'erscheint nach der richtigen Antwort';
  demo.readout({ label: 'S, A, B (m)', value: () => (solved ? `${formatVector(S, 0)}, ${formatVector(A, 0)}, ${formatVector(B, 0)}` : hidden) });
  demo.readout({ label: 'SA, SB', value: () => (solved ? `${formatVector(SA, 0)}, ${formatVector(SB, 0)}` : hidden) });
  demo.readout({
    label: 'φ = arccos(SA·SB / (|SA| |SB|))',
    value: () => (solved ? `arccos(${formatNumber(SA.dot(SB), 0)} / ${formatNumber(SA.length() * SB.length(), 0)}) = ${formatNumber(SA.angle(SB), 2)}°` : hidden),
  });
  demo.describe(() => (solved
    ? `Cheops-Pyramide mit Spitze S, Ecken A und B, Vektoren SA und SB und dem Winkel φ = ${formatNumber(SA.angle(SB), 1)}°`
    : `Cheops-Pyramide, Höhe ${CHEOPS.h} m, Kantenlänge ${CHEOPS.a} m; der Winkel an der Spitze ist gesucht`));

  const stop = demo.start({
    init(gl) {
      scene.init(gl, header.shaders.phong);
    },
    display(gl, frame) {
      scene.begin(gl, frame.width, frame.height);
      const s = (v: Vec3) => v.scale(SCALE);
      const half = (CHEOPS.a / 2) * SCALE, top = s(S);
      const base = [new Vec3(half, 0, half), new Vec3(half, 0, -half), new Vec3(-half, 0, -half), new Vec3(-half, 0, half)];
      // The four side faces, lit (normals outwards by the order of the corners).
      const { vArray, transform } = scene;
      transform.setLightPosition(gl, 3, 4, 5);
      transform.setShadingLevel(gl, 1);
      for (let i = 0; i < 4; i++) {
        const p = base[i]!, q = base[(i + 1) % 4]!;
        const n = q.subtract(p).cross(top.subtract(p));
        vArray.rewindBuffer(gl);
        vArray.setColor(0.85, 0.72, 0.45, solved ? 0.55 : 1);
        vArray.setNormal(n.x, n.y, n.z);
        for (const v of [p, q, top]) vArray.putVertex(v.x, v.y, v.z);
        vArray.copyBuffer(gl);
        if (solved) gl.depthMask(false);
        vArray.drawArrays(gl, gl.TRIANGLES);
        gl.depthMask(true);
      }
      transform.setShadingLevel(gl, 0);
      scene.polyBand(gl, [...base, base[0]!], [0.6, 0.5, 0.3], 1.5);
      if (!solved) {
        scene.dashed(gl, Vec3.ZERO, top, COLORS.white);
        scene.label(gl, top.scale(0.5), 'h = 146 m');
        scene.label(gl, base[3]!.add(base[0]!).scale(0.5), 'a = 230 m');
        return;
      }
      scene.arrow(gl, top, s(A), COLORS.a, 4);
      scene.arrow(gl, top, s(B), COLORS.b, 4);
      scene.arc(gl, top, SA, SB, 0.45, COLORS.c, { fill: [...COLORS.c, 0.35] });
      scene.dashed(gl, Vec3.ZERO, top, COLORS.grey);
      scene.label(gl, top, 'S');
      scene.label(gl, s(A), 'A', COLORS.a);
      scene.label(gl, s(B), 'B', COLORS.b);
      scene.label(gl, top.add(SA.normalize().add(SB.normalize()).normalize().scale(0.6)), `φ = ${formatNumber(SA.angle(SB), 1)}°`, COLORS.c);
    },
  });
  return () => {
    figure.removeEventListener(exerciseSolvedEvent, onSolved);
    stop();
  };
}
