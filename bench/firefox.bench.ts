// First frames and animations in Firefox ESR (Mesa llvmpipe under Xvfb), beside headless
// Chromium measured the same way in the same run: engine-bench.ts. Never fails.
//   npm run bench:firefox [-- --only=kapitel/8.html]   (Firefox ESR, Xvfb; the build in dist/, or BENCH_DIST)
import { engineBench } from './engine-bench';

await engineBench('firefox');
