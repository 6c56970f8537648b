// The browser parts the GL host and the mount use (OffscreenCanvas, observers,
// createImageBitmap, animation frames), as stand-ins a test drives by hand, in happy-dom, with
// the recording fake gl (fake-gl.ts) as every WebGL2 context.
import { vi } from 'vitest';
import type { Client, GLEventListener } from '../../../src/gl/host';
import { FakeGL } from './fake-gl';

/** The browser parts the host uses, as stand-ins. */
export class Browser {
  frameCallbacks: FrameRequestCallback[] = [];
  observers: { kind: 'intersection' | 'resize'; callback: (entries: unknown[]) => void; targets: Set<Element>; margin?: string }[] = [];
  /** What getContext('webgl2') answers: a FakeGL, or null (a browser without WebGL2). */
  webgl2 = true;
  /** What createImageBitmap does with a cut-out (x, y, w, h given): resolve or reject. */
  cropRefused = false;
  crops = 0;
  shown: { canvas: HTMLCanvasElement; width: number }[] = [];
  readonly fakes: FakeGL[] = [];
  readonly offscreens: { width: number; height: number }[] = [];

  install(): void {
    const browser = this;
    const bitmap = (width: number, height: number) => ({ width, height, close() {} });
    class Offscreen extends EventTarget {
      width: number;
      height: number;
      constructor(width: number, height: number) {
        super();
        this.width = width;
        this.height = height;
        browser.offscreens.push(this);
      }
      getContext(kind: string) {
        if (kind !== 'webgl2' || !browser.webgl2) return null;
        const f = new FakeGL();
        browser.fakes.push(f);
        return f;
      }
      transferToImageBitmap() {
        return bitmap(this.width, this.height);
      }
    }
    class Context2D {
      drawImage() {}
      getImageData() {
        return { data: [0, 0, 255, 255] };      // the probe's lower row reads blue: crops show
      }
    }
    const observer = (kind: 'intersection' | 'resize') => class {
      entry: Browser['observers'][number];
      constructor(callback: (entries: unknown[]) => void, options?: IntersectionObserverInit) {
        this.entry = { kind, callback, targets: new Set(), margin: options?.rootMargin };
        browser.observers.push(this.entry);
      }
      observe(target: Element) {
        this.entry.targets.add(target);
      }
      unobserve(target: Element) {
        this.entry.targets.delete(target);
      }
      disconnect() {}
    };
    vi.stubGlobal('OffscreenCanvas', Offscreen);
    vi.stubGlobal('CanvasRenderingContext2D', Context2D);
    vi.stubGlobal('IntersectionObserver', observer('intersection'));
    vi.stubGlobal('ResizeObserver', observer('resize'));
    vi.stubGlobal('ImageData', class { constructor(readonly data: unknown, readonly width: number, readonly height: number) {} });
    vi.stubGlobal('createImageBitmap', (_source: unknown, ...crop: number[]) => {
      if (crop.length === 0) return Promise.resolve(bitmap(2, 2));
      browser.crops++;
      // The probe in choosePath cuts 2 x 1; a demo's frame is refused while cropRefused.
      return browser.cropRefused && crop[2] !== 2 ? Promise.reject(new DOMException('refused', 'InvalidStateError')) : Promise.resolve(bitmap(crop[2]!, crop[3]!));
    });
    vi.stubGlobal('requestAnimationFrame', (cb: FrameRequestCallback) => browser.frameCallbacks.push(cb));
    vi.stubGlobal('cancelAnimationFrame', () => {});
    vi.spyOn(HTMLCanvasElement.prototype, 'getContext').mockImplementation(function (this: HTMLCanvasElement, kind: string) {
      if (kind === 'webgl2') return browser.webgl2 ? new FakeGL() as unknown as RenderingContext : null;   // webgl2Enabled's probe
      if (kind === 'bitmaprenderer') {
        const canvas = this;
        return { transferFromImageBitmap: (b: { width: number }) => browser.shown.push({ canvas, width: b.width }) } as unknown as RenderingContext;
      }
      return new Context2D() as unknown as RenderingContext;
    } as typeof HTMLCanvasElement.prototype.getContext);
  }

  /** Runs the pending animation frames (and what they request next, up to `passes` rounds), letting promises settle between. */
  async frames(passes = 1): Promise<void> {
    for (let i = 0; i < passes; i++) {
      const due = this.frameCallbacks;
      this.frameCallbacks = [];
      for (const cb of due) cb(performance.now());
      await settle();
    }
  }

  /** The canvas is laid out `width` device pixels wide, not (yet) in view. */
  layout(canvas: HTMLCanvasElement, width: number): void {
    for (const o of this.observers) {
      if (o.kind === 'resize' && o.targets.has(canvas)) o.callback([{ target: canvas, contentRect: { width }, devicePixelContentBoxSize: [{ inlineSize: width }] }]);
    }
  }

  /** The canvas is laid out `width` device pixels wide, within a screen of the screen but not on it. */
  near(canvas: HTMLCanvasElement, width: number): void {
    this.layout(canvas, width);
    for (const o of this.observers) {
      if (o.kind === 'intersection' && o.margin && o.targets.has(canvas)) o.callback([{ target: canvas, isIntersecting: true }]);
    }
  }

  /** The observer that asks "within a screen of the screen" reports these elements, each inside or not, in one report. */
  within(report: [Element, boolean][]): void {
    for (const o of this.observers) {
      if (o.kind !== 'intersection' || !o.margin) continue;
      const entries = report.filter(([e]) => o.targets.has(e)).map(([target, isIntersecting]) => ({ target, isIntersecting }));
      if (entries.length > 0) o.callback(entries);
    }
  }

  /** The canvas is laid out `width` device pixels wide and in view. */
  show(canvas: HTMLCanvasElement, width: number): void {
    for (const o of this.observers) {
      if (!o.targets.has(canvas)) continue;
      o.callback(o.kind === 'resize'
        ? [{ target: canvas, contentRect: { width }, devicePixelContentBoxSize: [{ inlineSize: width }] }]
        : [{ target: canvas, isIntersecting: true }]);
    }
  }
}

export async function settle(): Promise<void> {
  for (let i = 0; i < 10; i++) await Promise.resolve();
  await new Promise((r) => setTimeout(r, 0));
}

export function client(listener: GLEventListener): Client & { frames: number; failures: unknown[]; told: number } {
  const c = {
    told: 0,
    canvas: document.createElement('canvas'),
    listener,
    aspect: 2,
    playing: false,
    frames: 0,
    failures: [] as unknown[],
    afterFrame(frames: number) {
      c.frames = frames;
    },
    fail(error: unknown) {
      c.failures.push(error);
    },
    unavailable() {
      c.told++;
    },
  };
  document.body.append(c.canvas);
  return c;
}
