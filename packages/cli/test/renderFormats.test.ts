import { readdirSync, readFileSync } from "node:fs";
import { join } from "node:path";
import { describe, expect, it } from "vitest";
import { containerOf, probeVideo, readAviHeader } from "../../../scripts/test/media.js";
import { animlab, root, scratch } from "./runAnimlab.js";

// Issue 13 §2: AVI (Motion JPEG) output, FFD line drawings as .svg, options named as typed,
// `export --time` within the animation. The built executable, on the repository's examples.
const example = (name: string) => join(root, "examples", name);
const reference = example("path-reference.json");
const rod = example("ffd-twisting-rod.json");

describe("animlab render -o x.avi: Motion JPEG in AVI through the bundled ffmpeg", () => {
  it("the tension sweep: 12 frames at 11 fps, 320 × 240, read back by ffmpeg and from the RIFF headers", () => {
    const dir = scratch("avi");
    const out = join(dir, "sweep.avi");
    const args = ["--size", "320x240", "--fps", "11", "--duration", "1"];
    const { code, stderr } = animlab(["render", reference, "--animate", "tension", "-o", out, ...args]);
    expect(code, stderr).toBe(0);
    expect(stderr.trim().split("\n").pop()).toBe(`wrote ${out} (12 frames, 320 × 240 px, 11 fps)`);
    const bytes = readFileSync(out);
    expect(containerOf(bytes)).toBe("avi");
    const probe = probeVideo(out);
    expect(probe).toMatchObject({ codec: "mjpeg", width: 320, height: 240, frameCount: 12, fps: 11 });
    expect(probe.distinctFrames).toBeGreaterThan(6);
    const header = readAviHeader(bytes);
    expect(header).toMatchObject({
      totalFrames: 12,
      width: 320,
      height: 240,
      streamType: "vids",
      handler: "MJPG",
      length: 12,
      frameChunks: 12,
    });
    expect(header.rate / header.scale).toBe(11);
    expect(header.microSecPerFrame).toBe(Math.round(1e6 / 11));
    expect(readdirSync(dir)).toEqual(["sweep.avi"]);
  });

  it("a morph scene at its own 24 fps, odd sizes allowed, the same bytes every time", () => {
    const dir = scratch("avi-morph");
    const scene = example("morph-rectangles.json");
    for (const name of ["a.avi", "b.avi"]) {
      const run = animlab(["render", scene, "-o", join(dir, name), "--size", "161x121", "-q"]);
      expect(run.code, run.stderr).toBe(0);
    }
    const probe = probeVideo(join(dir, "a.avi"));
    expect(probe).toMatchObject({ codec: "mjpeg", width: 161, height: 121, fps: 24 });
    expect(probe.frameCount).toBe(readAviHeader(readFileSync(join(dir, "a.avi"))).totalFrames);
    expect(readFileSync(join(dir, "a.avi")).equals(readFileSync(join(dir, "b.avi")))).toBe(true);
  });
});

describe("animlab render ffd.json -o x.svg: the figures' line drawing", () => {
  it("draws the mesh wire and the 3 × 5 × 3 lattice at time 0, and at frame N", () => {
    const dir = scratch("ffd-svg");
    const start = join(dir, "rod.svg");
    const run = animlab(["render", rod, "-o", start]);
    expect(run.code, run.stderr).toBe(0);
    expect(run.stderr).toBe(`wrote ${start} (line drawing at t = 0 s, 800 × 600 px)\n`);
    const svg = readFileSync(start, "utf8");
    expect(svg.startsWith("<svg")).toBe(true);
    expect(svg).toContain('width="800"');
    // The rod's 2 × 4 × 2 divisions: 3 · 5 · 3 = 45 control points, drawn as circles.
    expect(svg.match(/<circle/g)?.length).toBe(45);
    const end = join(dir, "end.svg");
    const last = animlab(["render", rod, "-o", end, "--frames", "96", "--size", "400x300"]);
    expect(last.code, last.stderr).toBe(0);
    expect(last.stderr).toBe(`wrote ${end} (line drawing at t = 4 s, 400 × 300 px)\n`);
    expect(readFileSync(end, "utf8")).not.toBe(svg);
  });

  it("refuses a frame range and a frame past the end, naming the option as typed", () => {
    const dir = scratch("ffd-svg-bad");
    const range = animlab(["render", rod, "-o", join(dir, "x.svg"), "--frames", "1:3"]);
    expect(range.code).toBe(2);
    expect(range.stderr).toMatch(/^animlab: --frames 1:3: an \.svg is one frame; give one frame number/);
    const past = animlab(["render", rod, "-o", join(dir, "x.svg"), "--frames", "97"]);
    expect(past.code).toBe(2);
    expect(past.stderr).toBe("animlab: --frames 97: the first frame must be an integer in [0, 96]; got 97\n");
    expect(readdirSync(dir)).toEqual([]);
  });
});

describe("options named as the user typed them", () => {
  it("--frames 36:36 past a 25-frame morph names --frames 36:36 and the first frame, not firstFrame", () => {
    const run = animlab([
      "render",
      example("morph-rectangles.json"),
      "-o",
      join(scratch("opt"), "x.gif"),
      "--frames",
      "36:36",
    ]);
    expect(run.code).toBe(2);
    expect(run.stderr).toBe(
      "animlab: --frames 36:36: the first frame must be an integer in [0, 24]; got 36\n",
    );
    expect(run.stderr).not.toMatch(/firstFrame/);
  });

  it("--size 8x8 names the width", () => {
    const run = animlab([
      "render",
      reference,
      "--animate",
      "tension",
      "-o",
      join(scratch("opt"), "x.gif"),
      "--size",
      "8x8",
    ]);
    expect(run.code).toBe(2);
    expect(run.stderr).toBe(
      "animlab: --size 8x8: the width must be an integer number of pixels in [16, 8192]; got 8\n",
    );
  });

  it("export --time past the end is an error naming the range; the end itself is allowed", () => {
    const dir = scratch("export-time");
    const past = animlab(["export", rod, "-o", join(dir, "x.obj"), "--time", "4.5"]);
    expect(past.code).toBe(2);
    expect(past.stderr).toBe(
      'animlab: --time 4.5: expected seconds from 0 to 4 (the scene\'s animation runs from 0 to its duration, 4 s); that is past the end; got "4.5"\n',
    );
    expect(readdirSync(dir)).toEqual([]);
    expect(animlab(["export", rod, "-o", join(dir, "end.obj"), "--time", "4", "-q"]).code).toBe(0);
  });
});
