// Arc length against path size: building animlab's exact table (ArcLengthParameterization)
// against three.js's arc-length table (CatmullRomCurve3 updateArcLengths, 200 divisions, the
// default, and 20 divisions per segment), and position queries at arc length (animlab
// pointAtLength "table" against three.js getPointAt), for 10, 100, 1,000 and 10,000 control
// points, side by side in one process on the same curve. Run: npm run bench, or
// node bench/arclength-build.bench.mjs (after npm run build -w @animlab/core).
//
// The paths: the ten-point uneven 3D curve of bench/testCurve.mjs, and for more points a
// deterministic pseudo-random walk with uneven steps (0.05 to 3 units, turning by up to ~100
// degrees), the same Catmull-Rom curve for both (three.js 'catmullrom' 0.5 with its reflected
// ends, animlab cardinalSpline tau = 0.5, endpoints "reflect").
//
// animlab builds its per-segment tables lazily (on the first query or arcLengthAt in a
// segment), so two build figures are given: the constructor (lengths, exact to the tolerance),
// and the constructor plus every segment's table ("full": one query per segment forces it).
// ARC_BEFORE=/path/to/an/older/core/dist/index.js adds that build's constructor, full build and
// query in the same run (and ARC_CORE=/path/to/index.js measures another build as "animlab").
import * as installed from "@animlab/core";
import { CatmullRomCurve3, Vector3 } from "three";
import { Bench } from "tinybench";
import { UNEVEN_POINTS_3D } from "./testCurve.mjs";

const core = process.env.ARC_CORE ? await import(process.env.ARC_CORE) : installed;
const before = process.env.ARC_BEFORE ? await import(process.env.ARC_BEFORE) : undefined;
const sizes = (process.env.ARC_SIZES ?? "10,100,1000,10000").split(",").map(Number);

/** A deterministic uneven 3D walk of n points (LCG, so every run and engine gets the same). */
export function unevenPath(n) {
  if (n === 10) return UNEVEN_POINTS_3D;
  let seed = 20261213;
  const random = () => {
    seed = (seed * 1103515245 + 12345) % 2147483648;
    return seed / 2147483648;
  };
  const points = [[0, 0, 0]];
  let dx = 1;
  let dy = 0;
  let dz = 0;
  for (let i = 1; i < n; i++) {
    // Turn the heading by a random amount, then step by an uneven length.
    dx += (random() - 0.5) * 1.8;
    dy += (random() - 0.5) * 1.8;
    dz += (random() - 0.5) * 0.9;
    const norm = Math.hypot(dx, dy, dz) || 1;
    dx /= norm;
    dy /= norm;
    dz /= norm;
    const step = 0.05 + 2.95 * random() ** 2;
    const [x, y, z] = points[i - 1];
    points.push([x + step * dx, y + step * dy, z + step * dz]);
  }
  return points;
}

function threeCurve(points, divisions) {
  const c = new CatmullRomCurve3(
    points.map(([x, y, z]) => new Vector3(x, y, z)),
    false,
    "catmullrom",
    0.5,
  );
  c.arcLengthDivisions = divisions;
  c.updateArcLengths();
  return c;
}

// Timed by this process's CPU time (process.cpuUsage), not the wall clock: the machine is shared
// (load 6 to 13 on 2 cores while this was written), and wall time then mostly measures the wait
// for a core. Each sample runs a task `reps` times (>= ~1 ms of CPU, the clock's resolution is
// 1 µs); a figure is the fastest sample / reps (on a loaded machine interference only adds
// time, so the fastest sample is the least disturbed one). Each size is measured in ROUNDS rounds; a task's
// figure is its best round's, and each ratio is taken within a round, its range over the
// rounds shown.
const cpuNow = () => {
  const { user, system } = process.cpuUsage();
  return (user + system) / 1000;
};
const reps = new Map();
const fastest = (task) => (task.result.latency.min * 1e3) / reps.get(task.name);
/** Adds a task that runs `fn` `count` times per sample. */
const add = (bench, name, count, fn) => {
  reps.set(name, count);
  bench.add(name, () => {
    for (let i = 0; i < count; i++) fn();
  });
};
const ROUNDS = Number(process.env.ARC_ROUNDS ?? 3);
const rows = [];
let sink = 0;
for (const n of sizes) {
  const points = unevenPath(n);
  const curve = core.cardinalSpline(points, { tension: 0.5, endpoints: "reflect" });
  const segments = curve.segmentCount;
  const three200 = threeCurve(points, 200);
  const threeDense = threeCurve(points, 20 * segments);
  const arc = new core.ArcLengthParameterization(curve);
  const L = arc.totalLength;
  const out = new Float64Array(3);
  const target = new Vector3();
  let k = 0;
  // Touch every segment's table before timing queries (the lazy build is timed separately).
  const fullOf = (lib) => () => {
    const a = new lib.ArcLengthParameterization(curve);
    for (let i = 0; i < segments; i++) {
      a.pointAtLength(a.cumulativeLengths[i] + 0.5 * a.segmentLengths[i], out, "table");
    }
    return a.totalLength;
  };
  const full = fullOf(core);
  const fullBefore = before ? fullOf(before) : undefined;
  full();
  const arcBefore = before ? new before.ArcLengthParameterization(curve) : undefined;
  if (arcBefore) for (let i = 0; i < segments; i++) arcBefore.arcLengthAt(i, 0.5);
  for (let i = 0; i < segments; i++) arc.arcLengthAt(i, 0.5);
  const slow = n >= 1000;
  const makeBench = () => {
    const bench = new Bench({
      now: cpuNow,
      time: slow ? 300 : 150,
      warmupTime: 50,
      iterations: 5,
      warmupIterations: 2,
    });
    // Builds per sample: about 1 ms of work or more.
    const buildReps = Math.max(1, Math.round(100 / segments));
    add(bench, "three.js build (200)", 40, () => {
      three200.updateArcLengths();
      sink += three200.getLength();
    });
    add(bench, "three.js build (20/segment)", buildReps, () => {
      threeDense.updateArcLengths();
      sink += threeDense.getLength();
    });
    add(bench, "animlab build (constructor)", buildReps, () => {
      sink += new core.ArcLengthParameterization(curve).totalLength;
    });
    add(bench, "animlab build (full tables)", buildReps, () => {
      sink += full();
    });
    if (before) {
      add(bench, "animlab before (constructor)", buildReps, () => {
        sink += new before.ArcLengthParameterization(curve).totalLength;
      });
      add(bench, "animlab before (full tables)", buildReps, () => {
        sink += fullBefore();
      });
    }
    const q = 997;
    add(bench, "three.js getPointAt (200)", 4000, () => {
      three200.getPointAt((k++ % q) / q, target);
      sink += target.x;
    });
    add(bench, "three.js getPointAt (20/segment)", 4000, () => {
      threeDense.getPointAt((k++ % q) / q, target);
      sink += target.x;
    });
    add(bench, "animlab pointAtLength (table)", 4000, () => {
      arc.pointAtLength(((k++ % q) / q) * L, out, "table");
      sink += out[0];
    });
    if (arcBefore) {
      add(bench, "animlab before pointAtLength (table)", 4000, () => {
        arcBefore.pointAtLength(((k++ % q) / q) * L, out, "table");
        sink += out[0];
      });
    }
    return bench;
  };
  const perRound = [];
  for (let r = 0; r < ROUNDS; r++) {
    // A fresh Bench each round (a Bench keeps its tasks' results).
    const bench = makeBench();
    await bench.run();
    perRound.push(Object.fromEntries(bench.tasks.map((task) => [task.name, fastest(task)])));
    if (process.env.ARC_DEBUG) console.log(perRound.at(-1));
  }
  const t = Object.fromEntries(
    Object.keys(perRound[0]).map((name) => [name, Math.min(...perRound.map((round) => round[name]))]),
  );
  /** a / b in each round: "min–max" over the rounds. */
  const ratio = (a, b) => {
    const values = perRound.map((round) => round[a] / round[b]);
    const lo = Math.min(...values);
    const hi = Math.max(...values);
    return lo.toFixed(2) === hi.toFixed(2) ? lo.toFixed(2) : `${lo.toFixed(2)}–${hi.toFixed(2)}`;
  };
  rows.push({
    n,
    "three 200 build µs": t["three.js build (200)"].toFixed(1),
    "three 20/seg build µs": t["three.js build (20/segment)"].toFixed(1),
    "animlab build µs": t["animlab build (constructor)"].toFixed(1),
    "animlab full µs": t["animlab build (full tables)"].toFixed(1),
    ...(before
      ? {
          "before µs": t["animlab before (constructor)"].toFixed(1),
          "before full µs": t["animlab before (full tables)"].toFixed(1),
        }
      : {}),
    "build / three 200": ratio("animlab build (constructor)", "three.js build (200)"),
    "full / three 200": ratio("animlab build (full tables)", "three.js build (200)"),
    "full / three 20/seg": ratio("animlab build (full tables)", "three.js build (20/segment)"),
    ...(before
      ? {
          "before / three 200": ratio("animlab before (constructor)", "three.js build (200)"),
          "full / before full": ratio("animlab build (full tables)", "animlab before (full tables)"),
        }
      : {}),
    "three getPointAt(200) ns": (t["three.js getPointAt (200)"] * 1e3).toFixed(0),
    "three getPointAt(20/seg) ns": (t["three.js getPointAt (20/segment)"] * 1e3).toFixed(0),
    "animlab query ns": (t["animlab pointAtLength (table)"] * 1e3).toFixed(0),
    "query / three 200": ratio("animlab pointAtLength (table)", "three.js getPointAt (200)"),
    "query / three 20/seg": ratio("animlab pointAtLength (table)", "three.js getPointAt (20/segment)"),
    ...(before
      ? {
          "before query ns": (t["animlab before pointAtLength (table)"] * 1e3).toFixed(0),
          "query / before query": ratio(
            "animlab pointAtLength (table)",
            "animlab before pointAtLength (table)",
          ),
        }
      : {}),
    intervals: arc.tableSize,
  });
}
const { loadavg } = await import("node:os");
console.log(
  `load average at the end: ${loadavg()
    .map((x) => x.toFixed(1))
    .join(", ")}`,
);
if (process.env.ARC_JSON) console.log(JSON.stringify(rows));
else console.table(rows);
if (sink === 42) console.log("");
