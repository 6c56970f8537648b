// Throughput of our immutable math values next to gl-matrix's in-place functions, in one run.
// Prints a table (op, ours ops/s, gl-matrix ops/s, ratio); never passes or fails.
// Run: npm run bench   (node --import tsx bench/math.bench.ts)
//
// Every (op, library) pair is measured in its own worker thread, i.e. its own V8 isolate: our Mat4
// calls gl-matrix's mat4.multiply/invert on number[] storage, and sharing the JIT state with the
// Float32Array calls would make those functions polymorphic and slow down whichever side runs second.
// Each side reports the best of several rounds, which filters out other load on the machine.
import { Worker, isMainThread, parentPort, workerData } from 'node:worker_threads';
import { mat4, quat, vec3 } from 'gl-matrix';
import { Mat4, Quaternion, Vec3 } from '../src/math';

const SECONDS_PER_ROUND = Number(process.env.BENCH_SECONDS ?? 0.25);
const ROUNDS = 4;
const N = 1024; // distinct random inputs, cycled, so nothing can be constant-folded
const MASK = N - 1;

let sink = 0; // every result feeds this, so the JIT cannot drop the work

/** Runs `body(i)` in batches for ROUNDS rounds of SECONDS_PER_ROUND; returns the best operations per second. */
function measure(body: (i: number) => void): number {
  for (let i = 0; i < 50_000; i++) body(i & MASK); // warm-up: let the JIT optimise first
  const batch = 10_000;
  let best = 0;
  for (let round = 0; round < ROUNDS; round++) {
    let ops = 0;
    const start = performance.now();
    let elapsed = 0;
    do {
      for (let i = 0; i < batch; i++) body(i & MASK);
      ops += batch;
      elapsed = (performance.now() - start) / 1000;
    } while (elapsed < SECONDS_PER_ROUND);
    best = Math.max(best, ops / elapsed);
  }
  return best;
}

// Random inputs, the same numbers for both libraries.
const rnd = (lo: number, hi: number) => lo + Math.random() * (hi - lo);
const axes = Array.from({ length: N }, () => new Vec3(rnd(-1, 1), rnd(-1, 1), rnd(-1, 1) + 2));
const angles = Array.from({ length: N }, () => rnd(-180, 180));
const points = Array.from({ length: N }, () => new Vec3(rnd(-10, 10), rnd(-10, 10), rnd(-10, 10)));
const ours = Array.from({ length: N }, (_, i) =>
  Mat4.translate(points[i]!).postMultiply(Mat4.rotate(angles[i]!, axes[i]!)).postMultiply(Mat4.scale(2, 1, 0.5)),
);
const quats = Array.from({ length: N }, (_, i) => Quaternion.fromAxisAngle(angles[i]!, axes[i]!));

const glMats = ours.map((m) => m.toArray()); // Float32Array, gl-matrix's own storage type
const glAxes = axes.map((a) => new Float32Array([a.x, a.y, a.z]));
const glRad = angles.map((a) => (a * Math.PI) / 180);
const glPoints = points.map((p) => new Float32Array([p.x, p.y, p.z]));
const glQuats = quats.map((q) => new Float32Array([q.q1, q.q2, q.q3, q.q0]));
const outMat = mat4.create();
const outVec = vec3.create();
const outQuat = quat.create();

interface Case {
  op: string;
  ours: (i: number) => void;
  gl: (i: number) => void;
}

const cases: Case[] = [
  {
    op: 'Mat4 multiply',
    ours: (i) => (sink += Mat4.multiply(ours[i]!, ours[(i + 1) & MASK]!).get(0, 0)),
    gl: (i) => (sink += mat4.multiply(outMat, glMats[i]!, glMats[(i + 1) & MASK]!)[0]!),
  },
  {
    op: 'Mat4 inverse',
    ours: (i) => (sink += ours[i]!.inverse().get(0, 0)),
    gl: (i) => (sink += mat4.invert(outMat, glMats[i]!)![0]!),
  },
  {
    op: 'Mat4 transform point',
    ours: (i) => (sink += ours[i]!.transform(points[i]!).x),
    gl: (i) => (sink += vec3.transformMat4(outVec, glPoints[i]!, glMats[i]!)[0]!),
  },
  {
    op: 'Mat4 rotate (angle, axis)',
    ours: (i) => (sink += Mat4.rotate(angles[i]!, axes[i]!).get(0, 0)),
    gl: (i) => (sink += mat4.fromRotation(outMat, glRad[i]!, glAxes[i]!)![0]!),
  },
  {
    op: 'Quaternion slerp',
    ours: (i) => (sink += Quaternion.slerp(quats[i]!, quats[(i + 1) & MASK]!, 0.3).q0),
    gl: (i) => (sink += quat.slerp(outQuat, glQuats[i]!, glQuats[(i + 1) & MASK]!, 0.3)[3]!),
  },
];

/** Measures one case of one library in a fresh worker (its own isolate and JIT state). */
function runInWorker(index: number, lib: 'ours' | 'gl'): Promise<number> {
  // The worker loads this same file through tsx.
  const tsx = import.meta.resolve('tsx/esm/api');
  const source = `import(${JSON.stringify(tsx)}).then(({ register }) => { register(); return import(${JSON.stringify(import.meta.url)}); })`;
  const worker = new Worker(source, { eval: true, workerData: { index, lib } });
  return new Promise((resolve, reject) => {
    worker.once('message', (ops: number) => {
      void worker.terminate();
      resolve(ops);
    });
    worker.once('error', reject);
  });
}

if (!isMainThread) {
  const { index, lib } = workerData as { index: number; lib: 'ours' | 'gl' };
  const c = cases[index]!;
  const ops = measure(lib === 'gl' ? c.gl : c.ours);
  if (!Number.isFinite(sink)) throw new Error('benchmark results are not finite');
  parentPort!.postMessage(ops);
} else {
  const rows = [];
  for (const [index, c] of cases.entries()) {
    const oursOps = await runInWorker(index, 'ours');
    const glOps = await runInWorker(index, 'gl');
    rows.push({ op: c.op, oursOps, glOps, ratio: oursOps / glOps });
  }
  const fmt = (x: number) => `${(x / 1e6).toFixed(2)} M`;
  console.log(`Node ${process.version}; each figure the best of ${ROUNDS} rounds of ${SECONDS_PER_ROUND} s in its own worker.`);
  console.log('Operations per second. ours: immutable, a new object per operation;');
  console.log('gl-matrix: in place into a preallocated Float32Array.\n');
  console.log(`${'op'.padEnd(28)}${'ours'.padStart(12)}${'gl-matrix'.padStart(12)}${'ratio'.padStart(8)}`);
  for (const r of rows) {
    console.log(`${r.op.padEnd(28)}${fmt(r.oursOps).padStart(12)}${fmt(r.glOps).padStart(12)}${r.ratio.toFixed(2).padStart(8)}`);
  }
}
