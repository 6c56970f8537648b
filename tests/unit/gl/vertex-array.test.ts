// VertexArray against the recording fake context: what reaches GL (the uploaded floats, the
// attribute layout the shaders read, the draw calls), not the class's private fields. Expected
// values are written out by hand; the layout is the one of README.md / vertex-array.ts:
// 12 floats per vertex, x y z | r g b a | nx ny nz | u v.
import { beforeEach, describe, expect, it } from 'vitest';
import { initShaders, MyShaders } from '../../../src/gl/shaders';
import { VertexArray } from '../../../src/gl/vertex-array';
import { FakeGL, type GLCall } from './fake-gl';

let fake: FakeGL;
let gl: WebGL2RenderingContext;
let program: WebGLProgram;

beforeEach(() => {
  fake = new FakeGL();
  gl = fake.gl;
  program = initShaders(gl, MyShaders.vShader1, MyShaders.fShader1);
});

/** The floats a bufferSubData call transferred (WebGL 2: length 0 means up to the end of the source). */
function transferred(call: GLCall): number[] {
  const [, , src, srcOffset, length] = call.args as [number, number, Float32Array, number, number];
  return Array.from(src.subarray(srcOffset, length === 0 ? src.length : srcOffset + length));
}

function lastUpload(): number[] {
  const calls = fake.callsOf('bufferSubData');
  expect(calls.length).toBeGreaterThan(0);
  return transferred(calls[calls.length - 1]!);
}

/** The array's VAO and buffer: the only ones the fake handed out after initShaders. */
function vaoOf(): WebGLVertexArrayObject {
  const vaos = fake.createdOf('vertexArray');
  expect(vaos).toHaveLength(1);
  return vaos[0]!;
}

describe('VertexArray: set-up', () => {
  it('one VAO over one buffer of maxVerts * 48 bytes; locations 0..3 read 3, 4, 3, 2 floats at byte offsets 0, 12, 28, 40, stride 48', () => {
    new VertexArray(gl, program, 10);
    const vao = vaoOf();
    const [buffer] = fake.createdOf('buffer');
    expect(fake.callsOf('bufferData').map((c) => c.args.slice(0, 3))).toEqual([[fake.ARRAY_BUFFER, 480, fake.DYNAMIC_DRAW]]);
    const expected = [
      [0, 3, 0],
      [1, 4, 12],
      [2, 3, 28],
      [3, 2, 40],
    ];
    for (const [location, size, offset] of expected) {
      expect(fake.attrib(vao, location!)).toEqual({ enabled: true, size, type: fake.FLOAT, normalized: false, stride: 48, offset, buffer });
    }
    // nothing stays bound for the next user of the shared context
    expect(fake.callsOf('bindVertexArray').at(-1)!.args).toEqual([null]);
    expect(fake.callsOf('bindBuffer').at(-1)!.args).toEqual([fake.ARRAY_BUFFER, null]);
    expect(fake.errors).toEqual([]);
  });

  it('maxVerts must be a positive integer', () => {
    expect(() => new VertexArray(gl, program, 0)).toThrow(RangeError);
    expect(() => new VertexArray(gl, program, 2.5)).toThrow(RangeError);
  });
});

describe('VertexArray.putVertex', () => {
  it('a vertex beyond maxVerts throws a RangeError that names the limit; the vertices before stay', () => {
    const va = new VertexArray(gl, program, 3);
    va.putVertex(0, 0, 0);
    va.putVertex(1, 0, 0);
    va.putVertex(0, 1, 0);
    expect(() => va.putVertex(0, 0, 1)).toThrow(RangeError);
    expect(() => va.putVertex(0, 0, 1)).toThrow(/maxVerts = 3\b/);
    expect(va.size).toBe(3);
  });
});

describe('VertexArray.copyBuffer', () => {
  it('uploads exactly the vertices put, each with the colour, normal and texcoord current when it was put', () => {
    const va = new VertexArray(gl, program, 8);
    va.putVertex(1, 2, 3); //                 defaults: colour white, normal (0, 0, 1), texcoord (0, 0)
    va.setColor(1, 0.5, 0.25);
    va.setNormal(0, 1, 0);
    va.setTexCoord(0.75, 1);
    va.putVertex(-4, 5, -6);
    va.setColor(0, 0, 1, 0.5); //              only colour changes; normal and texcoord carry over
    va.putVertex(7, 8, 9);
    va.copyBuffer(gl);

    const calls = fake.callsOf('bufferSubData');
    expect(calls).toHaveLength(1);
    expect(calls[0]!.args[0]).toBe(fake.ARRAY_BUFFER);
    expect(calls[0]!.args[1]).toBe(0);
    expect(calls[0]!.arrayBuffer).toBe(fake.createdOf('buffer')[0]);
    // x y z | r g b a | nx ny nz | u v
    expect(transferred(calls[0]!)).toEqual([
      1, 2, 3,    1, 1, 1, 1,        0, 0, 1,   0, 0,
      -4, 5, -6,  1, 0.5, 0.25, 1,   0, 1, 0,   0.75, 1,
      7, 8, 9,    0, 0, 1, 0.5,      0, 1, 0,   0.75, 1,
    ]);
    expect(fake.errors).toEqual([]);
  });

  it('the shader inputs through the VAO: position (x, y, z, 1) with w = 1, colour, normal, texcoord per vertex', () => {
    const va = new VertexArray(gl, program, 4);
    va.setColor(0.25, 0.5, 0.75);
    va.setNormal(1, 0, 0);
    va.setTexCoord(0.5, 0.25);
    va.putVertex(2, -3, 4);
    va.setColor(1, 0, 0, 0);
    va.setNormal(0, 0, -1);
    va.setTexCoord(1, 0);
    va.putVertex(-1, 0.5, 8);
    va.copyBuffer(gl);
    const vao = vaoOf();
    // vec4 inputs: the components not in the buffer come from (0, 0, 0, 1)
    expect(fake.vertexInput(vao, 0, 0)).toEqual([2, -3, 4, 1]);
    expect(fake.vertexInput(vao, 1, 0)).toEqual([0.25, 0.5, 0.75, 1]);
    expect(fake.vertexInput(vao, 2, 0)).toEqual([1, 0, 0, 1]);
    expect(fake.vertexInput(vao, 3, 0)).toEqual([0.5, 0.25, 0, 1]);
    expect(fake.vertexInput(vao, 0, 1)).toEqual([-1, 0.5, 8, 1]);
    expect(fake.vertexInput(vao, 1, 1)).toEqual([1, 0, 0, 0]);
    expect(fake.vertexInput(vao, 2, 1)).toEqual([0, 0, -1, 1]);
    expect(fake.vertexInput(vao, 3, 1)).toEqual([1, 0, 0, 1]);
  });

  it('a copy after a rewind sends only the new vertices; an empty array sends nothing', () => {
    const va = new VertexArray(gl, program, 16);
    va.putVertex(1, 1, 1);
    va.putVertex(2, 2, 2);
    va.copyBuffer(gl);
    va.rewindBuffer(gl);
    va.setColor(0, 1, 0);
    va.putVertex(3, 3, 3);
    va.copyBuffer(gl);
    expect(lastUpload()).toEqual([3, 3, 3, 0, 1, 0, 1, 0, 0, 1, 0, 0]);

    // Nothing put: no bytes may reach GL. (bufferSubData with length 0 would send the whole
    // 16-vertex CPU array, stale vertices included.)
    va.rewindBuffer(gl);
    fake.clearLog();
    va.copyBuffer(gl);
    const sent = fake.callsOf('bufferSubData').flatMap(transferred);
    expect(sent).toEqual([]);
  });
});

describe('VertexArray.drawArrays', () => {
  it('draws the copied count with the given mode, from the array\'s VAO and program', () => {
    const va = new VertexArray(gl, program, 8);
    va.putVertex(0, 0, 0);
    va.putVertex(1, 0, 0);
    va.putVertex(0, 1, 0);
    va.copyBuffer(gl);
    gl.useProgram(null); // someone else left no program in use
    va.drawArrays(gl, gl.TRIANGLES);
    const draws = fake.callsOf('drawArrays');
    expect(draws.map((c) => c.args)).toEqual([[fake.TRIANGLES, 0, 3]]);
    expect(draws[0]!.program).toBe(program);
    expect(draws[0]!.vertexArray).toBe(vaoOf());
    expect(fake.callsOf('bindVertexArray').at(-1)!.args).toEqual([null]);
    expect(fake.errors).toEqual([]);
  });

  it('vertices put but not copied are not drawn', () => {
    const va = new VertexArray(gl, program, 8);
    va.putVertex(0, 0, 0);
    va.putVertex(1, 0, 0);
    va.copyBuffer(gl);
    va.putVertex(2, 0, 0);
    va.drawArrays(gl, gl.LINE_STRIP);
    expect(fake.callsOf('drawArrays').map((c) => c.args)).toEqual([[fake.LINE_STRIP, 0, 2]]);
    // and before any copy nothing at all
    const fresh = new VertexArray(gl, program, 8);
    fresh.putVertex(0, 0, 0);
    fresh.drawArrays(gl, gl.POINTS);
    expect(fake.callsOf('drawArrays').at(-1)!.args).toEqual([fake.POINTS, 0, 0]);
  });
});

describe('VertexArray.drawArrays2', () => {
  function fourCopied(): VertexArray {
    const va = new VertexArray(gl, program, 8);
    for (let i = 0; i < 4; i++) va.putVertex(i, 0, 0);
    va.copyBuffer(gl);
    return va;
  }

  it('draws the range start .. start + count - 1 of the copied vertices', () => {
    const va = fourCopied();
    va.drawArrays2(gl, gl.LINES, 1, 2);
    va.drawArrays2(gl, gl.LINE_LOOP, 0, 4);
    va.drawArrays2(gl, gl.POINTS, 4, 0); // empty range at the end: allowed, draws nothing
    expect(fake.callsOf('drawArrays').map((c) => c.args)).toEqual([
      [fake.LINES, 1, 2],
      [fake.LINE_LOOP, 0, 4],
      [fake.POINTS, 4, 0],
    ]);
    expect(fake.errors).toEqual([]);
  });

  it('a range outside the copied vertices throws a RangeError and draws nothing', () => {
    const va = fourCopied();
    expect(() => va.drawArrays2(gl, gl.LINES, 2, 3)).toThrow(RangeError); //  vertex 4 does not exist
    expect(() => va.drawArrays2(gl, gl.LINES, 2, 3)).toThrow(/4 copied/);
    expect(() => va.drawArrays2(gl, gl.LINES, 5, 0)).toThrow(RangeError);
    expect(() => va.drawArrays2(gl, gl.LINES, -1, 2)).toThrow(RangeError);
    expect(() => va.drawArrays2(gl, gl.LINES, 0, -1)).toThrow(RangeError);
    expect(fake.callsOf('drawArrays')).toEqual([]);
  });

  it('start and count must be integers: NaN and fractions throw instead of being truncated by GL', () => {
    const va = fourCopied();
    expect(() => va.drawArrays2(gl, gl.LINES, Number.NaN, 2)).toThrow(RangeError);
    expect(() => va.drawArrays2(gl, gl.LINES, 0, Number.NaN)).toThrow(RangeError);
    expect(() => va.drawArrays2(gl, gl.LINES, 0.5, 2)).toThrow(RangeError);
    expect(() => va.drawArrays2(gl, gl.LINES, 0, 2.5)).toThrow(RangeError);
    expect(() => va.drawArrays2(gl, gl.LINES, 0, Infinity)).toThrow(RangeError);
    expect(fake.callsOf('drawArrays')).toEqual([]);
  });

  it('after a rewind and a smaller copy, the old vertices are out of range', () => {
    const va = fourCopied();
    va.rewindBuffer(gl);
    va.putVertex(9, 9, 9);
    va.putVertex(8, 8, 8);
    va.copyBuffer(gl);
    expect(() => va.drawArrays2(gl, gl.LINES, 0, 3)).toThrow(RangeError);
    va.drawArrays(gl, gl.LINES);
    expect(fake.callsOf('drawArrays').map((c) => c.args)).toEqual([[fake.LINES, 0, 2]]);
  });
});

describe('VertexArray.rewindBuffer', () => {
  it('empties the array: size 0, and the next vertex goes to position 0', () => {
    const va = new VertexArray(gl, program, 3);
    va.putVertex(1, 1, 1);
    va.putVertex(2, 2, 2);
    va.putVertex(3, 3, 3);
    va.rewindBuffer(gl);
    expect(va.size).toBe(0);
    va.putVertex(4, 5, 6); // would throw if the array were still full
    expect(va.size).toBe(1);
    va.copyBuffer(gl);
    expect(lastUpload().slice(0, 3)).toEqual([4, 5, 6]);
    expect(lastUpload()).toHaveLength(12);
  });
});

describe('VertexArray.drawAxis', () => {
  it('draws the three positive axes of lengths a, b, c as 3 lines from the origin in the current colour', () => {
    const va = new VertexArray(gl, program, 8);
    va.putVertex(5, 5, 5); // thrown away: drawAxis rewinds first
    va.setColor(1, 1, 0);
    va.drawAxis(gl, 1, 2, 3);
    expect(fake.callsOf('drawArrays').map((c) => c.args)).toEqual([[fake.LINES, 0, 6]]);
    const vao = vaoOf();
    const ends = [
      [0, 0, 0, 1], [1, 0, 0, 1], // x-axis, length 1
      [0, 0, 0, 1], [0, 2, 0, 1], // y-axis, length 2
      [0, 0, 0, 1], [0, 0, 3, 1], // z-axis, length 3
    ];
    ends.forEach((p, i) => {
      expect(fake.vertexInput(vao, 0, i)).toEqual(p);
      expect(fake.vertexInput(vao, 1, i)).toEqual([1, 1, 0, 1]);
    });
    expect(va.size).toBe(6);
    expect(fake.errors).toEqual([]);
  });

  it('needs room for 6 vertices', () => {
    const va = new VertexArray(gl, program, 5);
    expect(() => va.drawAxis(gl, 1, 1, 1)).toThrow(RangeError);
    expect(fake.callsOf('drawArrays')).toEqual([]);
  });
});
