// First frames and animations in WebKitGTK's MiniBrowser (over WebKitWebDriver, Mesa llvmpipe
// under Xvfb), beside headless Chromium measured the same way in the same run: engine-bench.ts.
// Never fails.
//   npm run bench:webkit [-- --only=kapitel/8.html]   (MiniBrowser, Xvfb; the build in dist/, or BENCH_DIST)
import { engineBench } from './engine-bench';

await engineBench('webkit');
