// Normal vector of a triangle (2.3): n = AB x AC. The triangle is lit by fShader1 with this
// normal: Lambert's law (2.15) makes it darker the more n turns away from the light.
import { diffuseIntensity, SHADING_DEFAULTS, triangleNormal, Vec3 } from '../../math';
import { Demo, type Dispose, figureHeader, formatNumber, formatVector, PHONG_SHADERS } from '../../gl';
import { COLORS, Scene } from './scene';

const LIGHT = new Vec3(2, 4, 3);   // light source in the Welt-System

export const header = figureHeader({ aspect: 4 / 3, shaders: { phong: PHONG_SHADERS } });

export function mount(figure: HTMLElement): Dispose {
  const demo = new Demo(figure, header);
  const scene = new Scene(demo, { mode: '3d', extent: 4.5, center: new Vec3(1, 1, 0.5), azimuth: 30, elevation: 25, snap: 0.25, limit: 4 });
  const A = scene.handle('A', new Vec3(0, 0, 1.5));
  const B = scene.handle('B', new Vec3(3, 0.5, 1));
  const C = scene.handle('C', new Vec3(0.5, 2.5, -0.5));

  const normal = () => {
    try {
      return triangleNormal(A.value, B.value, C.value);     // AB x AC
    } catch {
      return null;                                          // the corners lie on a line
    }
  };
  const centroid = () => A.value.add(B.value).add(C.value).scale(1 / 3);
  const diffuse = () => {
    const n = normal();
    return n ? diffuseIntensity(SHADING_DEFAULTS.diffuse, LIGHT.subtract(centroid()), n) : 0;   // (2.15)
  };
  const none = 'keine: A, B und C liegen auf einer Geraden';
  demo.readout({ label: 'AB', value: () => formatVector(B.value.subtract(A.value), 2) });
  demo.readout({ label: 'AC', value: () => formatVector(C.value.subtract(A.value), 2) });
  demo.readout({ label: 'n = AB × AC', value: () => (normal() ? formatVector(normal()!, 3) : none) });
  demo.readout({ label: 'Fläche |n| / 2', value: () => formatNumber((normal()?.length() ?? 0) / 2, 3) });
  demo.readout({ label: 'diffus im Schwerpunkt a (ℓ·n)', value: () => formatNumber(diffuse(), 3) });
  demo.describe(() => (normal()
    ? `Dreieck A ${formatVector(A.value, 2)}, B ${formatVector(B.value, 2)}, C ${formatVector(C.value, 2)}, Normale ${formatVector(normal()!, 2)}, diffuse Helligkeit ${formatNumber(diffuse(), 2)}`
    : `Die Ecken liegen auf einer Geraden, das Dreieck hat keine Normale`));

  return demo.start({
    init(gl) {
      scene.init(gl, header.shaders.phong);
    },
    display(gl, frame) {
      scene.begin(gl, frame.width, frame.height);
      scene.axes(gl, 4);
      const n = normal();
      if (n) {
        const { vArray, transform } = scene;
        transform.setLightPosition(gl, LIGHT.x, LIGHT.y, LIGHT.z);
        transform.setShadingLevel(gl, 1);
        vArray.rewindBuffer(gl);
        vArray.setColor(0.85, 0.85, 0.85);
        vArray.setNormal(n.x, n.y, n.z);
        for (const p of [A.value, B.value, C.value]) vArray.putVertex(p.x, p.y, p.z);
        vArray.copyBuffer(gl);
        vArray.drawArrays(gl, gl.TRIANGLES);
        transform.setShadingLevel(gl, 0);
        const S = centroid();
        scene.arrow(gl, S, S.add(n.normalize().scale(1.5)), COLORS.c, 4);
        scene.label(gl, S.add(n.normalize().scale(1.5)), 'n', COLORS.c);
        scene.dashed(gl, S, LIGHT, [1, 1, 0.6, 0.6]);
      }
      scene.band(gl, A.value, B.value, COLORS.a, 2);
      scene.band(gl, A.value, C.value, COLORS.b, 2);
      scene.dot(gl, LIGHT, [1, 1, 0.6], 7);
      scene.label(gl, LIGHT, 'Licht', [1, 1, 0.6]);
      scene.handleMarks(gl);
      scene.label(gl, A.value, 'A');
      scene.label(gl, B.value, 'B');
      scene.label(gl, C.value, 'C');
    },
  });
}
