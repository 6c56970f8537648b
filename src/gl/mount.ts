// mountFigures: every <figure data-demo="chapter/name"> on the page gets its demo.
//
// The page paints first, while a worker sets up the page's GPU link (phases.ts); then the figures
// within a screen's height of the screen mount, one per task. A figure further away mounts when
// the reader comes that near: each mount adds its controls and readouts to the page, which is
// laid out again, and on a phone that is time that should go to the figures the reader looks at.
// Its module loads in idle time before that, so that printing (print.ts) can mount every figure
// at once and print its picture. In test mode every figure mounts, the far ones in idle time: the
// tests look at all of them. A demo draws only once it scrolls into view. An unknown name or a
// module that fails to load shows a visible message in its figure.
import type { DemoModule, Dispose } from './demo';
import { showFigureError } from './figure-view';
import { host } from './host';
import { whenIdle } from './idle';
import { ScreenWatch, withinAScreen } from './on-screen';
import { firstPaint, workerLinked } from './phases';
import { beforeSnapshotEvent } from './print';
import { testMode } from './testmode';

type Loaders = Record<string, () => Promise<DemoModule>>;

/**
 * Mounts the demo of every `figure[data-demo]` under `root` (see above for when).
 * @returns disposes every demo mounted by this call
 */
export function mountFigures(root: ParentNode, loaders: Loaders): Dispose {
  const settingUp = host.hold();     // test mode's ready flag waits at least for this call
  const queue = new MountQueue(new Modules(loaders));
  for (const figure of root.querySelectorAll<HTMLElement>('figure[data-demo]')) {
    if (figure.dataset.mounted) continue;
    figure.dataset.mounted = 'true';
    const name = figure.dataset.demo ?? '';
    if (!loaders[name]) {
      showFigureError(figure, `Unbekannte Demo „${name}“.`);
      console.error(`mountFigures: unknown demo '${name}'`);
      continue;
    }
    queue.add(figure);
  }
  queue.start();
  settingUp();
  return () => queue.dispose();
}

/** The page's demo modules, each loaded once; a loaded module's shader pairs are linked ahead. */
class Modules {
  private readonly loading = new Map<string, Promise<DemoModule>>();
  private readonly loaded = new Map<string, DemoModule>();

  constructor(private readonly loaders: Loaders) {}

  load(name: string): Promise<DemoModule> {
    let module = this.loading.get(name);
    if (!module) {
      module = this.loaders[name]!();
      this.loading.set(name, module);
      module.then((m) => {
        this.loaded.set(name, m);
        host.linkAhead(Object.values(m.header.shaders));
      }, () => undefined);
    }
    return module;
  }

  /** Asked for already (loaded or on its way). */
  asked(name: string): boolean {
    return this.loading.has(name);
  }

  /** The module if it has arrived. */
  arrived(name: string): DemoModule | undefined {
    return this.loaded.get(name);
  }
}

/** A figure not mounted yet, and its hold on test mode's ready flag. */
interface Waiting {
  readonly figure: HTMLElement;
  readonly release: () => void;
}

/** Which figure mounts next, and when: near the reader first, one per task, after the page is shown. */
class MountQueue {
  private readonly waiting: Waiting[] = [];
  private readonly near = new Set<Element>();
  private readonly disposers: Dispose[] = [];
  /** Where the figures are has been reported once (everything counts as near without an observer). */
  private located = !ScreenWatch.supported;
  /** The page is shown and the worker has set up the GPU link. */
  private open = false;
  /** A mount or a module load is scheduled. */
  private busy = false;
  private disposed = false;
  private readonly print = (): void => this.mountForPrint();

  constructor(private readonly modules: Modules) {}

  add(figure: HTMLElement): void {
    this.waiting.push({ figure, release: host.hold() });
    // near now, not once: a reader who jumps elsewhere (a link) gets the figures there first
    withinAScreen.watch(figure, (inside) => (inside ? this.near.add(figure) : this.near.delete(figure)), () => {
      this.located = true;
      this.pump();
    });
  }

  start(): void {
    addEventListener(beforeSnapshotEvent, this.print);
    void firstPaint.whenReached().then(() => {
      if (this.waiting.length === 0) return undefined;
      return workerLinked.whenReached().then(() => {
        this.open = true;
        this.pump();
      });
    });
  }

  dispose(): void {
    this.disposed = true;
    for (const { figure } of this.waiting) withinAScreen.unwatch(figure);
    removeEventListener(beforeSnapshotEvent, this.print);
    for (const d of this.disposers.splice(0)) d();
  }

  /** Schedules the next step: a figure near the reader, else (test mode) the next figure, else the next module to load. */
  private pump(): void {
    if (!this.open || !this.located || this.busy || this.disposed || this.waiting.length === 0) return;
    const nearby = this.waiting.find((w) => this.near.has(w.figure) || !ScreenWatch.supported);
    if (nearby) return this.mountLater(nearby, (run) => setTimeout(run, 0));
    if (testMode) return this.mountLater(this.waiting[0]!, idle);
    const unloaded = this.waiting.find((w) => !this.modules.asked(w.figure.dataset.demo!));
    if (!unloaded) return;
    this.busy = true;
    idle(() => {
      this.busy = false;
      if (this.disposed) return;
      void this.modules.load(unloaded.figure.dataset.demo!).catch(() => undefined);
      this.pump();
    });
  }

  /** Mounts `w` when `schedule` calls back, then looks for the next one. */
  private mountLater(w: Waiting, schedule: (run: () => void) => void): void {
    this.busy = true;
    schedule(() => {
      this.busy = false;
      if (this.disposed) return;
      if (this.waiting.includes(w)) {   // not taken meanwhile (by printing)
        this.take(w);
        this.mount(w);
      }
      this.pump();
    });
  }

  private take(w: Waiting): void {
    this.waiting.splice(this.waiting.indexOf(w), 1);
    withinAScreen.unwatch(w.figure);
    this.near.delete(w.figure);
  }

  private mount(w: Waiting): void {
    const name = w.figure.dataset.demo!;
    this.modules.load(name)
      .then((module) => {
        if (!this.disposed) this.mountNow(w.figure, module);
      }, (error: unknown) => {
        console.error(error);
        showFigureError(w.figure, `Die Demo „${name}“ konnte nicht geladen werden: ${error instanceof Error ? error.message : String(error)}`);
      })
      .finally(w.release);
  }

  private mountNow(figure: HTMLElement, module: DemoModule): void {
    try {
      keepingTextInPlace(figure, () => this.disposers.push(module.mount(figure)));
    } catch (error) {
      console.error(error);
      showFigureError(figure, `Die Demo „${figure.dataset.demo}“ konnte nicht gezeigt werden: ${error instanceof Error ? error.message : String(error)}`);
    }
  }

  /**
   * Printing shows every figure: those not mounted yet mount now, if their module is there, and
   * are drawn before the page copies the pictures (print.ts).
   */
  private mountForPrint(): void {
    for (const w of [...this.waiting]) {
      const module = this.modules.arrived(w.figure.dataset.demo!);
      if (!module || this.disposed) continue;
      this.take(w);
      this.mountNow(w.figure, module);
      w.release();
    }
    host.drawForPrint();
  }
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

/** In idle time where the browser tells, else soon; never later than 200 ms. */
function idle(run: () => void): void {
  whenIdle(run, 200, 16);
}
