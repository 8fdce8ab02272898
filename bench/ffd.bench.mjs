// Free-form deformation throughput: vertices per second for 100k and 1M points with 3x3x3 and
// 5x5x5 Bernstein lattices (l = m = n = 2 and 4): a full evaluation (binding + deformation), a
// frame after binding, and a one-control-point drag update; on one thread and on two workers
// (worker_threads, the binding shared); the frame by the direct sum beside the power form that
// `deform` uses, and for 3x3x3 the JavaScript loop beside core's WebAssembly SIMD kernel (the
// same expression, bit for bit; FfdOptions.simd), for 5x5x5 and 7x7x7 B-spline the power-form
// kernel beside its loop. Run: npm run bench.
import { availableParallelism } from "node:os";
import { Worker } from "node:worker_threads";
import { FreeFormDeformation, fitLattice } from "@animlab/core";

function randomCloud(count, seed = 1) {
  const positions = new Float32Array(count * 3);
  let x = seed;
  for (let i = 0; i < positions.length; i++) {
    x = (x * 1664525 + 1013904223) >>> 0;
    positions[i] = (x / 4294967296) * 2 - 1;
  }
  return positions;
}

function best(fn, repeats = 3) {
  let min = Number.POSITIVE_INFINITY;
  for (let r = 0; r < repeats; r++) {
    const start = performance.now();
    fn();
    min = Math.min(min, performance.now() - start);
  }
  return min;
}

const workerSource = `
const { parentPort, workerData } = require("node:worker_threads");
let state = null; // the worker's deformation and binding, made once (the SIMD kernel copies a binding once)
parentPort.on("message", async ({ first, last }) => {
  if (!state) {
    const { FreeFormDeformation } = await import(workerData.core);
    const ffd = new FreeFormDeformation(workerData.lattice);
    ffd.setControlPoints(new Float64Array(workerData.controlPoints));
    const b = workerData.binding;
    const binding = { count: b.count, rest: new Float64Array(b.rest), local: new Float64Array(b.local), weightsS: new Float64Array(b.weightsS), weightsT: new Float64Array(b.weightsT), weightsU: new Float64Array(b.weightsU), influence: new Float64Array(b.influence) };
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

async function twoWorkerFrame(lattice, ffd, binding, out) {
  const core = new URL(import.meta.resolve("@animlab/core")).href;
  const sharedBinding = {
    count: binding.count,
    rest: shared(binding.rest),
    local: shared(binding.local),
    weightsS: shared(binding.weightsS),
    weightsT: shared(binding.weightsT),
    weightsU: shared(binding.weightsU),
    influence: shared(binding.influence),
  };
  const outBuffer = new SharedArrayBuffer(out.byteLength);
  const workers = [0, 1].map(
    () =>
      new Worker(workerSource, {
        eval: true,
        workerData: {
          core,
          lattice,
          controlPoints: Array.from(ffd.controlPoints),
          binding: sharedBinding,
          out: outBuffer,
        },
      }),
  );
  const half = Math.floor(binding.count / 2);
  const run = () =>
    Promise.all(
      workers.map(
        (worker, w) =>
          new Promise((resolve) => {
            worker.once("message", resolve);
            worker.postMessage(w === 0 ? { first: 0, last: half } : { first: half, last: binding.count });
          }),
      ),
    );
  await run(); // warm up (module load, JIT)
  let min = Number.POSITIVE_INFINITY;
  for (let r = 0; r < 3; r++) {
    const start = performance.now();
    await run();
    min = Math.min(min, performance.now() - start);
  }
  await Promise.all(workers.map((w) => w.terminate()));
  return min;
}

const rows = {};
for (const count of [100_000, 1_000_000]) {
  const positions = randomCloud(count);
  for (const d of [2, 4]) {
    const lattice = fitLattice(positions, [d, d, d], 0.01);
    const ffd = new FreeFormDeformation(lattice);
    ffd.moveControlPoint(ffd.index(1, 1, 1), 0.1, 0.2, -0.1);
    const out = new Float32Array(positions.length);
    let binding = ffd.bind(positions);
    ffd.deform(binding, out); // warm up
    const full = best(() => {
      binding = ffd.bind(positions);
      ffd.deform(binding, out);
    });
    const frame = best(() => ffd.deform(binding, out));
    // The same frame by the direct tensor-product sum over the stored weights (the reference),
    // measured in the same run so that the ratio holds whatever else the machine is doing.
    const direct = best(() => ffd.deformDirect(binding, out));
    // The frame by the JavaScript loop the SIMD kernel replaces (3x3x3: quadraticKernel; 5x5x5:
    // the power-form kernel, powerKernel), same run, same binding.
    const javascript = new FreeFormDeformation(lattice, { simd: false });
    javascript.setControlPoints(ffd.controlPoints);
    javascript.deform(binding, out);
    const frameJs = ffd.kernel === "wasm-simd" ? best(() => javascript.deform(binding, out)) : null;
    const drag = best(() => ffd.applyControlPointMove(binding, ffd.index(1, 0, 1), 0.01, 0, 0, out));
    const workers = await twoWorkerFrame(lattice, ffd, binding, out);
    const rate = (ms) => `${(((count / ms) * 1e3) / 1e6).toFixed(1)} M/s`;
    rows[`${count / 1000}k points, ${d + 1}x${d + 1}x${d + 1}`] = {
      "full (bind + deform)": rate(full),
      "frame after binding": rate(frame),
      "frame, direct sum": rate(direct),
      "frame, JS loop": frameJs === null ? "—" : rate(frameJs),
      "drag update": rate(drag),
      "frame, 2 workers": rate(workers),
      "frame ms": frame.toFixed(1),
      path: `${ffd.evaluation} (${ffd.kernel})`,
    };
  }
}
// A fine B-spline lattice (7 x 7 x 7, cubic, local control): the piecewise power form evaluates
// only the 4 x 4 x 4 coefficients of each vertex's cell; the direct sum visits all 343 points.
{
  const count = 100_000;
  const positions = randomCloud(count, 2);
  const ffd = new FreeFormDeformation(fitLattice(positions, [6, 6, 6], 0.01), { basis: "bspline" });
  ffd.moveControlPoint(ffd.index(3, 3, 3), 0.1, 0.2, -0.1);
  const binding = ffd.bind(positions);
  const out = new Float32Array(positions.length);
  ffd.deform(binding, out);
  const frame = best(() => ffd.deform(binding, out));
  const direct = best(() => ffd.deformDirect(binding, out));
  const javascript = new FreeFormDeformation(ffd.lattice, { basis: "bspline", simd: false });
  javascript.setControlPoints(ffd.controlPoints);
  javascript.deform(binding, out);
  const frameJs = ffd.kernel === "wasm-simd" ? best(() => javascript.deform(binding, out)) : null;
  const rate = (ms) => `${(((count / ms) * 1e3) / 1e6).toFixed(1)} M/s`;
  rows["100k points, 7x7x7 B-spline"] = {
    "frame after binding": rate(frame),
    "frame, direct sum": rate(direct),
    "frame, JS loop": frameJs === null ? "—" : rate(frameJs),
    "frame ms": frame.toFixed(1),
    path: `${ffd.evaluation} (${ffd.kernel})`,
  };
}
console.table(rows);
console.log(`cores: ${availableParallelism()}`);
