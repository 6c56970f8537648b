// A recording stand-in for WebGL2RenderingContext, enough for VertexArray, Transform and
// initShaders to run in Node. Every call is logged with copies of its arguments (typed arrays
// are copied at the moment of the call, so later changes of the caller's array do not show).
// Besides the log the fake keeps the little state a test needs to ask "what would the GPU see":
// the bindings, the bytes of each buffer, the attribute pointers of each vertex array object,
// the last value of each uniform. Misuse that a real context reports with an error code
// (a uniform for a program that is not in use, a draw reading past the end of a buffer, ...)
// lands in `errors`, so a test can require it to be empty. The fixed-function state that
// resetState (host/reset-state.ts) restores is kept in `state`, one entry per piece of state, starting at
// WebGL's defaults (`FakeGL.defaultState()`), so a test can compare it after a reset.

export type FakeKind = 'buffer' | 'vertexArray' | 'shader' | 'program' | 'texture' | 'framebuffer' | 'renderbuffer' | 'sampler' | 'query';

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
  readonly UNIFORM_BUFFER = 0x8a11;
  readonly PIXEL_UNPACK_BUFFER = 0x88ec;
  readonly FRAMEBUFFER = 0x8d40;
  readonly RENDERBUFFER = 0x8d41;
  readonly COLOR_BUFFER_BIT = 0x4000;
  readonly DEPTH_BUFFER_BIT = 0x0100;
  readonly STENCIL_BUFFER_BIT = 0x0400;
  // capabilities (enable / disable)
  readonly BLEND = 0x0be2;
  readonly CULL_FACE = 0x0b44;
  readonly DEPTH_TEST = 0x0b71;
  readonly DITHER = 0x0bd0;
  readonly POLYGON_OFFSET_FILL = 0x8037;
  readonly RASTERIZER_DISCARD = 0x8c89;
  readonly SAMPLE_ALPHA_TO_COVERAGE = 0x809e;
  readonly SAMPLE_COVERAGE = 0x80a0;
  readonly SCISSOR_TEST = 0x0c11;
  readonly STENCIL_TEST = 0x0b90;
  // function and operation values
  readonly NEVER = 0x0200;
  readonly LESS = 0x0201;
  readonly ALWAYS = 0x0207;
  readonly ZERO = 0;
  readonly ONE = 1;
  readonly SRC_ALPHA = 0x0302;
  readonly ONE_MINUS_SRC_ALPHA = 0x0303;
  readonly FUNC_ADD = 0x8006;
  readonly FUNC_SUBTRACT = 0x800a;
  readonly KEEP = 0x1e00;
  readonly REPLACE = 0x1e01;
  readonly INCR = 0x1e02;
  readonly FRONT = 0x0404;
  readonly BACK = 0x0405;
  readonly FRONT_AND_BACK = 0x0408;
  readonly CW = 0x0900;
  readonly CCW = 0x0901;
  // textures and pixel storage
  readonly TEXTURE_2D = 0x0de1;
  readonly TEXTURE_CUBE_MAP = 0x8513;
  readonly TEXTURE_3D = 0x806f;
  readonly TEXTURE_2D_ARRAY = 0x8c1a;
  readonly TEXTURE0 = 0x84c0;
  readonly UNPACK_FLIP_Y_WEBGL = 0x9240;
  readonly UNPACK_PREMULTIPLY_ALPHA_WEBGL = 0x9241;
  readonly UNPACK_ALIGNMENT = 0x0cf5;
  readonly PACK_ALIGNMENT = 0x0d05;
  /** Texture units modelled (WebGL 2 guarantees at least 16). */
  static readonly TEXTURE_UNITS = 16;

  /**
   * The fixed-function state after context creation (WebGL 2 specification), keyed by what it is:
   * 'enabled:0x0be2' for a capability, 'texture:3:0x0de1' for unit 3's TEXTURE_2D binding, ...
   */
  static defaultState(): Map<string, unknown> {
    const g = new FakeGL();
    return g.state;
  }

  /** The fixed-function state now (see defaultState). */
  readonly state = new Map<string, unknown>();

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

  constructor() {
    const ones = 0xffffffff;
    const entries: [string, unknown][] = [
      ['framebuffer', null], ['renderbuffer', null], ['viewport', [0, 0, 300, 150]], ['scissor', [0, 0, 300, 150]],
      ['clearColor', [0, 0, 0, 0]], ['clearDepth', 1], ['clearStencil', 0], ['colorMask', [true, true, true, true]],
      ['depthMask', true], ['depthFunc', this.LESS], ['depthRange', [0, 1]],
      ['blendFunc', [this.ONE, this.ZERO, this.ONE, this.ZERO]], ['blendEquation', [this.FUNC_ADD, this.FUNC_ADD]], ['blendColor', [0, 0, 0, 0]],
      ['cullFace', this.BACK], ['frontFace', this.CCW], ['polygonOffset', [0, 0]],
      ['stencilFunc:front', [this.ALWAYS, 0, ones]], ['stencilFunc:back', [this.ALWAYS, 0, ones]],
      ['stencilOp:front', [this.KEEP, this.KEEP, this.KEEP]], ['stencilOp:back', [this.KEEP, this.KEEP, this.KEEP]],
      ['stencilMask:front', ones], ['stencilMask:back', ones], ['lineWidth', 1],
      ['program', null], ['vertexArray', null], [`buffer:${hex(this.ARRAY_BUFFER)}`, null], [`buffer:${hex(this.UNIFORM_BUFFER)}`, null],
      [`buffer:${hex(this.PIXEL_UNPACK_BUFFER)}`, null], ['activeTexture', this.TEXTURE0],
      [`pixelStore:${hex(this.UNPACK_FLIP_Y_WEBGL)}`, false], [`pixelStore:${hex(this.UNPACK_PREMULTIPLY_ALPHA_WEBGL)}`, false],
      [`pixelStore:${hex(this.UNPACK_ALIGNMENT)}`, 4], [`pixelStore:${hex(this.PACK_ALIGNMENT)}`, 4],
    ];
    for (const cap of [this.BLEND, this.CULL_FACE, this.DEPTH_TEST, this.POLYGON_OFFSET_FILL, this.RASTERIZER_DISCARD,
      this.SAMPLE_ALPHA_TO_COVERAGE, this.SAMPLE_COVERAGE, this.SCISSOR_TEST, this.STENCIL_TEST]) entries.push([`enabled:${hex(cap)}`, false]);
    entries.push([`enabled:${hex(this.DITHER)}`, true]);
    for (let unit = 0; unit < FakeGL.TEXTURE_UNITS; unit++) {
      for (const target of this.textureTargets()) entries.push([`texture:${unit}:${hex(target)}`, null]);
      entries.push([`sampler:${unit}`, null]);
    }
    for (const [k, v] of entries) this.state.set(k, v);
  }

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
    if (target !== this.ARRAY_BUFFER && target !== this.UNIFORM_BUFFER && target !== this.PIXEL_UNPACK_BUFFER) {
      return this.error(`bindBuffer: target 0x${target.toString(16)} is not modelled`);
    }
    this.requireKind('bindBuffer', buffer, 'buffer');
    this.state.set(`buffer:${hex(target)}`, buffer);
    if (target === this.ARRAY_BUFFER) this.arrayBuffer = buffer as FakeBuffer | null;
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
    this.state.set('vertexArray', vertexArray);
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
    this.state.set('program', program);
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
    this.remove('deleteShader', shader, 'shader');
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
    this.remove('deleteProgram', program, 'program');
  }

  deleteBuffer(buffer: WebGLBuffer | null): void {
    this.remove('deleteBuffer', buffer, 'buffer');
  }

  deleteVertexArray(vertexArray: WebGLVertexArrayObject | null): void {
    this.remove('deleteVertexArray', vertexArray, 'vertexArray');
  }

  createTexture(): WebGLTexture { return this.plain('createTexture', 'texture'); }
  deleteTexture(o: WebGLTexture | null): void { this.remove('deleteTexture', o, 'texture'); }
  createFramebuffer(): WebGLFramebuffer { return this.plain('createFramebuffer', 'framebuffer'); }
  deleteFramebuffer(o: WebGLFramebuffer | null): void { this.remove('deleteFramebuffer', o, 'framebuffer'); }
  createRenderbuffer(): WebGLRenderbuffer { return this.plain('createRenderbuffer', 'renderbuffer'); }
  deleteRenderbuffer(o: WebGLRenderbuffer | null): void { this.remove('deleteRenderbuffer', o, 'renderbuffer'); }
  createSampler(): WebGLSampler { return this.plain('createSampler', 'sampler'); }
  deleteSampler(o: WebGLSampler | null): void { this.remove('deleteSampler', o, 'sampler'); }
  createQuery(): WebGLQuery { return this.plain('createQuery', 'query'); }
  deleteQuery(o: WebGLQuery | null): void { this.remove('deleteQuery', o, 'query'); }

  drawElements(...args: unknown[]): void { this.record('drawElements', args); }
  drawArraysInstanced(...args: unknown[]): void { this.record('drawArraysInstanced', args); }
  drawElementsInstanced(...args: unknown[]): void { this.record('drawElementsInstanced', args); }
  drawRangeElements(...args: unknown[]): void { this.record('drawRangeElements', args); }
  clear(mask: number): void { this.record('clear', [mask]); }
  flush(): void { this.record('flush', []); }
  getContextAttributes(): WebGLContextAttributes {
    this.record('getContextAttributes', []);
    return { alpha: false, antialias: false, depth: true, stencil: false, premultipliedAlpha: true, preserveDrawingBuffer: false };
  }
  /** No multisampled renderbuffers here: the host draws every frame straight into the drawing buffer. */
  getInternalformatParameter(...args: unknown[]): Int32Array {
    this.record('getInternalformatParameter', args);
    return new Int32Array(0);
  }
  getExtension(name: string): unknown {
    this.record('getExtension', [name]);
    return name === 'WEBGL_lose_context' ? { loseContext() {}, restoreContext() {} } : null;
  }

  // the fixed-function state (see defaultState)
  bindFramebuffer(target: number, o: WebGLFramebuffer | null): void { this.setState('bindFramebuffer', 'framebuffer', o, [target, o]); }
  bindRenderbuffer(target: number, o: WebGLRenderbuffer | null): void { this.setState('bindRenderbuffer', 'renderbuffer', o, [target, o]); }
  viewport(...box: number[]): void { this.setState('viewport', 'viewport', box); }
  scissor(...box: number[]): void { this.setState('scissor', 'scissor', box); }
  enable(cap: number): void { this.setState('enable', `enabled:${hex(cap)}`, true, [cap]); }
  disable(cap: number): void { this.setState('disable', `enabled:${hex(cap)}`, false, [cap]); }
  clearColor(...rgba: number[]): void { this.setState('clearColor', 'clearColor', rgba); }
  clearDepth(d: number): void { this.setState('clearDepth', 'clearDepth', d); }
  clearStencil(s: number): void { this.setState('clearStencil', 'clearStencil', s); }
  colorMask(...rgba: boolean[]): void { this.setState('colorMask', 'colorMask', rgba); }
  depthMask(on: boolean): void { this.setState('depthMask', 'depthMask', on); }
  depthFunc(f: number): void { this.setState('depthFunc', 'depthFunc', f); }
  depthRange(near: number, far: number): void { this.setState('depthRange', 'depthRange', [near, far]); }
  blendFunc(src: number, dst: number): void { this.setState('blendFunc', 'blendFunc', [src, dst, src, dst]); }
  blendFuncSeparate(...f: number[]): void { this.setState('blendFuncSeparate', 'blendFunc', f); }
  blendEquation(e: number): void { this.setState('blendEquation', 'blendEquation', [e, e]); }
  blendEquationSeparate(rgb: number, alpha: number): void { this.setState('blendEquationSeparate', 'blendEquation', [rgb, alpha]); }
  blendColor(...rgba: number[]): void { this.setState('blendColor', 'blendColor', rgba); }
  cullFace(mode: number): void { this.setState('cullFace', 'cullFace', mode); }
  frontFace(mode: number): void { this.setState('frontFace', 'frontFace', mode); }
  polygonOffset(factor: number, units: number): void { this.setState('polygonOffset', 'polygonOffset', [factor, units]); }
  lineWidth(w: number): void { this.setState('lineWidth', 'lineWidth', w); }
  stencilFunc(...f: number[]): void { this.stencil('stencilFunc', this.FRONT_AND_BACK, f); }
  stencilFuncSeparate(face: number, ...f: number[]): void { this.stencil('stencilFunc', face, f); }
  stencilOp(...ops: number[]): void { this.stencil('stencilOp', this.FRONT_AND_BACK, ops); }
  stencilOpSeparate(face: number, ...ops: number[]): void { this.stencil('stencilOp', face, ops); }
  stencilMask(mask: number): void { this.stencil('stencilMask', this.FRONT_AND_BACK, mask); }
  stencilMaskSeparate(face: number, mask: number): void { this.stencil('stencilMask', face, mask); }
  pixelStorei(pname: number, value: number | boolean): void { this.setState('pixelStorei', `pixelStore:${hex(pname)}`, value, [pname, value]); }

  activeTexture(unit: number): void {
    this.record('activeTexture', [unit]);
    const index = unit - this.TEXTURE0;
    if (index < 0 || index >= FakeGL.TEXTURE_UNITS) return this.error(`activeTexture: unit 0x${unit.toString(16)} out of range`);
    this.state.set('activeTexture', unit);
  }

  bindTexture(target: number, texture: WebGLTexture | null): void {
    this.record('bindTexture', [target, texture]);
    if (!this.textureTargets().includes(target)) return this.error(`bindTexture: target 0x${target.toString(16)} is not a texture target`);
    this.requireKind('bindTexture', texture, 'texture');
    this.state.set(`texture:${(this.state.get('activeTexture') as number) - this.TEXTURE0}:${hex(target)}`, texture);
  }

  bindSampler(unit: number, sampler: WebGLSampler | null): void {
    this.record('bindSampler', [unit, sampler]);
    if (unit < 0 || unit >= FakeGL.TEXTURE_UNITS) return this.error(`bindSampler: unit ${unit} out of range`);
    this.requireKind('bindSampler', sampler, 'sampler');
    this.state.set(`sampler:${unit}`, sampler);
  }

  isContextLost(): boolean {
    this.record('isContextLost', []);
    return false;
  }

  // ---------------------------------------------------------------- internals

  private textureTargets(): number[] {
    return [this.TEXTURE_2D, this.TEXTURE_CUBE_MAP, this.TEXTURE_3D, this.TEXTURE_2D_ARRAY];
  }

  private setState(method: string, key: string, value: unknown, args: unknown[] = value as unknown[]): void {
    this.record(method, Array.isArray(args) ? args : [args]);
    this.state.set(key, value);
  }

  private stencil(what: 'stencilFunc' | 'stencilOp' | 'stencilMask', face: number, value: unknown): void {
    this.record(what, [face, value]);
    if (face !== this.BACK) this.state.set(`${what}:front`, value);
    if (face !== this.FRONT) this.state.set(`${what}:back`, value);
  }

  /** create* of an object that only has to exist and be deleted. */
  private plain(method: string, kind: FakeKind): FakeObject {
    this.record(method, []);
    return this.made({ kind, id: this.nextId++, deleted: false });
  }

  /** delete*: GL refuses (INVALID_OPERATION) an object of another kind. */
  private remove(method: string, o: unknown, kind: FakeKind): void {
    this.record(method, [o]);
    if (o === null) return;
    if (!this.requireKind(method, o, kind)) return;
    const obj = o as FakeObject;
    if (obj.deleted) return this.error(`${method}: ${kind} ${obj.id} was deleted before`);
    obj.deleted = true;
  }

  /** Whether `o` is null or a live object of `kind`; records an error if not. */
  private requireKind(method: string, o: unknown, kind: FakeKind): boolean {
    if (o === null) return true;
    const obj = o as FakeObject;
    if (obj?.kind !== kind) {
      this.error(`${method}: given a ${obj?.kind ?? typeof o} ${obj?.id ?? ''} instead of a ${kind}`.trim());
      return false;
    }
    return true;
  }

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

function hex(n: number): string {
  return `0x${n.toString(16).padStart(4, '0')}`;
}
