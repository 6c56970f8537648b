// The page's shader pairs linked ahead of time. The demo modules of a page name the pairs their
// init links (their header); right after the reader scrolls, every GL call that waits for the GPU
// process waits behind it showing the page, and a figure that linked in its first frame asked for
// the link status then. So once the GPU process is quiet, in idle tasks of their own: the page is
// asked whether it may have WebGL2 (where no figure made the context yet), every pair is started,
// and each link status is asked. A pair that fails is left to the demo's own init, which shows the
// driver's message.
import { whenIdle } from '../idle';
import type { Phase } from '../phases';
import { initShaders, type ShaderPair, startLinking } from '../shaders';
import type { SharedContext } from './context';

export class LinkAhead {
  /** Every pair named, by its sources; of them, those not linked and asked after yet, and those started. */
  private readonly pairs = new Map<string, ShaderPair>();
  private readonly toLink = new Set<string>();
  private readonly started = new Set<string>();
  private scheduled = false;
  private watching = false;
  /** The programs linked ahead (since the context was made or lost). */
  readonly linked = new Set<WebGLProgram>();

  /** @param quiet - the phase after which linking may begin */
  constructor(private readonly context: SharedContext, private readonly quiet: Phase) {}

  /** Pairs the page's figures link: linked ahead once the GPU process is quiet. */
  add(pairs: readonly ShaderPair[]): void {
    if (this.context.unavailable) return;
    for (const pair of pairs) {
      const key = pair.join('\0');
      if (this.pairs.has(key)) continue;
      this.pairs.set(key, pair);
      this.toLink.add(key);
    }
    if (!this.watching) {
      this.watching = true;
      void this.quiet.whenReached().then(() => this.schedule());
    }
    this.schedule();
  }

  /** Pairs not linked and asked after yet. */
  get pending(): number {
    return this.toLink.size;
  }

  /** The context was lost: every program is gone with it. */
  forget(): void {
    this.started.clear();
    this.linked.clear();
  }

  /** The context is back: every pair is linked again. */
  again(): void {
    for (const key of this.pairs.keys()) this.toLink.add(key);
    this.schedule();
  }

  private schedule(): void {
    if (!this.quiet.reached || this.scheduled || this.toLink.size === 0 || this.context.unavailable) return;
    this.scheduled = true;
    whenIdle(() => this.step(), 1000, 16);
  }

  /** One idle task: the probe, or the context and the start of every pair not started, or the status of one pair. */
  private step(): void {
    this.scheduled = false;
    if (!this.context.gl && !this.context.probed) {
      this.context.probe();
      this.schedule();
      return;
    }
    const gl = this.context.get();
    if (!gl || this.context.lost) return;      // after a restore the pairs are linked again (again)
    const unstarted = [...this.toLink].filter((key) => !this.started.has(key));
    if (unstarted.length > 0) {
      for (const key of unstarted) {
        startLinking(gl, this.pairs.get(key)!);
        this.started.add(key);
      }
      gl.flush();
    } else {
      const [key] = this.toLink;
      this.toLink.delete(key!);
      try {
        this.linked.add(initShaders(gl, ...this.pairs.get(key!)!));
      } catch { /* shown by the demo */ }
    }
    this.schedule();
  }
}
