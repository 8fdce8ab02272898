import { describe, expect, it } from "vitest";
import { parseSceneOfKind, samplePathQueries, samplePathScene, samplePathSegment } from "../src/index.js";

const points = [
  [0, 0],
  [1, 2],
  [3, 3],
  [4, 0],
  [6, -1],
  [7, 2],
];

describe("samplePathSegment", () => {
  for (const path of [
    { points, endpoints: "duplicate" },
    { points, endpoints: "reflect" },
    { points, closed: true },
    { points, curve: { type: "catmull-rom", alpha: 0.5 } },
    { points: points.map(([x, y], i) => [x!, y!, i]), dimension: 3, endpoints: "reflect" },
  ]) {
    it(`is samplePathScene's segment, every segment (${JSON.stringify({ ...path, points: path.points.length })})`, () => {
      const scene = parseSceneOfKind({ version: 1, kind: "path", path }, "path");
      const whole = samplePathScene(scene);
      for (let segment = 0; segment < whole.segmentCount; segment++) {
        expect(samplePathSegment(scene, segment)).toEqual(whole.segments[segment]);
      }
    });
  }

  it("two points: the one segment's phantom points on both sides", () => {
    const scene = parseSceneOfKind(
      {
        version: 1,
        kind: "path",
        path: {
          points: [
            [0, 0],
            [2, 1],
          ],
          endpoints: "reflect",
        },
      },
      "path",
    );
    const segment = samplePathSegment(scene, 0);
    expect(segment.controlIndices).toEqual([-1, 0, 1, 2]);
    expect(segment.controlPoints).toEqual([
      [-2, -1],
      [0, 0],
      [2, 1],
      [4, 2],
    ]);
  });
});

describe("samplePathScene's lengths", () => {
  it("each segment's arc length, adding up to L; straight segments (τ = 0) are their chords", () => {
    // Cardinal τ = 0: every tangent is zero, so each segment is the straight chord P(i) P(i+1)
    // (traversed with a varying speed): its length is |P(i+1) − P(i)| exactly.
    const straight = parseSceneOfKind(
      { version: 2, kind: "path", path: { points, curve: { type: "cardinal", tension: 0 } } },
      "path",
    );
    const sample = samplePathScene(straight);
    expect(sample.segmentLengths).toHaveLength(points.length - 1);
    for (const [i, length] of sample.segmentLengths.entries()) {
      const [x0, y0] = points[i]!;
      const [x1, y1] = points[i + 1]!;
      expect(Math.abs(length - Math.hypot(x1! - x0!, y1! - y0!))).toBeLessThan(1e-12);
    }
    const sum = sample.segmentLengths.reduce((a, b) => a + b, 0);
    expect(Math.abs(sum - sample.totalLength)).toBeLessThan(1e-12 * sample.totalLength);
    expect(sample.lengthError).toBeLessThan(1e-9 * sample.totalLength);
    // A curved path: the same lengths as the arc-length queries report.
    const curvedScene = parseSceneOfKind({ version: 2, kind: "path", path: { points } }, "path");
    expect(samplePathScene(curvedScene).segmentLengths).toEqual(
      samplePathQueries(curvedScene.path).segmentLengths,
    );
  });
});
