// Test mode's "ready" flag: <html data-ready="true"> once every figure on the screen has drawn
// (or failed) and nothing else holds it back: a figure still to mount, a texture image still on
// its way. Whoever has such work takes a hold and releases it when done.
import { testMode } from '../testmode';

export class Readiness {
  private holds = 0;

  /** @param settled - every figure on the screen has drawn or failed */
  constructor(private readonly settled: () => boolean) {}

  /** Holds the flag back until the returned release is called (once; more calls do nothing). */
  hold(): () => void {
    this.holds++;
    let released = false;
    return () => {
      if (released) return;
      released = true;
      this.holds--;
      this.check();
    };
  }

  /** How many holds are not released yet. */
  get held(): number {
    return this.holds;
  }

  /** Sets the flag in test mode when nothing holds it back and the figures have drawn. */
  check(): void {
    if (!testMode || this.holds > 0) return;
    if (this.settled()) document.documentElement.dataset.ready = 'true';
  }
}
