import { resolve } from 'node:path';
import { defineConfig } from '@playwright/test';

// Playwright cannot download its own browsers here: drive Debian's Chromium with SwiftShader,
// whose output is the same pixels run after run, so screenshot baselines compare strictly.
// It is started through scripts/chromium.sh (CHROMIUM_PATH or /usr/bin/chromium), which joins
// Playwright's --disable-features with the one below: Chromium would keep only the last.
export const chromiumExecutable = resolve('scripts/chromium.sh');
const executablePath = chromiumExecutable;
// Each worktree/helper may pick its own port so parallel runs do not share a server.
const port = Number(process.env.E2E_PORT ?? 4400);
// ... and its own built site (default dist/).
const dist = process.env.E2E_DIST ?? 'dist';
export const chromiumArgs = [
  '--use-angle=swiftshader',
  '--enable-unsafe-swiftshader',
  '--no-sandbox',
  '--disable-background-networking',
  '--disable-component-update',
  '--disable-sync',
  '--disable-quic',
  '--no-first-run',
  // Each new browser context opens a window whose address bar loads its suggestion popup, a
  // WebUI page of its own, which takes the CPU from every page being loaded (bench/RESULTS.md,
  // 2026-12-17).
  '--disable-features=WebUIOmniboxPopup,WebUIOmniboxFullPopup,WebUIOmniboxAimPopup,PreloadTopChromeWebUI',
];

export default defineConfig({
  testDir: 'tests/e2e',
  testMatch: '**/*.e2e.ts',
  timeout: 60_000,
  workers: 2,
  fullyParallel: true,
  forbidOnly: true,
  retries: 0,
  reporter: [['list'], ['./tests/e2e/reporters/project-times.ts']],
  snapshotPathTemplate: 'tests/e2e/__screenshots__/{testFileName}/{arg}{ext}',
  expect: { toHaveScreenshot: { maxDiffPixels: 0, threshold: 0 } },
  use: {
    baseURL: `http://127.0.0.1:${port}/lehrbuch/`,
    viewport: { width: 1200, height: 900 },
    deviceScaleFactor: 1,
    colorScheme: 'light',
    locale: 'de-DE',
    // The built site registers a service worker that precaches the whole book: in the tests it
    // would fetch every file of the site at each new page. Only the offline test lets it run.
    serviceWorkers: 'block',
    launchOptions: { executablePath, args: chromiumArgs },
  },
  // Firefox and WebKitGTK need a display for WebGL2: started here when there is none.
  globalSetup: './tests/e2e/engines/xvfb.ts',
  projects: [
    // The browser's own choice: in Chromium the shared context on an OffscreenCanvas, frames as ImageBitmaps.
    { name: 'chromium', testIgnore: '**/engines/**' },
    // The path WebKit takes (no WebGL2 on an OffscreenCanvas): the same baselines must hold on it.
    // Only what the path changes runs here (tagged @every-path): every strict baseline, the GL
    // errors after reading each figure, the shared programs' uniforms, motion and rest. The
    // controls, readouts and page shell behave the same on every path and run once, above.
    {
      name: 'chromium-element',
      testMatch: ['**/ch[1-8].e2e.ts', '**/programs.e2e.ts', '**/gl-errors.e2e.ts'],
      metadata: { glPath: 'element+2d' },
      grep: /@every-path/,
      // The baselines were taken on Chromium's own path, whose frames leave by
      // transferToImageBitmap; read from a <canvas> by drawImage, a few pixels of some pictures
      // round the other way (ch5: 9-67 of 280,000 pixels, each channel off by 1 of 255). This
      // threshold (pixelmatch's YIQ distance) takes exactly that and no 2-step difference in grey.
      expect: { toHaveScreenshot: { maxDiffPixels: 0, threshold: 0.004 } },
    },
    // Every reading page in Firefox and WebKitGTK against Chromium's pictures (tests/e2e/engines).
    { name: 'engines', testMatch: '**/engines/*.e2e.ts' },
  ],
  webServer: {
    command: `node scripts/serve.mjs --port=${port} --base=/lehrbuch/ --dir=${dist}`,
    url: `http://127.0.0.1:${port}/lehrbuch/`,
    reuseExistingServer: false,
  },
});
