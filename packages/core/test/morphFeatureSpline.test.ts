import fc from "fast-check";
import { describe, expect, it } from "vitest";
import {
  AnimlabInputError,
  buildSceneMorph,
  effectiveFeatureCount,
  featureSplineProblem,
  type MorphScene,
  parseScene,
  sampleMorphScene,
} from "../src/index.js";

// The feature-spline method's rule on a scene (build/morphFeatureSpline.ts): the same number of
// feature points on every keyframe, at least 3 on closed outlines and 2 on open ones; a scene
// that breaks it is refused by the build with the keyframe's shape.features named, never morphed
// point by point in silence.

type Point = [number, number];
const hexagon: Point[] = Array.from({ length: 6 }, (_, i) => [
  10 * Math.cos((Math.PI * i) / 3),
  10 * Math.sin((Math.PI * i) / 3),
]);
const moved = hexagon.map(([x, y]): Point => [x + 40, 2 * y]);

function scene(
  features: readonly (number[] | undefined)[],
  extra: { closed?: boolean; morph?: Record<string, unknown> } = {},
): MorphScene {
  return parseScene({
    version: 2,
    kind: "morph",
    closed: extra.closed ?? true,
    keyframes: features.map((f, k) => ({
      time: k,
      shape: { points: k % 2 === 0 ? hexagon : moved, ...(f ? { features: f } : {}) },
    })),
    morph: { method: "feature-spline", ...extra.morph },
  }) as MorphScene;
}

function refusal(s: MorphScene): AnimlabInputError {
  try {
    buildSceneMorph(s);
  } catch (error) {
    if (error instanceof AnimlabInputError) return error;
    throw error;
  }
  throw new Error("buildSceneMorph accepted the scene");
}

describe("featureSplineProblem", () => {
  it("none marked, too few, unequal counts, or nothing wrong; other methods have no rule", () => {
    expect(featureSplineProblem(scene([undefined, undefined]))).toEqual({ kind: "none", minimum: 3 });
    expect(featureSplineProblem(scene([[0, 2, 4], [1]]))).toEqual({ kind: "few", keys: [1], minimum: 3 });
    expect(featureSplineProblem(scene([[0], [0, 1, 2], []]))).toEqual({
      kind: "few",
      keys: [0, 2],
      minimum: 3,
    });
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
    expect(
      featureSplineProblem(
        scene([
          [4, 0, 4, 2],
          [1, 3, 5],
        ]),
      ),
    ).toBeNull(); // duplicates count once
    expect(featureSplineProblem(scene([[0], [1]], { closed: false }))).toEqual({
      kind: "few",
      keys: [0, 1],
      minimum: 2,
    });
    for (const method of ["linear", "vector", "intrinsic"])
      expect(featureSplineProblem(scene([undefined, undefined], { morph: { method } }))).toBeNull();
  });

  it("counts both ends of an open outline resampled automatically, as resampleOutline keeps them", () => {
    const open = scene([[2], [2, 5]], { closed: false, morph: { correspondence: { mode: "auto" } } });
    expect([effectiveFeatureCount(open, 0), effectiveFeatureCount(open, 1)]).toEqual([3, 3]);
    expect(featureSplineProblem(open)).toBeNull();
    expect(buildSceneMorph(open).pointCount).toBe(3);
    // No point marked: the ends alone are not features the student chose.
    expect(
      featureSplineProblem(
        scene([undefined, undefined], { closed: false, morph: { correspondence: { mode: "auto" } } }),
      ),
    ).toEqual({ kind: "none", minimum: 2 });
  });
});

describe("buildSceneMorph refuses what the rule refuses, naming the field", () => {
  it("no feature point marked: keyframes[0].shape.features, what to do, and the path", () => {
    const error = refusal(scene([undefined, undefined]));
    expect(error.field).toBe("keyframes[0].shape.features");
    expect(error.path).toEqual(["keyframes", 0, "shape", "features"]);
    expect(error.value).toEqual([]);
    expect(error.message).toBe(
      'keyframes[0].shape.features must be at least 3 feature points on every keyframe (a closed outline; morph.method "feature-spline" interpolates only the feature points: mark them, or choose another method); got an array of length 0',
    );
    // sample (the CLI's `animlab sample`) goes through the same build.
    expect(() => sampleMorphScene(scene([undefined, undefined]))).toThrow(error.message);
  });

  it("too few on keyframe 1, and unequal counts named at the first keyframe that differs", () => {
    const few = refusal(scene([[0, 2, 4], [1]]));
    expect(few.field).toBe("keyframes[1].shape.features");
    expect(few.value).toEqual([1]);
    const open = refusal(scene([[0, 3], [5]], { closed: false }));
    expect(open.message).toMatch(
      /^keyframes\[1\]\.shape\.features must be at least 2 feature points on every keyframe \(an open outline;/,
    );
    const mismatch = refusal(
      scene([
        [0, 2, 4],
        [1, 3, 5],
        [0, 1, 2, 3],
      ]),
    );
    expect(mismatch.field).toBe("keyframes[2].shape.features");
    expect(mismatch.allowed).toMatch(/^3 feature points like keyframes\[0\]\.shape\.features/);
  });

  it("builds exactly when the rule finds nothing wrong, from exactly the marked points (property)", () => {
    fc.assert(
      fc.property(
        fc.subarray([0, 1, 2, 3, 4, 5]),
        fc.subarray([0, 1, 2, 3, 4, 5]),
        fc.boolean(),
        (a, b, closed) => {
          const s = scene([a, b], { closed });
          const problem = featureSplineProblem(s);
          const minimum = closed ? 3 : 2;
          expect(problem === null).toBe(a.length === b.length && a.length >= minimum);
          if (problem === null) expect(buildSceneMorph(s).pointCount).toBe(a.length);
          else expect(() => buildSceneMorph(s)).toThrow(AnimlabInputError);
        },
      ),
    );
  });
});
