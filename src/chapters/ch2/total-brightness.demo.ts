// Total brightness (2.4.3): I = I_ambient + a (l.n) + b (n.h)^p on a sphere drawn by fShader1
// (Phong shading, 2.4.4). Each part can be switched off; at the pointer the demo computes the
// three parts with the same formulas (src/math/lighting.ts) and shows them.
import { diffuseIntensity, Mat4, SHADING_DEFAULTS, specularIntensity, Vec3, Vec4 } from '../../math';
import { Demo, type Dispose, figureHeader, formatNumber, PHONG_SHADERS, VertexArray, viewPointAt } from '../../gl';
import { Scene } from './scene';

const R = 1.5;                         // radius of the sphere, centre at the origin
const LIGHT = new Vec3(-4, 5, 6);      // light source in the Welt-System
const COLOR: [number, number, number] = [0.85, 0.6, 0.35];
const STACKS = 32, SLICES = 48;

export const header = figureHeader({ aspect: 4 / 3, shaders: { phong: PHONG_SHADERS } });

export function mount(figure: HTMLElement): Dispose {
  const demo = new Demo(figure, header);
  const scene = new Scene(demo, { mode: '3d', extent: 2.4, azimuth: 20, elevation: 15 });
  const ambientOn = demo.toggle({ label: 'ambient', value: true });
  const diffuseOn = demo.toggle({ label: 'diffus', value: true });
  const specularOn = demo.toggle({ label: 'spiegelnd', value: true });
  const a = demo.slider({ label: 'a (diffus)', min: 0, max: 1, step: 0.05, value: SHADING_DEFAULTS.diffuse });
  const b = demo.slider({ label: 'b (spiegelnd)', min: 0, max: 1, step: 0.05, value: SHADING_DEFAULTS.specular });
  const p = demo.slider({ label: 'Exponent p', min: 1, max: 200, value: SHADING_DEFAULTS.specExp });
  // The probed point, in Kamera-System coordinates relative to the sphere's centre (x', y').
  let probe = { x: -0.5, y: 0.55 };
  demo.onReset(() => (probe = { x: -0.5, y: 0.55 }));
  demo.state({
    name: 'Messpunkt',
    save: () => [probe.x, probe.y].map((c) => +c.toFixed(4)),
    load: ([x = 0, y = 0]) => {
      if (x * x + y * y > R * R) return false;     // not a point of the sphere
      probe = { x, y };
      return true;
    },
  });
  let V = Mat4.identity();

  /** The three parts of the brightness at the probed point, as fShader1 computes them. */
  const parts = () => {
    const centre = V.transform(new Vec4(0, 0, 0, 1));
    const z = Math.sqrt(Math.max(0, R * R - probe.x * probe.x - probe.y * probe.y));
    const point = new Vec3(centre.x + probe.x, centre.y + probe.y, centre.z + z);     // on the sphere, Kamera-System
    const normal = new Vec3(probe.x, probe.y, z);
    const light = V.transform(new Vec4(LIGHT.x, LIGHT.y, LIGHT.z, 1));
    const toLight = new Vec3(light.x, light.y, light.z).subtract(point);
    const toEye = point.negate();                  // the camera sits in the origin of its system
    const ambient = ambientOn.value ? SHADING_DEFAULTS.ambient : 0;
    const diffuse = diffuseOn.value ? diffuseIntensity(a.value, toLight, normal) : 0;                  // (2.15)
    // As in fShader1: no highlight where the light is behind the surface (l.n < 0).
    const specular = specularOn.value && toLight.dot(normal) >= 0 ? specularIntensity(b.value, p.value, toLight, toEye, normal) : 0;   // (2.17), (2.18)
    return { ambient, diffuse, specular, point };
  };
  demo.readout({
    label: 'Am Zeiger',
    value: () => {
      const q = parts();
      return `ambient ${formatNumber(q.ambient, 3)} + diffus ${formatNumber(q.diffuse, 3)} + spiegelnd ${formatNumber(q.specular, 3)} = ${formatNumber(q.ambient + q.diffuse + q.specular, 3)}`;
    },
  });
  demo.readout({
    label: 'Anteile',
    value: () => {
      const q = parts(), sum = q.ambient + q.diffuse + q.specular;
      const pct = (x: number) => `${formatNumber(sum > 0 ? (100 * x) / sum : 0, 0)} %`;
      return `${pct(q.ambient)} ambient, ${pct(q.diffuse)} diffus, ${pct(q.specular)} spiegelnd`;
    },
  });
  demo.describe(() => {
    const q = parts();
    return `Beleuchtete Kugel; am markierten Punkt ambient ${formatNumber(q.ambient, 2)}, diffus ${formatNumber(q.diffuse, 2)}, spiegelnd ${formatNumber(q.specular, 2)}`;
  });
  scene.onHover = (pt) => {
    if (!pt) return;
    // The pointer in the Kamera-System (P⁻¹ of the NDC), whose x and y are relative to the sphere's centre.
    const { x, y } = viewPointAt(demo.canvas, pt, { matrix: scene.getP() });
    if (x * x + y * y > R * R * 0.995) return;      // outside the sphere: keep the last point
    probe = { x, y };
    demo.redraw();
  };

  let sphere: VertexArray;

  return demo.start({
    init(gl) {
      scene.init(gl, header.shaders.phong);
      // The sphere once, into its own VertexArray: normals = position / R.
      sphere = new VertexArray(gl, scene.program, STACKS * SLICES * 6);
      sphere.setColor(...COLOR);
      const at = (i: number, j: number) => {
        const theta = (Math.PI * i) / STACKS, phi = (2 * Math.PI * j) / SLICES;
        return new Vec3(Math.sin(theta) * Math.cos(phi), Math.cos(theta), Math.sin(theta) * Math.sin(phi));
      };
      for (let i = 0; i < STACKS; i++) {
        for (let j = 0; j < SLICES; j++) {
          const q = [at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)];
          for (const k of [0, 2, 1, 0, 3, 2]) {
            const v = q[k]!;
            sphere.setNormal(v.x, v.y, v.z);
            sphere.putVertex(R * v.x, R * v.y, R * v.z);
          }
        }
      }
      sphere.copyBuffer(gl);
    },
    display(gl, frame) {
      scene.begin(gl, frame.width, frame.height);
      V = scene.getV();
      const { transform } = scene;
      transform.setLightPosition(gl, LIGHT.x, LIGHT.y, LIGHT.z);
      transform.setShadingParam(gl, ambientOn.value ? SHADING_DEFAULTS.ambient : 0, diffuseOn.value ? a.value : 0);
      transform.setShadingParam2(gl, specularOn.value ? b.value : 0, p.value);
      transform.setShadingLevel(gl, 1);
      sphere.drawArrays(gl, gl.TRIANGLES);
      transform.setShadingLevel(gl, 0);
      const world = V.inverse().transform(parts().point);
      gl.disable(gl.DEPTH_TEST);
      scene.ring(gl, world, [0.1, 0.9, 1], 6);
    },
  });
}
