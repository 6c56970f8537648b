// Test mode: `?test` in the URL of any page. Time is frozen (animations stand at t = 0 and
// move only through `window.__gl.step(n)`), nothing plays by itself, every figure counts its
// frames in `data-frames`, and <html data-ready="true"> is set once every visible demo drew.

/** True when the page was opened with `?test`. */
export const testMode: boolean =
  typeof location !== 'undefined' && new URLSearchParams(location.search).has('test');

/** True when the reader asked the system for reduced motion: animations do not start by themselves. */
export function prefersReducedMotion(): boolean {
  return typeof matchMedia === 'function' && matchMedia('(prefers-reduced-motion: reduce)').matches;
}
