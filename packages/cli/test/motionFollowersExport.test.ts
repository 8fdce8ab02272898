import { readFileSync } from "node:fs";
import { join } from "node:path";
import { animatedSceneSvg, type MotionScene, parseScene, sampleMotionScene } from "@animlab/core";
import { NodeIO } from "@gltf-transform/core";
import { validateBytes } from "gltf-validator";
import { describe, expect, it } from "vitest";
import { animlab, root, scratch } from "./runAnimlab.js";

// Issue 15's followers (several objects on one path with time offsets) in `animlab export`:
// the glTF animation has one node per object, each with its own translation and rotation
// channels, and a follower's translation at each key time is core's sample at t − offset
// (sampleMotionScene's followers, held at the ends); the animated SVG is core's, byte for byte.

const file = join(root, "examples", "motion-path-keys.json");
const scene = parseScene(JSON.parse(readFileSync(file, "utf8"))) as MotionScene;

function exportTo(name: string, ...extra: string[]): string {
  const out = join(scratch("motion-followers"), name);
  const run = animlab(["export", file, "-o", out, ...extra]);
  expect(run.stderr).toMatch(/^wrote /);
  expect(run.code).toBe(0);
  return out;
}

describe("animlab export of a motion with followers", { timeout: 120_000 }, () => {
  it("glTF: a node per object with its own tracks; each follower at core's sample at t − offset; the Khronos validator passes", async () => {
    const out = exportTo("convoy.glb");
    const bytes = new Uint8Array(readFileSync(out));
    const report = await validateBytes(bytes);
    expect(report.issues.messages.filter((m) => m.severity <= 1).map((m) => m.code)).toEqual([]);
    const document = await new NodeIO().readBinary(bytes);
    const nodes = document.getRoot().listNodes();
    expect(nodes.map((n) => n.getName())).toEqual(["object", "follower-1", "follower-2"]);
    expect(nodes.map((n) => n.getMesh()?.getName())).toEqual(["car", "car", "arrow"]);
    expect(nodes.map((n) => (n.getExtras() as { offset?: number }).offset ?? 0)).toEqual([0, 0.8, 1.6]);
    const [animation] = document.getRoot().listAnimations();
    const channels = animation!.listChannels();
    expect(channels.map((c) => [c.getTargetNode()!.getName(), c.getTargetPath()])).toEqual([
      ["object", "translation"],
      ["object", "rotation"],
      ["follower-1", "translation"],
      ["follower-1", "rotation"],
      ["follower-2", "translation"],
      ["follower-2", "rotation"],
    ]);

    const sampled = sampleMotionScene(scene);
    const expected = [sampled.frames, ...sampled.followers!.map((f) => f.frames)];
    channels
      .filter((c) => c.getTargetPath() === "translation")
      .forEach((channel, object) => {
        const times = channel.getSampler()!.getInput()!.getArray()!;
        const values = channel.getSampler()!.getOutput()!.getArray()!;
        expect(times).toHaveLength(sampled.frameCount);
        for (let k = 0; k < times.length; k++) {
          expect(times[k]).toBe(Math.fround(sampled.frames[k]!.time));
          const p = expected[object]![k]!.position;
          expect([values[3 * k], values[3 * k + 1], values[3 * k + 2]]).toEqual(
            [p[0]!, p[1]!, 0].map(Math.fround),
          );
        }
      });
    // The followers' tracks differ from the first's: each moves on its own.
    const translation = (i: number) =>
      channels
        .filter((c) => c.getTargetPath() === "translation")
        [i]!.getSampler()!
        .getOutput()!
        .getArray()!;
    expect(Array.from(translation(1))).not.toEqual(Array.from(translation(0)));
    // The arrow, 1.6 s behind, waits at the first point for its first 48 frames (30 fps).
    const arrow = translation(2);
    expect(Array.from(arrow.slice(3 * 48, 3 * 48 + 3))).toEqual(Array.from(arrow.slice(0, 3)));
  });

  it("glTF CUBICSPLINE: a follower held before its start has zero tangents there", async () => {
    const out = exportTo("convoy-cubic.glb", "--interpolation", "cubic");
    const bytes = new Uint8Array(readFileSync(out));
    const report = await validateBytes(bytes);
    expect(report.issues.numErrors).toBe(0);
    const document = await new NodeIO().readBinary(bytes);
    const arrowTranslation = document
      .getRoot()
      .listAnimations()[0]!
      .listChannels()
      .find((c) => c.getTargetNode()!.getName() === "follower-2" && c.getTargetPath() === "translation")!;
    const output = arrowTranslation.getSampler()!.getOutput()!.getArray()!;
    // Key k holds in-tangent, value, out-tangent (9 floats); before 1.6 s the arrow is held.
    for (let k = 0; k < 48; k++) {
      expect(Array.from(output.slice(9 * k, 9 * k + 3))).toEqual([0, 0, 0]);
      expect(Array.from(output.slice(9 * k + 6, 9 * k + 9))).toEqual([0, 0, 0]);
    }
  });

  it("animated SVG: core's animatedSceneSvg byte for byte, one moving group per object", () => {
    const svg = readFileSync(exportTo("convoy.svg"), "utf8");
    expect(svg).toBe(animatedSceneSvg(scene).svg);
    expect([...svg.matchAll(/<g class="moving-object" data-object="(\d)"/g)].map((m) => m[1])).toEqual([
      "0",
      "1",
      "2",
    ]);
  });
});
