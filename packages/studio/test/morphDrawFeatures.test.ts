import { buildSceneMorph, type MorphScene, parseSceneOfKind } from "@animlab/core";
import fc from "fast-check";
import { describe, expect, it } from "vitest";
import {
  effectiveFeatureCount,
  featureSplineProblem,
  withFeaturesCleared,
  withFeatureToggled,
} from "../src/morph/featureMarks.js";
import { featureMarksModel, shownMorphScene } from "../src/morph/featureMarksModel.js";
import { morphSceneModel, SceneMorphCache } from "../src/morph/morphSceneModel.js";

// Feature points from the studio (featureMarks.ts) and the feature-spline method's check (core's
// featureSplineProblem, which the lab re-exports, and featureMarksModel): what the lab accepts
// while points are marked one at a time, and what it draws meanwhile.

type Point = [number, number];
const hexagon: Point[] = Array.from({ length: 6 }, (_, i) => [
  10 * Math.cos((Math.PI * i) / 3),
  10 * Math.sin((Math.PI * i) / 3),
]);
const moved = hexagon.map(([x, y]): Point => [x + 40, 2 * y]);

function scene(features: [number[] | undefined, number[] | undefined], extra: Record<string, unknown> = {}) {
  return parseSceneOfKind(
    {
      version: 2,
      kind: "morph",
      keyframes: [
        { time: 0, shape: { points: hexagon, ...(features[0] ? { features: features[0] } : {}) } },
        { time: 1, shape: { points: moved, ...(features[1] ? { features: features[1] } : {}) } },
      ],
      morph: { method: "feature-spline" },
      ...extra,
    },
    "morph",
  );
}

describe("marking feature points", () => {
  it("a click marks a point, a second click unmarks it; the indices stay sorted and unique", () => {
    let s: MorphScene = scene([undefined, undefined]);
    for (const index of [4, 1, 3]) s = withFeatureToggled(s, 0, index);
    expect(s.keyframes[0]!.shape.features).toEqual([1, 3, 4]);
    expect(s.keyframes[1]!.shape.features).toBeUndefined();
    s = withFeatureToggled(s, 0, 3);
    expect(s.keyframes[0]!.shape.features).toEqual([1, 4]);
    s = withFeatureToggled(withFeatureToggled(s, 0, 1), 0, 4);
    expect("features" in s.keyframes[0]!.shape).toBe(false);
    expect(() => parseSceneOfKind(s, "morph")).not.toThrow();
  });

  it("toggling any sequence twice over gives back the keyframe (property)", () => {
    fc.assert(
      fc.property(fc.array(fc.integer({ min: 0, max: 5 }), { maxLength: 12 }), (clicks) => {
        const base = scene([[0, 2, 4], undefined]);
        let s: MorphScene = base;
        for (const i of [...clicks, ...clicks]) s = withFeatureToggled(s, 0, i);
        expect(s.keyframes[0]!.shape.features).toEqual([0, 2, 4]);
        const once = clicks.reduce((acc: MorphScene, i) => withFeatureToggled(acc, 0, i), base);
        const marked = once.keyframes[0]!.shape.features ?? [];
        expect(marked).toEqual([...new Set(marked)].sort((a, b) => a - b));
      }),
    );
  });

  it("clearing removes one keyframe's marks only", () => {
    const s = withFeaturesCleared(
      scene([
        [0, 2, 4],
        [1, 3, 5],
      ]),
      1,
    );
    expect(s.keyframes[0]!.shape.features).toEqual([0, 2, 4]);
    expect("features" in s.keyframes[1]!.shape).toBe(false);
  });
});

describe("featureSplineProblem: what stops the feature-spline method", () => {
  it("none marked, too few, unequal counts, or nothing wrong", () => {
    expect(featureSplineProblem(scene([undefined, undefined]))).toEqual({ kind: "none", minimum: 3 });
    expect(featureSplineProblem(scene([[0, 2, 4], [1]]))).toEqual({ kind: "few", keys: [1], minimum: 3 });
    expect(
      featureSplineProblem(
        scene([
          [0, 2, 4],
          [0, 1, 3, 5],
        ]),
      ),
    ).toEqual({
      kind: "mismatch",
      counts: [3, 4],
      minimum: 3,
    });
    expect(
      featureSplineProblem(
        scene([
          [0, 2, 4],
          [1, 3, 5],
        ]),
      ),
    ).toBeNull();
    // Other methods do not use them.
    expect(featureSplineProblem(scene([undefined, undefined], { morph: { method: "vector" } }))).toBeNull();
  });

  it("open outlines resampled automatically count both ends, as core's resampling keeps them", () => {
    const open = scene([[2], [2, 5]], {
      closed: false,
      morph: { method: "feature-spline", correspondence: { mode: "auto" } },
    });
    expect(effectiveFeatureCount(open, 0)).toBe(3);
    expect(effectiveFeatureCount(open, 1)).toBe(3);
    expect(featureSplineProblem(open)).toBeNull();
    expect(() => buildSceneMorph(open)).not.toThrow();
  });

  it("whenever it finds nothing wrong, core builds the morph from exactly the marked points (property)", () => {
    fc.assert(
      fc.property(fc.subarray([0, 1, 2, 3, 4, 5]), fc.subarray([0, 1, 2, 3, 4, 5]), (a, b) => {
        const s = scene([a, b]);
        const problem = featureSplineProblem(s);
        expect(problem === null).toBe(a.length === b.length && a.length >= 3);
        if (problem === null) expect(buildSceneMorph(s).pointCount).toBe(a.length);
      }),
    );
  });
});

describe("featureMarksModel: the lab's scene model", () => {
  const model = () => featureMarksModel(morphSceneModel(new SceneMorphCache()));

  it("accepts a feature-spline scene halfway marked (core would refuse it), and draws its keyframes only", () => {
    const half = scene([[0, 2, 4], [1]]);
    // Core's build refuses too few feature points, naming the keyframe's field...
    expect(() => buildSceneMorph(half)).toThrow(
      /^keyframes\[1\]\.shape\.features must be at least 3 feature points/,
    );
    // ...the lab keeps the scene as it is, to be marked further.
    const accepted = model().parse(half);
    expect(accepted.morph.method).toBe("feature-spline");
    expect(accepted.keyframes[1]!.shape.features).toEqual([1]);
    const shown = shownMorphScene(accepted);
    expect(shown).toBe(shownMorphScene(accepted));
    expect(shown.morph.method).toBe("linear");
    expect(shown.morph.steps).toBe(1);
    expect(shown.keyframes).toBe(accepted.keyframes);
  });

  it("a complete scene is morphed by the feature-spline method itself", () => {
    const complete = model().parse(
      scene([
        [0, 2, 4],
        [1, 3, 5],
      ]),
    );
    expect(shownMorphScene(complete)).toBe(complete);
    const frame = buildSceneMorph(complete).frameAt(0.5);
    // A closed Cardinal spline through the 3 interpolated feature points, grain 12: 36 samples.
    expect(frame.points.length).toBe(2 * 36);
  });

  it("other methods and schema errors go to core unchanged", () => {
    expect(() => model().parse({ ...scene([undefined, undefined]), keyframes: [] })).toThrow(/keyframes/);
    const vector = model().parse(scene([[0], undefined], { morph: { method: "vector" } }));
    expect(shownMorphScene(vector)).toBe(vector);
  });
});
