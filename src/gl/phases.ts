// The moments in a page's life that the runtime's work waits for, each a promise that is made
// when something first waits for it and stays resolved:
// - firstPaint: the reader sees the page (its first text is painted); figures mount after it;
// - workerLinked: a worker has set up the page's link to the GPU process (warmup.ts), which
//   otherwise costs the page's first WebGL context a long task of the main thread;
// - gpuQuiet: the GPU process answers quickly again after showing the loading page; figures not
//   on the screen yet set up (context, shaders) only after it.
import { gpuQuiet as workerQuiet, gpuWarmedUp } from './warmup';

/** A moment of the page that work waits for. */
export class Phase {
  /** It has come. */
  reached = false;
  private promise: Promise<void> | null = null;

  constructor(readonly name: string, private readonly begin: () => Promise<void>) {}

  /** Resolves when it has come; the first call starts watching for it. */
  whenReached(): Promise<void> {
    return (this.promise ??= this.begin().then(() => {
      this.reached = true;
    }));
  }

  /** Something waits for it and it has not come yet. */
  get pending(): boolean {
    return this.promise !== null && !this.reached;
  }
}


export const firstPaint = new Phase('first paint', () => new Promise((resolve) => afterFirstContentfulPaint(resolve)));
export const workerLinked = new Phase('worker linked', gpuWarmedUp);
export const gpuQuiet = new Phase('GPU quiet', workerQuiet);

/** The phases something waits for that have not come: for the test hook that tells when nothing is scheduled. */
export function pendingPhases(): string[] {
  return [firstPaint, workerLinked, gpuQuiet].filter((p) => p.pending).map((p) => p.name);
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
  if (typeof requestAnimationFrame !== 'function') {
    setTimeout(once, 0);
    return;
  }
  // rAF runs just before the frame is painted; the task after it runs once it has been
  requestAnimationFrame(() => setTimeout(once, 0));
}
