import { type PathScene, parseSceneOfKind } from "@animlab/core";
import { describe, expect, it } from "vitest";
import { explainMatrix, geometryRows, segmentOf } from "../src/explain/explainModel.js";

const scene = (changes: { closed?: boolean; endpoints?: "duplicate" | "reflect" } = {}): PathScene =>
  parseSceneOfKind(
    {
      version: 1,
      kind: "path",
      path: {
        points: [
          [0, 0],
          [10, 10],
          [20, 0],
          [30, 10],
        ],
        ...changes,
      },
    },
    "path",
  );

describe("Explain panel model", () => {
  it("marks the duplicated phantom points of an open path", () => {
    const s = scene();
    const first = geometryRows(s, segmentOf(s, 0)!);
    expect(first.map((r) => r.source)).toEqual(["P(−1) = P0 (duplicated)", "P0", "P1", "P2"]);
    expect(first[0]).toMatchObject({ phantom: true, point: [0, 0] });
    const last = geometryRows(s, segmentOf(s, 2)!);
    expect(last.map((r) => r.source)).toEqual(["P1", "P2", "P3", "P(4) = P3 (duplicated)"]);
    expect(last[3]!.point).toEqual([30, 10]);
  });

  it("marks reflected phantom points with their value", () => {
    const s = scene({ endpoints: "reflect" });
    const first = geometryRows(s, segmentOf(s, 0)!);
    expect(first[0]).toMatchObject({ source: "P(−1) = 2·P0 − P1 (reflected)", point: [-10, -10] });
  });

  it("marks wrapped indices of a closed path", () => {
    const s = scene({ closed: true });
    const rows = geometryRows(s, segmentOf(s, 3)!);
    expect(rows.map((r) => r.source)).toEqual([
      "P2",
      "P3",
      "P(4) = P0 (wrapped: closed path)",
      "P(5) = P1 (wrapped: closed path)",
    ]);
    expect(rows.some((r) => r.phantom)).toBe(false);
  });

  it("names the Cardinal matrix that applies, if any", () => {
    expect(explainMatrix({ type: "cardinal", tension: 0.3 }).tau).toBe(0.3);
    expect(explainMatrix({ type: "catmull-rom", alpha: 0 }).tau).toBe(0.5);
    expect(explainMatrix({ type: "catmull-rom", alpha: 1 }).tau).toBeUndefined();
    expect(explainMatrix({ type: "kochanek-bartels", tension: 0.4, continuity: 0, bias: 0 }).tau).toBeCloseTo(
      0.3,
      12,
    );
    expect(
      explainMatrix({ type: "kochanek-bartels", tension: 0, continuity: 0, bias: 0.2 }).tau,
    ).toBeUndefined();
  });
});
