// Inverse map (4.4): y = A x (4.8) is undone by x = A^-1 y. For a rotation the inverse is the
// rotation by -phi and equals the transpose, R^-1 = Rᵀ (4.13); a scaling by 0 has no inverse.
import { Mat3, MatrixMN, Vec3 } from '../../math';
import {
  Demo, type Dispose, drawVertices, embed2, figureHeader, formatNumber, initShaders, LETTER_F, LETTER_F_TRIANGLES, MAP_COLORS, mappedGridLines, MatrixView, note, PHONG_SHADERS, planeView, slot, Transform, VertexArray,
} from '../../gl';
import { block2, drawDashed } from './draw';
import { rotation, scaling, shear } from './maps2d';
const { equal, transpose } = MatrixMN;   // m x n matrices as rows (src/math/matrix-mn.ts)

type Kind = 'drehung' | 'streckung' | 'scherung';

export const header = figureHeader({ aspect: 4 / 3, shaders: { phong: PHONG_SHADERS } });

export function mount(figure: HTMLElement): Dispose {
  const demo = new Demo(figure, header);
  const kind = demo.radio<Kind>({ label: 'Abbildung A', options: { drehung: 'Drehung', streckung: 'Streckung in x', scherung: 'Scherung' }, value: 'drehung', onChange: () => showSliders() });
  const phi = demo.slider({ label: 'Drehwinkel φ', min: -180, max: 180, value: 40, unit: '°' });
  const k = demo.slider({ label: 'Faktor', min: -2, max: 2, step: 0.1, value: 1.5 });
  const s = demo.slider({ label: 'Scherung', min: -2, max: 2, step: 0.1, value: 0.8 });
  function showSliders() {
    phi.element.style.display = kind.value === 'drehung' ? '' : 'none';
    k.element.style.display = kind.value === 'streckung' ? '' : 'none';
    s.element.style.display = kind.value === 'scherung' ? '' : 'none';
  }
  showSliders();
  const A = () => (kind.value === 'drehung' ? rotation(phi.value) : kind.value === 'streckung' ? scaling(k.value, 1) : shear(s.value));
  const inverse = (): number[][] | null => {
    const M = embed2(A());
    return M.isInvertible() ? block2(M.inverse()) : null;
  };
  const views = { A: new MatrixView('A', 3), inv: new MatrixView('A⁻¹', 3), t: new MatrixView('Aᵀ', 3) };
  const row = document.createElement('div');
  row.className = 'ch-row';
  row.append(views.A.element, views.inv.element, views.t.element);
  const verdict = note();
  slot(figure, 'readouts').append(row, verdict);
  const parameter = () => (kind.value === 'drehung' ? `Drehung um ${formatNumber(phi.value, 0)}°` : kind.value === 'streckung' ? `Streckung mit Faktor ${formatNumber(k.value, 1)}` : `Scherung mit ${formatNumber(s.value, 1)}`);
  demo.describe(() => (inverse() ? `${parameter()}: die Umkehrabbildung bringt den Buchstaben F zurück` : `${parameter()}: keine Umkehrabbildung`));

  demo.addReadout({
    update() {
      const inv = inverse();
      views.A.set(A());
      views.t.set(transpose(A()));
      if (inv) {
        views.inv.set(inv);
        const same = equal(inv, transpose(A()));   // EPSILON, relative
        verdict.className = 'ch-note';
        verdict.textContent = kind.value === 'drehung'
          ? `A⁻¹ = R(${formatNumber(-phi.value, 0)}°) = Aᵀ: ${same ? 'stimmt, Zahl für Zahl' : 'stimmt nicht'} (4.13).`
          : `A⁻¹ ${same ? '=' : '≠'} Aᵀ: nur bei Drehungen (und Spiegelungen) ist die Inverse die Transponierte.`;
      } else {
        views.inv.clear('existiert nicht');
        verdict.className = 'ch-note ch-error';
        verdict.textContent = 'Mit Faktor 0 fällt die Ebene auf eine Gerade: A ist singulär, es gibt keine Umkehrabbildung.';
      }
    },
  });

  let vArray: VertexArray;
  let transform: Transform;
  const corner = new Vec3(0.8, 1, 0);   // the corner whose way there and back is drawn

  return demo.start({
    init(gl) {
      const program = initShaders(gl, ...header.shaders.phong);
      vArray = new VertexArray(gl, program, 512);
      transform = new Transform(gl, program);
    },
    display(gl, frame) {
      const inv = inverse();
      const v = planeView(frame.width, frame.height, 2.2);
      transform.ortho(gl, v.left, v.right, v.bottom, v.top, -1, 1);
      gl.clearColor(0, 0, 0, 1);
      gl.clear(gl.COLOR_BUFFER_BIT);
      gl.enable(gl.BLEND);
      gl.blendFunc(gl.SRC_ALPHA, gl.ONE_MINUS_SRC_ALPHA);
      const M = embed2(A());
      drawVertices(gl, vArray, gl.LINES, mappedGridLines(Mat3.identity(), 3), MAP_COLORS.grid);
      drawVertices(gl, vArray, gl.TRIANGLES, LETTER_F_TRIANGLES, MAP_COLORS.original, 0.35);
      drawVertices(gl, vArray, gl.TRIANGLES, LETTER_F_TRIANGLES.map((p) => M.transform(p)), MAP_COLORS.image, 0.6);
      drawDashed(gl, vArray, corner, M.transform(corner), MAP_COLORS.image, 0.06);
      if (inv) {
        // A^-1 applied to the image: back on the original.
        const N = embed2(inv);
        drawVertices(gl, vArray, gl.LINE_LOOP, LETTER_F.map((p) => N.transform(M.transform(p))), MAP_COLORS.accent);
      }
    },
  });
}
