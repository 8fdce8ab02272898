// Arc length: animlab's ArcLengthParameterization against three.js's arc-length table
// (Curve.getPointAt / getSpacedPoints, arcLengthDivisions 200 (default) and 5000), side by side
// in one process on the same curve. Run: npm run bench.
//
// The curve is the same for both: three.js CatmullRomCurve3 ('catmullrom', tension 0.5, its
// reflected end points) and animlab's cardinalSpline (tau = 0.5, endpoints: "reflect"); the
// positions agree to ~3e-15 (bench/curves.bench.mjs). Ground truth for lengths is animlab's
// adaptive Gauss-Legendre A(u), checked against closed forms and an independent Simpson rule in
// packages/core/test/arcLength.test.ts.
import { ArcLengthParameterization, cardinalSpline } from "@animlab/core";
import { CatmullRomCurve3, Vector3 } from "three";
import { Bench } from "tinybench";
import { UNEVEN_POINTS_3D } from "./testCurve.mjs";

const points = UNEVEN_POINTS_3D;
const curve = cardinalSpline(points, { tension: 0.5, endpoints: "reflect" });
const segments = curve.segmentCount;
const truth = new ArcLengthParameterization(curve, { tolerance: 1e-13 });
const L = truth.totalLength;
const location = { segment: 0, u: 0 };
/** Exact arc length at three.js's global parameter t in [0, 1]. */
const exactAt = (t) => {
  curve.locate(t * segments, location);
  return truth.arcLengthAt(location.segment, location.u);
};

function threeCurve(divisions) {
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

/** Worst |A(u(s)) - s| / L over 10^4 s, and worst spacing deviation of 1000 equal-length samples. */
function accuracy(parameterAt) {
  let worstInverse = 0;
  for (let j = 0; j <= 10_000; j++) {
    const s = (j / 10_000) * L;
    worstInverse = Math.max(worstInverse, Math.abs(parameterAt(s) - s) / L);
  }
  let previous = 0;
  let worstSpacing = 0;
  const step = L / 1000;
  for (let i = 1; i <= 1000; i++) {
    const s = parameterAt((i / 1000) * L);
    worstSpacing = Math.max(worstSpacing, Math.abs(s - previous - step) / step);
    previous = s;
  }
  return { worstInverse, worstSpacing };
}

const rows = [];
for (const divisions of [200, 5000]) {
  const c = threeCurve(divisions);
  const lengthError = (c.getLength() - L) / L;
  const { worstInverse, worstSpacing } = accuracy((s) => exactAt(c.getUtoTmapping(s / L)));
  rows.push({
    name: `three.js getPointAt (${divisions} divisions)`,
    lengthError,
    worstInverse,
    worstSpacing,
    curve: c,
  });
}
const arc = new ArcLengthParameterization(curve);
{
  const table = accuracy((s) => {
    arc.parameterAtLength(s, location, "table");
    return truth.arcLengthAt(location.segment, location.u);
  });
  rows.push({ name: "animlab pointAtLength (table)", lengthError: (arc.totalLength - L) / L, ...table });
  const newton = accuracy((s) => {
    arc.parameterAtLength(s, location, "newton");
    return truth.arcLengthAt(location.segment, location.u);
  });
  rows.push({ name: "animlab pointAtLength (newton)", lengthError: (arc.totalLength - L) / L, ...newton });
}

// Speed: position queries at arc length, and table builds.
let sink = 0;
let k = 0;
const target = new Vector3();
const out = new Float64Array(3);
const [three200, three5000] = [rows[0].curve, rows[1].curve];
const bench = new Bench({ time: 500, warmupTime: 150 });
bench
  .add("three.js getPointAt (200)", () => {
    three200.getPointAt((k++ % 997) / 997, target);
    sink += target.x;
  })
  .add("three.js getPointAt (5000)", () => {
    three5000.getPointAt((k++ % 997) / 997, target);
    sink += target.x;
  })
  .add("animlab pointAtLength (table)", () => {
    arc.pointAtLength(((k++ % 997) / 997) * L, out, "table");
    sink += out[0];
  })
  .add("animlab pointAtLength (newton)", () => {
    arc.pointAtLength(((k++ % 997) / 997) * L, out, "newton");
    sink += out[0];
  })
  .add("three.js build table (200)", () => {
    three200.updateArcLengths();
    sink += three200.getLength();
  })
  .add("three.js build table (5000)", () => {
    three5000.updateArcLengths();
    sink += three5000.getLength();
  })
  .add("animlab build ArcLengthParameterization", () => {
    sink += new ArcLengthParameterization(curve).totalLength;
  })
  .add("animlab build, every segment's table too", () => {
    sink += new ArcLengthParameterization(curve).tableSize; // tableSize builds the lazy tables
  })
  .add("animlab update after moving one point", () => {
    const moved = cardinalSpline(
      points.map((p, i) => (i === 4 ? [p[0] + ((k++ % 2) - 0.5) * 0.1, p[1], p[2]] : p)),
      { tension: 0.5, endpoints: "reflect" },
    );
    sink += arc.update(moved);
  });
await bench.run();
arc.update(curve);

const ns = (name) => bench.tasks.find((t) => t.name === name).result.latency.mean * 1e6;
console.table(
  Object.fromEntries(
    rows.map((r) => [
      r.name,
      {
        "length error / L": r.lengthError.toExponential(1),
        "worst |A(u(s)) - s| / L": r.worstInverse.toExponential(1),
        "worst spacing deviation": `${(r.worstSpacing * 100).toPrecision(3)}%`,
      },
    ]),
  ),
);
console.table(
  Object.fromEntries(bench.tasks.map((t) => [t.name, `${(t.result.latency.mean * 1e6).toFixed(0)} ns`])),
);
console.log(
  `table size: ${arc.tableSize} intervals (${arc.tableSize * 22 * 8} bytes); three.js: 201 / 5001 lengths`,
);
console.log(
  `error ratio three.js(200) / animlab(table): ${(rows[0].worstInverse / rows[2].worstInverse).toExponential(2)}`,
);
console.log(
  `spacing ratio three.js(200) / animlab(table): ${(rows[0].worstSpacing / rows[2].worstSpacing).toExponential(2)}`,
);
console.log(
  `query time ratio three.js getPointAt(200) / animlab table: ${(ns("three.js getPointAt (200)") / ns("animlab pointAtLength (table)")).toFixed(2)}`,
);
console.log(
  `query time ratio three.js getPointAt(5000) / animlab table: ${(ns("three.js getPointAt (5000)") / ns("animlab pointAtLength (table)")).toFixed(2)}`,
);
if (sink === 42) console.log("");
