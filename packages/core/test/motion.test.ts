import { readFileSync } from "node:fs";
import { join } from "node:path";
import { describe, expect, it } from "vitest";
import {
  AnimlabInputError,
  ArcLengthParameterization,
  accelerateCruiseDecelerate,
  angleAbout,
  buildPathCurve,
  cardinalSpline,
  constantSpeed,
  cruiseSpeed,
  Motion,
  type MotionScene,
  motionSceneDrawing,
  parseScene,
  parseSceneText,
  rotationMinimizingNormals,
  sampleMotionScene,
  VelocityCurve,
} from "../src/index.js";

const root = join(__dirname, "../../..");
const example = (name: string) =>
  parseSceneText(readFileSync(join(root, "examples", name), "utf8"), name) as MotionScene;

const ROAD = [
  [0, 0],
  [60, 40],
  [90, 120],
  [170, 140],
  [230, 80],
  [300, 60],
];

describe("Motion along an arc-length parameterized path", () => {
  const curve = cardinalSpline(ROAD);
  const arc = new ArcLengthParameterization(curve);
  const L = arc.totalLength;

  it("at constant speed puts equal-time frames at equal arc-length steps (1e-9 relative)", () => {
    const motion = new Motion(curve, { duration: 4, profile: constantSpeed() }, arc);
    const frames = 121;
    let previous = 0;
    for (let i = 1; i < frames; i++) {
      const sample = motion.sampleAt((i / (frames - 1)) * 4);
      const s = arc.arcLengthAt(sample.segment, sample.u);
      expect(Math.abs(s - previous - L / (frames - 1))).toBeLessThanOrEqual(1e-9 * (L / (frames - 1)));
      expect(sample.speed).toBe(L / 4);
      previous = s;
    }
  });

  it("accelerate-cruise-decelerate starts at rest, reaches v, cruises and stops exactly at the end at the end time", () => {
    const duration = 6;
    const motion = new Motion(curve, { duration, profile: accelerateCruiseDecelerate(0.25, 0.75) }, arc);
    const v = (cruiseSpeed(0.25, 0.75) * L) / duration;
    const start = motion.sampleAt(0);
    expect(start.speed).toBe(0);
    expect(start.position).toEqual(ROAD[0]);
    expect(Math.abs(motion.sampleAt(0.25 * duration).speed - v)).toBeLessThan(1e-9 * v);
    for (const t of [2, 3, 4]) expect(Math.abs(motion.sampleAt(t).speed - v)).toBeLessThan(1e-9 * v);
    const end = motion.sampleAt(duration);
    expect(end.speed).toBe(0);
    expect(end.s).toBe(L);
    expect(end.position).toEqual(ROAD[ROAD.length - 1]);
    // The speed really is ds/dt of the positions: compare with the arc length between frames.
    const dt = 1e-3;
    const a = motion.sampleAt(1);
    const b = motion.sampleAt(1 + dt);
    const measured = (arc.arcLengthAt(b.segment, b.u) - arc.arcLengthAt(a.segment, a.u)) / dt;
    expect(Math.abs(measured - (a.speed + b.speed) / 2)).toBeLessThan(1e-6 * v);
  });

  it("heads along the tangent in 2D", () => {
    const motion = new Motion(curve, { duration: 2, profile: constantSpeed() }, arc);
    for (const t of [0.3, 1, 1.7]) {
      const sample = motion.sampleAt(t);
      const d = curve.derivativeAt(sample.segment, sample.u, [0, 0]);
      expect(Math.abs(sample.heading! - Math.atan2(d[1]!, d[0]!))).toBeLessThan(1e-12);
    }
  });

  it("moves only between the given lengths and may run backwards", () => {
    const motion = new Motion(
      curve,
      { duration: 1, profile: constantSpeed(), fromLength: 0.75 * L, toLength: 0.25 * L },
      arc,
    );
    expect(Math.abs(motion.sampleAt(0).s - 0.75 * L)).toBeLessThan(1e-12 * L);
    expect(motion.sampleAt(1).s).toBe(0.25 * L);
    const sample = motion.sampleAt(0.5);
    const d = curve.derivativeAt(sample.segment, sample.u, [0, 0]);
    expect(sample.tangent[0]! * d[0]! + sample.tangent[1]! * d[1]!).toBeLessThan(0);
    expect(sample.speed).toBeLessThan(0);
  });

  it("rejects a bad duration and lengths outside the path", () => {
    expect(() => new Motion(curve, { duration: 0, profile: constantSpeed() }, arc)).toThrow(
      /^duration must be a positive number of seconds; got 0/,
    );
    expect(() => new Motion(curve, { duration: 1, profile: constantSpeed(), toLength: 2 * L }, arc)).toThrow(
      /^toLength must be a finite number in \[0, /,
    );
  });
});

describe("rotation-minimizing frames (double reflection)", () => {
  it("keep the normal perpendicular to the tangent and unit length", () => {
    const scene = example("motion-flight-3d.json");
    const result = sampleMotionScene(scene);
    for (const frame of result.frames) {
      const t = frame.tangent;
      const n = frame.normal!;
      expect(Math.abs(t[0]! * n[0]! + t[1]! * n[1]! + t[2]! * n[2]!)).toBeLessThan(1e-9);
      expect(Math.abs(Math.hypot(n[0]!, n[1]!, n[2]!) - 1)).toBeLessThan(1e-9);
    }
  });

  it("do not twist along a helix beyond its torsion (analytic RMF of a helix)", () => {
    // Helix r(t) = (cos t, sin t, c t): the RMF normal rotates relative to the Frenet normal at
    // rate tau * |r'| with torsion tau = c / (1 + c^2), i.e. angle c t / sqrt(1 + c^2) over t.
    const c = 0.5;
    const count = 2001;
    const turns = 2 * Math.PI;
    const points = new Float64Array(count * 3);
    const tangents = new Float64Array(count * 3);
    const frenet = new Float64Array(count * 3);
    const norm = Math.sqrt(1 + c * c);
    for (let i = 0; i < count; i++) {
      const t = (i / (count - 1)) * turns;
      points.set([Math.cos(t), Math.sin(t), c * t], i * 3);
      tangents.set([-Math.sin(t) / norm, Math.cos(t) / norm, c / norm], i * 3);
      frenet.set([-Math.cos(t), -Math.sin(t), 0], i * 3);
    }
    const normals = rotationMinimizingNormals(points, tangents, frenet.subarray(0, 3), false);
    const last = (count - 1) * 3;
    const angle = angleAbout(
      frenet.subarray(last, last + 3),
      normals.subarray(last, last + 3),
      tangents.subarray(last, last + 3),
    );
    const expected = (c * turns) / norm;
    const wrapped = Math.atan2(Math.sin(expected), Math.cos(expected));
    expect(Math.abs(Math.abs(angle) - Math.abs(wrapped))).toBeLessThan(1e-6);
  });

  it("close without a seam twist on closed paths", () => {
    const scene = parseScene({
      ...example("motion-flight-3d.json"),
      motion: {
        ...example("motion-flight-3d.json").motion,
        orientation: { mode: "rmf", up: [0, 1, 0], banking: 0 },
        profile: { type: "constant" },
      },
    }) as MotionScene;
    const result = sampleMotionScene(scene);
    const first = result.frames[0]!;
    const last = result.frames[result.frames.length - 1]!;
    // Same point, same tangent, same normal: the frame at the end is the frame at the start.
    for (let k = 0; k < 3; k++) {
      expect(Math.abs(first.position[k]! - last.position[k]!)).toBeLessThan(1e-9);
      expect(Math.abs(first.normal![k]! - last.normal![k]!)).toBeLessThan(1e-6);
    }
  });

  it("bank into turns when banking is on, and not otherwise", () => {
    const banked = sampleMotionScene(example("motion-flight-3d.json"));
    expect(Math.max(...banked.frames.map((f) => Math.abs(f.bank!)))).toBeGreaterThan(0.05);
    const level = example("motion-flight-3d.json");
    const flat = sampleMotionScene(
      parseScene({
        ...level,
        motion: { ...level.motion, orientation: { ...level.motion.orientation, banking: 0 } },
      }) as MotionScene,
    );
    expect(flat.frames.every((f) => f.bank === 0)).toBe(true);
  });
});

describe("motion scenes", () => {
  it.each([
    "motion-car-road.json",
    "motion-flight-3d.json",
    "motion-uniform-vs-arclength.json",
    "motion-velocity-curve.json",
  ])("%s samples every frame, ends at the end of the path at the end time", (name) => {
    const scene = example(name);
    const result = sampleMotionScene(scene);
    expect(result.frameCount).toBe(Math.round(scene.motion.duration * scene.motion.fps) + 1);
    expect(result.frames[0]!.time).toBe(0);
    expect(result.frames.at(-1)!.time).toBe(scene.motion.duration);
    expect(result.frames.at(-1)!.s).toBe(result.toLength);
    for (const frame of result.frames) {
      expect(frame.position.every(Number.isFinite)).toBe(true);
      expect(frame.tangent.every(Number.isFinite)).toBe(true);
    }
    expect(result.uniformParameterPositions.length).toBe(result.frameCount);
  });

  it("shows that uniform-u samples are unevenly spaced in arc length while the frames are not", () => {
    const scene = example("motion-uniform-vs-arclength.json");
    const result = sampleMotionScene(scene);
    const arc = new ArcLengthParameterization(buildPathCurve(scene.path));
    const frameS = result.frames.map((f) => arc.arcLengthAt(f.segment, f.u));
    const n = result.frameCount;
    const segments = arc.curve.segmentCount;
    const uniformS = Array.from({ length: n }, (_, i) => {
      const t = (i / (n - 1)) * segments;
      const segment = Math.min(segments - 1, Math.floor(t));
      return arc.arcLengthAt(segment, t - segment);
    });
    const gaps = (s: number[]) => s.slice(1).map((v, i) => v - s[i]!);
    const step = result.length / (n - 1);
    for (const gap of gaps(frameS)) expect(Math.abs(gap - step)).toBeLessThanOrEqual(1e-9 * step);
    const uniform = gaps(uniformS);
    expect(Math.max(...uniform) / Math.min(...uniform)).toBeGreaterThan(5);
  });

  it("validates motion fields with their JSON paths", () => {
    const base = JSON.parse(readFileSync(join(root, "examples/motion-car-road.json"), "utf8"));
    const bad = {
      ...base,
      motion: {
        ...base.motion,
        fps: 0,
        distance: { unit: "fraction", from: 0, to: 1.5 },
        profile: { type: "accelerate-cruise-decelerate", accelerateUntil: 0.9, decelerateFrom: 0.2 },
      },
    };
    let issues: { path: string }[] = [];
    try {
      parseScene(bad);
    } catch (error) {
      issues = (error as { issues: { path: string }[] }).issues;
    }
    const paths = issues.map((i) => i.path);
    expect(paths).toContain("motion.fps");
    expect(paths).toContain("motion.distance.to");
    expect(paths).toContain("motion.profile.decelerateFrom");
    const velocity = {
      ...base,
      motion: {
        ...base.motion,
        profile: {
          type: "velocity-curve",
          keys: [
            { t: 0.1, s: 0 },
            { t: 0.05, s: 1 },
          ],
        },
      },
    };
    try {
      parseScene(velocity);
      throw new Error("accepted");
    } catch (error) {
      const found = (error as { issues: { path: string; message: string }[] }).issues;
      expect(found.map((i) => i.path)).toEqual([
        "motion.profile.keys[0].t",
        "motion.profile.keys[1].t",
        "motion.profile.keys[1].t",
      ]);
    }
  });

  it("draws markers of both kinds and the object", () => {
    const scene = example("motion-car-road.json");
    const drawing = motionSceneDrawing(scene, { time: 3 });
    const count = (role: string) => drawing.shapes.filter((s) => s.role === role).length;
    expect(count("arc-length-marker")).toBe(scene.display.markerCount);
    expect(count("uniform-marker")).toBe(scene.display.markerCount);
    expect(count("object")).toBe(2);
  });
});

describe("motionAnimation (the frames every output encodes)", () => {
  it("has one frame per frame time, a still view, and the object moving along the path", async () => {
    const { motionAnimation } = await import("../src/index.js");
    const scene = example("motion-car-road.json");
    const source = motionAnimation(scene);
    expect(source.frameCount).toBe(Math.round(scene.motion.duration * scene.motion.fps) + 1);
    expect([source.width, source.height]).toEqual([scene.display.width, scene.display.height]);
    const curveOf = (svg: string) => svg.match(/<polyline class="curve"[^>]*points="([^"]+)"/)![1];
    const objectOf = (svg: string) => svg.match(/<polygon class="object"[^>]*points="([^"]+)"/)![1];
    const first = source.frameSvg(0);
    const middle = source.frameSvg(90);
    expect(curveOf(first)).toBe(curveOf(middle)); // the path and the view stay put
    expect(objectOf(first)).not.toBe(objectOf(middle)); // the car moves
    expect(source.frameSvg(90)).toBe(middle); // deterministic
    expect(() => motionAnimation({ ...scene, kind: "path" } as unknown as MotionScene)).toThrow(
      /^scene\.kind must be "motion"/,
    );
  });
});

describe("motion scene validation of velocity curves", () => {
  it("reports keys whose spline runs back in time at the JSON path of the first key", () => {
    const base = JSON.parse(readFileSync(join(root, "examples/motion-car-road.json"), "utf8"));
    const scene = {
      ...base,
      motion: {
        ...base.motion,
        profile: {
          type: "velocity-curve",
          tension: 1,
          keys: [
            { t: 0, s: 0 },
            { t: 0.45, s: 0 },
            { t: 0.5, s: 1 },
            { t: 1, s: 1 },
          ],
        },
      },
    };
    let issues: { path: string; message: string }[] = [];
    try {
      parseScene(scene);
    } catch (error) {
      issues = (error as { issues: { path: string; message: string }[] }).issues;
    }
    expect(issues.length).toBe(1);
    expect(issues[0]!.path).toMatch(/^motion\.profile\.keys\[\d\]$/);
    expect(issues[0]!.message).toMatch(/runs back in time/);
    // The curve's own error names the segment structurally (no message parsing downstream).
    let thrown: unknown;
    try {
      new VelocityCurve(scene.motion.profile.keys, 1);
    } catch (error) {
      thrown = error;
    }
    expect(thrown).toBeInstanceOf(AnimlabInputError);
    const { path } = thrown as AnimlabInputError;
    expect(path[0]).toBe("keys");
    expect(issues[0]!.path).toBe(`motion.profile.keys[${path[1]}]`);
    expect(issues[0]!.message).toContain(`between keys ${path[1]} and ${Number(path[1]) + 1}`);
  });

  it("updates a given arc-length parameterization instead of rebuilding it", async () => {
    const { buildSceneMotion } = await import("../src/index.js");
    const scene = example("motion-car-road.json");
    const first = buildSceneMotion(scene);
    const moved = parseScene({
      ...scene,
      path: { ...scene.path, points: scene.path.points.map((p, i) => (i === 4 ? [p[0]! + 5, p[1]!] : p)) },
    }) as MotionScene;
    const second = buildSceneMotion(moved, first.arc);
    expect(second.arc).toBe(first.arc);
    expect(first.arc.rebuiltSegments).toBe(4);
  });
});
