// Composition of rotations (7.4, "Zusammensetzungen"): first R1, then R2. The quaternion of
// R2·R1 is the product q2·q1; from it (7.11) gives the angle and the axis of the one rotation
// that does both at once. The slider "Anteil" turns the body about that axis only part of the
// way: at 100 % it stands exactly where R1 followed by R2 put it.
import { Quaternion, Vec3 } from '../../math';
import {
  Demo, type Dispose, drawArrow, figureHeader, fitOrtho, formatNumber, formatQuaternion, formatShort, formatVector, initShaders, Labels, orbitSliders, PHONG_SHADERS, Transform, VertexArray,
} from '../../gl';
import { arrowStyle, BLUE, drawBody, drawWorldAxes, RED, YELLOW } from './scene';

type AxisName = 'x' | 'y' | 'z';
const AXES: Record<AxisName, Vec3> = { x: Vec3.E1, y: Vec3.E2, z: Vec3.E3 };
const AXIS_LABELS: Record<AxisName, string> = { x: 'x-Achse', y: 'y-Achse', z: 'z-Achse' };

export const header = figureHeader({ aspect: 4 / 3, shaders: { phong: PHONG_SHADERS } });

export function mount(figure: HTMLElement): Dispose {
  const demo = new Demo(figure, header);
  const axis1 = demo.select({ label: 'R₁ um die', options: AXIS_LABELS, value: 'x' });
  const phi1 = demo.slider({ label: 'φ₁', min: -180, max: 180, value: 60, unit: '°' });
  const axis2 = demo.select({ label: 'R₂ um die', options: AXIS_LABELS, value: 'z' });
  const phi2 = demo.slider({ label: 'φ₂', min: -180, max: 180, value: 45, unit: '°' });
  const share = demo.slider({ label: 'Anteil der Drehung um n⃗', min: 0, max: 100, step: 1, value: 100, unit: '%' });
  const ghost = demo.toggle({ label: 'Lage nach R₁ zeigen', value: true });
  const { azimuth, elevation } = orbitSliders(demo, { azimuth: 30, elevation: 20 });

  const q1 = () => Quaternion.fromAxisAngle(phi1.value, AXES[axis1.value]);   // (7.10)
  const q2 = () => Quaternion.fromAxisAngle(phi2.value, AXES[axis2.value]);
  const q = () => q2().multiply(q1());                                          // R2·R1 <-> q2·q1
  const result = () => q().toAxisAngle();                                       // (7.11)

  demo.readout({ label: 'q₁', value: () => formatQuaternion(q1()) });
  demo.readout({ label: 'q₂', value: () => formatQuaternion(q2()) });
  demo.readout({ label: 'q = q₂·q₁', value: () => formatQuaternion(q()) });
  demo.readout({ label: 'φ = 2·arccos(q₀)', value: () => `${formatNumber(result().angle, 2)}°` });
  demo.readout({ label: 'n⃗', value: () => formatVector(result().axis, 4, 'short') });
  demo.readout({ label: 'q₁·q₂ (umgekehrte Reihenfolge)', value: () => formatQuaternion(q1().multiply(q2())) });
  demo.matrix({ label: 'R₂·R₁', size: 3, decimals: 4, value: () => q().toMat3() });
  demo.describe(() => `Erst ${formatShort(phi1.value, 0)}° um die ${axis1.value}-Achse, dann ${formatShort(phi2.value, 0)}° um die ${axis2.value}-Achse: zusammen ${formatShort(result().angle, 2)}° um ${formatVector(result().axis, 4, 'short')}`);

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
      const { angle, axis } = result();
      drawArrow(gl, vArray, AXES[axis1.value].scale(-1.9), AXES[axis1.value].scale(1.9), arrowStyle(RED, 0.15));
      drawArrow(gl, vArray, AXES[axis2.value].scale(-1.9), AXES[axis2.value].scale(1.9), arrowStyle(BLUE, 0.15));
      drawArrow(gl, vArray, axis.scale(-2), axis.scale(2), arrowStyle(YELLOW, 0.2));      // the resulting axis
      labels.put(gl, transform, 'n⃗', axis.scale(2), { color: new Vec3(...YELLOW) });
      labels.put(gl, transform, 'R₁', AXES[axis1.value].scale(-1.9), { color: new Vec3(...RED) });
      labels.put(gl, transform, 'R₂', AXES[axis2.value].scale(-1.9), { color: new Vec3(...BLUE) });
      transform.setShadingLevel(gl, 1);
      if (ghost.value) {
        transform.pushM();
        transform.multM(gl, q1().toMat4());                                   // after R1 only
        drawBody(gl, vArray, 0.25);
        transform.popM(gl);
      }
      transform.rotateM(gl, (angle * share.value) / 100, axis.x, axis.y, axis.z);
      drawBody(gl, vArray);
    },
  });
}
