// The telescope (5.4.3, example 2): a camera on a stand, turnable about two axes. Raising it is a
// relative rotation about its own x'-axis, V = R1(δ)⁻¹ · V. Panning is an absolute rotation about
// the vertical through the stand, built as translate – rotate – translate back,
// D = T(q) · R2(δ) · T(-q), and applied from the right, V = V · D⁻¹. For contrast the pan about
// the y-axis through O, V = V · R2(δ)⁻¹, carries the telescope away from its stand.
import { Mat4, Vec3 } from '../../math';
import {
  beginView, Demo, type Dispose, drawBox, drawCameraGlyph, figureHeader, fitPerspective, initShaders, Labels, PHONG_SHADERS, sideBySide, Transform, VertexArray, viewTitle,
} from '../../gl';
import { formatSteps, parseSteps } from './motions';
import { drawTown } from './scene';

const Q = new Vec3(4, 1.5, 4);                // the telescope's pivot on top of the stand
const START = Mat4.translate(Q.negate());     // looking along -z, axes parallel to the world's

type Turn = { kind: 'heben' | 'schwenken' | 'um-o'; deg: number };

/** A turn from a link: `heben10`, `schwenken-15`, `um-o15`. */
function parseTurn(text: string): Turn | undefined {
  const m = /^(heben|schwenken|um-o)(-?\d+(?:\.\d+)?)$/.exec(text);
  return m && Math.abs(Number(m[2])) <= 360 ? { kind: m[1] as Turn['kind'], deg: Number(m[2]) } : undefined;
}

export const header = figureHeader({ aspect: 2, shaders: { phong: PHONG_SHADERS } });

export function mount(figure: HTMLElement): Dispose {
  const demo = new Demo(figure, header);
  // The telescope's state is the turns taken so far, in the link e.g. `heben10_schwenken-15_um-o15`.
  let turns: Turn[] = [];
  let V = START;
  const take = (t: Turn) => {
    turns.push(t);
    if (t.kind === 'heben') {
      V = Mat4.rotateX(t.deg).inverse().postMultiply(V);            // relative: V = R1(δ)⁻¹ · V
    } else if (t.kind === 'schwenken') {
      const D = Mat4.translate(Q).postMultiply(Mat4.rotateY(t.deg)).postMultiply(Mat4.translate(Q.negate()));
      V = V.postMultiply(D.inverse());                               // absolute: V = V · D⁻¹
    } else {
      V = V.postMultiply(Mat4.rotateY(t.deg).inverse());             // about the y-axis through O
    }
  };
  const last = () => {
    const t = turns.at(-1);
    if (!t) return 'noch keiner';
    if (t.kind === 'heben') return `Anheben: V = R₁(${t.deg}°)⁻¹ · V`;
    if (t.kind === 'schwenken') return `Schwenken: D = T(q)·R₂(${t.deg}°)·T(−q), V = V · D⁻¹`;
    return `Schwenken um O: V = V · R₂(${t.deg}°)⁻¹`;
  };
  const raise = (deg: number) => take({ kind: 'heben', deg });
  const pan = (deg: number) => take({ kind: 'schwenken', deg });
  const panAboutO = (deg: number) => take({ kind: 'um-o', deg });
  demo.button({ label: 'Anheben +10°', onClick: () => raise(10) });
  demo.button({ label: 'Senken −10°', onClick: () => raise(-10) });
  demo.button({ label: 'Schwenken links +15°', onClick: () => pan(15) });
  demo.button({ label: 'Schwenken rechts −15°', onClick: () => pan(-15) });
  demo.button({ label: 'Schwenken um O +15°', onClick: () => panAboutO(15) });
  demo.onReset(() => { turns = []; V = START; });
  demo.state({
    name: 'Drehfolge',
    save: () => formatSteps(turns, (t) => `${t.kind}${t.deg}`),
    load: (text) => {
      const taken = parseSteps(text, parseTurn);
      if (!taken) return false;
      [turns, V] = [[], START];
      taken.forEach(take);
      return true;
    },
  });
  demo.keys({ ArrowUp: () => raise(10), ArrowDown: () => raise(-10), ArrowLeft: () => pan(15), ArrowRight: () => pan(-15) },
    '↑/↓: anheben/senken, ←/→: schwenken');

  const pivot = () => V.inverse().transform(Vec3.ZERO);
  demo.readout({ label: 'Letzter Schritt', value: last });
  demo.readout({ label: 'Fernrohr auf dem Stativ', value: () => (pivot().equals(Q) ? 'ja' : 'nein – es hat das Stativ verlassen') });
  demo.matrix({ label: 'V', value: () => V });
  demo.describe(() => `Fernrohr ${pivot().equals(Q) ? 'auf seinem Stativ' : 'neben seinem Stativ'}; ${last()}`);

  let vArray: VertexArray;
  let transform: Transform;
  const labels = new Labels(demo.overlay);

  function zeichneFernrohr(gl: WebGL2RenderingContext) {
    transform.setShadingLevel(gl, 1);
    drawBox(gl, vArray, new Vec3(Q.x - 0.08, 0, Q.z - 0.08), new Vec3(Q.x + 0.08, Q.y - 0.1, Q.z + 0.08), [0.6, 0.6, 0.6]);   // stand
    transform.pushM();
    transform.multM(gl, V.inverse());   // the tube, in the Kamera-System
    drawBox(gl, vArray, new Vec3(-0.12, -0.12, -1.4), new Vec3(0.12, 0.12, 0.4), [0.9, 0.9, 0.95]);
    transform.popM(gl);
    transform.setShadingLevel(gl, 0);
  }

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
        transform.setV(gl, view === 'outside' ? Mat4.lookAt2(20, 40, 30) : V);
        transform.setLightPosition(gl, 4, 10, 6);
        drawTown(gl, vArray, transform, view === 'outside' ? labels : undefined);
        if (view === 'outside') {
          zeichneFernrohr(gl);
          drawCameraGlyph(gl, vArray, transform, V.inverse(), { labels: labels });
          labels.put(gl, transform, 'Stativ', new Vec3(Q.x, 0, Q.z));
        }
        viewTitle(gl, labels, transform, view === 'outside' ? 'von aussen' : 'Blick durch das Fernrohr');
      }
    },
  });
}
