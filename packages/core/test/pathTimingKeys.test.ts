import fc from "fast-check";
import { describe, expect, it } from "vitest";
import {
  ArcLengthParameterization,
  buildPathCurve,
  buildSceneMotion,
  controlPointLength,
  EASE_NAMES,
  type EaseName,
  easeByName,
  easeCurve,
  KeyedLengthTime,
  MonotoneDistanceTime,
  type MotionScene,
  parseScene,
  SceneValidationError,
  sampleMotionScene,
  speedProfileFunction,
  VelocityCurve,
} from "../src/index.js";

// Timing keys tied to the path (issue 15, Motion lab): "at time t be at control point i",
// eased per key (core's KeyedLengthTime on the arc lengths of core's parameterization).

const ROAD = [
  [0, 0],
  [60, 40],
  [90, 120],
  [170, 140],
  [230, 80],
  [300, 60],
];

type Key = { time: number; point?: number; distance?: number; ease?: EaseName };

function keyedScene(keys: Key[], extra: { path?: object; motion?: object } = {}): MotionScene {
  return parseScene({
    version: 2,
    kind: "motion",
    path: { points: ROAD, ...extra.path },
    motion: { duration: 5, fps: 30, profile: { type: "path-keys", keys }, ...extra.motion },
  }) as MotionScene;
}

function issuesOf(input: unknown): { path: string; message: string }[] {
  try {
    parseScene(input);
  } catch (error) {
    expect(error).toBeInstanceOf(SceneValidationError);
    return (error as SceneValidationError).issues;
  }
  throw new Error("the scene was accepted");
}

const distanceTo = (a: ArrayLike<number>, b: ArrayLike<number>) =>
  Math.hypot(...Array.from(a, (value, k) => value - b[k]!));

describe("path timing keys: the object is at the key's control point at the key's time", () => {
  it("puts the car on control point 2 at t = 2 s to 1e-9 of the length (every inversion)", () => {
    for (const inversion of ["table", "newton", "bisection"] as const) {
      const scene = keyedScene(
        [
          { time: 0, point: 0, ease: "ease-in" },
          { time: 2, point: 2, ease: "ease-in-out" },
          { time: 5, point: 5 },
        ],
        { motion: { inversion } },
      );
      const { motion, arc } = buildSceneMotion(scene);
      const L = arc.totalLength;
      for (const [time, point] of [
        [0, 0],
        [2, 2],
        [5, 5],
      ] as const) {
        const sample = motion.sampleAt(time);
        expect(sample.s).toBe(controlPointLength(arc, point));
        expect(distanceTo(sample.position, ROAD[point]!)).toBeLessThan(1e-9 * L);
      }
    }
  });

  it("is exact at every key for random paths, curve types, closed paths and key times (property)", () => {
    const point = fc.tuple(fc.integer({ min: -500, max: 500 }), fc.integer({ min: -500, max: 500 }));
    const curve = fc.constantFrom(
      { type: "cardinal", tension: 0.5 },
      { type: "cardinal", tension: 0 },
      { type: "catmull-rom", alpha: 0.5 },
      { type: "kochanek-bartels", tension: 0.2, continuity: -0.3, bias: 0.4 },
    );
    fc.assert(
      fc.property(
        fc.uniqueArray(point, { minLength: 3, maxLength: 8, selector: ([x, y]) => `${x},${y}` }),
        curve,
        fc.boolean(),
        fc.constantFrom(...EASE_NAMES),
        (points, curveSpec, closed, ease) => {
          const keys = points.map((_, i) => ({ time: (5 * i) / (points.length - 1), point: i, ease }));
          const scene = keyedScene(keys, { path: { points, curve: curveSpec, closed } });
          const { motion, arc } = buildSceneMotion(scene);
          const L = arc.totalLength;
          keys.forEach((key) => {
            const sample = motion.sampleAt(key.time);
            expect(distanceTo(sample.position, points[key.point]!)).toBeLessThanOrEqual(1e-9 * L);
          });
        },
      ),
      { numRuns: 60 },
    );
  });

  it("places a key at a distance: a fraction of L, or a length when the unit is absolute", () => {
    const fraction = buildSceneMotion(
      keyedScene([
        { time: 0, distance: 0 },
        { time: 3, distance: 0.25 },
        { time: 5, distance: 1 },
      ]),
    );
    const L = fraction.arc.totalLength;
    expect(fraction.motion.kinematicsAt(3).s).toBe(0.25 * L);
    expect(fraction.motion.kinematicsAt(5).s).toBe(L);
    const absolute = buildSceneMotion(
      keyedScene(
        [
          { time: 1, distance: 40 },
          { time: 4, distance: 100 },
        ],
        { motion: { distance: { unit: "absolute" } } },
      ),
    );
    expect(absolute.motion.kinematicsAt(0).s).toBe(40);
    expect(absolute.motion.kinematicsAt(4).s).toBe(100);
    expect(() =>
      buildSceneMotion(
        keyedScene([{ time: 1, distance: 1e6 }], { motion: { distance: { unit: "absolute" } } }),
      ),
    ).toThrow(/motion\.profile\.keys\[0\]\.distance/);
  });

  it("samples as the CLI does: the frame at t = 2 s is on control point 2", () => {
    const scene = keyedScene([
      { time: 0, point: 0, ease: "smooth" },
      { time: 2, point: 2, ease: "ease-out" },
      { time: 5, point: 5 },
    ]);
    const result = sampleMotionScene(scene);
    const frame = result.frames.find((f) => f.time === 2)!;
    expect(frame.frame).toBe(60);
    expect(distanceTo(frame.position, ROAD[2]!)).toBeLessThan(1e-9 * result.length);
    expect(result.fromLength).toBe(0);
    expect(result.toLength).toBe(result.length);
  });
});

describe("KeyedLengthTime: s(t) between keys", () => {
  it("follows s_k + (s_{k+1} - s_k) e(x) with v and a its exact derivatives", () => {
    const keys = [
      { time: 1, length: 10, ease: "ease-in-out" as const },
      { time: 3, length: 50, ease: "smooth" as const },
      { time: 4, length: 20, ease: "linear" as const },
    ];
    const track = new KeyedLengthTime(keys);
    const smooth = (x: number) => (1 - Math.cos(Math.PI * x)) / 2;
    expect(track.distance(2)).toBeCloseTo(10 + 40 * easeByName("ease-in-out")(0.5), 12);
    expect(track.distance(3.25)).toBeCloseTo(50 - 30 * smooth(0.25), 12);
    expect(track.velocity(3.25)).toBeCloseTo(-30 * (Math.PI / 2) * Math.sin(Math.PI * 0.25), 12);
    expect(track.acceleration(3.25)).toBeCloseTo(
      -30 * ((Math.PI * Math.PI) / 2) * Math.cos(Math.PI * 0.25),
      10,
    );
    // Before the first key and after the last the object waits.
    expect(track.distance(0)).toBe(10);
    expect(track.distance(9)).toBe(20);
    expect(track.velocity(0.5)).toBe(0);
    expect(track.velocity(4.5)).toBe(0);
    // Direction: forwards, then back (the heading turns), and it stays back while waiting.
    expect(track.direction(2)).toBe(1);
    expect(track.direction(3.5)).toBe(-1);
    expect(track.direction(7)).toBe(-1);
  });

  it("never runs backwards between keys of non-decreasing distance, for every ease (property)", () => {
    fc.assert(
      fc.property(
        fc.array(
          fc.tuple(
            fc.double({ min: 0.01, max: 3, noNaN: true }),
            fc.double({ min: 0, max: 50, noNaN: true }),
            fc.constantFrom(...EASE_NAMES),
          ),
          { minLength: 1, maxLength: 6 },
        ),
        (steps) => {
          let time = 0;
          let length = 0;
          const keys = [{ time: 0, length: 0, ease: "linear" as EaseName }];
          for (const [dt, ds, ease] of steps) {
            keys[keys.length - 1]!.ease = ease;
            time += dt;
            length += ds;
            keys.push({ time, length, ease: "linear" });
          }
          const track = new KeyedLengthTime(keys);
          let previous = -Infinity;
          for (let i = 0; i <= 400; i++) {
            const s = track.distance((i / 400) * time);
            expect(s).toBeGreaterThanOrEqual(previous);
            previous = s;
          }
          keys.forEach((key) => {
            expect(track.distance(key.time)).toBe(key.length);
          });
        },
      ),
      { numRuns: 80 },
    );
  });

  it("holds still between two keys at one place, and accepts keys at t = 0 and t = duration", () => {
    const scene = keyedScene([
      { time: 0, point: 1, ease: "ease-in" },
      { time: 1.5, point: 3, ease: "linear" },
      { time: 3.5, point: 3, ease: "ease-out" },
      { time: 5, point: 5 },
    ]);
    const { motion, arc } = buildSceneMotion(scene);
    const s3 = controlPointLength(arc, 3);
    for (const t of [1.5, 2, 2.75, 3.5]) expect(motion.kinematicsAt(t).s).toBe(s3);
    // During the hold the speed is 0; at 3.5 s it is the right-hand speed of the next interval.
    for (const t of [1.5, 2, 2.75]) expect(motion.kinematicsAt(t).speed).toBe(0);
    expect(motion.kinematicsAt(0).s).toBe(controlPointLength(arc, 1));
    expect(motion.kinematicsAt(5).s).toBe(arc.totalLength);
    // One key alone: the object stands at that point for the whole motion.
    const still = buildSceneMotion(keyedScene([{ time: 2, point: 4 }]));
    for (const t of [0, 2, 5])
      expect(distanceTo(still.motion.sampleAt(t).position, ROAD[4]!)).toBeLessThan(1e-9);
  });

  it("refuses keys out of order, non-finite values and unknown eases, naming the key", () => {
    expect(() => new KeyedLengthTime([])).toThrow(/keys/);
    expect(
      () =>
        new KeyedLengthTime([
          { time: 1, length: 0, ease: "linear" },
          { time: 1, length: 5, ease: "linear" },
        ]),
    ).toThrow(/keys\[1\]\.time/);
    expect(() => new KeyedLengthTime([{ time: 0, length: Number.NaN, ease: "linear" }])).toThrow(
      /keys\[0\]\.length/,
    );
    expect(() => new KeyedLengthTime([{ time: 0, length: 0, ease: "bounce" as EaseName }])).toThrow(
      /keys\[0\]\.ease/,
    );
  });
});

describe("easeCurve: the standard eases with exact derivatives", () => {
  it("matches easeByName, starts at 0 and ends at 1 exactly", () => {
    for (const name of EASE_NAMES) {
      const curve = easeCurve(name);
      const value = easeByName(name);
      expect(curve.distance(0)).toBe(0);
      expect(curve.distance(1)).toBe(1);
      for (const x of [0.1, 0.37, 0.5, 0.9]) expect(curve.distance(x)).toBe(value(x));
    }
  });

  it("has derivatives equal to central differences of its values (to 1e-6)", () => {
    const h = 1e-5;
    for (const name of EASE_NAMES) {
      const curve = easeCurve(name);
      for (const x of [0.05, 0.2, 0.5, 0.71, 0.95]) {
        const v = (curve.distance(x + h) - curve.distance(x - h)) / (2 * h);
        const a = (curve.velocity(x + h) - curve.velocity(x - h)) / (2 * h);
        expect(Math.abs(curve.velocity(x) - v)).toBeLessThan(1e-6);
        expect(Math.abs(curve.acceleration(x) - a)).toBeLessThan(1e-4 * Math.max(1, Math.abs(a)));
      }
    }
  });

  it("has the limits at the ends: ease-in and ease-in-out start at rest, ease-out ends at rest", () => {
    // cubic-bezier(x1, y1, x2, y2): dy/dx at 0 is y1/x1, at 1 is (1 - y2)/(1 - x2); where a
    // denominator is 0, l'Hôpital: Y''/X'' = (y2 - 2 y1)/(x2 - 2 x1) at 0, (y1 - 2y2 + 1)/(x1 - 2x2 + 1) at 1.
    expect(easeCurve("ease-in").velocity(0)).toBe(0);
    expect(easeCurve("ease-in").velocity(1)).toBeCloseTo((0 - 2 + 1) / (0.42 - 2 + 1), 12);
    expect(easeCurve("ease-out").velocity(0)).toBeCloseTo((1 - 0) / (0.58 - 0), 12);
    expect(easeCurve("ease-out").velocity(1)).toBe(0);
    expect(easeCurve("ease-in-out").velocity(0)).toBe(0);
    expect(easeCurve("ease-in-out").velocity(1)).toBe(0);
    expect(easeCurve("ease").velocity(0)).toBeCloseTo(0.1 / 0.25, 12);
    expect(easeCurve("linear").velocity(0.3)).toBe(1);
    expect(easeCurve("smooth").velocity(0.5)).toBeCloseTo(Math.PI / 2, 14);
  });

  it("is the `ease` profile of a motion scene: s = ease(t)", () => {
    const fn = speedProfileFunction({ type: "ease", ease: "ease-out" });
    expect(fn.distance(0.3)).toBe(easeByName("ease-out")(0.3));
    const scene = parseScene({
      version: 2,
      kind: "motion",
      path: { points: ROAD },
      motion: { duration: 4, profile: { type: "ease", ease: "ease-in" } },
    }) as MotionScene;
    const { motion, arc } = buildSceneMotion(scene);
    expect(motion.kinematicsAt(2).s).toBeCloseTo(arc.totalLength * easeByName("ease-in")(0.5), 9);
  });
});

describe("velocity curve with monotone interpolation (Fritsch–Carlson)", () => {
  const keys = [
    { t: 0, s: 0 },
    { t: 0.4, s: 0.6 },
    { t: 0.5, s: 0.6 },
    { t: 1, s: 1 },
  ];
  it("never runs backwards where the Cardinal spline through the same keys does", () => {
    expect(new VelocityCurve(keys, 0.5).backwardSegments().length).toBeGreaterThan(0);
    const fn = speedProfileFunction({
      type: "velocity-curve",
      keys,
      tension: 0.5,
      interpolation: "monotone",
    });
    expect(fn).toBeInstanceOf(MonotoneDistanceTime);
    let previous = -1;
    for (let i = 0; i <= 1000; i++) {
      const s = fn.distance(i / 1000);
      // On the flat interval (s = 0.6 at both ends) the Hermite sum rounds by one ulp.
      expect(s).toBeGreaterThanOrEqual(previous - Number.EPSILON);
      previous = s;
    }
  });

  it("is accepted by the scene even where the Cardinal spline would run back in time", () => {
    const wild = [
      { t: 0, s: 0 },
      { t: 0.02, s: 0.9 },
      { t: 0.98, s: 0.1 },
      { t: 1, s: 1 },
    ];
    const base = { version: 2, kind: "motion", path: { points: ROAD } };
    const cardinalIssues = issuesOf({
      ...base,
      motion: { profile: { type: "velocity-curve", keys: wild, tension: 0 } },
    });
    expect(cardinalIssues.length).toBeGreaterThan(0);
    expect(() =>
      parseScene({
        ...base,
        motion: { profile: { type: "velocity-curve", keys: wild, interpolation: "monotone" } },
      }),
    ).not.toThrow();
  });
});

describe("path keys in the scene format", () => {
  const base = { version: 2, kind: "motion", path: { points: ROAD.slice(0, 3) } };
  const withKeys = (keys: unknown[], motion: object = {}) => ({
    ...base,
    motion: { duration: 5, ...motion, profile: { type: "path-keys", keys } },
  });
  it("names the field of every problem", () => {
    const issues = issuesOf(
      withKeys([
        { time: 0, point: 0 },
        { time: 0, point: 3 },
        { time: 6, point: 1, distance: 0.5 },
        { time: 7 },
        { time: 8, distance: 1.5 },
      ]),
    );
    const byPath = Object.fromEntries(issues.map((i) => [i.path, i.message]));
    expect(byPath["motion.profile.keys[1].time"]).toMatch(/times must increase: 0 follows 0/);
    expect(byPath["motion.profile.keys[2]"]).toMatch(/not both/);
    expect(byPath["motion.profile.keys[2].time"]).toMatch(/within the motion's duration \(5 s\), got 6/);
    expect(byPath["motion.profile.keys[3]"]).toMatch(/needs a place/);
    expect(byPath["motion.profile.keys[4].distance"]).toMatch(/a fraction must be in \[0, 1\]/);
    const ease = issuesOf(withKeys([{ time: 0, point: 0, ease: "bounce" }]));
    expect(ease.map((i) => i.path)).toEqual(["motion.profile.keys[0].ease"]);
  });

  it("refuses a control point the path does not have, and a fraction above 1", () => {
    const points = issuesOf(withKeys([{ time: 0, point: 3 }]));
    expect(points).toEqual([
      { path: "motion.profile.keys[0].point", message: "the path has 3 control points (0 to 2), got 3" },
    ]);
    const fraction = issuesOf(withKeys([{ time: 0, distance: 1.5 }]));
    expect(fraction.map((i) => i.path)).toEqual(["motion.profile.keys[0].distance"]);
  });

  it("keeps every other profile's parsed form unchanged (the new fields are optional)", () => {
    const scene = parseScene({
      ...base,
      motion: {
        profile: {
          type: "velocity-curve",
          keys: [
            { t: 0, s: 0 },
            { t: 1, s: 1 },
          ],
        },
      },
    }) as MotionScene;
    expect(scene.motion.profile).toEqual({
      type: "velocity-curve",
      keys: [
        { t: 0, s: 0 },
        { t: 1, s: 1 },
      ],
      tension: 0.5,
    });
  });

  it("refuses a profile function for path keys without their path", () => {
    expect(() => speedProfileFunction({ type: "path-keys", keys: [{ time: 0, point: 0 }] })).toThrow(
      /buildSceneMotion/,
    );
  });

  it("gives the control point's arc length from the parameterization, the last point at L", () => {
    const curve = buildPathCurve((parseScene(base) as MotionScene).path);
    const arc = new ArcLengthParameterization(curve);
    expect(controlPointLength(arc, 0)).toBe(0);
    expect(controlPointLength(arc, 1)).toBe(arc.arcLengthAt(1, 0));
    expect(controlPointLength(arc, 2)).toBe(arc.totalLength);
  });
});
