import { readFileSync, writeFileSync } from "node:fs";
import { join } from "node:path";
import { describe, expect, it } from "vitest";
import { decodeGif } from "../../../scripts/test/media.js";
import { animlab, root, scratch } from "./runAnimlab.js";

/**
 * Timing keys tied to the path (issue 15) through the built CLI: `animlab sample` puts the car
 * on the keyed control point at the key's time (to 1e-9 of the length), `validate` names the
 * key's field of every problem, and `render` reproduces the timing (a hold between two keys at
 * one point is a run of identical frames).
 */

const road = JSON.parse(readFileSync(join(root, "examples/motion-car-road.json"), "utf8")) as {
  path: { points: number[][] };
};

function keyedScene(keys: unknown[]) {
  return {
    version: 2,
    kind: "motion",
    title: "Timing keys",
    path: road.path,
    motion: { duration: 6, fps: 10, profile: { type: "path-keys", keys } },
  };
}

const KEYS = [
  { time: 0, point: 0, ease: "ease-in" },
  { time: 2, point: 2, ease: "linear" },
  { time: 4, point: 2, ease: "ease-in-out" },
  { time: 6, point: 9 },
];

describe("animlab with timing keys tied to the path", () => {
  const dir = scratch("timing-keys");
  const file = join(dir, "keys.json");
  writeFileSync(file, JSON.stringify(keyedScene(KEYS)));

  it("validates the file and samples the car on control point 2 at t = 2 s and through the hold", () => {
    const check = animlab(["validate", file]);
    expect(check.code).toBe(0);
    const run = animlab(["sample", file]);
    expect(run.stderr).toBe("");
    expect(run.code).toBe(0);
    const printed = JSON.parse(run.stdout) as {
      length: number;
      frames: { time: number; s: number; speed: number; position: number[] }[];
    };
    const L = printed.length;
    const [x, y] = road.path.points[2]!;
    const held = printed.frames.filter((f) => f.time >= 2 && f.time <= 4);
    expect(held.map((f) => f.time)).toEqual([
      2, 2.1, 2.2, 2.3, 2.4, 2.5, 2.6, 2.7, 2.8, 2.9, 3, 3.1, 3.2, 3.3, 3.4, 3.5, 3.6, 3.7, 3.8, 3.9, 4,
    ]);
    for (const frame of held) {
      expect(Math.hypot(frame.position[0]! - x!, frame.position[1]! - y!)).toBeLessThan(1e-9 * L);
      expect(frame.s).toBe(held[0]!.s);
    }
    const last = road.path.points[9]!;
    const end = printed.frames.at(-1)!;
    expect(Math.hypot(end.position[0]! - last[0]!, end.position[1]! - last[1]!)).toBeLessThan(1e-9 * L);
    // Between the first two keys it moves forward (ease-in: from rest).
    const first = printed.frames.filter((f) => f.time <= 2);
    for (let i = 1; i < first.length; i++) expect(first[i]!.s).toBeGreaterThan(first[i - 1]!.s);
    expect(first[0]!.speed).toBe(0);
  });

  it("names the key's field of every problem", () => {
    const bad = join(dir, "bad.json");
    writeFileSync(
      bad,
      JSON.stringify(
        keyedScene([
          { time: 0, point: 10 },
          { time: 0, point: 1 },
          { time: 7, distance: 0.5 },
        ]),
      ),
    );
    const run = animlab(["validate", bad]);
    expect(run.code).not.toBe(0);
    const text = run.stdout + run.stderr;
    expect(text).toContain("motion.profile.keys[0].point: the path has 10 control points (0 to 9), got 10");
    expect(text).toContain("motion.profile.keys[1].time: times must increase: 0 follows 0");
    expect(text).toContain(
      "motion.profile.keys[2].time: a key must be within the motion's duration (6 s), got 7",
    );
  });

  it("renders the timing: the frames of the hold (t = 2 s to 4 s) are identical, the car moved before it", () => {
    const out = join(dir, "keys.gif");
    const run = animlab(["render", file, "-o", out, "--size", "320x240", "-q"]);
    expect(run.stderr).toBe("");
    expect(run.code).toBe(0);
    const gif = decodeGif(readFileSync(out));
    expect(gif.frames).toHaveLength(61);
    const same = (a: Uint8Array, b: Uint8Array) => a.length === b.length && a.every((v, i) => v === b[i]);
    for (let frame = 21; frame <= 40; frame++) expect(same(gif.frames[frame]!, gif.frames[20]!)).toBe(true);
    expect(same(gif.frames[0]!, gif.frames[20]!)).toBe(false);
    expect(same(gif.frames[40]!, gif.frames[60]!)).toBe(false);
  });
});
