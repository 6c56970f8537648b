// An Ortsbasis S' = (A, e1', e2', e3') and its Lage-Matrix M (5.1), and the transformation
// equations x = M · x', x' = M⁻¹ · x (5.1) for a point P. The rotation R of S' is built from a
// rotation about x and one about the absolute y-axis: R = R2(ψ) · R1(χ); then M = T(A) · R.
import { Mat4, Vec3, Vec4 } from '../../math';
import {
  beginView, Demo, type Dispose, drawAxes, drawPoint, drawVertices, figureHeader, fitPerspective, formatVector, initShaders, Labels, PHONG_SHADERS, Transform, VertexArray,
} from '../../gl';

export const header = figureHeader({ aspect: 16 / 10, shaders: { phong: PHONG_SHADERS } });

export function mount(figure: HTMLElement): Dispose {
  const demo = new Demo(figure, header);
  const a1 = demo.slider({ label: 'A: a₁', min: -3, max: 3, step: 0.1, value: 2 });
  const a2 = demo.slider({ label: 'A: a₂', min: -3, max: 3, step: 0.1, value: 0.5 });
  const a3 = demo.slider({ label: 'A: a₃', min: -3, max: 3, step: 0.1, value: -1 });
  const psi = demo.slider({ label: 'R: Drehung ψ um y', min: -180, max: 180, value: 40, unit: '°' });
  const chi = demo.slider({ label: 'R: Drehung χ um x', min: -90, max: 90, value: 20, unit: '°' });
  const px = demo.slider({ label: 'P: x', min: -4, max: 4, step: 0.1, value: 1 });
  const py = demo.slider({ label: 'P: y', min: -4, max: 4, step: 0.1, value: 2 });
  const pz = demo.slider({ label: 'P: z', min: -4, max: 4, step: 0.1, value: 1.5 });

  const M = () => Mat4.translate(a1.value, a2.value, a3.value).postMultiply(Mat4.rotateY(psi.value)).postMultiply(Mat4.rotateX(chi.value));
  const x = () => new Vec4(px.value, py.value, pz.value, 1);
  const xPrime = () => M().inverse().transform(x());                    // x' = M⁻¹ · x (5.1)
  const vec = (v: Vec4) => formatVector(v, 2);
  demo.matrix({ label: 'M', value: M });
  demo.readout({ label: 'x (absolut)', value: () => vec(x()) });
  demo.readout({ label: 'x′ = M⁻¹·x (in S′)', value: () => vec(xPrime()) });
  demo.readout({ label: 'Probe M·x′', value: () => vec(M().transform(xPrime())) });
  demo.describe(() => `Ortsbasis mit Ursprung A ${vec(new Vec4(a1.value, a2.value, a3.value, 1))}; Punkt P mit x = ${vec(x())} und x′ = ${vec(xPrime())}`);

  let vArray: VertexArray;
  let transform: Transform;
  const labels = new Labels(demo.overlay);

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
      transform.lookAt2(gl, 13, 35, 25);
      transform.setLightPosition(gl, 4, 10, 6);
      const P = new Vec3(px.value, py.value, pz.value);
      const A = new Vec3(a1.value, a2.value, a3.value);
      transform.setShadingLevel(gl, 1);
      drawAxes(gl, vArray, { length: 3, names: ['x', 'y', 'z'], labels, transform });   // S
      vArray.setColor(1, 0.9, 0.2);
      drawPoint(gl, vArray, P, 0.12);
      transform.setShadingLevel(gl, 0);
      drawVertices(gl, vArray, gl.LINES, [Vec3.ZERO, P], [0.6, 0.6, 0.6]);    // the position vector x of P in S
      drawVertices(gl, vArray, gl.LINES, [A, P], [1, 0.75, 0.4]);             // and its position relative to A
      labels.put(gl, transform, 'O', Vec3.ZERO);
      labels.put(gl, transform, 'P', P, { color: new Vec3(1, 0.9, 0.2) });
      transform.setM(gl, M());                                  // from here on: coordinates in S'
      transform.setShadingLevel(gl, 1);
      drawAxes(gl, vArray, { length: 2, names: ['x′', 'y′', 'z′'], labels, transform });
      transform.setShadingLevel(gl, 0);
      labels.put(gl, transform, 'A', Vec3.ZERO, { color: new Vec3(1, 0.75, 0.4) });
    },
  });
}
