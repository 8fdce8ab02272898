// SVG path morphing: animlab's interpolatePaths against flubber 0.4.2's interpolate (npm), side by
// side in one run, on the same path strings: two closed blobs of 200 and 2,000 vertices (start
// points shifted, so both must find the correspondence), maxSegmentLength 10. Measures building
// the interpolator and writing 100 in-betweens as path data. One run, wall-clock (performance.now):
// a rough comparison, not a timing test. Run: npm run bench.
import { interpolatePaths } from "@animlab/core";
import flubber from "flubber";

function blobPath(n, lobes, phase, radius, shift) {
  const points = [];
  for (let i = 0; i < n; i++) {
    const a = (2 * Math.PI * i) / n;
    const r = radius * (1 + 0.25 * Math.cos(lobes * a + phase));
    points.push([r * Math.cos(a), r * Math.sin(a)]);
  }
  const shifted = [...points.slice(shift), ...points.slice(0, shift)];
  return `M${shifted.map(([x, y]) => `${x.toFixed(3)} ${y.toFixed(3)}`).join(" L")} Z`;
}

function time(fn) {
  const start = performance.now();
  const result = fn();
  return { ms: performance.now() - start, result };
}

const rows = {};
for (const n of [200, 2000]) {
  const a = blobPath(n, 3, 0, 200, 0);
  const b = blobPath(n, 5, 0.7, 160, Math.floor(n / 3));
  for (const [name, make] of [
    ["flubber interpolate", () => flubber.interpolate(a, b, { maxSegmentLength: 10 })],
    ["animlab interpolatePaths", () => interpolatePaths(a, b, { maxSegmentLength: 10 })],
  ]) {
    const built = time(make);
    const frames = time(() => {
      let sink = 0;
      // Strictly inside (0, 1): flubber returns its input string unchanged near the ends.
      for (let j = 1; j <= 100; j++) sink += built.result(j / 101).length;
      return sink;
    });
    rows[`${name} ${n}`] = {
      "build (ms)": built.ms.toFixed(1),
      "100 in-betweens (ms)": frames.ms.toFixed(1),
      "points per in-between": (built.result(0.5).match(/L/g) ?? []).length + 1,
    };
  }
}
console.table(rows);
