import { readdirSync, readFileSync } from "node:fs";
import { join } from "node:path";
import { describe, expect, it } from "vitest";
import { buildSceneMorph } from "../src/build/morphBuild.js";
import { morphSceneDrawing } from "../src/render/morphDrawing.js";
import { type MorphScene, morphSceneSchema } from "../src/scene/schema.js";

/**
 * The example shapes of the keyframe shape-interpolation lab (examples/morph-*.json): they parse,
 * every closed outline is a simple counter-clockwise polygon, index-corresponding keyframes have
 * equal counts, and the two scenes that make a point by construction (the flipped pencil, the
 * arm) really are built that way.
 */

type Point = readonly [number, number];

const examplesDir = join(__dirname, "../../../examples");
const files = readdirSync(examplesDir)
  .filter((f) => f.startsWith("morph-") && f.endsWith(".json"))
  .sort();

function load(file: string): MorphScene {
  return morphSceneSchema.parse(JSON.parse(readFileSync(join(examplesDir, file), "utf8")));
}

/** Twice the signed area of triangle abc: > 0 when a, b, c turn counter-clockwise. */
function orient(a: Point, b: Point, c: Point): number {
  return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
}

/** p lies in the bounding box of segment ab (used when p is collinear with ab). */
function inBox(a: Point, b: Point, p: Point): boolean {
  return (
    Math.min(a[0], b[0]) <= p[0] &&
    p[0] <= Math.max(a[0], b[0]) &&
    Math.min(a[1], b[1]) <= p[1] &&
    p[1] <= Math.max(a[1], b[1])
  );
}

/** Closed segments ab and cd share at least one point (touching and collinear overlap count). */
function segmentsIntersect(a: Point, b: Point, c: Point, d: Point): boolean {
  const o1 = orient(a, b, c);
  const o2 = orient(a, b, d);
  const o3 = orient(c, d, a);
  const o4 = orient(c, d, b);
  if (((o1 > 0 && o2 < 0) || (o1 < 0 && o2 > 0)) && ((o3 > 0 && o4 < 0) || (o3 < 0 && o4 > 0))) return true;
  return (
    (o1 === 0 && inBox(a, b, c)) ||
    (o2 === 0 && inBox(a, b, d)) ||
    (o3 === 0 && inBox(c, d, a)) ||
    (o4 === 0 && inBox(c, d, b))
  );
}

/** Pairs [i, j] of non-adjacent edges (edge i runs from point i to point i + 1) that intersect. */
function edgeCrossings(points: readonly Point[], closed: boolean): [number, number][] {
  const n = points.length;
  const m = closed ? n : n - 1;
  const crossings: [number, number][] = [];
  for (let i = 0; i < m; i++) {
    for (let j = i + 2; j < m; j++) {
      if (closed && i === 0 && j === n - 1) continue; // the closing edge is adjacent to edge 0
      if (segmentsIntersect(points[i]!, points[(i + 1) % n]!, points[j]!, points[(j + 1) % n]!)) {
        crossings.push([i, j]);
      }
    }
  }
  return crossings;
}

/** Vertices where the outline doubles back on itself along a line (adjacent edges overlapping). */
function foldBacks(points: readonly Point[], closed: boolean): number[] {
  const n = points.length;
  const folds: number[] = [];
  for (let i = closed ? 0 : 1; i < (closed ? n : n - 1); i++) {
    const a = points[(i + n - 1) % n]!;
    const b = points[i]!;
    const c = points[(i + 1) % n]!;
    const dot = (a[0] - b[0]) * (c[0] - b[0]) + (a[1] - b[1]) * (c[1] - b[1]);
    if (orient(a, b, c) === 0 && dot > 0) folds.push(i);
  }
  return folds;
}

/** Shoelace formula: the signed area, > 0 for a counter-clockwise outline. */
function signedArea(points: readonly Point[]): number {
  let sum = 0;
  for (let i = 0; i < points.length; i++) {
    const a = points[i]!;
    const b = points[(i + 1) % points.length]!;
    sum += a[0] * b[1] - b[0] * a[1];
  }
  return sum / 2;
}

const distance = (a: Point, b: Point) => Math.hypot(b[0] - a[0], b[1] - a[1]);

describe("the segment test", () => {
  it("tells crossing, touching, collinear and disjoint segments apart", () => {
    expect(segmentsIntersect([0, 0], [2, 2], [0, 2], [2, 0])).toBe(true);
    expect(segmentsIntersect([0, 0], [2, 0], [1, 0], [1, 5])).toBe(true); // touching
    expect(segmentsIntersect([0, 0], [2, 0], [1, 0], [3, 0])).toBe(true); // overlapping
    expect(segmentsIntersect([0, 0], [1, 0], [2, 0], [3, 0])).toBe(false); // collinear apart
    expect(segmentsIntersect([0, 0], [1, 1], [0, 1], [0.4, 0.6])).toBe(false);
  });

  it("finds the crossing of a bow tie and none in a square", () => {
    const bowTie: Point[] = [
      [0, 0],
      [2, 2],
      [2, 0],
      [0, 2],
    ];
    const square: Point[] = [
      [0, 0],
      [2, 0],
      [2, 2],
      [0, 2],
    ];
    expect(edgeCrossings(bowTie, true)).toEqual([[0, 2]]);
    expect(edgeCrossings(square, true)).toEqual([]);
    expect(signedArea(square)).toBe(4);
  });
});

describe("examples/morph-*.json", () => {
  it("has the lab's thirteen example scenes", () => {
    expect(files).toEqual(
      [
        "morph-apple-jar.json",
        "morph-arm.json",
        "morph-car.json",
        "morph-convex-concave.json",
        "morph-elephant.json",
        "morph-hand.json",
        "morph-horse.json",
        "morph-house-star.json",
        "morph-pencil-flipped.json",
        "morph-pencil.json",
        "morph-rectangles.json",
        "morph-stool.json",
        "morph-walk-cycle.json",
      ].sort(),
    );
  });

  describe.each(files)("%s", (file) => {
    const scene = load(file);
    const shapes = scene.keyframes.map((k) => k.shape.points as Point[]);

    it("parses, with a title and a description for the student", () => {
      expect(scene.kind).toBe("morph");
      expect(scene.title.length).toBeGreaterThan(10);
      expect(scene.description?.length ?? 0).toBeGreaterThan(80);
    });

    it("has outlines without self-intersections, closed ones counter-clockwise", () => {
      shapes.forEach((points, k) => {
        const where = `${file} keyframe ${k}`;
        expect(edgeCrossings(points, scene.closed), where).toEqual([]);
        expect(foldBacks(points, scene.closed), where).toEqual([]);
        if (scene.closed) expect(signedArea(points), where).toBeGreaterThan(0);
      });
    });

    it("has equal point counts where point i matches point i", () => {
      if (scene.morph.correspondence.mode !== "index") return;
      for (const points of shapes) expect(points.length).toBe(shapes[0]!.length);
    });
  });

  it("turns the pencil to face the opposite way: exactly 180° about its vertex centroid", () => {
    const scene = load("morph-pencil-flipped.json");
    expect(scene.title).toMatch(/opposite way/);
    expect(scene.keyframes.length).toBe(2);
    const p0 = scene.keyframes[0]!.shape.points as Point[];
    const p1 = scene.keyframes[1]!.shape.points as Point[];
    expect(p1.length).toBe(p0.length);
    const c = [0, 1].map((axis) => p0.reduce((sum, p) => sum + p[axis]!, 0) / p0.length) as [number, number];
    p0.forEach((p, i) => {
      expect(Math.abs(p1[i]![0] - (2 * c[0] - p[0]))).toBeLessThan(1e-9);
      expect(Math.abs(p1[i]![1] - (2 * c[1] - p[1]))).toBeLessThan(1e-9);
    });
    // Linear interpolation collapses it: the midpoint shape has no area.
    const midpoint = p0.map((p, i) => [(p[0] + p1[i]![0]) / 2, (p[1] + p1[i]![1]) / 2] as const);
    expect(Math.abs(signedArea(midpoint))).toBeLessThan(1e-9 * Math.abs(signedArea(p0)));
  });

  it("bends the arm at the elbow: an open polyline, upper arm fixed, forearm as long in both keyframes", () => {
    const scene = load("morph-arm.json");
    expect(scene.closed).toBe(false);
    expect(scene.keyframes.length).toBe(2);
    const [shoulder0, elbow0, wrist0, tip0] = scene.keyframes[0]!.shape.points as Point[];
    const [shoulder1, elbow1, wrist1, tip1] = scene.keyframes[1]!.shape.points as Point[];
    expect(shoulder1).toEqual(shoulder0);
    expect(elbow1).toEqual(elbow0);
    expect(Math.abs(distance(elbow1!, wrist1!) - distance(elbow0!, wrist0!))).toBeLessThan(1e-9);
    // The hand turns with the forearm, about the elbow, by about 100°.
    expect(Math.abs(distance(elbow1!, tip1!) - distance(elbow0!, tip0!))).toBeLessThan(1e-9);
    const angle = (p: Point) => Math.atan2(p[1] - elbow0![1], p[0] - elbow0![0]);
    const turn = ((angle(wrist1!) - angle(wrist0!)) * 180) / Math.PI;
    expect(turn).toBeGreaterThan(90);
    expect(turn).toBeLessThan(110);
  });

  it("gives the objects and animals 20 to 60 points an outline", () => {
    for (const file of [
      "morph-apple-jar.json",
      "morph-stool.json",
      "morph-elephant.json",
      "morph-horse.json",
      "morph-hand.json",
      "morph-walk-cycle.json",
    ]) {
      for (const key of load(file).keyframes) {
        expect(key.shape.points.length, file).toBeGreaterThanOrEqual(20);
        expect(key.shape.points.length, file).toBeLessThanOrEqual(60);
      }
    }
  });

  it("blends the apple into the jar intrinsically, and walks the horse through four smooth keyframes", () => {
    expect(load("morph-apple-jar.json").morph.method).toBe("intrinsic");
    const walk = load("morph-walk-cycle.json");
    expect(walk.keyframes.map((k) => k.time)).toEqual([0, 0.5, 1, 1.5]);
    expect(walk.morph.timing).toBe("smooth");
  });

  it("draws the start keyframe pink, the middle ones violet and the end blue", () => {
    const walk = load("morph-walk-cycle.json");
    const strokes = morphSceneDrawing(walk).shapes.flatMap((shape) =>
      shape.type === "polyline" && shape.tag?.startsWith("keyframe ") ? [[shape.tag, shape.stroke]] : [],
    );
    expect(strokes).toEqual([
      ["keyframe 0", "#e377c2"],
      ["keyframe 1", "#9467bd"],
      ["keyframe 2", "#9467bd"],
      ["keyframe 3", "#1f77b4"],
    ]);
  });

  it("turns the house into the star with every hint met: corner and tip on one in-between point", () => {
    const scene = load("morph-house-star.json");
    const [house, star] = scene.keyframes.map((k) => k.shape.points as Point[]);
    expect([house!.length, star!.length]).toEqual([5, 10]);
    const morph = buildSceneMorph(scene);
    const at = (k: number, p: Point) => {
      const xy = morph.keys[k]!.xy;
      for (let o = 0; o < xy.length / 2; o++) if (xy[2 * o] === p[0] && xy[2 * o + 1] === p[1]) return o;
      return -1;
    };
    const hints = scene.morph.correspondence.hints;
    expect(hints).toHaveLength(5);
    for (const [i, j] of hints) {
      expect(at(0, house![i]!)).toBeGreaterThanOrEqual(0);
      expect(at(0, house![i]!)).toBe(at(1, star![j]!));
    }
  });
});
