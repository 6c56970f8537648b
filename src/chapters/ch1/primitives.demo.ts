// Primitives (1.6): the same six numbered vertices drawn as each of OpenGL's primitive types,
// and the vertex array beside it: the attributes of each vertex stored one after the other
// ("interleaved"), 12 floats per vertex as our VertexArray keeps them.
import './primitives.css';
import { Vec3 } from '../../math';
import { Demo, type Dispose, figureHeader, fitOrtho, formatNumber, initShaders, Labels, MyShaders, Transform, VertexArray } from '../../gl';
import { type Mode, primitivesOf, VERTICES } from './primitives';

// vShader1's transformation without the lighting outputs, plus the size of a GL_POINTS point.
const vShaderPoints = `#version 300 es
uniform mat4 M, V, P;
layout(location = 0) in vec4 vPosition;
layout(location = 1) in vec4 vColor;
out vec4 fColor;
void main() {
  gl_Position = P * V * M * vPosition;
  gl_PointSize = 10.0;
  fColor = vColor;
}
`;

export const header = figureHeader({ aspect: 16 / 9, shaders: { points: [vShaderPoints, MyShaders.fShader0] } });

export function mount(figure: HTMLElement): Dispose {
  const demo = new Demo(figure, header);
  const mode = demo.select<Mode>({
    label: 'Grundfigur',
    options: {
      POINTS: 'GL_POINTS', LINES: 'GL_LINES', LINE_STRIP: 'GL_LINE_STRIP', LINE_LOOP: 'GL_LINE_LOOP',
      TRIANGLES: 'GL_TRIANGLES', TRIANGLE_STRIP: 'GL_TRIANGLE_STRIP', TRIANGLE_FAN: 'GL_TRIANGLE_FAN',
    },
    value: 'TRIANGLE_STRIP',
  });
  const labels = new Labels(demo.overlay);
  demo.readout({ label: 'Grundfiguren', value: () => primitivesOf(mode.value, VERTICES.length).map((g) => g.join('-')).join(', ') });
  demo.describe(() => `Sechs nummerierte Vertices gezeichnet als GL_${mode.value}: ${primitivesOf(mode.value, VERTICES.length).map((g) => g.join('-')).join(', ')}`);
  figure.querySelector('.demo-body')!.append(vertexTable());

  let vArray: VertexArray;
  let transform: Transform;

  return demo.start({
    init(gl) {
      const program = initShaders(gl, ...header.shaders.points);
      vArray = new VertexArray(gl, program, 16);
      transform = new Transform(gl, program);
      vArray.setNormal(0, 0, 1);
      for (const v of VERTICES) {
        vArray.setColor(v.color.x, v.color.y, v.color.z);
        vArray.putVertex(v.p.x, v.p.y, v.p.z);
      }
      vArray.copyBuffer(gl);                         // 1. the vertex array into the GL buffer
    },
    reshape(gl, width, height) {
      transform.setP(gl, fitOrtho({ width, height }, 1, -1, 1, 'height'));   // y from -1 to 1, x in proportion: no distortion
    },
    display(gl) {
      gl.clearColor(0.05, 0.05, 0.08, 1);
      gl.clear(gl.COLOR_BUFFER_BIT);
      labels.clear();
      vArray.drawArrays(gl, gl[mode.value]);         // 2. glDrawArrays with the primitive type
      VERTICES.forEach((v, i) => labels.put(gl, transform, String(i), v.p.add(new Vec3(0, v.p.y > 0 ? 0.14 : -0.14, 0)), { align: 'center', color: v.color }));
    },
  });
}

/** The interleaved vertex array as a table: one row per vertex, the 12 floats in storage order. */
function vertexTable(): HTMLElement {
  const wrap = document.createElement('div');
  wrap.className = 'demo-readout vertex-table';
  const table = document.createElement('table');
  table.setAttribute('aria-label', 'Vertex-Array (interleaved)');
  const caption = document.createElement('caption');
  caption.textContent = 'Vertex-Array: 12 Floats pro Vertex, hintereinander gespeichert';
  table.append(caption);
  const head = table.createTHead().insertRow();
  for (const h of ['Vertex', 'x', 'y', 'z', 'r', 'g', 'b', 'a', 'nx', 'ny', 'nz', 'u', 'v', 'Index']) {
    const th = document.createElement('th');
    th.scope = 'col';
    th.textContent = h;
    head.append(th);
  }
  const body = table.createTBody();
  VERTICES.forEach((v, i) => {
    const row = body.insertRow();
    const th = document.createElement('th');
    th.scope = 'row';
    th.textContent = String(i);
    row.append(th);
    // Layout of VertexArray: position (3) | colour (4) | normal (3) | texture coordinates (2).
    for (const f of [v.p.x, v.p.y, v.p.z, v.color.x, v.color.y, v.color.z, 1, 0, 0, 1, 0, 0]) row.insertCell().textContent = formatNumber(f, 2);
    row.insertCell().textContent = `${12 * i}–${12 * i + 11}`;
  });
  wrap.append(table);
  return wrap;
}
