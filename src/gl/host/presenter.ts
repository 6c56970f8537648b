// How a finished frame reaches a figure's own <canvas>. Every demo draws into the lower left
// width x height pixels of the shared drawing buffer, which is as large as the largest figure
// (resizing it per figure would cost far more). The way is chosen once per page, by asking the
// browser, never by its name:
// - 'offscreen+bitmap': the context on an OffscreenCanvas, frames as ImageBitmaps on
//   'bitmaprenderer' canvases: the whole buffer leaves without a copy when it has the figure's
//   size, else the figure's part is cut out of it;
// - 'offscreen+2d': OffscreenCanvas, frames drawn into '2d' canvases (a browser that shows a
//   cropped ImageBitmap uncropped: Firefox 153);
// - 'element+2d': the context on an off-document <canvas> (no WebGL2 on an OffscreenCanvas:
//   WebKitGTK, Safari before 17), frames drawn into '2d' canvases.
import { fitCanvas } from './buffers';
import type { ContextCanvas } from './context';

export type GlPath = 'offscreen+bitmap' | 'offscreen+2d' | 'element+2d';

/** What the host tells `present` about the frame's figure, asked when the frame is ready. */
export interface Delivery {
  /** The figure is still there at the size the frame was drawn for. */
  current(): boolean;
  /** The frame is on the figure's canvas. */
  shown(): void;
  /** The browser refused to cut the frame out: the figure must be drawn again. */
  refused(): void;
}

export class Presenter {
  /** null until the browser has answered whether bitmap crops show. */
  path: GlPath | null = null;
  private chosen: Promise<void> | null = null;
  private source: ContextCanvas | null = null;
  private readonly targets = new WeakMap<HTMLCanvasElement, ImageBitmapRenderingContext | CanvasRenderingContext2D>();

  /** @param forced - test mode's `?glpath=offscreen+2d`, else null */
  constructor(private readonly forced: GlPath | null) {}

  /** With the page's first demo: the browser is asked what the first frames need, so they need not wait. */
  ask(): void {
    void askCropsShow();
  }

  /** The context exists: the path is known now or once the browser answered, then `chosen` runs. */
  attach(source: ContextCanvas, chosen: () => void): void {
    this.source = source;
    this.path ??= pathKnownFor(source, this.forced);
    this.chosen = askCropsShow().then(() => {
      this.path ??= pathKnownFor(source, this.forced);   // unless printing came first
      chosen();
    });
  }

  /** Resolves once the path is chosen (at once when it is). */
  whenChosen(): Promise<void> {
    return this.chosen ?? Promise.resolve();
  }

  /** Printing before the path was chosen: the '2d' way works everywhere, and stays. */
  chooseNow(): void {
    this.path ??= this.source instanceof HTMLCanvasElement ? 'element+2d' : 'offscreen+2d';
  }

  /** Hands the frame just drawn, the lower left width x height pixels of the shared buffer, to `canvas`; resolves when it is there or let go. */
  present(canvas: HTMLCanvasElement, width: number, height: number, delivery: Delivery): Promise<void> {
    const source = this.source!;
    // Image rows count from the top, GL's from the bottom: the figure's part starts at this row.
    const top = source.height - height;
    const target = this.target(canvas);
    if (target instanceof CanvasRenderingContext2D) {
      // An OffscreenCanvas leaves as a bitmap (after a GPU-process crash Chromium reads an
      // OffscreenCanvas itself as empty); a <canvas> is read as it is.
      const image = source instanceof HTMLCanvasElement ? source : source.transferToImageBitmap();
      fitCanvas(canvas, width, height);
      target.drawImage(image, 0, top, width, height, 0, 0, width, height);
      if (image instanceof ImageBitmap) image.close();
      delivery.shown();
      return Promise.resolve();
    }
    // The whole drawing buffer leaves as a bitmap (without a copy); a larger one has the figure's
    // part cut out. Cutting straight from the OffscreenCanvas would do too, but after a real
    // GPU-process crash Chromium hands out empty bitmaps there.
    const whole = (source as OffscreenCanvas).transferToImageBitmap();
    const show = (bitmap: ImageBitmap | null): void => {
      if (!bitmap || !delivery.current()) {
        bitmap?.close();       // disposed or resized meanwhile: a newer frame follows
        if (!bitmap) delivery.refused();
        return;
      }
      fitCanvas(canvas, width, height);
      target.transferFromImageBitmap(bitmap);
      delivery.shown();
    };
    if (whole.width === width && whole.height === height) {
      show(whole);
      return Promise.resolve();
    }
    return createImageBitmap(whole, 0, top, width, height)
      .finally(() => whole.close())
      .then(show, () => show(null));
  }

  /** The context of the figure's canvas that receives its frames (its kind follows the path). */
  private target(canvas: HTMLCanvasElement): ImageBitmapRenderingContext | CanvasRenderingContext2D {
    let target = this.targets.get(canvas);
    if (!target) {
      target = this.path === 'offscreen+bitmap' ? canvas.getContext('bitmaprenderer')! : canvas.getContext('2d')!;
      this.targets.set(canvas, target);
    }
    return target;
  }
}

let cropsShowAsked: Promise<boolean> | null = null;
let cropsShow: boolean | undefined;

/** The browser's answer to bitmapCropsShow, asked once per page. */
function askCropsShow(): Promise<boolean> {
  return (cropsShowAsked ??= bitmapCropsShow().then((answer) => (cropsShow = answer)));
}

/** The path where it needs nothing more from the browser, else null. */
function pathKnownFor(canvas: ContextCanvas, forced: GlPath | null): GlPath | null {
  if (canvas instanceof HTMLCanvasElement) return 'element+2d';
  if (forced === 'offscreen+2d') return 'offscreen+2d';
  return cropsShow === undefined ? null : cropsShow ? 'offscreen+bitmap' : 'offscreen+2d';
}

/**
 * Whether a cropped ImageBitmap shows cropped on a 'bitmaprenderer' canvas: the lower row of a
 * red-over-blue 2 x 2 picture must come out blue. (Firefox 153 shows the uncropped source.)
 */
async function bitmapCropsShow(): Promise<boolean> {
  try {
    const red = [255, 0, 0, 255], blue = [0, 0, 255, 255];
    const pixels = new ImageData(new Uint8ClampedArray([...red, ...red, ...blue, ...blue]), 2, 2);
    const whole = await createImageBitmap(pixels);
    const lowerRow = await createImageBitmap(whole, 0, 1, 2, 1);
    whole.close();
    const shown = document.createElement('canvas');
    shown.width = 2;
    shown.height = 1;
    const renderer = shown.getContext('bitmaprenderer');
    if (!renderer) return false;
    renderer.transferFromImageBitmap(lowerRow);
    const reader = document.createElement('canvas');
    reader.width = 2;
    reader.height = 1;
    const read = reader.getContext('2d', { willReadFrequently: true });
    if (!read) return false;
    read.drawImage(shown, 0, 0);
    const [r, , b] = read.getImageData(0, 0, 1, 1).data;
    return b! > 128 && r! < 128;
  } catch {
    return false;     // whatever failed, the '2d' way works everywhere
  }
}
