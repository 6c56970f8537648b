// Pitch, yaw and roll (5.4.2). An aeroplane with its Objekt-System: nose along -z, right wing
// along +x, fin along +y. A pilot's rotations are relative, M = M · R (about the aeroplane's own
// axes); for contrast the same inputs can be taken as absolute rotations, M = R · M, about the
// fixed axes of the Welt-System (drawn through the aeroplane's position, the origin).
import { Mat4, Vec3 } from '../../math';
import {
  beginView, Demo, type Dispose, drawAxes, drawBox, drawVertices, figureHeader, fitPerspective, formatVector, initShaders, Labels, PHONG_SHADERS, Transform, VertexArray,
} from '../../gl';
import {
  applyStep, type Axis, formatMove, formatSteps, type Mode, type Move, parseMove, parseSteps, stepLabel, stepMatrix,
} from './motions';

const STEP = 15;   // degrees per key press

export const header = figureHeader({ aspect: 16 / 10, shaders: { phong: PHONG_SHADERS } });

export function mount(figure: HTMLElement): Dispose {
  const demo = new Demo(figure, header);
  const mode = demo.radio<Mode>({
    label: 'Drehungen', value: 'relativ',
    options: { relativ: 'relativ, wie ein Pilot (M = M·R)', absolut: 'absolut, um die Welt-Achsen (M = R·M)' },
  });
  // The aeroplane's state is the turns taken so far (each absolute or relative): M is their product.
  const NAMES: Record<Axis, string> = { x: 'Nicken', y: 'Gieren', z: 'Rollen' };
  let turns: Move[] = [];
  let M = Mat4.identity();
  const take = (m: Move) => {
    turns.push(m);
    M = applyStep(M, stepMatrix(m), m.mode);
  };
  const turn = (axis: Axis, sign: 1 | -1) => take({ mode: mode.value, kind: 'rotate', axis, amount: sign * STEP });
  const last = () => {
    const m = turns.at(-1);
    return m ? `${NAMES[m.axis]}: ${m.mode === 'relativ' ? `M = M · ${stepLabel(m)}` : `M = ${stepLabel(m)} · M`}` : 'noch keine';
  };
  const controls: [string, Axis, 1 | -1, string][] = [
    ['Nicken (Nase hoch)', 'x', 1, 'w'], ['Nicken (Nase runter)', 'x', -1, 's'],
    ['Gieren links', 'y', 1, 'a'], ['Gieren rechts', 'y', -1, 'd'],
    ['Rollen links', 'z', 1, 'q'], ['Rollen rechts', 'z', -1, 'e'],
  ];
  for (const [label, axis, sign] of controls) demo.button({ label, onClick: () => turn(axis, sign) });
  demo.keys(Object.fromEntries(controls.map(([, axis, sign, key]) => [key, () => turn(axis, sign)])), 'W/S nicken, A/D gieren, Q/E rollen');
  demo.onReset(() => { turns = []; M = Mat4.identity(); });
  demo.state({
    name: 'Drehfolge',
    save: () => formatSteps(turns, formatMove),
    load: (text) => {
      const taken = parseSteps(text, (t) => (parseMove(t)?.kind === 'rotate' ? parseMove(t) : undefined));
      if (!taken) return false;
      [turns, M] = [[], Mat4.identity()];
      taken.forEach(take);
      return true;
    },
  });

  const nose = () => M.transformDirection(new Vec3(0, 0, -1));
  demo.readout({ label: 'Letzte Drehung', value: last });
  demo.matrix({ label: 'M', value: () => M });
  demo.describe(() => {
    const n = nose();
    return `Flugzeug, Nase zeigt in Richtung ${formatVector(n, 2)}; ${last()}`;
  });

  let vArray: VertexArray;
  let transform: Transform;
  const labels = new Labels(demo.overlay);

  function zeichneFlugzeug(gl: WebGL2RenderingContext) {
    transform.setShadingLevel(gl, 1);
    drawBox(gl, vArray, new Vec3(-0.25, -0.25, -2), new Vec3(0.25, 0.25, 1.6), [0.9, 0.9, 0.95]);      // fuselage
    drawBox(gl, vArray, new Vec3(-0.15, 0.25, -2), new Vec3(0.15, 0.3, -1.7), [0.3, 0.6, 1]);          // cockpit
    drawBox(gl, vArray, new Vec3(-2.4, -0.05, -0.6), new Vec3(0, 0.05, 0.4), [0.95, 0.4, 0.3]);        // left wing
    drawBox(gl, vArray, new Vec3(0, -0.05, -0.6), new Vec3(2.4, 0.05, 0.4), [0.3, 0.85, 0.4]);         // right wing (green, as at sea)
    drawBox(gl, vArray, new Vec3(-0.9, -0.03, 1.1), new Vec3(0.9, 0.03, 1.6), [0.8, 0.8, 0.85]);       // tailplane
    drawBox(gl, vArray, new Vec3(-0.04, 0.25, 1.1), new Vec3(0.04, 1.1, 1.6), [0.95, 0.75, 0.2]);      // fin
    drawAxes(gl, vArray, { length: 2.6, headLength: 0.3, shaftRadius: 0.03, names: ['x′', 'y′', 'z′'], labels, transform });
    transform.setShadingLevel(gl, 0);
  }

  return demo.start({
    init(gl) {
      const program = initShaders(gl, ...header.shaders.phong);
      vArray = new VertexArray(gl, program, 4096);
      transform = new Transform(gl, program);
    },
    reshape(gl, width, height) {
      transform.setP(gl, fitPerspective({ width, height }, 0.5, 1, 100));
    },
    display(gl, frame) {
      beginView(gl, { x: 0, y: 0, width: frame.width, height: frame.height }, [0.08, 0.09, 0.12]);
      gl.enable(gl.DEPTH_TEST);
      labels.clear();
      transform.resetM(gl);
      transform.lookAt2(gl, 12, 35, 25);
      transform.setLightPosition(gl, 4, 10, 6);
      // The fixed world axes through the aeroplane's position.
      for (const [d, c] of [[Vec3.E1, [0.6, 0.2, 0.2]], [Vec3.E2, [0.2, 0.55, 0.2]], [Vec3.E3, [0.2, 0.35, 0.7]]] as const) {
        drawVertices(gl, vArray, gl.LINES, [d.scale(-4), d.scale(4)], c);
      }
      transform.setM(gl, M);
      zeichneFlugzeug(gl);
    },
  });
}
