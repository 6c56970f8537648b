// Absolute and relative motions of a coordinate system (5.3, Satz 5.3.1). The reader moves an
// Objekt-System step by step. Absolute steps multiply its Lage-Matrix from the left, M = S·M (5.2):
// axes and distances are those of the Welt-System. Relative steps multiply from the right,
// M = M·S (5.3): axes and distances are the system's own. The same steps taken the other way are
// drawn as a ghost, so the difference is in the picture, not only in the matrices.
import { Mat4, Vec3 } from '../../math';
import {
  beginView, Demo, type Dispose, drawAxes, drawBox, drawGrid, drawVertices, figureHeader, fitPerspective, formatVector, initShaders, Labels, orbitSliders, PHONG_SHADERS, prefersReducedMotion, testMode, Transform, VertexArray,
} from '../../gl';
import { type Axis, compose, formatStep, formatSteps, type Mode, parseStep, parseSteps, productLabel, type Step, stepLabel, stepMatrix } from './motions';

const STEP_SECONDS = 0.7;   // duration of one animated step

export const header = figureHeader({ aspect: 16 / 10, shaders: { phong: PHONG_SHADERS } });

export function mount(figure: HTMLElement): Dispose {
  // Played on the host's clock: ▶ plays the steps (again from the first once all are played), ‖ holds
  // them; off-screen they stand still.
  const demo = new Demo(figure, header, { animated: true, autoplay: false });
  const mode = demo.radio<Mode>({
    label: 'Schritte ausführen', value: 'absolut',
    options: { absolut: 'absolut (M = R·M, Linksmultiplikation)', relativ: 'relativ (M = M·R, Rechtsmultiplikation)' },
  });
  const angle = demo.slider({ label: 'Drehwinkel', min: -180, max: 180, step: 15, value: 90, unit: '°' });
  const dist = demo.slider({ label: 'Strecke', min: -3, max: 3, step: 0.5, value: 2 });
  const { azimuth, elevation } = orbitSliders(demo, { azimuth: 35, elevation: 25, elevationRange: [-10, 90], labels: ['Azimut (Ansicht)', 'Elevation (Ansicht)'] });

  const initial: Step[] = [
    { kind: 'rotate', axis: 'z', amount: 90 },
    { kind: 'translate', axis: 'x', amount: 2 },
  ];
  let steps: Step[] = [...initial];
  // The steps played one after the other: step `index` has run for `elapsed` seconds of play.
  let anim: { index: number; elapsed: number } | null = null;

  /** Plays the steps from `index` on; in test mode and for a reader who asked for reduced motion they are taken at once. */
  const animate = (index: number) => {
    anim = testMode || prefersReducedMotion() || index >= steps.length ? null : { index, elapsed: 0 };
    demo.playing = anim !== null;
  };
  const stop = () => {
    anim = null;
    demo.playing = false;
  };
  const add = (kind: Step['kind'], axis: Axis) => {
    steps.push({ kind, axis, amount: kind === 'rotate' ? angle.value : dist.value });
    animate(steps.length - 1);
  };
  for (const axis of ['x', 'y', 'z'] as const) demo.button({ label: `Drehung um ${axis}`, onClick: () => add('rotate', axis) });
  for (const axis of ['x', 'y', 'z'] as const) demo.button({ label: `Translation in ${axis}`, onClick: () => add('translate', axis) });
  demo.button({ label: '↶ Rückgängig', onClick: () => { steps.pop(); stop(); } });
  demo.button({ label: 'Alle Schritte löschen', onClick: () => { steps = []; stop(); } });
  demo.onReset(() => { steps = [...initial]; stop(); });
  demo.state({
    name: 'Schritte',
    save: () => formatSteps(steps, formatStep),
    load: (text) => {
      const taken = parseSteps(text, parseStep);
      if (taken) {
        steps = taken;
        stop();
      }
      return taken !== undefined;
    },
  });

  const other = (): Mode => (mode.value === 'absolut' ? 'relativ' : 'absolut');
  let partial: { index: number; t: number } | undefined;
  const M = () => compose(steps, mode.value, partial);
  const ghost = () => compose(steps, other(), partial);
  const point = (p: Vec3) => formatVector(p, 2);

  demo.readout({ label: 'Schritte', value: () => (steps.length ? steps.map((s, i) => `${i + 1}. ${stepLabel(s)}`).join('   ') : 'keine') });
  demo.readout({ label: 'Lage-Matrix (hell gezeichnet)', value: () => productLabel(steps, mode.value) });
  demo.matrix({ label: 'M', value: M });
  demo.readout({ label: 'Dieselben Schritte andersherum (Geist)', value: () => productLabel(steps, other()) });
  demo.matrix({ label: 'M (Geist)', value: ghost });
  demo.readout({ label: 'Ursprung von S′ hell / Geist', value: () => `${point(M().transform(Vec3.ZERO))} / ${point(ghost().transform(Vec3.ZERO))}` });
  demo.describe(() => `${steps.length} Schritte ${mode.value}: ${productLabel(steps, mode.value)}; Ursprung des Objekt-Systems bei ${point(M().transform(Vec3.ZERO))}, `
    + `andersherum bei ${point(ghost().transform(Vec3.ZERO))}`);

  let vArray: VertexArray;
  let transform: Transform;
  const labels = new Labels(demo.overlay);

  // The body of the Objekt-System: a flat block along its x-axis and a post along its y-axis,
  // so that every rotation of the system shows.
  function zeichneObjekt(gl: WebGL2RenderingContext, names: boolean) {
    transform.setShadingLevel(gl, 1);
    drawAxes(gl, vArray, { length: 1.5, ...(names ? { names: ['x′', 'y′', 'z′'], labels, transform } : {}) });
    drawBox(gl, vArray, new Vec3(0, 0, 0), new Vec3(1.2, 0.25, 0.5), [0.95, 0.6, 0.2]);
    drawBox(gl, vArray, new Vec3(0, 0.25, 0), new Vec3(0.25, 0.9, 0.5), [0.85, 0.85, 0.9]);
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
      partial = undefined;
      if (demo.playing && !anim) animate(0);     // ▶ with nothing left to play: from the first step
      if (anim) {
        anim.elapsed += frame.dt;
        while (anim && anim.elapsed >= STEP_SECONDS) {
          anim = anim.index < steps.length - 1 ? { index: anim.index + 1, elapsed: anim.elapsed - STEP_SECONDS } : null;
        }
        if (anim) partial = { index: anim.index, t: anim.elapsed / STEP_SECONDS };
        else demo.playing = false;
      }
      beginView(gl, { x: 0, y: 0, width: frame.width, height: frame.height }, [0.08, 0.09, 0.12]);
      gl.enable(gl.DEPTH_TEST);
      labels.clear();
      transform.resetM(gl);
      transform.setV(gl, Mat4.lookAt2(12, azimuth.value, elevation.value).postMultiply(Mat4.translate(0, -1.2, 0)));   // looking at (0, 1.2, 0)
      transform.setLightPosition(gl, 6, 10, 8);
      vArray.setColor(0.25, 0.27, 0.32);
      drawGrid(gl, vArray, 'xz', 5, 1);
      transform.setShadingLevel(gl, 1);
      drawAxes(gl, vArray, { length: 3.5, headLength: 0.3, headRadius: 0.1, shaftRadius: 0.025, names: ['x', 'y', 'z'], labels, transform });   // the Welt-System
      transform.setShadingLevel(gl, 0);
      labels.put(gl, transform, 'O', Vec3.ZERO);

      // The axis of the step being taken (or of the last one): through O for an absolute step,
      // through the origin of S' along its own axis for a relative one.
      const k = partial ? partial.index : steps.length - 1;
      const last = steps[k];
      if (last?.kind === 'rotate') {
        const before = compose(steps, mode.value, { index: k, t: 0 });
        const dir = stepMatrix({ kind: 'translate', axis: last.axis, amount: 1 }).transform(Vec3.ZERO);
        const axisMatrix = mode.value === 'absolut' ? transform.getM() : before;
        // Often on a grid line (the z-axis through O): a hair nearer in depth, so that the axis
        // and not the grid wins in every engine, while what stands in front still hides it.
        gl.depthRange(0, 0.9999);
        drawVertices(gl, vArray, gl.LINES, [axisMatrix.transform(dir.scale(-6)), axisMatrix.transform(dir.scale(6))], [1, 0.9, 0.2]);
        gl.depthRange(0, 1);
      }

      transform.setM(gl, M());
      zeichneObjekt(gl, true);
      labels.put(gl, transform, 'S′', Vec3.ZERO, { color: new Vec3(1, 0.75, 0.4) });

      // The ghost: the same steps the other way, blended over the picture.
      gl.enable(gl.BLEND);
      gl.blendColor(0, 0, 0, 0.4);
      gl.blendFunc(gl.CONSTANT_ALPHA, gl.ONE_MINUS_CONSTANT_ALPHA);
      gl.depthMask(false);
      transform.setM(gl, ghost());
      zeichneObjekt(gl, false);
      labels.put(gl, transform, 'Geist', Vec3.ZERO, { color: new Vec3(0.6, 0.6, 0.6) });
      gl.depthMask(true);
      gl.disable(gl.BLEND);
    },
  });
}
