import { readFileSync } from "node:fs";
import { join } from "node:path";
import {
  animatedSceneSvg,
  buildSceneMorph,
  buildSceneMotion,
  type MorphScene,
  type MotionScene,
  parseScene,
} from "@animlab/core";
import { NodeIO } from "@gltf-transform/core";
import { validateBytes } from "gltf-validator";
import { Quaternion, Vector3 } from "three";
import { describe, expect, it } from "vitest";
import { animlab, root, scratch as scratchDir } from "./runAnimlab.js";

// `animlab export` of morph and motion scenes (animated SVG, glTF animations), and the Khronos
// validator (gltf-validator) on every glTF/GLB animlab exports, FFD's included: 0 errors.
const example = (name: string) => join(root, "examples", name);
const scene = (name: string) => parseScene(JSON.parse(readFileSync(example(name), "utf8")));
const scratch = () => scratchDir("animated-export");

async function expectValid(file: string): Promise<void> {
  const report = await validateBytes(new Uint8Array(readFileSync(file)));
  const errors = report.issues.messages.filter((m) => m.severity === 0);
  expect(errors.map((m) => `${m.code} at ${m.pointer}: ${m.message}`)).toEqual([]);
  expect(report.issues.numErrors).toBe(0);
  expect(report.issues.numWarnings).toBe(0);
}

function exportScene(name: string, output: string, ...extra: string[]): string {
  const out = join(scratch(), output);
  const run = animlab(["export", example(name), "-o", out, ...extra]);
  expect(run.stderr).toMatch(/^wrote /);
  expect(run.code).toBe(0);
  return out;
}

describe("animlab export: animated SVG", { timeout: 120_000 }, () => {
  it("writes core's animatedSceneSvg byte for byte, for a morph and a motion", () => {
    for (const name of ["morph-house-star.json", "motion-car-road.json"]) {
      const out = exportScene(name, "a.svg");
      expect(readFileSync(out, "utf8")).toBe(animatedSceneSvg(scene(name) as MorphScene | MotionScene).svg);
    }
    const out = exportScene("motion-car-road.json", "b.svg", "--fps", "5", "--duration", "2");
    const svg = readFileSync(out, "utf8");
    expect(/values="([^"]*)"/.exec(svg)![1]!.split(";")).toHaveLength(11);
    expect(svg).toContain('dur="2s"');
  });

  it("refuses what does not apply, naming the option", () => {
    const dir = scratch();
    const refuse = (args: string[], message: RegExp) => {
      const run = animlab(["export", example("motion-car-road.json"), ...args]);
      expect(run.code).toBe(2);
      expect(run.stderr).toMatch(message);
    };
    refuse(["-o", join(dir, "x.obj")], /unsupported export type "\.obj" for a motion scene; use \.svg/);
    refuse(["-o", join(dir, "x.svg"), "--time", "1"], /--time picks one pose of an FFD mesh/);
    refuse(
      ["-o", join(dir, "x.svg"), "--interpolation", "cubic"],
      /--interpolation cubic applies to the glTF export of a motion/,
    );
    refuse(
      ["-o", join(dir, "x.glb"), "--interpolation", "smooth"],
      /--interpolation: expected linear or cubic; got "smooth"/,
    );
    refuse(["-o", join(dir, "x.glb"), "--fps", "0"], /^animlab: --fps: fps must be/m);
  });
});

describe("animlab export: glTF animations, checked by the Khronos validator", { timeout: 180_000 }, () => {
  it("motion: translation and rotation channels at the frame times, positions from core's arc-length timing", async () => {
    const motion = scene("motion-car-road.json") as MotionScene;
    const out = exportScene("motion-car-road.json", "car.glb");
    await expectValid(out);
    const document = await new NodeIO().readBinary(new Uint8Array(readFileSync(out)));
    const [animation] = document.getRoot().listAnimations();
    const channels = animation!.listChannels();
    expect(channels.map((c) => [c.getTargetPath(), c.getSampler()!.getInterpolation()])).toEqual([
      ["translation", "LINEAR"],
      ["rotation", "LINEAR"],
    ]);
    const times = channels[0]!.getSampler()!.getInput()!.getArray()!;
    const translations = channels[0]!.getSampler()!.getOutput()!.getArray()!;
    const rotations = channels[1]!.getSampler()!.getOutput()!.getArray()!;
    expect(times).toHaveLength(motion.motion.duration * motion.motion.fps + 1);
    const { motion: m } = buildSceneMotion(motion);
    for (let k = 0; k < times.length; k++) {
      const sample = m.sampleAt((k / (times.length - 1)) * motion.motion.duration);
      expect(times[k]).toBe(Math.fround((k / (times.length - 1)) * motion.motion.duration));
      expect([translations[3 * k], translations[3 * k + 1], translations[3 * k + 2]]).toEqual(
        [sample.position[0]!, sample.position[1]!, 0].map(Math.fround),
      );
      // 2D: the model's X (forward) along the heading, its Y (roof) out of the picture (+Z).
      const h = sample.heading!;
      const q = [...rotations.slice(4 * k, 4 * k + 4)];
      const turn = new Quaternion(q[0], q[1], q[2], q[3]);
      const forward = new Vector3(1, 0, 0).applyQuaternion(turn);
      const roof = new Vector3(0, 1, 0).applyQuaternion(turn);
      expect(forward.distanceTo(new Vector3(Math.cos(h), Math.sin(h), 0))).toBeLessThan(1e-6);
      expect(roof.distanceTo(new Vector3(0, 0, 1))).toBeLessThan(1e-6);
      if (k > 0) {
        const dot = q.reduce((s, v, i) => s + v * rotations[4 * (k - 1) + i]!, 0);
        expect(dot).toBeGreaterThan(0);
      }
    }
  });

  it("motion, CUBICSPLINE: each key's in- and out-tangent is the motion's velocity (ds/dt along the unit tangent)", async () => {
    const motion = scene("motion-flight-3d.json") as MotionScene;
    const out = exportScene("motion-flight-3d.json", "flight.gltf", "--interpolation", "cubic");
    await expectValid(out);
    const document = await new NodeIO().readJSON({
      json: JSON.parse(readFileSync(out, "utf8")),
      resources: {},
    });
    const sampler = document.getRoot().listAnimations()[0]!.listChannels()[0]!.getSampler()!;
    expect(sampler.getInterpolation()).toBe("CUBICSPLINE");
    const values = sampler.getOutput()!.getArray()!;
    const count = sampler.getInput()!.getCount();
    const { motion: m } = buildSceneMotion(motion);
    for (const k of [0, Math.floor(count / 3), count - 1]) {
      const sample = m.sampleAt((k / (count - 1)) * motion.motion.duration);
      const velocity = sample.tangent.map((t) => Math.fround(t * sample.speed));
      expect([...values.slice(9 * k, 9 * k + 3)]).toEqual(velocity);
      expect([...values.slice(9 * k + 3, 9 * k + 6)]).toEqual(sample.position.map(Math.fround));
      expect([...values.slice(9 * k + 6, 9 * k + 9)]).toEqual(velocity);
    }
  });

  it("morph: one morph target per frame, LINEAR weights e_k at frame k's time, frame k = core's in-between", async () => {
    const morph = scene("morph-house-star.json") as MorphScene;
    const out = exportScene("morph-house-star.json", "house.glb");
    await expectValid(out);
    const document = await new NodeIO().readBinary(new Uint8Array(readFileSync(out)));
    const [mesh] = document.getRoot().listMeshes();
    const primitive = mesh!.listPrimitives()[0]!;
    expect(primitive.getMode()).toBe(2); // LINE_LOOP: the scene is closed
    const targets = primitive.listTargets();
    const sampler = document.getRoot().listAnimations()[0]!.listChannels()[0]!.getSampler()!;
    expect(sampler.getInterpolation()).toBe("LINEAR");
    const count = sampler.getInput()!.getCount();
    expect(targets).toHaveLength(count);
    const weights = sampler.getOutput()!.getArray()!;
    const built = buildSceneMorph(morph);
    const base = primitive.getAttribute("POSITION")!.getArray()!;
    const t0 = morph.keyframes[0]!.time;
    const span = morph.keyframes.at(-1)!.time - t0;
    for (const k of [0, 7, count - 1]) {
      expect([...weights.slice(k * count, (k + 1) * count)]).toEqual(
        Array.from({ length: count }, (_, i) => +(i === k)),
      );
      const d = targets[k]!.getAttribute("POSITION")!.getArray()!;
      const points = built.frameAt(t0 + (span * k) / (count - 1)).points;
      for (let i = 0; i < built.pointCount; i++) {
        // base + displacement, summed in float32 as a reader does: within one float32 step.
        for (let axis = 0; axis < 2; axis++) {
          const value = Math.fround(base[3 * i + axis]! + d[3 * i + axis]!);
          expect(Math.abs(value - points[2 * i + axis]!)).toBeLessThanOrEqual(
            4e-7 * Math.max(1, Math.abs(points[2 * i + axis]!)),
          );
        }
      }
    }
  });

  it("FFD exports pass too: one frame and --animation, .glb and .gltf", async () => {
    const rod = "ffd-twisting-rod.json";
    await expectValid(exportScene(rod, "rod.glb"));
    await expectValid(exportScene(rod, "rod-animation.glb", "--animation", "--fps", "6"));
    await expectValid(exportScene(rod, "rod.gltf", "--animation", "--fps", "4", "--duration", "1"));
  });
});
