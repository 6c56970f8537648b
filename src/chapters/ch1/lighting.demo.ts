// Lighting (1.5): the brightness of a surface point is ambient light plus diffusely and
// specularly reflected light of a point light source; the fragment shader computes it with the
// normals (model of 2.4). Sliders for the four parameters, the light's position by azimuth and
// elevation (drag the picture to move it) and lighting on/off (shading level 1 / 0).
import { Mat4, SHADING_DEFAULTS, Vec3 } from '../../math';
import {
  Demo, type Dispose, drawBox, drawPoint, drawSegment, drawSphere, figureHeader, fitWindow, formatNumber, formatVector, initShaders, Labels, orbitSliders, PHONG_SHADERS, Transform, VertexArray,
} from '../../gl';

export const header = figureHeader({ aspect: 4 / 3, shaders: { phong: PHONG_SHADERS } });

export function mount(figure: HTMLElement): Dispose {
  const demo = new Demo(figure, header);
  const shading = demo.toggle({ label: 'Beleuchtung', value: true });
  const ambient = demo.slider({ label: 'ambient', min: 0, max: 1, step: 0.05, value: SHADING_DEFAULTS.ambient });
  const diffuse = demo.slider({ label: 'diffuse', min: 0, max: 1, step: 0.05, value: SHADING_DEFAULTS.diffuse });
  const specular = demo.slider({ label: 'specular', min: 0, max: 1, step: 0.05, value: SHADING_DEFAULTS.specular });
  const specExp = demo.slider({ label: 'specExp', min: 1, max: 200, step: 1, value: SHADING_DEFAULTS.specExp });
  const { azimuth: lightAz, elevation: lightEl } = orbitSliders(demo, { azimuth: 40, elevation: 35, elevationRange: [-89, 89], labels: ['Licht: Azimut', 'Licht: Elevation'] });
  const labels = new Labels(demo.overlay);

  // The light on a sphere of radius 4 around the origin, placed like a camera (azimuth from the z-axis).
  const light = () => {
    const az = (lightAz.value * Math.PI) / 180, el = (lightEl.value * Math.PI) / 180;
    return new Vec3(4 * Math.cos(el) * Math.sin(az), 4 * Math.sin(el), 4 * Math.cos(el) * Math.cos(az));
  };
  const V = Mat4.lookAt2(10, 15, 20);
  demo.readout({ label: 'Lichtquelle (Welt-System)', value: () => formatVector(light(), 2) });
  demo.describe(() => (shading.value
    ? `Kugel und Quader beleuchtet von einer Lichtquelle bei ${formatNumber(lightAz.value, 0)}° Azimut und ${formatNumber(lightEl.value, 0)}° Elevation; ambient ${formatNumber(ambient.value, 2)}, diffuse ${formatNumber(diffuse.value, 2)}, specular ${formatNumber(specular.value, 2)}, specExp ${formatNumber(specExp.value, 0)}`
    : 'Kugel und Quader ohne Beleuchtung: jede Fläche in ihrer einheitlichen Farbe'));

  let vArray: VertexArray;
  let transform: Transform;

  return demo.start({
    init(gl) {
      const program = initShaders(gl, ...header.shaders.phong);
      vArray = new VertexArray(gl, program, 10000);
      transform = new Transform(gl, program);
    },
    reshape(gl, width, height) {
      const b = fitWindow({ width, height }, 3.2);
      transform.ortho(gl, b.left, b.right, b.bottom, b.top, -10, 30);
    },
    display(gl) {
      gl.clearColor(0.05, 0.05, 0.08, 1);
      gl.enable(gl.DEPTH_TEST);
      gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
      labels.clear();
      transform.setV(gl, V);
      transform.resetM(gl);
      const L = light();
      transform.setLightPosition(gl, L.x, L.y, L.z);          // given in the Welt-System (M = I)
      transform.setShadingParam(gl, ambient.value, diffuse.value);
      transform.setShadingParam2(gl, specular.value, specExp.value);

      transform.setShadingLevel(gl, shading.value ? 1 : 0);
      vArray.setColor(0.9, 0.35, 0.3);
      drawSphere(gl, vArray, new Vec3(-1.1, 0, 0), 1, 48, 32);
      vArray.setColor(0.3, 0.55, 0.95);
      transform.rotateM(gl, 25, 0, 1, 0);
      drawBox(gl, vArray, new Vec3(0.4, -0.8, -0.8), new Vec3(2, 0.8, 0.8));
      transform.resetM(gl);

      transform.setShadingLevel(gl, 0);                       // the light itself: a bright point
      vArray.setColor(1, 0.9, 0.3);
      drawPoint(gl, vArray, L, 0.12);
      vArray.setColor(0.5, 0.45, 0.2);
      drawSegment(gl, vArray, L, Vec3.ZERO);
      labels.put(gl, transform, 'Lichtquelle', L, { color: new Vec3(1, 0.9, 0.3) });
    },
  });
}
