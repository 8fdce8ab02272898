// Morphing: animlab's Morph against flubber 0.4.2 (npm), side by side in one run, on closed
// polygons of 1,000 and 10,000 points whose start points are shifted (so both must find the
// correspondence). Measures building the interpolator and computing 1,000 frames (as arrays),
// and the quality figures of both at t = 0.5. Run: npm run bench.
import { countSelfIntersections, Morph, perimeter, signedArea } from "@animlab/core";
import flubber from "flubber";

const { interpolate } = flubber;

function blob(n, lobes, phase, radius, shift) {
  const points = [];
  for (let i = 0; i < n; i++) {
    const a = (2 * Math.PI * i) / n;
    const r = radius * (1 + 0.25 * Math.cos(lobes * a + phase) + 0.08 * Math.sin((lobes + 2) * a));
    points.push([r * Math.cos(a), r * Math.sin(a)]);
  }
  return [...points.slice(shift), ...points.slice(0, shift)];
}

function time(fn) {
  const start = performance.now();
  const result = fn();
  return { ms: performance.now() - start, result };
}

function quality(points, a, b) {
  const xy = Float64Array.from(points.flat());
  const area = signedArea(xy, true);
  const expected =
    0.5 * signedArea(Float64Array.from(a.flat()), true) + 0.5 * signedArea(Float64Array.from(b.flat()), true);
  return {
    areaRatio: area / expected,
    selfIntersections: countSelfIntersections(xy, true),
    perimeter: perimeter(xy, true),
  };
}

const rows = {};
for (const n of [1000, 10000]) {
  const a = blob(n, 3, 0, 200, 0);
  const b = blob(n, 5, 0.7, 160, Math.floor(n / 3));
  // flubber: interpolate() finds the best rotation of the start point (O(n^2)); frames as arrays.
  const fb = time(() => interpolate(a, b, { string: false, maxSegmentLength: Number.POSITIVE_INFINITY }));
  const fbFrames = time(() => {
    let sink = 0;
    for (let j = 0; j < 1000; j++) sink += fb.result(j / 999).length;
    return sink;
  });
  const fbMid = fb.result(0.5);
  rows[`flubber ${n}`] = { build: fb.ms, frames: fbFrames.ms, ...quality(fbMid, a, b) };
  for (const method of ["linear", "intrinsic"]) {
    const built = time(
      () =>
        new Morph(
          [
            { time: 0, points: a },
            { time: 1, points: b },
          ],
          { closed: true, method, correspondence: { mode: "auto", samples: n } },
        ),
    );
    const frames = time(() => {
      let sink = 0;
      for (let j = 0; j < 1000; j++) sink += built.result.frameAt(j / 999).points.length;
      return sink;
    });
    // The same frames written into one reused array (a playback loop: no allocation per frame).
    const out = new Float64Array(2 * n);
    const reused = time(() => {
      let sink = 0;
      for (let j = 0; j < 1000; j++) sink += built.result.frameAt(j / 999, out).points.length;
      return sink;
    });
    const mid = built.result.frameAt(0.5).points;
    const nested = [];
    for (let i = 0; i < mid.length; i += 2) nested.push([mid[i], mid[i + 1]]);
    rows[`animlab ${method} ${n}`] = {
      build: built.ms,
      frames: frames.ms,
      reused: reused.ms,
      ...quality(nested, a, b),
    };
  }
}
console.table(
  Object.fromEntries(
    Object.entries(rows).map(([name, r]) => [
      name,
      {
        "build (ms)": r.build.toFixed(1),
        "1000 frames (ms)": r.frames.toFixed(1),
        "1000 frames, reused array (ms)": r.reused === undefined ? "" : r.reused.toFixed(1),
        "area / interpolated area at t=0.5": r.areaRatio.toFixed(4),
        "self-intersections": r.selfIntersections,
      },
    ]),
  ),
);
for (const n of [1000, 10000]) {
  const f = rows[`flubber ${n}`];
  const l = rows[`animlab linear ${n}`];
  console.log(
    `n=${n}: build ratio flubber/animlab ${(f.build / l.build).toFixed(1)}, frames ratio ${(f.frames / l.frames).toFixed(1)}, total ratio ${((f.build + f.frames) / (l.build + l.frames)).toFixed(1)}`,
  );
}
