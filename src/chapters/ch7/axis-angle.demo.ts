// The quaternion of a rotation (7.10): angle phi and axis n give q = (cos(phi/2), sin(phi/2) n).
// The body is turned with the matrix of q (7.16). The toggle uses -q instead: the matrix has
// only products of two components, so -q gives the same matrix and the same picture.
import { Quaternion, Vec3 } from '../../math';
import {
  Demo, type Dispose, drawArrow, figureHeader, fitOrtho, formatQuaternion, formatShort, formatVector, initShaders, Labels, orbitSliders, PHONG_SHADERS, Transform, VertexArray,
} from '../../gl';
import { arrowStyle, drawBody, drawWorldAxes, YELLOW } from './scene';

export const header = figureHeader({ aspect: 4 / 3, shaders: { phong: PHONG_SHADERS } });

export function mount(figure: HTMLElement): Dispose {
  const demo = new Demo(figure, header);
  const phi = demo.slider({ label: 'Drehwinkel φ', min: 0, max: 360, step: 1, value: 60, unit: '°' });
  const n1 = demo.slider({ label: 'Achse n₁', min: -1, max: 1, step: 0.05, value: 1 });
  const n2 = demo.slider({ label: 'Achse n₂', min: -1, max: 1, step: 0.05, value: 0 });
  const n3 = demo.slider({ label: 'Achse n₃', min: -1, max: 1, step: 0.05, value: 0 });
  const minus = demo.toggle({ label: '−q statt q verwenden', value: false });
  const { azimuth, elevation } = orbitSliders(demo, { azimuth: 30, elevation: 20 });

  const axis = () => new Vec3(n1.value, n2.value, n3.value);
  const valid = () => axis().length() > 0;   // any direction, however short, is an axis (fromAxisAngle normalises)
  // (7.10); with the toggle the opposite quaternion -q, i.e. R(-phi, -n) written as a quaternion.
  const q = () => {
    if (!valid()) return Quaternion.identity();
    const p = Quaternion.fromAxisAngle(phi.value, axis());
    return minus.value ? p.negate() : p;
  };
  demo.readout({ label: 'n⃗ = Achse / |Achse|', value: () => (valid() ? formatVector(axis().normalize(), 4, 'short') : 'Die Achse (0; 0; 0) hat keine Richtung – keine Drehung') });
  demo.readout({ label: 'Quaternion (q bzw. −q)', value: () => formatQuaternion(q()) });
  demo.readout({ label: '|q|', value: () => formatShort(q().norm(), 6) });
  demo.matrix({ label: 'R (7.16)', size: 3, decimals: 4, value: () => q().toMat3() });
  demo.describe(() => `Drehung um ${formatShort(phi.value, 0)}° um die Achse ${formatVector(axis(), 2, 'short')}, Quaternion ${minus.value ? '−q' : 'q'} = ${formatQuaternion(q())}`);

  const labels = new Labels(demo.overlay);
  let vArray: VertexArray;
  let transform: Transform;

  return demo.start({
    init(gl) {
      const program = initShaders(gl, ...header.shaders.phong);
      vArray = new VertexArray(gl, program, 4096);
      transform = new Transform(gl, program);
    },
    reshape(gl, width, height) {
      transform.setP(gl, fitOrtho({ width, height }, 2.2, -100, 100, 'shorter'));
    },
    display(gl) {
      gl.clearColor(0, 0, 0, 1);
      gl.enable(gl.DEPTH_TEST);
      gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
      transform.lookAt2(gl, 8, azimuth.value, elevation.value);
      transform.resetM(gl);
      transform.setLightPosition(gl, 2, 6, 8);
      transform.setShadingLevel(gl, 0);
      labels.clear();
      drawWorldAxes(gl, vArray, 2, labels, transform);
      if (valid()) {
        const n = axis().normalize().scale(1.9);
        drawArrow(gl, vArray, n.negate(), n, arrowStyle(YELLOW, 0.2));   // the rotation axis
        labels.put(gl, transform, 'n⃗', n, { color: new Vec3(...YELLOW) });
      }
      transform.multM(gl, q().toMat4());                      // Objekt-System turned by q (7.16)
      transform.setShadingLevel(gl, 1);
      drawBody(gl, vArray);
    },
  });
}
