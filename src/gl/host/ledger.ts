// Which demo owns which GL object, and which uniform values each demo set. Every demo of a page
// draws with one shared context, so the ledger wraps that context's create, delete, useProgram
// and uniform functions once and records what they do on behalf of the owner named by `as`:
// a disposed demo's objects are deleted (release), and the uniforms a demo set in a program the
// page shares (shaders.ts) are put back before its frame when another demo changed them since
// (restoreUniforms).
import { isShared } from '../shaders';

type Kind = 'buffers' | 'textures' | 'programs' | 'vertexArrays' | 'framebuffers' | 'renderbuffers' | 'shaders' | 'samplers' | 'queries';
const KINDS: [string, Kind][] = [
  ['Buffer', 'buffers'], ['Texture', 'textures'], ['Program', 'programs'], ['VertexArray', 'vertexArrays'],
  ['Framebuffer', 'framebuffers'], ['Renderbuffer', 'renderbuffers'], ['Shader', 'shaders'],
  ['Sampler', 'samplers'], ['Query', 'queries'],
];
const UNIFORM_SETTERS = [1, 2, 3, 4].flatMap((n) => ['f', 'i', 'ui', 'fv', 'iv', 'uiv'].map((t) => `uniform${n}${t}`))
  .concat(['2fv', '3fv', '4fv', '2x3fv', '3x2fv', '2x4fv', '4x2fv', '3x4fv', '4x3fv'].map((t) => `uniformMatrix${t}`));
const DRAWS = ['drawArrays', 'drawElements', 'drawArraysInstanced', 'drawElementsInstanced', 'drawRangeElements'];

type Calls = Record<string, (...args: unknown[]) => unknown>;

export class Ledger<Owner extends object> {
  /** Live GL objects by kind. */
  readonly counts: Record<Kind, number> = {
    buffers: 0, textures: 0, programs: 0, vertexArrays: 0, framebuffers: 0, renderbuffers: 0, shaders: 0, samplers: 0, queries: 0,
  };
  drawCalls = 0;
  /** linkProgram calls: one per shader pair of the page (programs are shared, shaders.ts). */
  links = 0;
  private owner: Owner | null = null;
  private readonly objects = new Map<object, { kind: Kind; owner: Owner | null }>();
  private readonly owned = new Map<Owner, Set<object>>();
  private readonly deleters = new Map<Kind, (o: object) => void>();
  /** The uniform values each owner set, per program and uniform name. */
  private readonly uniforms = new Map<Owner, Map<WebGLProgram, Map<unknown, () => void>>>();
  /** Which owner set a program's uniforms last. */
  private readonly uniformsBy = new WeakMap<WebGLProgram, Owner>();
  private readonly uniformNames = new WeakMap<WebGLUniformLocation, string>();
  private readonly drawnWith = new Set<WebGLProgram>();
  private inUse: WebGLProgram | null = null;

  /** Runs `work` with what it creates and sets recorded as `owner`'s; null: the page's own, nobody's to release. */
  as<T>(owner: Owner | null, work: () => T): T {
    const before = this.owner;
    this.owner = owner;
    try {
      return work();
    } finally {
      this.owner = before;
    }
  }

  /** The owner `as` runs for right now; null outside it. */
  current(): Owner | null {
    return this.owner;
  }

  /** Programs an owner has drawn with (useProgram inside `as`), since the context was made or lost. */
  programsDrawnWith(): ReadonlySet<WebGLProgram> {
    return this.drawnWith;
  }

  /** Deletes every GL object `owner` created (not the page's shared programs); with no `gl` (lost), only forgets them. */
  release(gl: WebGL2RenderingContext | null, owner: Owner): void {
    if (gl) {
      for (const o of [...(this.owned.get(owner) ?? [])]) {
        if (isShared(o)) continue;     // the page's programs outlive the demo that linked them first
        const kind = this.objects.get(o)?.kind;
        if (kind) this.deleters.get(kind)?.(o);    // an object never recorded is not guessed at
      }
    }
    this.owned.delete(owner);
    this.uniforms.delete(owner);
  }

  /** Puts back the uniform values of `owner` in each shared program another owner set since. */
  restoreUniforms(gl: WebGL2RenderingContext, owner: Owner): void {
    const programs = this.uniforms.get(owner);
    if (!programs) return;
    for (const [program, values] of programs) {
      if (this.uniformsBy.get(program) === owner) continue;
      gl.useProgram(program);
      for (const set of values.values()) set();
      this.uniformsBy.set(program, owner);
    }
    gl.useProgram(null);
  }

  /** The context was lost: every object is gone with it. */
  forget(): void {
    this.objects.clear();
    this.owned.clear();
    this.uniforms.clear();
    this.drawnWith.clear();
    for (const k of Object.keys(this.counts) as Kind[]) this.counts[k] = 0;
  }

  /** Wraps the context's create/delete, useProgram, uniform and draw functions (once per context). */
  instrument(gl: WebGL2RenderingContext): void {
    const g = gl as unknown as Calls;
    for (const [name, kind] of KINDS) this.recordObjects(g, name, kind);
    const useProgram = g.useProgram!.bind(gl);
    g.useProgram = (p: unknown) => {
      this.inUse = p as WebGLProgram | null;
      if (this.owner && p) this.drawnWith.add(p as WebGLProgram);
      return useProgram(p);
    };
    const getLocation = g.getUniformLocation!.bind(gl);
    g.getUniformLocation = (p: unknown, name: unknown) => {
      const loc = getLocation(p, name);
      if (loc && typeof loc === 'object') this.uniformNames.set(loc, String(name));
      return loc;
    };
    const linkProgram = g.linkProgram!.bind(gl);
    g.linkProgram = (p: unknown) => {
      this.links++;
      return linkProgram(p);
    };
    for (const name of UNIFORM_SETTERS) this.recordUniforms(g, name, gl);
    for (const name of DRAWS) {
      const draw = g[name]!.bind(gl);
      g[name] = (...args: unknown[]) => {
        this.drawCalls++;
        return draw(...args);
      };
    }
  }

  private recordObjects(g: Calls, name: string, kind: Kind): void {
    const create = g[`create${name}`]!.bind(g);
    const remove = g[`delete${name}`]!.bind(g);
    g[`create${name}`] = (...args: unknown[]) => {
      const o = create(...args);
      if (o && typeof o === 'object') {
        // Shaders belong to the page-wide cache of initShaders, not to the demo that compiled them first.
        const owner = kind === 'shaders' ? null : this.owner;
        this.objects.set(o, { kind, owner });
        if (owner) this.ownedBy(owner).add(o);
        this.counts[kind]++;
      }
      return o;
    };
    g[`delete${name}`] = (o: unknown) => {
      const entry = o && typeof o === 'object' ? this.objects.get(o) : undefined;
      if (entry) {
        this.objects.delete(o as object);
        if (entry.owner) this.owned.get(entry.owner)?.delete(o as object);
        this.counts[kind]--;
      }
      return remove(o);
    };
    this.deleters.set(kind, g[`delete${name}`] as (o: object) => void);
  }

  private recordUniforms(g: Calls, name: string, gl: WebGL2RenderingContext): void {
    const set = g[name]?.bind(gl);
    if (!set) return;
    g[name] = (loc: unknown, ...args: unknown[]) => {
      const owner = this.owner, program = this.inUse;
      if (owner && program && loc && typeof loc === 'object') {
        let programs = this.uniforms.get(owner);
        if (!programs) this.uniforms.set(owner, (programs = new Map()));
        let values = programs.get(program);
        if (!values) programs.set(program, (values = new Map()));
        const copy = args.map((a) => (ArrayBuffer.isView(a) || Array.isArray(a) ? (a as Float32Array).slice() : a));
        values.set(this.uniformNames.get(loc) ?? loc, () => set(loc, ...copy));
        this.uniformsBy.set(program, owner);
      }
      return set(loc, ...args);
    };
  }

  private ownedBy(owner: Owner): Set<object> {
    let set = this.owned.get(owner);
    if (!set) this.owned.set(owner, (set = new Set()));
    return set;
  }
}
