// MyFirst3D (1.8.6): a lit triangle pierced by a red line (the light ray). The camera is set by
// azimuth and elevation (lookAt2), the projection is orthographic, and its y-bounds follow the
// canvas's aspect ratio so that circles stay round.
import { Vec3 } from '../../math';
import { Demo, type Dispose, figureHeader, formatNumber, initShaders, orbitSliders, PHONG_SHADERS, Transform, VertexArray } from '../../gl';

export const header = figureHeader({ aspect: 800 / 600, shaders: { phong: PHONG_SHADERS } });

export function mount(figure: HTMLElement): Dispose {
  const demo = new Demo(figure, header);
  const { azimuth, elevation } = orbitSliders(demo, { azimuth: 30, elevation: 10 });
  const dist = 8;                              // distance of the camera from the origin
  const xleft = -3, xright = 3;                // viewing volume
  const znear = -10, zfar = 100;
  let ybottom = -3, ytop = 3;

  let vArray: VertexArray;
  let transform: Transform;
  demo.matrix({ label: 'M', value: () => transform.getM() });
  demo.matrix({ label: 'V', value: () => transform.getV() });
  demo.matrix({ label: 'P', value: () => transform.getP() });
  demo.describe(() => `Dreieck mit rotem Lichtstrahl, Azimut ${formatNumber(azimuth.value, 0)}°, Elevation ${formatNumber(elevation.value, 0)}°`);

  function zeichneStrecke(gl: WebGL2RenderingContext, A: Vec3, B: Vec3, color: Vec3) {
    vArray.rewindBuffer(gl);
    vArray.setColor(color.x, color.y, color.z);
    vArray.putVertex(A.x, A.y, A.z);
    vArray.putVertex(B.x, B.y, B.z);
    vArray.copyBuffer(gl);
    vArray.drawArrays(gl, gl.LINES);
  }

  function zeichneDreieck(gl: WebGL2RenderingContext, A: Vec3, B: Vec3, C: Vec3, color: Vec3) {
    vArray.rewindBuffer(gl);
    vArray.setColor(color.x, color.y, color.z);
    const n = B.subtract(A).cross(C.subtract(A));   // normal of the triangle
    vArray.setNormal(n.x, n.y, n.z);
    vArray.putVertex(A.x, A.y, A.z);
    vArray.putVertex(B.x, B.y, B.z);
    vArray.putVertex(C.x, C.y, C.z);
    vArray.copyBuffer(gl);
    vArray.drawArrays(gl, gl.TRIANGLES);
  }

  return demo.start({
    init(gl) {
      const program = initShaders(gl, ...header.shaders.phong);
      vArray = new VertexArray(gl, program, 2048);
      transform = new Transform(gl, program);
    },
    reshape(gl, width, height) {
      const heightToWidth = height / width;  // y-bounds in the window's proportions: no distortion
      ybottom = heightToWidth * xleft;
      ytop = heightToWidth * xright;
      transform.ortho(gl, xleft, xright, ybottom, ytop, znear, zfar);   // orthographic projection
    },
    display(gl) {
      gl.clearColor(0, 0, 0, 1);
      gl.enable(gl.DEPTH_TEST);                                  // visibility test with the depth buffer
      gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
      transform.lookAt2(gl, dist, azimuth.value, elevation.value);   // Kamera-System
      transform.setLightPosition(gl, -1, 2.7, -1);               // light source
      vArray.setColor(0.7, 0.7, 0.7);
      vArray.drawAxis(gl, 5, 5, 5);
      const A = new Vec3(0, 0.3, 0.3);                            // corners of the triangle
      const B = new Vec3(2.5, 0.8, 1);
      const C = new Vec3(0.5, 1.5, -1);
      transform.setShadingLevel(gl, 1);                          // lighting on
      zeichneDreieck(gl, A, B, C, new Vec3(0.8, 0.8, 0.8));
      transform.setShadingLevel(gl, 0);                          // the ray: constant brightness
      zeichneStrecke(gl, new Vec3(-1, 3, 5), new Vec3(2, -0.5, -4), new Vec3(1, 0, 0));
    },
  });
}
