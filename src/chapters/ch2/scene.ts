// The vector figures of chapter 2 share one set-up: an orthographic camera on the xy-plane (2D)
// or orbiting the origin (3D, orbitSliders), points the reader drags (PointerHandles of
// src/gl/pointer.ts) or types in, and the chapter's colours. The drawing is src/gl's: thick
// camera-facing lines, flat arrows, dots and rings of src/gl/lines.ts, so that they stay visible
// where WebGL lines are only one pixel wide; everything through VertexArray and Transform with
// vShader1/fShader1, as in the notes' programs.
import { Mat4, Vec3 } from '../../math';
import {
  arcPoints, type ClientPoint, type Demo, drawDashedLine, drawDisc, drawFlatArrow, drawLines, drawRing, drawSegment, drawThickLine,
  initShaders, Labels, type OrbitSliders, orbitSliders, PointerHandles, type PointFields, type ScreenFacing, screenFacing, type ShaderPair, Transform,
  VertexArray,
} from '../../gl';

/** An RGB colour (0..1) with optional opacity. */
export type Color = readonly [number, number, number, number?];

/** The colours of the chapter: a red, b blue, results yellow/orange, helpers grey. */
export const COLORS = {
  a: [0.95, 0.3, 0.25],
  b: [0.3, 0.55, 1],
  c: [1, 0.85, 0.2],
  d: [1, 0.55, 0.1],
  e: [0.3, 0.85, 0.95],
  green: [0.35, 0.85, 0.35],
  magenta: [0.95, 0.4, 0.9],
  white: [0.95, 0.95, 0.95],
  grey: [0.55, 0.55, 0.6],
  grid: [0.2, 0.2, 0.24],
} as const satisfies Record<string, Color>;

export interface SceneOptions {
  /** '2d': the xy-plane seen from the front; '3d': a camera orbiting the origin. */
  mode: '2d' | '3d';
  /** Half the width of the visible region, in world units. */
  extent: number;
  /** Point in the middle of the picture; default the origin. */
  center?: Vec3;
  /** Initial azimuth / elevation of the 3D camera in degrees. */
  azimuth?: number;
  elevation?: number;
  /** Handles snap to multiples of this (world units); default 0.1. */
  snap?: number;
  /** Handles stay within [-limit, limit] in every coordinate; default extent. */
  limit?: number;
}

/** A point the reader can drag. */
export class Handle {
  private current: Vec3;

  constructor(readonly name: string, private readonly initial: Vec3, private readonly changed: () => void) {
    this.current = initial;
  }

  get value(): Vec3 {
    return this.current;
  }

  set value(v: Vec3) {
    if (v.equals(this.current, 0)) return;
    this.current = v;
    this.changed();
  }

  reset(): void {
    this.current = this.initial;
  }
}

/**
 * The drawing surface of one chapter-2 figure. Create it in mount, call `init` in the
 * listener's init and `begin` at the start of display; then draw.
 */
export class Scene {
  readonly handles: Handle[] = [];
  /** Called with the pointer while it moves over the canvas without dragging; null when it leaves. */
  onHover: ((p: ClientPoint | null) => void) | null = null;
  /** The 3D camera's azimuth and elevation sliders; null in 2D. */
  private readonly orbit: OrbitSliders | null;
  program!: WebGLProgram;
  vArray!: VertexArray;
  transform!: Transform;
  private width = 1;
  private halfHeight = 1;
  private height = 1;
  private V = Mat4.identity();
  private P = Mat4.identity();
  private readonly labels: Labels;
  private readonly fields: PointFields;
  private readonly snap: number;
  private readonly limit: number;
  private readonly pointer: PointerHandles;

  constructor(private readonly demo: Demo, private readonly options: SceneOptions) {
    this.snap = options.snap ?? 0.1;
    this.limit = options.limit ?? options.extent;
    // The drag that orbits comes after the handles, which take a press on a point first.
    const orbit = options.mode === '3d' ? orbitSliders(demo, { azimuth: options.azimuth ?? 30, elevation: options.elevation ?? 20, drag: false }) : null;
    this.labels = new Labels(demo.overlay);
    // Points are dragged parallel to the screen, by as much as the pointer moves; a press beside them orbits (3D).
    this.pointer = new PointerHandles(demo, {
      view: () => ({ matrix: this.P.postMultiply(this.V) }),
      onHover: (p) => this.onHover?.(p),
    });
    if (orbit) demo.dragOrbit(orbit);
    this.orbit = orbit;
    // The draggable points can also be typed in (keyboard, exact values): a disclosure below the demo.
    this.fields = demo.pointFields('Punkte als Zahlen eingeben');
    demo.onReset(() => {
      this.handles.forEach((h) => h.reset());
      this.fields.show();
    });
  }

  /** A draggable point, initially at `at`, that can be typed in too. */
  handle(name: string, at: Vec3): Handle {
    let row: { show(): void } | null = null;
    const h = new Handle(name, at, () => {
      row?.show();
      this.demo.redraw();
    });
    this.handles.push(h);
    this.pointer.add({ get: () => h.value, set: (p) => (h.value = this.constrain(p)) });
    row = this.fields.add({
      name, dims: this.options.mode === '2d' ? 2 : 3, get: () => h.value, set: (p) => (h.value = p), limit: this.limit,
      decimals: Math.min(3, (String(this.snap).split('.')[1] ?? '').length || 1),
    });
    return h;
  }

  /** Listener init: program (of the pair the demo's header names, `header.shaders.phong`), VertexArray and Transform. */
  init(gl: WebGL2RenderingContext, shaders: ShaderPair, maxVerts = 8192): void {
    const program = (this.program = initShaders(gl, ...shaders));
    this.vArray = new VertexArray(gl, program, maxVerts);
    this.transform = new Transform(gl, program);
  }

  /** Start of display: clear, set V and P for the current size and camera. */
  begin(gl: WebGL2RenderingContext, width: number, height: number): void {
    this.width = width;
    this.height = height;
    const e = this.options.extent;
    const h = (e * height) / width;
    this.halfHeight = h;
    const c = this.options.center ?? Vec3.ZERO;
    this.V = this.options.mode === '3d'
      ? Mat4.lookAt2(50, this.orbit!.azimuth.value, this.orbit!.elevation.value).postMultiply(Mat4.translate(c.negate()))
      : Mat4.translate(c.negate());
    this.P = Mat4.ortho(-e, e, -h, h, -100, 100);
    this.transform.setV(gl, this.V);
    this.transform.setP(gl, this.P);
    this.transform.resetM(gl);
    this.transform.setShadingLevel(gl, 0);
    gl.clearColor(0.05, 0.05, 0.07, 1);
    gl.enable(gl.DEPTH_TEST);
    gl.enable(gl.BLEND);
    gl.blendFunc(gl.SRC_ALPHA, gl.ONE_MINUS_SRC_ALPHA);
    gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
    this.labels.clear();
  }

  getV(): Mat4 {
    return this.V;
  }

  getP(): Mat4 {
    return this.P;
  }

  /** World units per CSS pixel (drawing sizes that should look the same at every width). */
  get unit(): number {
    return (2 * this.options.extent) / Math.max(1, this.demo.canvas.clientWidth || this.width);
  }

  /** The camera seen from the Welt-System, for the camera-facing shapes of gl/lines.ts. */
  get facing(): ScreenFacing {
    return screenFacing(this.V, this.unit);
  }

  // ---------------------------------------------------------------- drawing

  private color(c: Color, alpha?: number): void {
    this.vArray.setColor(c[0], c[1], c[2], alpha ?? c[3] ?? 1);
  }

  /** Draws in colour c; see-through colours do not write depth, so they hide nothing behind them. */
  private paint(gl: WebGL2RenderingContext, c: Color, draw: () => void): void {
    this.color(c);
    const translucent = (c[3] ?? 1) < 1;
    if (translucent) gl.depthMask(false);
    draw();
    if (translucent) gl.depthMask(true);
  }

  /** Triangles from a flat list of corners (3 per triangle), unlit. */
  triangles(gl: WebGL2RenderingContext, corners: Vec3[], color: Color): void {
    this.paint(gl, color, () => drawLines(gl, this.vArray, corners, gl.TRIANGLES, 'Scene.triangles'));
  }

  /** A thin line (one pixel). */
  line(gl: WebGL2RenderingContext, a: Vec3, b: Vec3, color: Color): void {
    this.color(color);
    drawSegment(gl, this.vArray, a, b);
  }

  /** A dashed thin line. */
  dashed(gl: WebGL2RenderingContext, a: Vec3, b: Vec3, color: Color): void {
    this.color(color);
    drawDashedLine(gl, this.vArray, a, b, this.facing);
  }

  /** A band of `widthPx` CSS pixels from a to b, facing the camera. */
  band(gl: WebGL2RenderingContext, a: Vec3, b: Vec3, color: Color, widthPx = 3): void {
    this.polyBand(gl, [a, b], color, widthPx);
  }

  /** A polyline drawn as a band facing the camera. */
  polyBand(gl: WebGL2RenderingContext, points: Vec3[], color: Color, widthPx = 3): void {
    this.paint(gl, color, () => drawThickLine(gl, this.vArray, points, this.facing, widthPx));
  }

  /** An arrow from `from` to `to`: a band with a triangular head, facing the camera. */
  arrow(gl: WebGL2RenderingContext, from: Vec3, to: Vec3, color: Color, widthPx = 3): void {
    this.paint(gl, color, () => drawFlatArrow(gl, this.vArray, from, to, this.facing, widthPx));
  }

  /** A round dot of `radiusPx` CSS pixels facing the camera. */
  dot(gl: WebGL2RenderingContext, p: Vec3, color: Color, radiusPx = 5): void {
    this.paint(gl, color, () => drawDisc(gl, this.vArray, p, this.facing, radiusPx));
  }

  /** A ring of `radiusPx` CSS pixels around p facing the camera: the mark of a draggable point. */
  ring(gl: WebGL2RenderingContext, p: Vec3, color: Color = COLORS.white, radiusPx = 8): void {
    this.paint(gl, color, () => drawRing(gl, this.vArray, p, this.facing, radiusPx));
  }

  /** Rings around every handle. */
  handleMarks(gl: WebGL2RenderingContext): void {
    for (const h of this.handles) this.ring(gl, h.value, [1, 1, 1, 0.7]);
  }

  /** A lit box with its faces in six colours (front/back red, left/right green, top/bottom blue), centred at c. */
  box(gl: WebGL2RenderingContext, c: Vec3, size: number): void {
    const h = size / 2, va = this.vArray;
    const faces: [Vec3, Vec3, Vec3, Color][] = [   // normal, two edge directions, colour
      [Vec3.E3, Vec3.E1, Vec3.E2, [0.9, 0.35, 0.3]], [Vec3.E3.negate(), Vec3.E2, Vec3.E1, [0.55, 0.2, 0.18]],
      [Vec3.E1, Vec3.E2, Vec3.E3, [0.35, 0.8, 0.35]], [Vec3.E1.negate(), Vec3.E3, Vec3.E2, [0.2, 0.5, 0.2]],
      [Vec3.E2, Vec3.E3, Vec3.E1, [0.35, 0.55, 0.95]], [Vec3.E2.negate(), Vec3.E1, Vec3.E3, [0.2, 0.3, 0.6]],
    ];
    this.transform.setShadingLevel(gl, 1);
    va.rewindBuffer(gl);
    for (const [n, u, v, color] of faces) {
      this.color(color);
      va.setNormal(n.x, n.y, n.z);
      const m = c.add(n.scale(h));
      const q = [m.subtract(u.scale(h)).subtract(v.scale(h)), m.add(u.scale(h)).subtract(v.scale(h)), m.add(u.scale(h)).add(v.scale(h)), m.subtract(u.scale(h)).add(v.scale(h))];
      for (const i of [0, 1, 2, 0, 2, 3]) va.putVertex(q[i]!.x, q[i]!.y, q[i]!.z);
    }
    va.copyBuffer(gl);
    va.drawArrays(gl, gl.TRIANGLES);
    this.transform.setShadingLevel(gl, 0);
  }

  /** A convex polygon, filled (translucent when color has an opacity below 1). */
  polygon(gl: WebGL2RenderingContext, corners: Vec3[], color: Color): void {
    const tri: Vec3[] = [];
    for (let i = 1; i + 1 < corners.length; i++) tri.push(corners[0]!, corners[i]!, corners[i + 1]!);
    this.triangles(gl, tri, color);
  }

  /**
   * The arc of radius r at `center` from direction u towards direction v (the shorter way, in
   * the plane of u and v), as a band; with `head` an arrowhead at its end.
   */
  arc(gl: WebGL2RenderingContext, center: Vec3, u: Vec3, v: Vec3, r: number, color: Color, options: { widthPx?: number; head?: boolean; fill?: Color } = {}): void {
    if (u.length() < 1e-12 || v.length() < 1e-12 || u.angle(v) < 1e-6) return;
    const pts = arcPoints(center, u, v, r, Math.max(4, Math.ceil(u.angle(v) / 4)));
    if (options.fill) {
      const tri: Vec3[] = [];
      for (let i = 0; i + 1 < pts.length; i++) tri.push(center, pts[i]!, pts[i + 1]!);
      this.triangles(gl, tri, options.fill);
    }
    if (options.head && pts.length > 3) {
      this.polyBand(gl, pts.slice(0, -2), color, options.widthPx ?? 2);
      this.arrow(gl, pts[pts.length - 4]!, pts[pts.length - 1]!, color, options.widthPx ?? 2);
    } else {
      this.polyBand(gl, pts, color, options.widthPx ?? 2);
    }
  }

  /** The coordinate axes (2D: x and y with a faint unit grid; 3D: x1, x2, x3 with labels). */
  axes(gl: WebGL2RenderingContext, length: number, options: { grid?: boolean; labels?: boolean } = {}): void {
    const L = length;
    if (options.grid ?? this.options.mode === '2d') {
      const grid: Vec3[] = [];
      for (let i = -Math.floor(L); i <= Math.floor(L); i++) {
        if (i === 0) continue;
        grid.push(new Vec3(i, -L, 0), new Vec3(i, L, 0), new Vec3(-L, i, 0), new Vec3(L, i, 0));
      }
      this.color(COLORS.grid);
      drawLines(gl, this.vArray, grid);
    }
    const tip = L;
    const at = 0.94 * L;
    // In the plane the x2-axis may reach beyond the top of the picture: label it inside.
    const atY = this.options.mode === '2d' ? Math.min(at, 0.9 * this.halfHeight) : at;
    this.line(gl, new Vec3(this.options.mode === '2d' ? -L : 0, 0, 0), new Vec3(tip, 0, 0), COLORS.grey);
    this.line(gl, new Vec3(0, this.options.mode === '2d' ? -L : 0, 0), new Vec3(0, tip, 0), COLORS.grey);
    if (this.options.mode === '3d') this.line(gl, Vec3.ZERO, new Vec3(0, 0, tip), COLORS.grey);
    if (options.labels ?? true) {
      this.label(gl, new Vec3(at, 0, 0), 'x₁', COLORS.grey);
      this.label(gl, new Vec3(0, atY, 0), 'x₂', COLORS.grey);
      if (this.options.mode === '3d') this.label(gl, new Vec3(0, 0, at), 'x₃', COLORS.grey);
    }
  }

  /** A text label at a world point (gl/labels.ts), above right of it ('center': centred on it). */
  label(gl: WebGL2RenderingContext, at: Vec3, text: string, color: Color = COLORS.white, align: 'corner' | 'center' = 'corner'): void {
    this.labels.put(gl, this.transform, text, at, { color: new Vec3(color[0], color[1], color[2]), align });
  }

  // ---------------------------------------------------------------- pointer

  private constrain(v: Vec3): Vec3 {
    const s = this.snap, L = this.limit;
    const f = (x: number) => Math.min(L, Math.max(-L, Math.round(x / s) * s));
    return new Vec3(f(v.x), f(v.y), this.options.mode === '2d' ? 0 : f(v.z));
  }
}
