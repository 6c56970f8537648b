// The azimuth-elevation principle (1.4, lookAt2): the camera sits on a sphere of radius r around
// the origin and looks at the origin. The azimuth turns it about the y-axis, measured from the
// z-axis; the elevation lifts it above the xz-plane. V = T(0, 0, -r) · Rx(elevation) · Ry(-azimuth).
import { Mat4, Vec3 } from '../../math';
import {
  beginView, Demo, type Dispose, drawArc, drawCircle, drawLines, drawPoint, drawSegment, figureHeader, fitWindow, formatNumber, formatVector, initShaders, Labels, orbitSliders, PHONG_SHADERS, sideBySide, Transform, VertexArray,
} from '../../gl';
import { CAMERA_COLOR, drawCamera, drawObject, drawWorld, GRID_COLOR, observerProjection, observerView } from './scene';

export const header = figureHeader({ aspect: 2, shaders: { phong: PHONG_SHADERS } });

export function mount(figure: HTMLElement): Dispose {
  const demo = new Demo(figure, header);
  const { azimuth, elevation } = orbitSliders(demo, { azimuth: 40, elevation: 30, elevationRange: [-89, 89] });
  const r = demo.slider({ label: 'Distanz r', min: 2, max: 5, step: 0.1, value: 4 });
  const labels = new Labels(demo.overlay);

  const V = () => Mat4.lookAt2(r.value, azimuth.value, elevation.value);
  // The camera's position: the origin of the Kamera-System in world coordinates, V^-1 (0, 0, 0).
  const eye = () => V().inverse().transform(Vec3.ZERO);
  demo.readout({ label: 'Kamera-Position', value: () => formatVector(eye(), 2) });
  demo.matrix({ label: 'V', value: V });
  demo.describe(() => `Kamera auf der Kugel mit Radius ${formatNumber(r.value, 1)} unter Azimut ${formatNumber(azimuth.value, 0)}° und Elevation ${formatNumber(elevation.value, 0)}°; rechts ihr Bild`);

  let vArray: VertexArray;
  let transform: Transform;
  const M = Mat4.identity();

  return demo.start({
    init(gl) {
      const program = initShaders(gl, ...header.shaders.phong);
      vArray = new VertexArray(gl, program, 4096);
      transform = new Transform(gl, program);
    },
    display(gl, frame) {
      // the observer on the left half, the camera's picture 2 px right of it
      const [left, right] = sideBySide(frame.width, frame.height, 2, Math.floor(frame.width / 2));
      gl.enable(gl.DEPTH_TEST);
      gl.clearColor(0.05, 0.05, 0.08, 1);
      gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
      labels.clear();

      // Left: from outside, the camera on its sphere and the two angles.
      gl.viewport(left.x, left.y, left.width, left.height);
      transform.setP(gl, observerProjection(left));
      transform.setV(gl, observerView(110, 25, 12.5));
      transform.resetM(gl);
      transform.setLightPosition(gl, 4, 8, 6);
      drawWorld(gl, vArray, transform, labels, 2);
      drawObject(gl, vArray, transform, M);
      transform.resetM(gl);
      transform.setShadingLevel(gl, 0);

      const E = eye();
      const foot = new Vec3(E.x, 0, E.z);                 // E projected onto the xz-plane
      const ground = foot.length() > 1e-9 ? foot : Vec3.E3;
      vArray.setColor(GRID_COLOR.x * 1.6, GRID_COLOR.y * 1.6, GRID_COLOR.z * 1.6);
      drawCircle(gl, vArray, Vec3.ZERO, Vec3.E2, r.value);                     // the camera's horizon circle
      drawCircle(gl, vArray, Vec3.ZERO, ground.cross(Vec3.E2), r.value);       // its meridian
      vArray.setColor(0.8, 0.8, 0.8);
      drawSegment(gl, vArray, Vec3.ZERO, E);
      drawLines(gl, vArray, [Vec3.ZERO, foot, foot, E]);
      vArray.setColor(0.3, 0.9, 1);
      drawArc(gl, vArray, Vec3.ZERO, Vec3.E3, ground, 0.5 * r.value);           // azimuth, from the z-axis
      labels.put(gl, transform, 'Azimut', Vec3.E3.add(ground.normalize()).normalize().scale(0.62 * r.value), { color: new Vec3(0.3, 0.9, 1), align: 'center' });
      vArray.setColor(1, 0.45, 0.85);
      drawArc(gl, vArray, Vec3.ZERO, ground, E, 0.7 * r.value);                // elevation, above the xz-plane
      labels.put(gl, transform, 'Elevation', ground.normalize().add(E.normalize()).normalize().scale(0.75 * r.value), { color: new Vec3(1, 0.45, 0.85) });
      vArray.setColor(CAMERA_COLOR.x, CAMERA_COLOR.y, CAMERA_COLOR.z);
      drawPoint(gl, vArray, E, 0.08);
      drawCamera(gl, vArray, transform, V(), null, undefined, 0.8);

      // Right: what the camera sees (orthographic, M = I).
      beginView(gl, right, [0, 0, 0], { clip: false });
      const b = fitWindow(right, 3);
      transform.setP(gl, Mat4.ortho(b.left, b.right, b.bottom, b.top, -10, 20));
      transform.setV(gl, V());
      transform.resetM(gl);
      transform.setLightPosition(gl, 4, 8, 6);
      drawWorld(gl, vArray, transform, labels, 2);
      drawObject(gl, vArray, transform, M);
    },
  });
}
