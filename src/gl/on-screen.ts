// Where a figure is relative to the screen, watched by one IntersectionObserver per question for
// the whole page: `visible` (on the screen: the host draws it) and `withinAScreen` (within a
// screen's height of it: the figure mounts, its demo sets up ahead). The mount watches figures,
// the host their canvases; both ask the same two observers.

type Listener = (inside: boolean) => void;

export class ScreenWatch {
  private observer: IntersectionObserver | null = null;
  private readonly listeners = new Map<Element, { changed: Listener; after?: () => void }>();

  /** @param margin - how far beyond the screen counts as inside (CSS rootMargin); none: on the screen */
  constructor(private readonly margin?: string) {}

  /**
   * Calls `changed` with whether `element` is inside, once when first known and at every change;
   * `after` once after each report that changed any element it was given for.
   */
  watch(element: Element, changed: Listener, after?: () => void): void {
    if (typeof IntersectionObserver !== 'function') return;
    this.observer ??= new IntersectionObserver((entries) => this.report(entries), this.margin ? { rootMargin: this.margin } : undefined);
    this.listeners.set(element, { changed, after });
    this.observer.observe(element);
  }

  unwatch(element: Element): void {
    if (!this.listeners.delete(element)) return;
    this.observer?.unobserve(element);
  }

  /** Whether this browser can tell at all (no IntersectionObserver: everything counts as near). */
  static get supported(): boolean {
    return typeof IntersectionObserver === 'function';
  }

  private report(entries: IntersectionObserverEntry[]): void {
    const after = new Set<() => void>();
    for (const e of entries) {
      const listener = this.listeners.get(e.target);
      if (!listener) continue;
      listener.changed(e.isIntersecting);
      if (listener.after) after.add(listener.after);
    }
    for (const run of after) run();
  }
}

export const visible = new ScreenWatch();
export const withinAScreen = new ScreenWatch('100% 0px');
