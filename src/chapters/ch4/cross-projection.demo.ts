// Two linear maps with a fixed unit vector a (4.2, examples 3 and 4): the cross product
// x -> a x x with its antisymmetric matrix (4.6), and the orthogonal projection onto the
// direction a, x -> (x · a) a, with the matrix a aᵀ. Each image is computed both ways.
import { crossProductMatrix, projectionMatrix, Vec3 } from '../../math';
import {
  Demo, type Dispose, drawArrow, figureHeader, formatVector, initShaders, MAP_COLORS, orbitSliders, PHONG_SHADERS, thinArrow, Transform, VertexArray,
} from '../../gl';
import { drawDashed } from './draw';
import { beginScene, direction } from './scene';

export const header = figureHeader({ aspect: 4 / 3, shaders: { phong: PHONG_SHADERS } });

export function mount(figure: HTMLElement): Dispose {
  const demo = new Demo(figure, header);
  const map = demo.radio({ label: 'Abbildung', options: { kreuz: 'Vektorprodukt a × x', projektion: 'Projektion (x · a) a' }, value: 'kreuz' });
  const aAz = demo.slider({ label: 'a: Azimut', min: -180, max: 180, value: 60, unit: '°' });
  const aEl = demo.slider({ label: 'a: Elevation', min: -90, max: 90, value: 30, unit: '°' });
  const x1 = demo.slider({ label: 'x₁', min: -2, max: 2, step: 0.1, value: 1.5 });
  const x2 = demo.slider({ label: 'x₂', min: -2, max: 2, step: 0.1, value: 0.3 });
  const x3 = demo.slider({ label: 'x₃', min: -2, max: 2, step: 0.1, value: -0.5 });
  const view = orbitSliders(demo, { azimuth: 25, elevation: 20 });
  const a = () => direction(aAz.value, aEl.value);
  const x = () => new Vec3(x1.value, x2.value, x3.value);
  const matrix = () => (map.value === 'kreuz' ? crossProductMatrix(a()) : projectionMatrix(a()));   // (4.6) / a aᵀ
  const byFormula = () => (map.value === 'kreuz' ? a().cross(x()) : a().scale(x().dot(a())));
  const f = (v: Vec3) => formatVector(v, 3);
  demo.matrix({ label: 'A', size: 3, decimals: 3, value: matrix });
  demo.readout({ label: 'a', value: () => f(a()) });
  demo.readout({ label: 'mit der Matrix: A · x', value: () => f(matrix().transform(x())) });
  demo.readout({ label: 'mit der Formel', value: () => `${map.value === 'kreuz' ? 'a × x' : '(x · a) a'} = ${f(byFormula())}` });
  demo.describe(() => `${map.value === 'kreuz' ? 'Vektorprodukt' : 'Projektion'}: Bild von x ist ${f(byFormula())}`);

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
      beginScene(gl, transform, vArray, view, 2.6, frame.width, frame.height);
      const y = matrix().transform(x());
      drawDashed(gl, vArray, a().scale(-2.4), a().scale(2.4), MAP_COLORS.gridImage);   // the line through a
      drawArrow(gl, vArray, O, a(), thinArrow(MAP_COLORS.accent));
      drawArrow(gl, vArray, O, x(), thinArrow(MAP_COLORS.point));
      drawArrow(gl, vArray, O, y, thinArrow(MAP_COLORS.violet));
      if (map.value === 'projektion') drawDashed(gl, vArray, x(), y, MAP_COLORS.violet, 0.08);   // x - y is perpendicular to a
    },
  });
}
