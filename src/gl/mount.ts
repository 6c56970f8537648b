// mountFigures: every <figure data-demo="chapter/name"> on the page gets its demo.
import { type DemoModule, type Dispose, showFigureError } from './demo';
import { host } from './host';
import { gpuWarmedUp } from './warmup';

/**
 * Mounts the demo of every `figure[data-demo]` under `root`. The page paints first, while a
 * worker sets up the page's GPU link (warmup.ts); then the figures near the screen mount, then
 * the others, one per task in idle time, so that neither the first paint nor the reader's input
 * waits for figures far down the page. A figure the reader
 * scrolls to is mounted next. A demo draws only once it scrolls into view. An unknown name or a
 * module that fails to load shows a visible message in its figure.
 * @returns disposes every demo mounted by this call
 */
export function mountFigures(root: ParentNode, loaders: Record<string, () => Promise<DemoModule>>): Dispose {
  const disposers: Dispose[] = [];
  let disposed = false;
  const waiting: HTMLElement[] = [];
  for (const figure of root.querySelectorAll<HTMLElement>('figure[data-demo]')) {
    if (figure.dataset.mounted) continue;
    figure.dataset.mounted = 'true';
    const name = figure.dataset.demo ?? '';
    if (!loaders[name]) {
      showFigureError(figure, `Unbekannte Demo „${name}“.`);
      console.error(`mountFigures: unknown demo '${name}'`);
      continue;
    }
    host.pendingMounts++;
    waiting.push(figure);
  }

  const mount = (figure: HTMLElement): void => {
    const name = figure.dataset.demo!;
    loaders[name]!()
      .then((module) => {
        if (disposed) return;
        disposers.push(module.mount(figure));
      })
      .catch((error: unknown) => {
        console.error(error);
        showFigureError(figure, `Die Demo „${name}“ konnte nicht geladen werden: ${error instanceof Error ? error.message : String(error)}`);
      })
      .finally(() => {
        host.pendingMounts--;
        host.checkReady();
      });
  };

  const near = new Set<Element>();
  let located = false; // the observer's first report: which figures are near the screen
  const observer = typeof IntersectionObserver === 'function'
    ? new IntersectionObserver((entries) => {
      for (const e of entries) if (e.isIntersecting) near.add(e.target);
      located = true;
      pump();
    }, { rootMargin: '100% 0px' })
    : null;
  let scheduled = false;
  let painted = false;
  let warm = false;
  const pump = (): void => {
    if (!painted || !warm || (observer && !located) || scheduled || disposed || waiting.length === 0) return;
    const i = waiting.findIndex((f) => near.has(f) || !observer);
    scheduled = true;
    const next = (): void => {
      scheduled = false;
      if (disposed || waiting.length === 0) return;
      const k = waiting.findIndex((f) => near.has(f) || !observer);
      const [figure] = waiting.splice(k >= 0 ? k : 0, 1);
      observer?.unobserve(figure!);
      mount(figure!);
      pump();
    };
    if (i >= 0) setTimeout(next, 0);
    else idle(next);
  };
  for (const figure of waiting) observer?.observe(figure);
  afterFirstContentfulPaint(() => {
    painted = true;
    pump();
    if (waiting.length === 0) return;
    void gpuWarmedUp().then(() => {
      warm = true;
      pump();
    });
  });
  host.checkReady();
  return () => {
    disposed = true;
    observer?.disconnect();
    for (const d of disposers.splice(0)) d();
  };
}

/**
 * Once the reader sees the page: the browser has shown its first text (paint timing), or, where
 * it does not tell, after the first frame. The worker's WebGL context (warmup.ts) is set up in
 * the GPU process, which also has to show that first frame: any earlier, the two compete.
 */
function afterFirstContentfulPaint(run: () => void): void {
  let done = false;
  const once = (): void => {
    if (done) return;
    done = true;
    run();
  };
  if (typeof PerformanceObserver === 'function' && PerformanceObserver.supportedEntryTypes?.includes('paint')) {
    const seen = (entries: PerformanceEntryList): boolean => entries.some((e) => e.name === 'first-contentful-paint');
    const observer = new PerformanceObserver((list) => {
      if (!seen(list.getEntries())) return;
      observer.disconnect();
      setTimeout(once, 0);
    });
    observer.observe({ type: 'paint', buffered: true });
    setTimeout(() => { observer.disconnect(); once(); }, 1500);   // a page that paints no text
    return;
  }
  afterFirstPaint(once);
}

function afterFirstPaint(run: () => void): void {
  if (typeof requestAnimationFrame !== 'function') {
    setTimeout(run, 0);
    return;
  }
  // rAF runs just before the frame is painted; the task after it runs once it has been
  requestAnimationFrame(() => setTimeout(run, 0));
}

/** In idle time where the browser tells (requestIdleCallback), else soon; never later than 200 ms. */
function idle(run: () => void): void {
  if (typeof requestIdleCallback === 'function') requestIdleCallback(run, { timeout: 200 });
  else setTimeout(run, 16);
}
