// Phong versus Gouraud shading (1.9): the same coarse sphere, the same light and parameters.
// Left the fragment shader lights every pixel with interpolated normals (vShader1/fShader1,
// Phong shading); right the vertex shader lights only the vertices and the colours are
// interpolated (vShader2/fShader2, Gouraud shading). A sharp highlight between vertices
// disappears with Gouraud; with a finer subdivision the two pictures approach each other.
import { Mat4, Vec3 } from '../../math';
import {
  beginView, Demo, type Dispose, drawSphere, figureHeader, fitWindow, formatNumber, initShaders, Labels, MyShaders, PHONG_SHADERS, type ShaderPair, sideBySide, Transform, VertexArray,
} from '../../gl';

export const header = figureHeader({ aspect: 2, shaders: { phong: PHONG_SHADERS, gouraud: [MyShaders.vShader2, MyShaders.fShader2] } });

export function mount(figure: HTMLElement): Dispose {
  const demo = new Demo(figure, header);
  const slices = demo.slider({ label: 'Unterteilung (Sektoren)', min: 4, max: 48, value: 10 });
  const specExp = demo.slider({ label: 'specExp', min: 1, max: 200, value: 80 });
  const lightAz = demo.slider({ label: 'Licht: Azimut', min: -90, max: 90, value: 36, unit: '°', keys: ['ArrowLeft', 'ArrowRight'] });
  const labels = new Labels(demo.overlay);
  const stacks = () => Math.max(2, Math.round((slices.value * 2) / 3));
  demo.readout({ label: 'Vertices pro Kugel', value: () => String(6 * slices.value * stacks()) });
  demo.describe(() => `Kugel aus ${slices.value} × ${stacks()} Vierecken, links Phong-, rechts Gouraud-Shading, specExp ${formatNumber(specExp.value, 0)}, Licht unter ${formatNumber(lightAz.value, 0)}° Azimut`);

  const V = Mat4.lookAt2(6, 0, 0);
  const light = () => {
    const a = (lightAz.value * Math.PI) / 180;
    return new Vec3(6 * Math.sin(a), 0, 6 * Math.cos(a));   // in the equator plane, like the eye
  };
  // One program, VertexArray and Transform per shading method.
  let phong: { vArray: VertexArray; transform: Transform };
  let gouraud: { vArray: VertexArray; transform: Transform };

  function make(gl: WebGL2RenderingContext, shaders: ShaderPair) {
    const program = initShaders(gl, ...shaders);
    return { vArray: new VertexArray(gl, program, 6 * 48 * 32), transform: new Transform(gl, program) };
  }

  return demo.start({
    init(gl) {
      phong = make(gl, header.shaders.phong);
      gouraud = make(gl, header.shaders.gouraud);
    },
    display(gl, frame) {
      gl.clearColor(0.3, 0.3, 0.33, 1);
      gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
      gl.enable(gl.DEPTH_TEST);
      labels.clear();
      const L = light();
      const views = sideBySide(frame.width, frame.height);
      for (const [side, { vArray, transform }] of [['Phong', phong], ['Gouraud', gouraud]] as const) {
        const view = views[side === 'Phong' ? 0 : 1];
        beginView(gl, view, [0, 0, 0], { clip: false });
        const b = fitWindow(view, 1.5);
        transform.ortho(gl, b.left, b.right, b.bottom, b.top, 1, 20);
        transform.setV(gl, V);
        transform.resetM(gl);
        transform.setLightPosition(gl, L.x, L.y, L.z);
        transform.setShadingParam2(gl, 0.6, specExp.value);
        transform.setShadingLevel(gl, 1);
        vArray.setColor(0.25, 0.45, 0.85);
        drawSphere(gl, vArray, Vec3.ZERO, 1.2, slices.value, stacks());
        labels.put(gl, transform, side === 'Phong' ? 'Phong (pro Fragment)' : 'Gouraud (pro Vertex)', new Vec3(b.left + 0.08, b.top - 0.2, 0), { color: new Vec3(0.9, 0.9, 0.9) });
      }
    },
  });
}
