// mountFigures: every <figure data-demo="chapter/name"> on the page gets its demo.
import { type DemoModule, type Dispose, showFigureError } from './demo';
import { host } from './host';

/**
 * Mounts the demo of every `figure[data-demo]` under `root`. Modules load in parallel; a
 * demo draws only once it scrolls into view. An unknown name or a module that fails to
 * load shows a visible message in its figure.
 * @returns disposes every demo mounted by this call
 */
export function mountFigures(root: ParentNode, loaders: Record<string, () => Promise<DemoModule>>): Dispose {
  const disposers: Dispose[] = [];
  let disposed = false;
  for (const figure of root.querySelectorAll<HTMLElement>('figure[data-demo]')) {
    if (figure.dataset.mounted) continue;
    figure.dataset.mounted = 'true';
    const name = figure.dataset.demo ?? '';
    const load = loaders[name];
    if (!load) {
      showFigureError(figure, `Unbekannte Demo „${name}“.`);
      console.error(`mountFigures: unknown demo '${name}'`);
      continue;
    }
    host.pendingMounts++;
    load()
      .then((module) => {
        if (disposed) return;
        disposers.push(module.mount(figure));
      })
      .catch((error: unknown) => {
        console.error(error);
        showFigureError(figure, `Die Demo „${name}“ konnte nicht geladen werden: ${error instanceof Error ? error.message : String(error)}`);
      })
      .finally(() => {
        host.pendingMounts--;
        host.checkReady();
      });
  }
  host.checkReady();
  return () => {
    disposed = true;
    for (const d of disposers.splice(0)) d();
  };
}
