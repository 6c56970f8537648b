// The notes' class VertexArray (1.8.2): a CPU-side array of vertices with their attributes,
// a GL buffer it is copied into, and the draw calls. Vertices are interleaved,
// 12 floats each, read by the shaders at fixed locations (docs/architecture.md, Conventions):
//   position x y z (location 0, w = 1) | colour r g b a (1) | normal x y z (2) | texcoord u v (3)
import { ATTRIB } from './shaders';

const FLOATS = 12;
const STRIDE = FLOATS * Float32Array.BYTES_PER_ELEMENT;

export class VertexArray {
  /** Maximum number of vertices; one more `putVertex` throws. */
  readonly maxVerts: number;
  private readonly program: WebGLProgram;
  private readonly data: Float32Array;
  private readonly buffer: WebGLBuffer;
  private readonly vao: WebGLVertexArrayObject;
  private count = 0;       // vertices put since the last rewind
  private copied = 0;      // vertices in the GL buffer
  private color: [number, number, number, number] = [1, 1, 1, 1];
  private normal: [number, number, number] = [0, 0, 1];
  private texCoord: [number, number] = [0, 0];

  /**
   * @param program - the program that draws these vertices (result of initShaders)
   * @param maxVerts - capacity of the array
   */
  constructor(gl: WebGL2RenderingContext, program: WebGLProgram, maxVerts: number) {
    if (!Number.isInteger(maxVerts) || maxVerts < 1) throw new RangeError(`VertexArray: maxVerts must be a positive integer, got ${maxVerts}`);
    this.program = program;
    this.maxVerts = maxVerts;
    this.data = new Float32Array(maxVerts * FLOATS);
    this.vao = gl.createVertexArray();
    this.buffer = gl.createBuffer();
    gl.bindVertexArray(this.vao);
    gl.bindBuffer(gl.ARRAY_BUFFER, this.buffer);
    gl.bufferData(gl.ARRAY_BUFFER, this.data.byteLength, gl.DYNAMIC_DRAW);
    const attrib = (location: number, size: number, offsetFloats: number) => {
      gl.enableVertexAttribArray(location);
      gl.vertexAttribPointer(location, size, gl.FLOAT, false, STRIDE, offsetFloats * 4);
    };
    attrib(ATTRIB.position, 3, 0);
    attrib(ATTRIB.color, 4, 3);
    attrib(ATTRIB.normal, 3, 7);
    attrib(ATTRIB.texCoord, 2, 10);
    gl.bindVertexArray(null);
    gl.bindBuffer(gl.ARRAY_BUFFER, null);
  }

  /** Number of vertices put since the last rewind. */
  get size(): number {
    return this.count;
  }

  /** Stores a vertex with the current colour, normal and texture coordinates. */
  putVertex(x: number, y: number, z: number): void {
    if (this.count >= this.maxVerts) throw new RangeError(`VertexArray full: maxVerts = ${this.maxVerts}`);
    const d = this.data;
    const i = this.count * FLOATS;
    d[i] = x; d[i + 1] = y; d[i + 2] = z;
    d.set(this.color, i + 3);
    d.set(this.normal, i + 7);
    d.set(this.texCoord, i + 10);
    this.count++;
  }

  /** Colour of the vertices put from now on; components in [0, 1]. */
  setColor(r: number, g: number, b: number, a = 1): void {
    this.color = [r, g, b, a];
  }

  /** Normal of the vertices put from now on (need not be unit length; the shader normalises). */
  setNormal(x: number, y: number, z: number): void {
    this.normal = [x, y, z];
  }

  /** Texture coordinates of the vertices put from now on. */
  setTexCoord(u: number, v: number): void {
    this.texCoord = [u, v];
  }

  /** Empties the array: the next vertex goes to position 0. */
  rewindBuffer(_gl: WebGL2RenderingContext): void {
    this.count = 0;
  }

  /** Copies the vertices into the GL buffer. */
  copyBuffer(gl: WebGL2RenderingContext): void {
    // bufferSubData reads a length of 0 as "up to the end of the source": an empty array
    // would send all maxVerts vertices, old ones included. So nothing is sent then.
    if (this.count > 0) {
      gl.bindBuffer(gl.ARRAY_BUFFER, this.buffer);
      gl.bufferSubData(gl.ARRAY_BUFFER, 0, this.data, 0, this.count * FLOATS);
      gl.bindBuffer(gl.ARRAY_BUFFER, null);
    }
    this.copied = this.count;
  }

  /** Draws all copied vertices as primitives of type `mode` (gl.TRIANGLES, gl.LINES, ...). */
  drawArrays(gl: WebGL2RenderingContext, mode: GLenum): void {
    this.drawArrays2(gl, mode, 0, this.copied);
  }

  /** Draws the copied vertices `start` .. `start + count - 1`; throws RangeError for a range outside them. */
  drawArrays2(gl: WebGL2RenderingContext, mode: GLenum, start: number, count: number): void {
    // Integers only: GL would truncate 2.5 to 2 and NaN to 0 without a word.
    if (!Number.isInteger(start) || !Number.isInteger(count)) {
      throw new RangeError(`drawArrays2: start and count must be integers, got start = ${start}, count = ${count}`);
    }
    if (start < 0 || count < 0 || start + count > this.copied) {
      throw new RangeError(`drawArrays2: vertices ${start}..${start + count - 1} requested, ${this.copied} copied`);
    }
    gl.useProgram(this.program);
    gl.bindVertexArray(this.vao);
    gl.drawArrays(mode, start, count);
    gl.bindVertexArray(null);
  }

  /**
   * Draws the positive coordinate axes with lengths a, b, c in the current colour, as lines
   * from the origin. Uses the array itself: it is rewound before and holds the axes after.
   */
  drawAxis(gl: WebGL2RenderingContext, a: number, b: number, c: number): void {
    this.rewindBuffer(gl);
    this.putVertex(0, 0, 0);
    this.putVertex(a, 0, 0);
    this.putVertex(0, 0, 0);
    this.putVertex(0, b, 0);
    this.putVertex(0, 0, 0);
    this.putVertex(0, 0, c);
    this.copyBuffer(gl);
    this.drawArrays(gl, gl.LINES);
  }
}
