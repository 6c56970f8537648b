// mountFigures: every <figure data-demo="chapter/name"> on the page gets its demo.
import { type DemoModule, type Dispose, showFigureError } from './demo';
import { host } from './host';
import { whenIdle } from './idle';
import { beforeSnapshotEvent } from './print';
import { testMode } from './testmode';
import { gpuWarmedUp } from './warmup';

/**
 * Mounts the demo of every `figure[data-demo]` under `root`. The page paints first, while a
 * worker sets up the page's GPU link (warmup.ts); then the figures within a screen's height of
 * the screen mount, one per task. A figure further away mounts when the reader comes that near:
 * each mount adds its controls and readouts to the page, which is laid out again, and on a
 * phone that takes 100-250 ms a figure, time that should go to figures the reader looks at.
 * Its module loads in idle time before that, so that printing (print.ts) can mount every figure
 * at once and print its picture. In test mode every figure mounts, the far ones in idle time:
 * the tests look at all of them. A demo draws only once it scrolls into view. An unknown name
 * or a module that fails to load shows a visible message in its figure.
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

  const modules = new Map<string, Promise<DemoModule>>();
  const loaded = new Map<string, DemoModule>();
  const load = (name: string): Promise<DemoModule> => {
    let module = modules.get(name);
    if (!module) {
      module = loaders[name]!();
      modules.set(name, module);
      module.then((m) => {
        loaded.set(name, m);
        host.linkAhead(Object.values(m.header.shaders));
      }, () => undefined);
    }
    return module;
  };
  const finished = (): void => {
    host.pendingMounts--;
    host.checkReady();
  };
  const mountNow = (figure: HTMLElement, module: DemoModule): void => {
    try {
      keepingTextInPlace(figure, () => disposers.push(module.mount(figure)));
    } catch (error) {
      console.error(error);
      showFigureError(figure, `Die Demo „${figure.dataset.demo}“ konnte nicht gezeigt werden: ${error instanceof Error ? error.message : String(error)}`);
    }
  };
  const mount = (figure: HTMLElement): void => {
    const name = figure.dataset.demo!;
    load(name)
      .then((module) => {
        if (!disposed) mountNow(figure, module);
      }, (error: unknown) => {
        console.error(error);
        showFigureError(figure, `Die Demo „${name}“ konnte nicht geladen werden: ${error instanceof Error ? error.message : String(error)}`);
      })
      .finally(finished);
  };
  const take = (figure: HTMLElement): void => {
    waiting.splice(waiting.indexOf(figure), 1);
    observer?.unobserve(figure);
  };

  const near = new Set<Element>();
  let located = false; // the observer's first report: which figures are near the screen
  const observer = typeof IntersectionObserver === 'function'
    ? new IntersectionObserver((entries) => {
      // near now, not once: a reader who jumps elsewhere (a link) gets the figures there first
      for (const e of entries) if (e.isIntersecting) near.add(e.target); else near.delete(e.target);
      located = true;
      pump();
    }, { rootMargin: '100% 0px' })
    : null;
  let scheduled = false;
  let painted = false;
  let warm = false;
  /** Mounts `figure` when `schedule` calls back, then looks for the next one. */
  const mountLater = (figure: HTMLElement, schedule: (run: () => void) => void): void => {
    scheduled = true;
    schedule(() => {
      scheduled = false;
      if (disposed) return;
      if (waiting.includes(figure)) {   // not taken meanwhile (by printing)
        take(figure);
        mount(figure);
      }
      pump();
    });
  };
  const pump = (): void => {
    if (!painted || !warm || (observer && !located) || scheduled || disposed || waiting.length === 0) return;
    const nearby = waiting.find((f) => near.has(f) || !observer);
    if (nearby) return mountLater(nearby, (run) => setTimeout(run, 0));
    if (testMode) return mountLater(waiting[0]!, idle);
    const unloaded = waiting.find((f) => !modules.has(f.dataset.demo!));
    if (!unloaded) return;
    scheduled = true;
    idle(() => {
      scheduled = false;
      if (disposed) return;
      void load(unloaded.dataset.demo!).catch(() => undefined);
      pump();
    });
  };
  for (const figure of waiting) observer?.observe(figure);
  // Printing shows every figure: those not mounted yet mount now, if their module is there,
  // and are drawn before the page copies the pictures (print.ts).
  const mountForPrint = (): void => {
    for (const figure of [...waiting]) {
      const module = loaded.get(figure.dataset.demo!);
      if (!module || disposed) continue;
      take(figure);
      mountNow(figure, module);
      finished();
    }
    host.drawForPrint();
  };
  addEventListener(beforeSnapshotEvent, mountForPrint);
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
    removeEventListener(beforeSnapshotEvent, mountForPrint);
    for (const d of disposers.splice(0)) d();
  };
}

/**
 * Runs `grow`, which makes `figure` taller (its demo mounts). Where the browser has scroll
 * anchoring (CSS overflow-anchor; not Safari), it keeps the text on the screen in its place. Elsewhere a
 * figure wholly above the screen scrolls the page by as much as it grew, so the reader's text
 * stays where it was.
 */
function keepingTextInPlace(figure: HTMLElement, grow: () => void): void {
  if (scrollAnchoring()) {
    grow();
    return;
  }
  const before = figure.getBoundingClientRect();
  grow();
  if (before.bottom > 0) return;
  const grown = figure.getBoundingClientRect().height - before.height;
  if (grown !== 0) scrollBy({ top: grown, behavior: 'instant' });
}

/** Whether the browser keeps the content in view in place when content above it changes size. */
function scrollAnchoring(): boolean {
  return typeof CSS !== 'undefined' && typeof CSS.supports === 'function' && CSS.supports('overflow-anchor', 'auto');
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

/** In idle time where the browser tells, else soon; never later than 200 ms. */
function idle(run: () => void): void {
  whenIdle(run, 200, 16);
}
