// The notes' class MyShaders (1.8.1): the standard shader sources and initShaders, which
// compiles and links them. The sources live in public/shaders/ so a reader can open them;
// the build inlines them here, so they work from every page and any sub-path.
import vShader0 from '../../public/shaders/vShader0.vert?raw';
import fShader0 from '../../public/shaders/fShader0.frag?raw';
import vShader1 from '../../public/shaders/vShader1.vert?raw';
import fShader1 from '../../public/shaders/fShader1.frag?raw';
import vShader2 from '../../public/shaders/vShader2.vert?raw';
import fShader2 from '../../public/shaders/fShader2.frag?raw';

/** The standard shaders. 0: pass-through, 1: M, V, P with Phong shading, 2: Gouraud shading. */
export const MyShaders = { vShader0, fShader0, vShader1, fShader1, vShader2, fShader2 } as const;

/** A vertex and a fragment shader source, linked together into one program by initShaders. */
export type ShaderPair = readonly [vertexSource: string, fragmentSource: string];

/** The standard pair with Phong shading (MyShaders 1), the one most figures link. */
export const PHONG_SHADERS: ShaderPair = [MyShaders.vShader1, MyShaders.fShader1];

/** Fixed attribute locations of every shader: `layout(location = N)` (docs/architecture.md, Conventions). */
export const ATTRIB = { position: 0, color: 1, normal: 2, texCoord: 3 } as const;

/** A shader failed to compile or a program failed to link; the message carries the driver log and the source lines. */
export class ShaderError extends Error {
  override name = 'ShaderError';
}

// Compiled shaders and linked programs, shared by all demos of a page: most demos use the same
// sources, and linking is slow in SwiftShader (bench/RESULTS.md). A shared program's uniforms
// are set by several demos; the host puts back each demo's own values before its frame (host/ledger.ts).
// Compile and link status are asked once, after linking (a failed link names the shader that
// did not compile): each query waits for the driver. Cleared on context loss.
interface Linked { program: WebGLProgram; vs: WebGLShader; fs: WebGLShader; checked: boolean }
const shaderCache = new WeakMap<WebGL2RenderingContext, Map<string, WebGLShader>>();
const programCache = new WeakMap<WebGL2RenderingContext, Map<string, Linked>>();
const shared = new WeakSet<object>();

/** Forget every cached shader and program of `gl` (after a context loss the objects are gone). */
export function clearShaderCache(gl: WebGL2RenderingContext): void {
  shaderCache.delete(gl);
  programCache.delete(gl);
}

/** True for the page-wide shaders and programs of initShaders: no demo owns them. */
export function isShared(o: object): boolean {
  return shared.has(o);
}

/**
 * Compiles both shaders and links them into a program, like the notes' MyShaders.initShaders.
 * @returns the page's program of this shader pair (the same object for the same sources).
 * @throws ShaderError with the driver's log and the numbered source around the failing line.
 */
export function initShaders(gl: WebGL2RenderingContext, vertexSource: string, fragmentSource: string): WebGLProgram {
  const linked = link(gl, vertexSource, fragmentSource);
  if (!linked.checked && !gl.isContextLost()) {
    if (!gl.getProgramParameter(linked.program, gl.LINK_STATUS)) {
      const log = (gl.getProgramInfoLog(linked.program) ?? '').trim();
      programCache.get(gl)?.delete(`${vertexSource}\0${fragmentSource}`);
      gl.deleteProgram(linked.program);
      checkCompiled(gl, linked.vs, gl.VERTEX_SHADER, vertexSource);
      checkCompiled(gl, linked.fs, gl.FRAGMENT_SHADER, fragmentSource);
      throw new ShaderError(`Programm lässt sich nicht linken:\n${log}`);
    }
    linked.checked = true;
  }
  return linked.program;
}

/**
 * Starts compiling and linking a pair without asking the driver how it went (that waits for it):
 * initShaders, called later with the same sources, finds the program and asks then.
 */
export function startLinking(gl: WebGL2RenderingContext, [vertexSource, fragmentSource]: ShaderPair): void {
  link(gl, vertexSource, fragmentSource);
}

function link(gl: WebGL2RenderingContext, vertexSource: string, fragmentSource: string): Linked {
  let cache = programCache.get(gl);
  if (!cache) programCache.set(gl, (cache = new Map()));
  const key = `${vertexSource}\0${fragmentSource}`;
  const cached = cache.get(key);
  if (cached) return cached;
  const vs = compile(gl, gl.VERTEX_SHADER, vertexSource);
  const fs = compile(gl, gl.FRAGMENT_SHADER, fragmentSource);
  const program = gl.createProgram();
  gl.attachShader(program, vs);
  gl.attachShader(program, fs);
  gl.linkProgram(program);
  shared.add(program);
  const linked = { program, vs, fs, checked: false };
  cache.set(key, linked);
  return linked;
}

function compile(gl: WebGL2RenderingContext, type: GLenum, source: string): WebGLShader {
  let cache = shaderCache.get(gl);
  if (!cache) shaderCache.set(gl, (cache = new Map()));
  const key = `${type}\n${source}`;
  const cached = cache.get(key);
  if (cached) return cached;

  const shader = gl.createShader(type);
  if (!shader) throw new ShaderError('createShader fehlgeschlagen (Kontext verloren?)');
  gl.shaderSource(shader, source);
  gl.compileShader(shader);
  shared.add(shader);
  cache.set(key, shader);
  return shader;
}

/** Throws the compiler's message for a shader that did not compile (and forgets it). */
function checkCompiled(gl: WebGL2RenderingContext, shader: WebGLShader, type: GLenum, source: string): void {
  if (gl.getShaderParameter(shader, gl.COMPILE_STATUS)) return;
  const log = (gl.getShaderInfoLog(shader) ?? '').trim();
  shaderCache.get(gl)?.delete(`${type}\n${source}`);
  gl.deleteShader(shader);
  const kind = type === gl.VERTEX_SHADER ? 'Vertex-Shader' : 'Fragment-Shader';
  throw new ShaderError(`${kind}: Übersetzung fehlgeschlagen\n${log}\n\n${excerpt(source, log)}`);
}

/**
 * The source with line numbers around the first line the log names ("ERROR: 0:12: ..."),
 * that line marked with '>' and underlined with '^' (after twgl.js).
 */
export function excerpt(source: string, log: string, context = 3): string {
  const lines = source.split('\n');
  const match = /ERROR:\s*\d+:(\d+)/.exec(log);
  const bad = match ? Number(match[1]) : 0;
  const from = bad > 0 ? Math.max(1, bad - context) : 1;
  const to = bad > 0 ? Math.min(lines.length, bad + context) : lines.length;
  const width = String(to).length;
  const out: string[] = [];
  for (let n = from; n <= to; n++) {
    const text = lines[n - 1] ?? '';
    out.push(`${n === bad ? '>' : ' '} ${String(n).padStart(width)} | ${text}`);
    if (n === bad) {
      const indent = /^\s*/.exec(text)?.[0] ?? '';
      out.push(`  ${' '.repeat(width)} | ${indent}${'^'.repeat(Math.max(1, text.trim().length))}`);
    }
  }
  return out.join('\n');
}
