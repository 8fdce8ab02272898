// FFD lattices beyond 3 x 3 x 3 (issue 17 goal 1), one process: frames per second of vertices
// ("M/s") for a frame after binding on one thread and on two workers, and the one-control-point
// drag update, for the 7 x 7 x 7 cubic B-spline and 5 x 5 x 5 Bernstein lattices on a random
// cloud (consecutive points in different span cells) and on the same points in cell order; then
// every small lattice the studio offers (the course's 3 x 5 x 3 rod, 2 x 3 x 4, the cubes 2³ … 5³,
// both bases) by each evaluator core has (the direct sum, the JavaScript power-form loop, the
// power-form SIMD kernel), so that the choice `deform` makes is measured, not guessed.
//
//   node bench/ffd-lattices.bench.mjs
//   FFD_BEFORE=/path/to/an/older/core/dist/index.js node bench/ffd-lattices.bench.mjs
//   FFD_ONLY=7x7x7 FFD_ROUNDS=5 node bench/ffd-lattices.bench.mjs     (one lattice, more rounds)
//
// With FFD_BEFORE the older build runs beside the current one, alternating within each round, and
// the table gains its columns and the ratio now / before (same process, same points, same minute).
// Timing: the fastest of `REPEATS` calls per round (wall clock, performance.now; "cpu": process
// CPU time, while the workers are idle), ROUNDS rounds; each cell shows the spread over the
// rounds (min–max), as docs/performance.md reports them.
import { loadavg } from "node:os";
import { Worker } from "node:worker_threads";

const current = await import(process.env.FFD_CORE ?? "@animlab/core");
const before = process.env.FFD_BEFORE ? await import(process.env.FFD_BEFORE) : null;
const coreUrl = process.env.FFD_CORE ?? new URL(import.meta.resolve("@animlab/core")).href;
const ROUNDS = Number(process.env.FFD_ROUNDS ?? 3);
const REPEATS = Number(process.env.FFD_REPEATS ?? 7);
/** FFD_ONLY=7x7x7 runs only the cases whose name contains it (and skips the small lattices). */
const ONLY = process.env.FFD_ONLY ?? "";

/** A deterministic cloud in [-1, 1]³ (LCG), f32 as a mesh's positions are. */
function randomCloud(count, seed = 1) {
  const positions = new Float32Array(count * 3);
  let x = seed;
  for (let i = 0; i < positions.length; i++) {
    x = (x * 1664525 + 1013904223) >>> 0;
    positions[i] = (x / 4294967296) * 2 - 1;
  }
  return positions;
}

/** The same points ordered by their span cell of `cellsPerAxis`³ (a mesh in spatial order). */
function cellOrdered(positions, cellsPerAxis) {
  const count = positions.length / 3;
  const cell = (v) => {
    let c = 0;
    for (let a = 0; a < 3; a++) {
      const x = Math.min(
        cellsPerAxis - 1,
        Math.max(0, Math.floor(((positions[3 * v + a] + 1) / 2) * cellsPerAxis)),
      );
      c = c * cellsPerAxis + x;
    }
    return c;
  };
  const order = Array.from({ length: count }, (_, v) => v).sort((a, b) => cell(a) - cell(b) || a - b);
  const out = new Float32Array(positions.length);
  for (let i = 0; i < count; i++) out.set(positions.subarray(3 * order[i], 3 * order[i] + 3), 3 * i);
  return out;
}

function fastest(fn, repeats = REPEATS) {
  let min = Number.POSITIVE_INFINITY;
  for (let r = 0; r < repeats; r++) {
    const start = performance.now();
    fn();
    min = Math.min(min, performance.now() - start);
  }
  return min;
}

/**
 * The fastest of `repeats` calls in process CPU time (ms): on a loaded machine the wall clock
 * counts the wait for a core; CPU time does not (this process runs one thread here).
 */
function fastestCpu(fn, repeats = REPEATS) {
  let min = Number.POSITIVE_INFINITY;
  for (let r = 0; r < repeats; r++) {
    const start = process.cpuUsage();
    fn();
    const used = process.cpuUsage(start);
    min = Math.min(min, (used.user + used.system) / 1000);
  }
  return min;
}

const workerSource = `
const { parentPort, workerData } = require("node:worker_threads");
let state = null;
parentPort.on("message", async ({ first, last }) => {
  if (!state) {
    const { FreeFormDeformation } = await import(workerData.core);
    const ffd = new FreeFormDeformation(workerData.lattice, workerData.options);
    ffd.setControlPoints(new Float64Array(workerData.controlPoints));
    const b = workerData.binding;
    const binding = { count: b.count };
    for (const key of ["rest", "local", "weightsS", "weightsT", "weightsU", "influence"]) binding[key] = new Float64Array(b[key]);
    state = { ffd, binding, out: new Float32Array(workerData.out) };
  }
  state.ffd.deform(state.binding, state.out, first, last);
  parentPort.postMessage("done");
});`;

function shared(array) {
  const buffer = new SharedArrayBuffer(array.byteLength);
  new array.constructor(buffer).set(array);
  return buffer;
}

/** Two workers, each evaluating half of the frame into one shared output. */
async function twoWorkers(core, ffd, options, binding) {
  const sharedBinding = { count: binding.count };
  for (const key of ["rest", "local", "weightsS", "weightsT", "weightsU", "influence"])
    sharedBinding[key] = shared(binding[key]);
  const out = new SharedArrayBuffer(binding.count * 12);
  const workers = [0, 1].map(
    () =>
      new Worker(workerSource, {
        eval: true,
        workerData: {
          core,
          lattice: ffd.lattice,
          options,
          controlPoints: Array.from(ffd.controlPoints),
          binding: sharedBinding,
          out,
        },
      }),
  );
  const half = Math.floor(binding.count / 2);
  const frame = () =>
    Promise.all(
      workers.map(
        (worker, w) =>
          new Promise((resolve) => {
            worker.once("message", resolve);
            worker.postMessage(w === 0 ? { first: 0, last: half } : { first: half, last: binding.count });
          }),
      ),
    );
  await frame(); // module load, binding copy, JIT
  await frame();
  return {
    async time() {
      let min = Number.POSITIVE_INFINITY;
      for (let r = 0; r < REPEATS; r++) {
        const start = performance.now();
        await frame();
        min = Math.min(min, performance.now() - start);
      }
      return min;
    },
    close: () => Promise.all(workers.map((w) => w.terminate())),
  };
}

/** One lattice case in one build: a deformation with moved control points and its binding. */
function setUp(core, positions, divisions, basis) {
  const lattice = core.fitLattice(positions, divisions, 0.01);
  const options = { basis };
  const ffd = new core.FreeFormDeformation(lattice, options);
  const [l, m, n] = divisions;
  ffd.moveControlPoint(ffd.index(l >> 1, m >> 1, n >> 1), 0.1, 0.2, -0.1);
  ffd.moveControlPoint(ffd.index(1, 0, 1), -0.05, 0.1, 0.02);
  const binding = ffd.bind(positions);
  const out = new Float32Array(positions.length);
  ffd.deform(binding, out);
  return { ffd, options, binding, out };
}

const rate = (count, ms) => (count / ms) * 1e-3;
const spread = (values) => {
  const lo = Math.min(...values);
  const hi = Math.max(...values);
  return lo.toFixed(1) === hi.toFixed(1) ? lo.toFixed(1) : `${lo.toFixed(1)}–${hi.toFixed(1)}`;
};

const builds = before
  ? [
      ["now", current, coreUrl],
      ["before", before, process.env.FFD_BEFORE],
    ]
  : [["now", current, coreUrl]];
const rows = {};
console.log(
  `load average at start: ${loadavg()
    .map((x) => x.toFixed(2))
    .join(" ")}`,
);

const heavy = [
  ["7x7x7 B-spline", [6, 6, 6], "bspline", 4],
  ["5x5x5 Bernstein", [4, 4, 4], "bernstein", 2],
];
for (const count of [100_000, 1_000_000]) {
  const cloud = randomCloud(count, count === 100_000 ? 2 : 3);
  for (const [name, divisions, basis, cells] of heavy) {
    if (!name.includes(ONLY)) continue;
    for (const [order, positions] of [
      ["random order", cloud],
      ["cell order", cellOrdered(cloud, cells)],
    ]) {
      if (order === "cell order" && count > 100_000) continue;
      const results = {};
      const cases = builds.map(([label, core, url]) => ({
        label,
        url,
        ...setUp(core, positions, divisions, basis),
      }));
      for (const c of cases) c.workers = await twoWorkers(c.url, c.ffd, c.options, c.binding);
      for (let round = 0; round < ROUNDS; round++) {
        for (const c of cases) {
          const frame = fastest(() => c.ffd.deform(c.binding, c.out));
          const frameCpu = fastestCpu(() => c.ffd.deform(c.binding, c.out));
          const drag = fastest(() =>
            c.ffd.applyControlPointMove(c.binding, c.ffd.index(1, 0, 1), 1e-3, 0, 0, c.out),
          );
          const two = await c.workers.time();
          for (const [key, ms] of [
            ["1 thread", frame],
            ["1 thread cpu", frameCpu],
            ["2 workers", two],
            ["drag", drag],
          ]) {
            const name = `${key} ${c.label}`;
            results[name] = [...(results[name] ?? []), rate(count, ms)];
          }
        }
      }
      for (const c of cases) await c.workers.close();
      const row = {};
      for (const key of ["1 thread", "1 thread cpu", "2 workers", "drag"]) {
        row[`${key} M/s`] = spread(results[`${key} now`]);
        if (before) {
          row[`${key} before`] = spread(results[`${key} before`]);
          row[`${key} now/before`] = spread(
            results[`${key} now`].map((x, r) => x / results[`${key} before`][r]),
          );
        }
      }
      row.path = `${cases[0].ffd.evaluation} (${cases[0].ffd.kernel})`;
      rows[`${name}, ${count / 1000}k, ${order}`] = row;
    }
  }
}
console.table(rows);

// Small lattices: each evaluator on the same binding, 20,000 points of a cloud (the rod and the
// course's 2 x 3 x 4 are the studio's own; the cubes are its presets), one thread, CPU time.
const small = [
  ["3x5x3 rod Bernstein", [2, 4, 2], "bernstein"],
  ["2x3x4 Bernstein", [1, 2, 3], "bernstein"],
  ["2x2x2 Bernstein", [1, 1, 1], "bernstein"],
  ["3x3x3 Bernstein", [2, 2, 2], "bernstein"],
  ["4x4x4 Bernstein", [3, 3, 3], "bernstein"],
  ["5x5x5 Bernstein", [4, 4, 4], "bernstein"],
  ["3x5x3 rod B-spline", [2, 4, 2], "bspline"],
  ["3x3x3 B-spline", [2, 2, 2], "bspline"],
  ["4x4x4 B-spline", [3, 3, 3], "bspline"],
  ["5x5x5 B-spline", [4, 4, 4], "bspline"],
];
const smallRows = {};
if (ONLY === "") {
  const count = 20_000;
  const positions = randomCloud(count, 5);
  for (const [name, divisions, basis] of small) {
    const { ffd, binding, out } = setUp(current, positions, divisions, basis);
    const loop = new current.FreeFormDeformation(ffd.lattice, { basis, simd: false });
    loop.setControlPoints(ffd.controlPoints);
    const results = { direct: [], loop: [], deform: [] };
    // Ten frames per timed call (20,000 vertices take well under a millisecond in the kernels).
    const tenFrames = (evaluate) =>
      rate(
        10 * count,
        fastestCpu(() => {
          for (let f = 0; f < 10; f++) evaluate();
        }),
      );
    for (let round = 0; round < ROUNDS; round++) {
      results.direct.push(tenFrames(() => ffd.deformDirect(binding, out)));
      results.loop.push(tenFrames(() => loop.deform(binding, out)));
      results.deform.push(tenFrames(() => ffd.deform(binding, out)));
    }
    const winner = Object.entries(results).sort((a, b) => Math.max(...b[1]) - Math.max(...a[1]))[0][0];
    smallRows[name] = {
      "direct sum M/s": spread(results.direct),
      "JS loop M/s": spread(results.loop),
      "deform M/s": spread(results.deform),
      "deform uses": `${ffd.evaluation} (${ffd.kernel})`,
      fastest: winner,
    };
  }
}
if (ONLY === "") console.table(smallRows);
console.log(
  `load average at end: ${loadavg()
    .map((x) => x.toFixed(2))
    .join(" ")}`,
);
