// The first WebGL context of a page costs Chromium 0.3-1.1 s of the main thread in SwiftShader
// (it sets up the page's link to the GPU process; every later context costs 10-50 ms). Created
// in a worker first, that time passes beside the page, which stays responsive: the figures mount
// once the worker has answered (mount.ts). Measured by bench/load.bench.ts (longest task).

/** Longest wait for the worker: where it hangs or is refused, the page goes on without it. */
const WAIT_MS = 3000;

let warmed: Promise<void> | null = null;

/** Resolves when the GPU link is set up by a worker, or at once where there is nothing to warm up. */
export function gpuWarmedUp(): Promise<void> {
  warmed ??= new Promise<void>((resolve) => {
    if (typeof Worker !== 'function' || typeof OffscreenCanvas !== 'function') {
      resolve();
      return;
    }
    let worker: Worker;
    try {
      worker = new Worker(new URL('./warmup.worker.ts', import.meta.url), { type: 'module' });
    } catch {
      resolve();     // a host that forbids workers
      return;
    }
    const done = (): void => {
      clearTimeout(timer);
      worker.terminate();
      resolve();
    };
    const timer = setTimeout(done, WAIT_MS);
    worker.onmessage = done;
    worker.onerror = done;
  });
  return warmed;
}
