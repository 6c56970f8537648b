// Throughput of our immutable math values next to gl-matrix's in-place functions, in one run.
// Prints a table (op, ours ops/s, gl-matrix ops/s, ratio); never passes or fails.
// Run: npm run bench   (node --import tsx bench/math.bench.ts)
//
// Every (op, library) pair is measured in its own worker thread, i.e. its own V8 isolate: our Mat4
// calls gl-matrix's mat4.multiply/invert on number[] storage, and sharing the JIT state with the
// Float32Array calls would make those functions polymorphic and slow down whichever side runs second.
// Time is CPU time of the process (the main thread only waits), so other load on the machine does
// not count; each side reports the best of several rounds. The CPU time includes V8's garbage
// collector, which is part of the price of a new object per operation.
import { Worker, isMainThread, parentPort, workerData } from 'node:worker_threads';
import { mat4, quat, vec3 } from 'gl-matrix';
import { Mat4, Quaternion, Vec3 } from '../src/math';

const SECONDS_PER_ROUND = Number(process.env.BENCH_SECONDS ?? 0.25);
const ROUNDS = 4;
const N = 1024; // distinct random inputs, cycled, so nothing can be constant-folded
const MASK = N - 1;

let sink = 0; // every result feeds this, so the JIT cannot drop the work

/** CPU seconds used by this process so far: unlike wall time, not inflated by other load on the machine. */
function cpuSeconds(): number {
  const { user, system } = process.cpuUsage();
  return (user + system) / 1e6;
}

/** Runs `body(i)` in batches for ROUNDS rounds of SECONDS_PER_ROUND CPU seconds; returns the best operations per CPU second. */
function measure(body: (i: number) => void): number {
  for (let i = 0; i < 50_000; i++) body(i & MASK); // warm-up: let the JIT optimise first
  const batch = 10_000;
  let best = 0;
  for (let round = 0; round < ROUNDS; round++) {
    let ops = 0;
    const start = cpuSeconds();
    let elapsed = 0;
    do {
      for (let i = 0; i < batch; i++) body(i & MASK);
      ops += batch;
      elapsed = cpuSeconds() - start;
    } while (elapsed < SECONDS_PER_ROUND);
    best = Math.max(best, ops / elapsed);
  }
  return best;
}

// The same pseudo-random inputs in every worker (fixed seed). Each worker builds only the inputs of
// the library it measures, so the other library's code never runs there.
function mulberry32(seed: number): () => number {
  return () => {
    seed = (seed + 0x6d2b79f5) | 0;
    let t = Math.imul(seed ^ (seed >>> 15), 1 | seed);
    t = (t + Math.imul(t ^ (t >>> 7), 61 | t)) ^ t;
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}
const random = mulberry32(20261213);
const rnd = (lo: number, hi: number) => lo + random() * (hi - lo);
const raw = Array.from({ length: N }, () => ({
  angleDeg: rnd(-180, 180),
  axis: [rnd(-1, 1), rnd(-1, 1), rnd(-1, 1) + 2] as const,
  point: [rnd(-10, 10), rnd(-10, 10), rnd(-10, 10)] as const,
}));
const lib: 'ours' | 'gl' | undefined = isMainThread ? undefined : (workerData as { lib: 'ours' | 'gl' }).lib;

// Ours: the matrix T(p) R(angle, axis) S(2, 1, 0.5) and the quaternion of R(angle, axis).
const oursIn =
  lib === 'ours'
    ? raw.map((r) => {
        const axis = new Vec3(...r.axis);
        const point = new Vec3(...r.point);
        const m = Mat4.translate(point).postMultiply(Mat4.rotate(r.angleDeg, axis)).postMultiply(Mat4.scale(2, 1, 0.5));
        return { angleDeg: r.angleDeg, axis, point, m, q: Quaternion.fromAxisAngle(r.angleDeg, axis) };
      })
    : [];
// gl-matrix: the same matrix and quaternion in its own Float32Array storage, built by gl-matrix.
const glIn =
  lib === 'gl'
    ? raw.map((r) => {
        const rad = (r.angleDeg * Math.PI) / 180;
        const axis = vec3.normalize(vec3.create(), new Float32Array(r.axis));
        const q = quat.setAxisAngle(quat.create(), axis, rad);
        const point = new Float32Array(r.point);
        const m = mat4.fromRotationTranslationScale(mat4.create(), q, point, [2, 1, 0.5]);
        return { rad, axis: new Float32Array(r.axis), point, m, q };
      })
    : [];
const outMat = mat4.create();
const outVec = vec3.create();
const outQuat = quat.create();

interface Case {
  op: string;
  ours: (i: number) => void;
  gl: (i: number) => void;
}

const next = (i: number) => (i + 1) & MASK;
const cases: Case[] = [
  {
    op: 'Mat4 multiply',
    ours: (i) => (sink += Mat4.multiply(oursIn[i]!.m, oursIn[next(i)]!.m).get(0, 0)),
    gl: (i) => (sink += mat4.multiply(outMat, glIn[i]!.m, glIn[next(i)]!.m)[0]!),
  },
  {
    op: 'Mat4 inverse',
    ours: (i) => (sink += oursIn[i]!.m.inverse().get(0, 0)),
    gl: (i) => (sink += mat4.invert(outMat, glIn[i]!.m)![0]!),
  },
  {
    op: 'Mat4 transform point',
    ours: (i) => (sink += oursIn[i]!.m.transform(oursIn[next(i)]!.point).x),
    gl: (i) => (sink += vec3.transformMat4(outVec, glIn[next(i)]!.point, glIn[i]!.m)[0]!),
  },
  {
    op: 'Mat4 rotate (angle, axis)',
    ours: (i) => (sink += Mat4.rotate(oursIn[i]!.angleDeg, oursIn[i]!.axis).get(0, 0)),
    gl: (i) => (sink += mat4.fromRotation(outMat, glIn[i]!.rad, glIn[i]!.axis)![0]!),
  },
  {
    op: 'Quaternion slerp',
    ours: (i) => (sink += Quaternion.slerp(oursIn[i]!.q, oursIn[next(i)]!.q, 0.3).q0),
    gl: (i) => (sink += quat.slerp(outQuat, glIn[i]!.q, glIn[next(i)]!.q, 0.3)[3]!),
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
  const { index } = workerData as { index: number };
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
  console.log(`Node ${process.version}; each figure the best of ${ROUNDS} rounds of ${SECONDS_PER_ROUND} CPU s in its own worker.`);
  console.log('Operations per CPU second. ours: immutable, a new object per operation;');
  console.log('gl-matrix: in place into a preallocated Float32Array.\n');
  console.log(`${'op'.padEnd(28)}${'ours'.padStart(12)}${'gl-matrix'.padStart(12)}${'ratio'.padStart(8)}`);
  for (const r of rows) {
    console.log(`${r.op.padEnd(28)}${fmt(r.oursOps).padStart(12)}${fmt(r.glOps).padStart(12)}${r.ratio.toFixed(2).padStart(8)}`);
  }
}
