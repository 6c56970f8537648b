// The size each figure's picture has on the page, in device pixels, as the browser lays it out.

/** Watches canvases for their width in device pixels (one ResizeObserver for the page). */
export class CanvasWidths {
  private observer: ResizeObserver | null = null;
  private readonly listeners = new Map<Element, (width: number) => void>();

  /** @param after - runs after each report, once */
  constructor(private readonly after: () => void) {}

  /** Calls `changed` with the canvas's width in device pixels when first laid out and at every change. */
  watch(canvas: HTMLCanvasElement, changed: (width: number) => void): void {
    this.observer ??= new ResizeObserver((entries) => this.report(entries));
    this.listeners.set(canvas, changed);
    this.observer.observe(canvas);
  }

  unwatch(canvas: HTMLCanvasElement): void {
    if (this.listeners.delete(canvas)) this.observer?.unobserve(canvas);
  }

  private report(entries: ResizeObserverEntry[]): void {
    for (const e of entries) {
      const box = e.devicePixelContentBoxSize?.[0];
      this.listeners.get(e.target)?.(box ? box.inlineSize : Math.round(e.contentRect.width * devicePixelRatio));
    }
    this.after();
  }
}

/** The canvas's width in device pixels from its layout now, before the observer reports it. */
export function measuredWidth(canvas: HTMLCanvasElement): number {
  return Math.round(canvas.getBoundingClientRect().width * devicePixelRatio);
}

/**
 * The picture's height in device pixels for a width: from the width and the figure's aspect, not
 * from the layout, whose fractional heights snap to different pixel counts at different places.
 */
export function heightFor(width: number, aspect: number): number {
  return Math.max(1, Math.round(width / aspect));
}
