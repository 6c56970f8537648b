// The first WebGL context of a page costs Chromium a long task of the main thread in SwiftShader
// (it sets up the page's link to the GPU process; every later context costs far less; figures in
// bench/RESULTS.md, 2026-12-15). Created in a worker first, that time passes beside the page,
// which stays responsive: the figures mount once the worker has answered (mount.ts, phases.ts).
//
// While the page loads, the GPU process is busy showing it, and every GL call that waits for an
// answer (a context, a link status) waits behind that: a figure set up then took one long task on
// a phone (Lighthouse, kapitel/3; RESULTS.md, 2026-12-22). The same worker tells when the GPU
// process answers quickly again (warmup.worker.ts); figures not yet on the screen set up only then
// (host/index.ts).

/** Longest wait for the worker's context: where it hangs or is refused, the page goes on without it. */
const WAIT_MS = 3000;
/** Longest wait for a quiet GPU process after that (a page with an animation on its first screen keeps it busy). */
const QUIET_WAIT_MS = 4000;

let linked: Promise<void> | null = null;
let quiet: Promise<void> | null = null;

/** Resolves when the GPU link is set up by a worker, or at once where there is nothing to warm up. */
export function gpuWarmedUp(): Promise<void> {
  start();
  return linked!;
}

/**
 * Resolves when the GPU process answers quickly, as the worker measured (at most
 * QUIET_WAIT_MS after the link), or at once where no worker can ask (no WebGL2 on an
 * OffscreenCanvas in a worker: WebKit, Safari before 17).
 */
export function gpuQuiet(): Promise<void> {
  start();
  return quiet!;
}

function start(): void {
  if (linked) return;
  let resolveLinked!: () => void, resolveQuiet!: () => void;
  linked = new Promise((resolve) => (resolveLinked = resolve));
  quiet = new Promise((resolve) => (resolveQuiet = resolve));
  if (typeof Worker !== 'function' || typeof OffscreenCanvas !== 'function') {
    resolveLinked();
    resolveQuiet();
    return;
  }
  let worker: Worker;
  try {
    worker = new Worker(new URL('./warmup.worker.ts', import.meta.url), { type: 'module' });
  } catch {
    resolveLinked();     // a host that forbids workers
    resolveQuiet();
    return;
  }
  let timer: ReturnType<typeof setTimeout> | undefined;
  const finish = (): void => {
    clearTimeout(timer);
    worker.terminate();
    resolveLinked();
    resolveQuiet();
  };
  timer = setTimeout(finish, WAIT_MS);
  worker.onerror = finish;
  worker.onmessage = (event: MessageEvent<{ kind: 'linked' | 'quiet'; created?: boolean }>) => {
    if (event.data.kind === 'quiet' || !event.data.created) return finish();
    resolveLinked();
    clearTimeout(timer);
    timer = setTimeout(finish, QUIET_WAIT_MS);
  };
}
