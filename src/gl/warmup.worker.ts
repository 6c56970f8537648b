// Runs in a worker (warmup.ts). It creates one WebGL2 context and says so at once: from then on
// the page's link to the GPU process exists before the page's own context is created. Then it
// asks the GPU process small questions (getError waits for the answer) until three in a row
// come back quickly, and says that too: the GPU process has caught up with the page's first
// pictures, and a figure the reader does not see yet can set itself up without waiting.
const QUICK_MS = 4;
const IN_A_ROW = 3;
const GAP_MS = 15;

let gl: WebGL2RenderingContext | null = null;
try {
  gl = new OffscreenCanvas(1, 1).getContext('webgl2');
} catch {
  // no WebGL on an OffscreenCanvas in a worker (WebKit, Safari before 17): nothing to warm up
}
postMessage({ kind: 'linked', created: gl !== null });

let quick = 0;
const ask = (): void => {
  if (!gl || gl.isContextLost()) {
    postMessage({ kind: 'quiet' });
    return;
  }
  const start = performance.now();
  gl.getError();
  quick = performance.now() - start < QUICK_MS ? quick + 1 : 0;
  if (quick >= IN_A_ROW) {
    gl.getExtension('WEBGL_lose_context')?.loseContext();
    postMessage({ kind: 'quiet' });
    return;
  }
  setTimeout(ask, GAP_MS);
};
ask();
