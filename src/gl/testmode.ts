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
 * context reaches the figures that another engine takes (host/presenter.ts), so Chromium runs each path
 * under the screenshot baselines. Unknown values are ignored.
 */
export const forcedGlPath: 'element+2d' | 'offscreen+2d' | null = (() => {
  if (!testMode) return null;
  const asked = new URLSearchParams(location.search).get('glpath');
  return asked === 'element+2d' || asked === 'offscreen+2d' ? asked : null;
})();

declare global {
  interface Window {
    /** Test mode: every script error, console error or warning and CSP violation of the page. */
    __pageErrors?: string[];
  }
}

/**
 * Test mode: records what would otherwise reach only the browser's console, so a test driver
 * without console access (WebDriver) can read it from `window.__pageErrors`.
 */
export function recordPageErrors(): void {
  if (!testMode || window.__pageErrors) return;
  const errors: string[] = (window.__pageErrors = []);
  const text = (args: unknown[]) => args.map((a) => (a instanceof Error ? `${a.name}: ${a.message}` : String(a))).join(' ');
  for (const level of ['error', 'warn'] as const) {
    const original = console[level].bind(console);
    console[level] = (...args: unknown[]) => {
      errors.push(`console.${level}: ${text(args)}`);
      original(...args);
    };
  }
  addEventListener('error', (e) => {
    const target = e.target as Element | null;
    // A resource that failed to load (img, script, link) reports on its element, not as a script error.
    if (target && target !== (window as unknown) && 'tagName' in target) {
      const address = target.getAttribute('href') ?? target.getAttribute('src') ?? '';
      errors.push(`failed to load: <${target.tagName.toLowerCase()}> ${address}`.trimEnd());
    }
    else errors.push(`uncaught: ${e.message}`);
  }, true);
  addEventListener('unhandledrejection', (e) => errors.push(`unhandled rejection: ${text([e.reason])}`));
  document.addEventListener('securitypolicyviolation', (e) => errors.push(`CSP: ${e.violatedDirective} ${e.blockedURI}`));
}
