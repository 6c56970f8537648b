// Playwright global setup: Firefox and WebKitGTK get WebGL2 here only with a display (Mesa
// llvmpipe), so without one an Xvfb server is started for the run and DISPLAY set for the
// workers. Returns the teardown.
import { spawn } from 'node:child_process';
import { existsSync } from 'node:fs';

export default async function startXvfb(): Promise<(() => void) | undefined> {
  if (process.env.DISPLAY || !existsSync('/usr/bin/Xvfb')) return undefined;
  for (let n = 90; n < 100; n++) {
    if (existsSync(`/tmp/.X11-unix/X${n}`) || existsSync(`/tmp/.X${n}-lock`)) continue;
    const xvfb = spawn('/usr/bin/Xvfb', [`:${n}`, '-screen', '0', '1600x1200x24', '-nolisten', 'tcp'], { stdio: 'ignore' });
    for (let i = 0; i < 50 && !existsSync(`/tmp/.X11-unix/X${n}`); i++) await new Promise((r) => setTimeout(r, 100));
    if (!existsSync(`/tmp/.X11-unix/X${n}`)) {
      xvfb.kill();
      continue;
    }
    process.env.DISPLAY = `:${n}`;
    return () => xvfb.kill();
  }
  return undefined;
}
