// The width : height of a demo's picture, read from its source at build time: the page reserves
// the picture's place before the demo mounts, so the text below does not jump when it does.

/** The default of `new Demo(figure, options)` (src/gl/demo.ts). */
const DEFAULT_ASPECT = 4 / 3;

/**
 * The `aspect` a demo passes to `new Demo(...)`: a number, a quotient or product of numbers, or
 * of constants that `constant(name)` knows (`const WIN_W = 400` in the file or a sibling module).
 * @returns undefined when the source says something else (the page then reserves nothing)
 */
export function demoAspect(source: string, constant: (name: string) => number | undefined): number | undefined {
  const found = [...source.matchAll(/\baspect:\s*([^,}\n]+)/g)];
  if (found.length === 0) return /\bnew Demo\(/.test(source) ? DEFAULT_ASPECT : undefined;
  if (found.length > 1) return undefined;     // several Demos or a computed choice: not guessed at
  const factors = found[0]![1]!.trim().split(/\s*([/*])\s*/);
  let value = factorValue(factors[0]!, constant);
  for (let i = 1; i < factors.length && value !== undefined; i += 2) {
    const next = factorValue(factors[i + 1] ?? '', constant);
    value = next === undefined ? undefined : factors[i] === '/' ? value / next : value * next;
  }
  return value !== undefined && Number.isFinite(value) && value > 0 ? value : undefined;
}

function factorValue(text: string, constant: (name: string) => number | undefined): number | undefined {
  if (/^\d+(\.\d+)?$/.test(text)) return Number(text);
  return /^[A-Za-z_]\w*$/.test(text) ? constant(text) : undefined;
}

/** The value of `const NAME = 123` (or `NAME = 123` in a list of constants) in `source`, if any. */
export function numericConstant(source: string, name: string): number | undefined {
  const m = new RegExp(`(?:\\bconst\\s+|,\\s*)${name}\\s*=\\s*(\\d+(?:\\.\\d+)?)\\s*[,;]`).exec(source);
  return m ? Number(m[1]) : undefined;
}
