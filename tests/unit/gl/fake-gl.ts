// A recording stand-in for WebGL2RenderingContext, enough for VertexArray, Transform and
// initShaders to run in Node. Every call is logged with copies of its arguments (typed arrays
// are copied at the moment of the call, so later changes of the caller's array do not show).
// Besides the log the fake keeps the little state a test needs to ask "what would the GPU see":
// the bindings, the bytes of each buffer, the attribute pointers of each vertex array object,
// the last value of each uniform. Misuse that a real context reports with an error code
// (a uniform for a program that is not in use, a draw reading past the end of a buffer, ...)
// lands in `errors`, so a test can require it to be empty.

export type FakeKind = 'buffer' | 'vertexArray' | 'shader' | 'program';

/** A GL object handed out by create*: its kind and a serial number (1, 2, ... per fake). */
export interface FakeObject {
  readonly kind: FakeKind;
  readonly id: number;
  deleted: boolean;
}

/** The location getUniformLocation returns: the program it belongs to and the uniform's name. */
export interface FakeUniformLocation {
  readonly program: FakeObject;
  readonly name: string;
}

/** One vertex attribute as vertexAttribPointer set it in a vertex array object. */
export interface AttribPointer {
  enabled: boolean;
  size: number;
  type: number;
  normalized: boolean;
  stride: number;
  offset: number;
  buffer: FakeBuffer | null;
}

/** A logged call: the method, copies of its arguments, and what was bound when it was made. */
export interface GLCall {
  readonly name: string;
  readonly args: readonly unknown[];
  readonly program: FakeObject | null;
  readonly vertexArray: FakeObject | null;
  readonly arrayBuffer: FakeObject | null;
}

interface FakeBuffer extends FakeObject {
  bytes: Uint8Array;
}

interface FakeVertexArray extends FakeObject {
  readonly attribs: Map<number, AttribPointer>;
}

interface FakeShader extends FakeObject {
  readonly type: number;
  source: string;
  compiled: boolean;
}

interface FakeProgram extends FakeObject {
  readonly shaders: FakeShader[];
  linked: boolean;
}

function copyArg(a: unknown): unknown {
  if (ArrayBuffer.isView(a) && !(a instanceof DataView)) return (a as unknown as { slice(): unknown }).slice();
  if (a instanceof ArrayBuffer) return a.slice(0);
  if (Array.isArray(a)) return a.map(copyArg);
  return a;
}

export class FakeGL {
  // The constants the code under test reads, with the values of the WebGL 2 specification.
  readonly POINTS = 0x0000;
  readonly LINES = 0x0001;
  readonly LINE_LOOP = 0x0002;
  readonly LINE_STRIP = 0x0003;
  readonly TRIANGLES = 0x0004;
  readonly TRIANGLE_STRIP = 0x0005;
  readonly TRIANGLE_FAN = 0x0006;
  readonly FLOAT = 0x1406;
  readonly ARRAY_BUFFER = 0x8892;
  readonly STATIC_DRAW = 0x88e4;
  readonly DYNAMIC_DRAW = 0x88e8;
  readonly FRAGMENT_SHADER = 0x8b30;
  readonly VERTEX_SHADER = 0x8b31;
  readonly COMPILE_STATUS = 0x8b81;
  readonly LINK_STATUS = 0x8b82;

  /** Every call, in order. */
  readonly calls: GLCall[] = [];
  /** Every object handed out by create*, in order. */
  readonly created: FakeObject[] = [];
  /** What a real context would have reported through getError, as readable messages. */
  readonly errors: string[] = [];
  /**
   * Uniform names the programs have; getUniformLocation returns null for others, as GL does for
   * a name the shader lacks (or optimised away). `null`: every name exists.
   */
  activeUniforms: ReadonlySet<string> | null = null;
  /** When set, compileShader fails for a source containing this text, with `compileLog` as the log. */
  failCompileOn: string | null = null;
  compileLog = '';

  private nextId = 1;
  private program: FakeProgram | null = null;
  private vertexArray: FakeVertexArray | null = null;
  private arrayBuffer: FakeBuffer | null = null;
  private readonly uniformValues = new Map<FakeObject, Map<string, unknown[]>>();

  /** This fake, typed as the context the code under test expects. */
  get gl(): WebGL2RenderingContext {
    return this as unknown as WebGL2RenderingContext;
  }

  // ---------------------------------------------------------------- queries for tests

  /** The objects of one kind created so far, in order. */
  createdOf(kind: FakeKind): FakeObject[] {
    return this.created.filter((o) => o.kind === kind);
  }

  /** The logged calls of one method. */
  callsOf(name: string): GLCall[] {
    return this.calls.filter((c) => c.name === name);
  }

  /** Forget the log and the errors (state and buffer contents stay). */
  clearLog(): void {
    this.calls.length = 0;
    this.errors.length = 0;
  }

  /** The values last set for uniform `name` of `program` (the arguments after the location), or undefined. */
  uniform(program: WebGLProgram, name: string): unknown[] | undefined {
    return this.uniformValues.get(program as FakeObject)?.get(name);
  }

  /** Every upload to uniform `name`, oldest first: the arguments after the location. */
  uploadsOf(name: string): unknown[][] {
    return this.calls
      .filter((c) => c.name.startsWith('uniform') && (c.args[0] as FakeUniformLocation | null)?.name === name)
      .map((c) => c.args.slice(1));
  }

  /** The contents of a buffer read as floats. */
  bufferFloats(buffer: WebGLBuffer): Float32Array {
    const b = buffer as FakeBuffer;
    return new Float32Array(b.bytes.buffer.slice(0, b.bytes.byteLength - (b.bytes.byteLength % 4)));
  }

  /** The attribute pointer of `location` in a vertex array object, or undefined if never set. */
  attrib(vertexArray: WebGLVertexArrayObject, location: number): AttribPointer | undefined {
    return (vertexArray as FakeVertexArray).attribs.get(location);
  }

  /**
   * The value a vertex shader's `vec4` input at `location` receives for vertex `index` when
   * `vertexArray` is drawn: `size` floats from the buffer, the rest filled from (0, 0, 0, 1).
   */
  vertexInput(vertexArray: WebGLVertexArrayObject, location: number, index: number): number[] {
    const a = this.attrib(vertexArray, location);
    if (!a?.enabled || !a.buffer) throw new Error(`fake-gl: attribute ${location} is not enabled with a buffer`);
    if (a.type !== this.FLOAT) throw new Error('fake-gl: only FLOAT attributes are decoded');
    const stride = a.stride || a.size * 4;
    const view = new DataView(a.buffer.bytes.buffer);
    const out = [0, 0, 0, 1];
    for (let k = 0; k < a.size; k++) out[k] = view.getFloat32(a.offset + index * stride + 4 * k, true);
    return out;
  }

  // ---------------------------------------------------------------- the WebGL2RenderingContext methods

  createBuffer(): WebGLBuffer {
    const b: FakeBuffer = { kind: 'buffer', id: this.nextId++, deleted: false, bytes: new Uint8Array(0) };
    this.record('createBuffer', []);
    return this.made(b);
  }

  bindBuffer(target: number, buffer: WebGLBuffer | null): void {
    this.record('bindBuffer', [target, buffer]);
    this.requireTarget('bindBuffer', target);
    this.arrayBuffer = buffer as FakeBuffer | null;
  }

  bufferData(target: number, sizeOrData: number | ArrayBufferView | ArrayBuffer, usage: number, srcOffset = 0, length = 0): void {
    this.record('bufferData', [target, sizeOrData, usage, srcOffset, length]);
    this.requireTarget('bufferData', target);
    const b = this.arrayBuffer;
    if (!b) return this.error('bufferData: no buffer bound to ARRAY_BUFFER');
    if (typeof sizeOrData === 'number') {
      b.bytes = new Uint8Array(sizeOrData);
    } else {
      const src = FakeGL.sourceBytes(sizeOrData, srcOffset, length);
      if (!src) return this.error('bufferData: srcOffset + length beyond the source array');
      b.bytes = src.slice();
    }
  }

  bufferSubData(target: number, dstByteOffset: number, srcData: ArrayBufferView | ArrayBuffer, srcOffset = 0, length = 0): void {
    this.record('bufferSubData', [target, dstByteOffset, srcData, srcOffset, length]);
    this.requireTarget('bufferSubData', target);
    const b = this.arrayBuffer;
    if (!b) return this.error('bufferSubData: no buffer bound to ARRAY_BUFFER');
    // WebGL 2: length 0 means "from srcOffset to the end of srcData".
    const src = FakeGL.sourceBytes(srcData, srcOffset, length);
    if (!src) return this.error('bufferSubData: srcOffset + length beyond the source array');
    if (dstByteOffset < 0 || dstByteOffset + src.byteLength > b.bytes.byteLength) {
      return this.error(`bufferSubData: ${src.byteLength} bytes at ${dstByteOffset} do not fit a buffer of ${b.bytes.byteLength}`);
    }
    b.bytes.set(src, dstByteOffset);
  }

  createVertexArray(): WebGLVertexArrayObject {
    const v: FakeVertexArray = { kind: 'vertexArray', id: this.nextId++, deleted: false, attribs: new Map() };
    this.record('createVertexArray', []);
    return this.made(v);
  }

  bindVertexArray(vertexArray: WebGLVertexArrayObject | null): void {
    this.record('bindVertexArray', [vertexArray]);
    this.vertexArray = vertexArray as FakeVertexArray | null;
  }

  enableVertexAttribArray(location: number): void {
    this.record('enableVertexAttribArray', [location]);
    this.pointer(location).enabled = true;
  }

  vertexAttribPointer(location: number, size: number, type: number, normalized: boolean, stride: number, offset: number): void {
    this.record('vertexAttribPointer', [location, size, type, normalized, stride, offset]);
    if (!this.arrayBuffer) return this.error('vertexAttribPointer: no buffer bound to ARRAY_BUFFER');
    Object.assign(this.pointer(location), { size, type, normalized, stride, offset, buffer: this.arrayBuffer });
  }

  drawArrays(mode: number, first: number, count: number): void {
    this.record('drawArrays', [mode, first, count]);
    if (!this.program) return this.error('drawArrays: no program in use');
    if (first < 0 || count < 0) return this.error(`drawArrays: negative first ${first} or count ${count}`);
    if (count === 0) return;
    for (const [location, a] of this.vertexArray?.attribs ?? []) {
      if (!a.enabled || !a.buffer) continue;
      const stride = a.stride || a.size * 4;
      const end = a.offset + (first + count - 1) * stride + a.size * 4;
      if (end > a.buffer.bytes.byteLength) {
        this.error(`drawArrays: attribute ${location} reads ${end} bytes of a buffer of ${a.buffer.bytes.byteLength}`);
      }
    }
  }

  useProgram(program: WebGLProgram | null): void {
    this.record('useProgram', [program]);
    this.program = program as FakeProgram | null;
  }

  getUniformLocation(program: WebGLProgram, name: string): WebGLUniformLocation | null {
    this.record('getUniformLocation', [program, name]);
    if (this.activeUniforms && !this.activeUniforms.has(name)) return null;
    const location: FakeUniformLocation = { program: program as FakeObject, name };
    return location;
  }

  uniformMatrix4fv(location: WebGLUniformLocation | null, transpose: boolean, data: Float32Array | number[]): void {
    this.setUniform('uniformMatrix4fv', location, [transpose, data]);
    if (transpose) this.error('uniformMatrix4fv: transpose must be false in WebGL');
    if (data.length !== 16) this.error(`uniformMatrix4fv: ${data.length} values instead of 16`);
  }

  uniform4f(location: WebGLUniformLocation | null, x: number, y: number, z: number, w: number): void {
    this.setUniform('uniform4f', location, [x, y, z, w]);
  }

  uniform1i(location: WebGLUniformLocation | null, x: number): void {
    this.setUniform('uniform1i', location, [x]);
  }

  uniform1f(location: WebGLUniformLocation | null, x: number): void {
    this.setUniform('uniform1f', location, [x]);
  }

  createShader(type: number): WebGLShader | null {
    this.record('createShader', [type]);
    const s: FakeShader = { kind: 'shader', id: this.nextId++, deleted: false, type, source: '', compiled: false };
    return this.made(s);
  }

  shaderSource(shader: WebGLShader, source: string): void {
    this.record('shaderSource', [shader, source]);
    (shader as FakeShader).source = source;
  }

  compileShader(shader: WebGLShader): void {
    this.record('compileShader', [shader]);
    const s = shader as FakeShader;
    s.compiled = !(this.failCompileOn !== null && s.source.includes(this.failCompileOn));
  }

  getShaderParameter(shader: WebGLShader, pname: number): unknown {
    this.record('getShaderParameter', [shader, pname]);
    return pname === this.COMPILE_STATUS ? (shader as FakeShader).compiled : null;
  }

  getShaderInfoLog(shader: WebGLShader): string | null {
    this.record('getShaderInfoLog', [shader]);
    return (shader as FakeShader).compiled ? '' : this.compileLog;
  }

  deleteShader(shader: WebGLShader | null): void {
    this.record('deleteShader', [shader]);
    if (shader) (shader as FakeObject).deleted = true;
  }

  createProgram(): WebGLProgram {
    this.record('createProgram', []);
    const p: FakeProgram = { kind: 'program', id: this.nextId++, deleted: false, shaders: [], linked: false };
    return this.made(p);
  }

  attachShader(program: WebGLProgram, shader: WebGLShader): void {
    this.record('attachShader', [program, shader]);
    (program as FakeProgram).shaders.push(shader as FakeShader);
  }

  linkProgram(program: WebGLProgram): void {
    this.record('linkProgram', [program]);
    const p = program as FakeProgram;
    const types = p.shaders.map((s) => s.type).sort();
    p.linked = p.shaders.every((s) => s.compiled) && types.join() === [this.FRAGMENT_SHADER, this.VERTEX_SHADER].sort().join();
  }

  getProgramParameter(program: WebGLProgram, pname: number): unknown {
    this.record('getProgramParameter', [program, pname]);
    return pname === this.LINK_STATUS ? (program as FakeProgram).linked : null;
  }

  getProgramInfoLog(program: WebGLProgram): string | null {
    this.record('getProgramInfoLog', [program]);
    return (program as FakeProgram).linked ? '' : 'link failed (fake-gl)';
  }

  deleteProgram(program: WebGLProgram | null): void {
    this.record('deleteProgram', [program]);
    if (program) (program as FakeObject).deleted = true;
  }

  isContextLost(): boolean {
    this.record('isContextLost', []);
    return false;
  }

  // ---------------------------------------------------------------- internals

  private record(name: string, args: unknown[]): void {
    this.calls.push({ name, args: args.map(copyArg), program: this.program, vertexArray: this.vertexArray, arrayBuffer: this.arrayBuffer });
  }

  private made<T extends FakeObject>(o: T): T {
    this.created.push(o);
    return o;
  }

  private error(message: string): void {
    this.errors.push(message);
  }

  private requireTarget(method: string, target: number): void {
    if (target !== this.ARRAY_BUFFER) this.error(`${method}: target 0x${target.toString(16)} is not ARRAY_BUFFER (the only one modelled)`);
  }

  /** The attribute pointer of `location` in the bound VAO (created on first use). */
  private pointer(location: number): AttribPointer {
    if (!this.vertexArray) {
      this.error(`attribute ${location} set up with no vertex array object bound (WebGL 2's default VAO is not modelled)`);
      return { enabled: false, size: 4, type: this.FLOAT, normalized: false, stride: 0, offset: 0, buffer: null };
    }
    let a = this.vertexArray.attribs.get(location);
    if (!a) this.vertexArray.attribs.set(location, (a = { enabled: false, size: 4, type: this.FLOAT, normalized: false, stride: 0, offset: 0, buffer: null }));
    return a;
  }

  private setUniform(name: string, location: WebGLUniformLocation | null, values: unknown[]): void {
    this.record(name, [location, ...values]);
    if (location === null) return; // GL ignores a null location silently
    const loc = location as FakeUniformLocation;
    if (loc.program !== this.program) {
      return this.error(`${name}(${loc.name}): the location belongs to program ${loc.program.id}, the program in use is ${this.program?.id ?? 'none'}`);
    }
    let values0 = this.uniformValues.get(loc.program);
    if (!values0) this.uniformValues.set(loc.program, (values0 = new Map()));
    values0.set(loc.name, values.map(copyArg));
  }

  /** The bytes srcData[srcOffset .. srcOffset + length) (elements; length 0: to the end), or null if out of range. */
  private static sourceBytes(srcData: ArrayBufferView | ArrayBuffer, srcOffset: number, length: number): Uint8Array | null {
    const view = srcData instanceof ArrayBuffer ? new Uint8Array(srcData) : srcData;
    const elementSize = 'BYTES_PER_ELEMENT' in view ? (view as unknown as { BYTES_PER_ELEMENT: number }).BYTES_PER_ELEMENT : 1;
    const elements = view.byteLength / elementSize;
    const n = length === 0 ? elements - srcOffset : length;
    if (srcOffset < 0 || n < 0 || srcOffset + n > elements) return null;
    return new Uint8Array(view.buffer, view.byteOffset + srcOffset * elementSize, n * elementSize);
  }
}
