// Runs in a worker (warmup.ts): creates one WebGL2 context and gives it back at once, so that
// the page's link to the GPU process exists before the page's own context is created.
let created = false;
try {
  const gl = new OffscreenCanvas(1, 1).getContext('webgl2');
  created = gl !== null;
  gl?.getExtension('WEBGL_lose_context')?.loseContext();
} catch {
  // no WebGL on an OffscreenCanvas in a worker (WebKit, Safari before 17): nothing to warm up
}
postMessage(created);
