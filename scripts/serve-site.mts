// The built site on a port of its own, for the scripts and tests that need a server of their own
// (the PDF edition, the offline tests): scripts/serve.mjs serving a directory under /lehrbuch/
// with the site's strict CSP, as the e2e tests' own server does.
import { type ChildProcess, spawn } from 'node:child_process';
import { createServer } from 'node:net';
import { fileURLToPath } from 'node:url';

/** A port nobody listens on now. */
export async function freePort(): Promise<number> {
  return new Promise((done, fail) => {
    const probe = createServer();
    probe.once('error', fail);
    probe.listen(0, '127.0.0.1', () => {
      const address = probe.address();
      probe.close(() => done(typeof address === 'object' && address ? address.port : 0));
    });
  });
}

/** scripts/serve.mjs for `dir` under /lehrbuch/ on a free port; resolves once it answers. */
export async function serveSite(dir: string): Promise<{ base: string; server: ChildProcess }> {
  const port = await freePort();
  const script = fileURLToPath(new URL('./serve.mjs', import.meta.url));
  const server = spawn(process.execPath, [script, `--port=${port}`, '--base=/lehrbuch/', `--dir=${dir}`], { stdio: 'ignore' });
  const base = `http://127.0.0.1:${port}/lehrbuch/`;
  for (let i = 0; i < 100; i++) {
    try {
      if ((await fetch(base)).ok) return { base, server };
    } catch { /* not listening yet */ }
    await new Promise((r) => setTimeout(r, 100));
  }
  server.kill();
  throw new Error(`scripts/serve.mjs did not answer at ${base}`);
}
