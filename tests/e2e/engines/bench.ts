// The workbench of the cross-engine suite: each Playwright worker gets Firefox and WebKit and a
// server of its own, launched once for all the files it runs.
import { type ChildProcess, spawn } from 'node:child_process';
import { createInterface } from 'node:readline';
import { type Engine, type EngineName, launch, missing } from './drivers';
import { test } from '../fixtures';

export const ENGINES: EngineName[] = ['firefox', 'webkit'];

/** A server of its own per engine that names every failed request, since WebDriver sees no network. */
function serve(port: number): { process: ChildProcess; failures: string[] } {
  const child = spawn(process.execPath, ['scripts/serve.mjs', `--port=${port}`, '--base=/lehrbuch/', `--dir=${process.env.E2E_DIST ?? 'dist'}`, '--log'], { stdio: ['ignore', 'pipe', 'inherit'] });
  const failures: string[] = [];
  createInterface({ input: child.stdout! }).on('line', (line) => {
    if (/^\d{3} /.test(line)) failures.push(line);
  });
  return { process: child, failures };
}

interface Workbench {
  engines: Record<EngineName, Engine>;
  server: ReturnType<typeof serve>;
  base: string;
}

// Each worker gets both engines and a server of its own, launched once for all its pages.
export const engineTest = test.extend<object, { bench: Workbench }>({
  bench: [async ({}, use, workerInfo) => {
    for (const name of ENGINES) {
      const why = missing(name);
      if (why) throw new Error(`${name} cannot run: ${why}. On Debian: apt-get install firefox-esr webkit2gtk-driver xvfb libgl1-mesa-dri`);
    }
    const port = 4461 + workerInfo.workerIndex;
    const server = serve(port);
    const base = `http://127.0.0.1:${port}/lehrbuch/`;
    for (let i = 0; i < 100; i++) {
      try {
        if ((await fetch(base)).ok) break;
      } catch {
        await new Promise((r) => setTimeout(r, 100));
      }
    }
    const engines = { firefox: await launch('firefox'), webkit: await launch('webkit') };
    try {
      await use({ engines, server, base });
    } finally {
      for (const e of Object.values(engines)) await e.close().catch(() => {});
      server.process.kill();
    }
  }, { scope: 'worker' }],
});

