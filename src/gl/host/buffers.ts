// The two buffers every demo draws into: the shared context's drawing buffer and the
// multisampled buffer of still frames (multisample.ts). Both are as large as the largest figure
// laid out so far; resizing either reallocates it, which costs a software renderer far more than
// a frame, so they grow ahead of the first frame in idle time, once the figures are laid out, and
// again when a larger figure is laid out later. A frame in motion gets the drawing buffer at
// exactly its figure's size, so that it leaves without a copy (presenter.ts).
import { whenIdle } from '../idle';
import type { ContextCanvas, SharedContext } from './context';
import type { Size } from './contract';
import { Multisample } from './multisample';

/**
 * Gives a canvas (a figure's, or the shared drawing buffer) this size, setting only what changes:
 * each assignment to width or height clears it and reallocates its buffer, also with the value it has.
 */
export function fitCanvas(canvas: ContextCanvas, width: number, height: number): void {
  if (canvas.width !== width) canvas.width = width;
  if (canvas.height !== height) canvas.height = height;
}

export class Buffers {
  /** Where still frames are drawn; undefined until the first, null when the context cannot multisample. */
  private multisample: Multisample | null | undefined = undefined;
  private preparing = false;
  private preparedFor: Size = { width: 0, height: 0 };

  /**
   * @param sizes - the sizes of the figures laid out now
   * @param asPage - runs GL work as the page's own, not the figure's being drawn (ledger.ts)
   */
  constructor(
    private readonly context: SharedContext,
    private readonly sizes: () => Size[],
    private readonly asPage: <T>(work: () => T) => T,
  ) {}

  /** Makes the drawing buffer exactly `size`, or at least as large. */
  fit(size: Size, exactly: boolean): void {
    const canvas = this.context.canvas!;
    if (exactly) fitCanvas(canvas, size.width, size.height);
    else fitCanvas(canvas, Math.max(canvas.width, size.width), Math.max(canvas.height, size.height));
  }

  /** The multisampled buffer of still frames, grown (once) to every figure laid out; null without multisampling. */
  still(gl: WebGL2RenderingContext): Multisample | null {
    return this.asPage(() => {
      this.multisample ??= Multisample.create(gl);
      const { width, height } = this.largest();
      this.multisample?.grow(gl, width, height);
      return this.multisample;
    });
  }

  /**
   * Grows the drawing buffer and then the multisampled one to the largest figure, each in an idle
   * task of its own, and again when a larger figure was laid out meanwhile.
   */
  prepare(): void {
    if (this.preparing) return;
    const wanted = this.largest();
    if (wanted.width <= this.preparedFor.width && wanted.height <= this.preparedFor.height) return;
    this.preparing = true;
    const idle = (task: () => void): void => whenIdle(task, 1000);
    idle(() => {
      const canvas = this.context.canvas;
      if (!this.context.usable() || !canvas) {
        this.preparing = false;
        return;
      }
      this.fit(this.largest(), false);
      idle(() => {
        const gl = this.context.usable();
        this.preparing = false;
        if (!gl) return;
        this.asPage(() => {
          this.multisample ??= Multisample.create(gl);
          const size = this.largest();
          this.multisample?.prepare(gl, size.width, size.height);
          this.preparedFor = size;
        });
        this.prepare();     // a figure laid out meanwhile may be larger still
      });
    });
  }

  /** The context was lost: the multisampled buffer is gone with it. */
  forget(): void {
    this.multisample = undefined;
    this.preparedFor = { width: 0, height: 0 };
  }

  private largest(): Size {
    const sized = this.sizes().filter((s) => s.width > 0 && s.height > 0);
    return { width: Math.max(0, ...sized.map((s) => s.width)), height: Math.max(0, ...sized.map((s) => s.height)) };
  }
}
