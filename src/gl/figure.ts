// What a figure module (src/chapters/<chapter>/<name>.demo.ts) declares once, in its header: the
// build reads it to keep the picture's place before the demo mounts (src/site/build/headers.ts),
// the page to link the demo's shader pairs ahead of time (mount.ts), and the demo's own code to
// create its canvas (`new Demo(figure, header)`) and its programs (`initShaders(gl, ...header.shaders.phong)`).
import type { ShaderPair } from './shaders';

/** Removes a demo from its figure and deletes its GL resources. */
export type Dispose = () => void;

/** A figure module's header: read by the build (the picture's place, from `aspect`) and by the runtime (the pairs linked ahead). */
export interface FigureHeader {
  /** Width / height of the picture. */
  readonly aspect: number;
  /** The shader pairs the figure's init links, by name. */
  readonly shaders: Readonly<Record<string, ShaderPair>>;
}

/** What a demo module exports. */
export interface DemoModule {
  /** Read before the figure mounts: by the build (its place on the page) and by the page (its shader pairs linked ahead, host.ts). */
  readonly header: FigureHeader;
  mount(figure: HTMLElement): Dispose;
}

/**
 * The header of a figure module, checked: `export const header = figureHeader({ aspect: 16 / 9,
 * shaders: { phong: PHONG_SHADERS } });`. The names of the pairs stay known to TypeScript, so
 * `header.shaders.phong` is a ShaderPair.
 * @throws RangeError for an aspect that is no positive finite number, or a pair that is not two sources
 */
export function figureHeader<const S extends Readonly<Record<string, ShaderPair>>>(header: { readonly aspect: number; readonly shaders: S }): {
  readonly aspect: number;
  readonly shaders: S;
} {
  const problem = headerProblem(header);
  if (problem) throw new RangeError(`figureHeader: ${problem}`);
  return header;
}

/** What is wrong with a value read as a figure's header (also one from outside TypeScript: the build's), or null. */
export function headerProblem(value: unknown): string | null {
  if (typeof value !== 'object' || value === null) return 'the header must be an object { aspect, shaders }';
  const { aspect, shaders } = value as Record<string, unknown>;
  if (typeof aspect !== 'number' || !(aspect > 0) || !Number.isFinite(aspect)) {
    return `aspect (width / height) must be a positive number, got ${String(aspect)}`;
  }
  if (typeof shaders !== 'object' || shaders === null || Array.isArray(shaders)) {
    return 'shaders must be an object of named shader pairs, e.g. { phong: PHONG_SHADERS }';
  }
  for (const [name, pair] of Object.entries(shaders)) {
    if (!Array.isArray(pair) || pair.length !== 2 || !pair.every((s) => typeof s === 'string' && s.length > 0)) {
      return `shaders.${name} must be a pair [vertexSource, fragmentSource]`;
    }
  }
  return null;
}
