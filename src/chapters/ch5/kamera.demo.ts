// Camera motions (5.4.3). The demo keeps only the View-Matrix V and changes it as the table
// says: a relative motion S multiplies from the left, V = S⁻¹ · V; an absolute one from the
// right, V = V · S⁻¹. The Lage-Matrix of the camera is M = V⁻¹. Left: the camera in the town,
// right: its picture.
import { Mat4 } from '../../math';
import {
  beginView, Demo, type Dispose, drawCameraGlyph, figureHeader, fitPerspective, formatVector, initShaders, Labels, PHONG_SHADERS, sideBySide, Transform, VertexArray, viewTitle,
} from '../../gl';
import {
  applyCameraStep, type Axis, formatMove, formatSteps, type Mode, type Move, parseMove, parseSteps, type Step, stepLabel, stepMatrix,
} from './motions';
import { drawTown } from './scene';

const START = Mat4.lookAt2(9, 20, 15);   // the camera's initial position

export const header = figureHeader({ aspect: 2, shaders: { phong: PHONG_SHADERS } });

export function mount(figure: HTMLElement): Dispose {
  const demo = new Demo(figure, header);
  const mode = demo.radio<Mode>({
    label: 'Bewegung', value: 'relativ',
    options: { relativ: 'relativ zur Kamera (V = S⁻¹·V)', absolut: 'absolut im Welt-System (V = V·S⁻¹)' },
  });
  const axis = demo.radio<Axis>({ label: 'Achse', options: { x: 'x', y: 'y', z: 'z' }, value: 'y' });
  // The camera's state is the moves taken so far: V is their product from START (5.4.3).
  let moves: Move[] = [];
  let V = START;
  const take = (m: Move) => {
    moves.push(m);
    V = applyCameraStep(V, stepMatrix(m), m.mode);
  };
  const move = (kind: Step['kind'], amount: number) => take({ mode: mode.value, kind, axis: axis.value, amount });
  const last = (): Move | undefined => moves.at(-1);
  demo.button({ label: 'Drehen +10°', onClick: () => move('rotate', 10) });
  demo.button({ label: 'Drehen −10°', onClick: () => move('rotate', -10) });
  demo.button({ label: 'Verschieben +1', onClick: () => move('translate', 1) });
  demo.button({ label: 'Verschieben −1', onClick: () => move('translate', -1) });
  demo.onReset(() => { moves = []; V = START; });
  demo.state({
    name: 'Bewegungen',
    save: () => formatSteps(moves, formatMove),
    load: (text) => {
      const taken = parseSteps(text, parseMove);
      if (!taken) return false;
      [moves, V] = [[], START];
      taken.forEach(take);
      return true;
    },
  });
  demo.keys({
    ArrowLeft: () => move('rotate', 10), ArrowRight: () => move('rotate', -10),
    ArrowUp: () => move('translate', -1), ArrowDown: () => move('translate', 1),
  }, '←/→: drehen, ↑/↓: verschieben (um die gewählte Achse)');

  demo.readout({
    label: 'Letzter Schritt',
    value: () => {
      const m = last();
      return m ? `S = ${stepLabel(m)}, ${m.mode === 'relativ' ? 'V = S⁻¹ · V' : 'V = V · S⁻¹'}` : 'noch keiner';
    },
  });
  demo.matrix({ label: 'V', value: () => V });
  demo.matrix({ label: 'M = V⁻¹', value: () => V.inverse() });
  demo.describe(() => {
    const eye = V.inverse().column(3);
    const m = last();
    return `Kamera bei ${formatVector([eye.x, eye.y, eye.z], 1)}${m ? `, zuletzt ${stepLabel(m)} ${m.mode}` : ''}`;
  });

  let vArray: VertexArray;
  let transform: Transform;
  const labels = new Labels(demo.overlay);

  return demo.start({
    init(gl) {
      const program = initShaders(gl, ...header.shaders.phong);
      vArray = new VertexArray(gl, program, 4096);
      transform = new Transform(gl, program);
    },
    display(gl, frame) {
      const [outside, camera] = sideBySide(frame.width, frame.height);
      gl.enable(gl.DEPTH_TEST);
      labels.clear();
      for (const [view, rect] of [['outside', outside], ['camera', camera]] as const) {
        beginView(gl, rect, [0.08, 0.09, 0.12]);
        transform.resetM(gl);
        transform.setP(gl, fitPerspective(rect, 0.3, 0.5, 60));
        transform.setV(gl, view === 'outside' ? Mat4.lookAt2(22, -40, 35) : V);
        transform.setLightPosition(gl, 4, 10, 6);
        drawTown(gl, vArray, transform, view === 'outside' ? labels : undefined);
        if (view === 'outside') drawCameraGlyph(gl, vArray, transform, V.inverse(), { labels: labels });
        viewTitle(gl, labels, transform, view === 'outside' ? 'von aussen' : 'Bild der Kamera');
      }
    },
  });
}
