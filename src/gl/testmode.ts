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

/**
 * Test mode only: `?glpath=element+2d` or `?glpath=offscreen+2d` forces the way the shared
 * context reaches the figures that another engine takes (host.ts), so Chromium runs each path
 * under the screenshot baselines. Unknown values are ignored.
 */
export const forcedGlPath: 'element+2d' | 'offscreen+2d' | null = (() => {
  if (!testMode) return null;
  const asked = new URLSearchParams(location.search).get('glpath');
  return asked === 'element+2d' || asked === 'offscreen+2d' ? asked : null;
})();
