import { describe, expect, it } from "vitest";
import { parseSceneOfKind, samplePathScene, samplePathSegment } from "../src/index.js";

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
