// Curves: animlab's Cardinal / Catmull-Rom against three.js CatmullRomCurve3, side by side in
// one process on the same control points. Run: npm run bench (builds core first).
// Reports time per position query, per tangent query, to build, and to sample; and the
// accuracy of three.js's finite-difference tangents against the analytic ones.
import { cardinalSpline, catmullRomSpline, sampleCurve } from "@animlab/core";
import { CatmullRomCurve3, Vector3 } from "three";
import { Bench } from "tinybench";
import { UNEVEN_POINTS_3D } from "./testCurve.mjs";

const points = UNEVEN_POINTS_3D;
const vectors = points.map(([x, y, z]) => new Vector3(x, y, z));
const threeUniform = new CatmullRomCurve3(vectors, false, "catmullrom", 0.5);
const threeCentripetal = new CatmullRomCurve3(vectors, false, "centripetal");
// three.js uses reflected phantom end points; use the same for a like-for-like comparison.
const ours = cardinalSpline(points, { tension: 0.5, endpoints: "reflect" });
const oursCentripetal = catmullRomSpline(points, { alpha: 0.5, endpoints: "reflect" });

// 1. Same curve? Compare positions at 10,000 global parameters.
const segments = points.length - 1;
const target = new Vector3();
const out = new Float64Array(3);
let worstPosition = 0;
for (let j = 0; j <= 10_000; j++) {
  const t = j / 10_000;
  threeUniform.getPoint(t, target);
  ours.pointAtParameter(t * segments, out);
  worstPosition = Math.max(
    worstPosition,
    Math.hypot(target.x - out[0], target.y - out[1], target.z - out[2]),
  );
}

// 2. Tangent accuracy: three.js getTangent is a finite difference; ours is analytic.
const location = { segment: 0, u: 0 };
let worstTangentDegrees = 0;
const d = new Float64Array(3);
for (let j = 1; j < 10_000; j++) {
  const t = j / 10_000;
  threeUniform.getTangent(t, target);
  ours.locate(t * segments, location);
  ours.unitTangentAt(location.segment, location.u, d);
  const cos = Math.min(1, target.x * d[0] + target.y * d[1] + target.z * d[2]);
  worstTangentDegrees = Math.max(worstTangentDegrees, (Math.acos(cos) * 180) / Math.PI);
}

// 3. Speed.
let sink = 0;
let k = 0;
const bench = new Bench({ time: 400, warmupTime: 100 });
bench
  .add("three.js getPoint (catmullrom)", () => {
    threeUniform.getPoint((k++ % 997) / 997, target);
    sink += target.x;
  })
  .add("animlab pointAtParameter (cardinal)", () => {
    ours.pointAtParameter(((k++ % 997) / 997) * segments, out);
    sink += out[0];
  })
  .add("three.js getPoint (centripetal)", () => {
    threeCentripetal.getPoint((k++ % 997) / 997, target);
    sink += target.x;
  })
  .add("animlab pointAtParameter (centripetal)", () => {
    oursCentripetal.pointAtParameter(((k++ % 997) / 997) * segments, out);
    sink += out[0];
  })
  .add("three.js getTangent", () => {
    threeUniform.getTangent((k++ % 997) / 997, target);
    sink += target.x;
  })
  .add("animlab derivativeAt", () => {
    ours.locate(((k++ % 997) / 997) * segments, location);
    ours.derivativeAt(location.segment, location.u, d);
    sink += d[0];
  })
  .add("three.js getPoints(9000)", () => {
    sink += threeUniform.getPoints(9000).length;
  })
  .add("animlab sampleCurve(grain 1000)", () => {
    sink += sampleCurve(ours, 1000).count;
  })
  .add("animlab build cardinalSpline (10 points)", () => {
    sink += cardinalSpline(points, { tension: 0.5 }).segmentCount;
  });
await bench.run();

const nsPerOp = (name) => bench.tasks.find((t) => t.name === name).result.latency.mean * 1e6;
const rows = bench.tasks.map((t) => [t.name, `${(t.result.latency.mean * 1e6).toFixed(1)} ns`]);
console.table(Object.fromEntries(rows));
const ratio = (a, b) => (nsPerOp(a) / nsPerOp(b)).toFixed(2);
console.log(
  `same curve as three.js catmullrom/0.5 (reflected ends): worst position difference ${worstPosition.toExponential(2)}`,
);
console.log(`three.js getTangent worst angle error vs analytic: ${worstTangentDegrees.toFixed(3)} degrees`);
console.log(
  `ratio three.js/animlab, position query (uniform): ${ratio("three.js getPoint (catmullrom)", "animlab pointAtParameter (cardinal)")}`,
);
console.log(
  `ratio three.js/animlab, position query (centripetal): ${ratio("three.js getPoint (centripetal)", "animlab pointAtParameter (centripetal)")}`,
);
console.log(`ratio three.js/animlab, tangent query: ${ratio("three.js getTangent", "animlab derivativeAt")}`);
console.log(
  `ratio three.js/animlab, 9,000 samples: ${ratio("three.js getPoints(9000)", "animlab sampleCurve(grain 1000)")}`,
);
if (sink === 42) console.log("");
