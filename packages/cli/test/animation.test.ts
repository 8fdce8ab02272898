import { existsSync, mkdirSync, readdirSync, readFileSync, writeFileSync } from "node:fs";
import { join } from "node:path";
import { describe, expect, it } from "vitest";
import { containerOf, decodeGif, distinctFrames, pngSize, probeVideo } from "../../../scripts/test/media.js";
import { animlab, root, scratch as scratchDir, startAnimlab } from "./runAnimlab.js";

// `animlab render --animate`: the built executable run as a user would, on the repository's
// examples. Small pictures (320 × 240) and 12 frames keep it fast.
const reference = join(root, "examples", "path-reference.json");
const small = ["--size", "320x240", "--fps", "11", "--duration", "1"]; // 12 frames, τ = 0, 1/11, …, 1

const scratch = () => scratchDir("anim");

/** `animlab render <path-reference> --animate tension -o <out> ...options`: the tension sweep. */
const sweep = (out: string, options: string[], env?: NodeJS.ProcessEnv) =>
  animlab(["render", reference, "--animate", "tension", "-o", out, ...options], env);

/** Pixels of the picture: ink (not near-white) and the control points' red #d62728. */
function inkAndRed(rgba: Uint8Array): { ink: number; red: number } {
  let ink = 0;
  let red = 0;
  for (let i = 0; i < rgba.length; i += 4) {
    const [r, g, b] = [rgba[i]!, rgba[i + 1]!, rgba[i + 2]!];
    if (r < 200 || g < 200 || b < 200) ink++;
    if (r > 180 && g < 80 && b < 80) red++;
  }
  return { ink, red };
}

describe("animlab render --animate tension: GIF", () => {
  it("writes a GIF of the expected frames and size whose frames differ", () => {
    const dir = scratch();
    const out = join(dir, "sweep.gif");
    const { code, stderr } = sweep(out, small);
    expect(code).toBe(0);
    expect(stderr.trim().split("\n").pop()).toBe(`wrote ${out} (12 frames, 320 × 240 px, 11 fps)`);
    const gif = decodeGif(readFileSync(out));
    expect([gif.width, gif.height]).toEqual([320, 240]);
    expect(gif.frames.length).toBe(12);
    expect(distinctFrames(gif.frames)).toBe(12);
    for (const frame of gif.frames) {
      const { ink, red } = inkAndRed(frame);
      expect(ink).toBeGreaterThan(2000); // curve, grain points, labels, caption
      expect(red).toBeGreaterThan(500); // the 8 control points, in every frame
    }
    // 100 / 11 hundredths per frame, rounded without drift: 9 or 10, 100 in all for 11 frames.
    expect(gif.delays.every((d) => d === 9 || d === 10)).toBe(true);
    expect(gif.delays.slice(0, 11).reduce((a, b) => a + b, 0)).toBe(100);
    expect(gif.loopCount).toBeNull(); // not a loop: plays once, ending on τ = 1
    expect(readdirSync(dir)).toEqual(["sweep.gif"]);
  });

  it("leaves the end frame out of a loop, which repeats forever", () => {
    const out = join(scratch(), "loop.gif");
    expect(sweep(out, [...small, "--loop"]).code).toBe(0);
    const gif = decodeGif(readFileSync(out));
    expect(gif.frames.length).toBe(11);
    expect(gif.loopCount).toBe(0);
  });

  it("gives the same bytes every time", () => {
    const dir = scratch();
    for (const name of ["a.gif", "b.gif"]) {
      expect(sweep(join(dir, name), small).code).toBe(0);
    }
    expect(readFileSync(join(dir, "a.gif")).equals(readFileSync(join(dir, "b.gif")))).toBe(true);
  });

  it("renders the scene's display size by default and a frame range on request", () => {
    const out = join(scratch(), "range.gif");
    const result = sweep(out, ["--frames", "70:72", "-q"]);
    expect(result.code).toBe(0);
    expect(result.stderr).toBe("");
    const gif = decodeGif(readFileSync(out));
    expect([gif.width, gif.height, gif.frames.length]).toEqual([800, 600, 3]);
  });

  it("refuses to overwrite without --force and keeps the old file", () => {
    const dir = scratch();
    const out = join(dir, "keep.gif");
    writeFileSync(out, "precious");
    const refused = sweep(out, small);
    expect(refused.code).toBe(2);
    expect(refused.stderr).toBe(`animlab: ${out} exists; pass --force to overwrite it\n`);
    expect(readFileSync(out, "utf8")).toBe("precious");
    expect(sweep(out, [...small, "-f", "-q"]).code).toBe(0);
    expect(decodeGif(readFileSync(out)).frames.length).toBe(12);
    expect(readdirSync(dir)).toEqual(["keep.gif"]);
  });
});

describe("animlab render --animate tension: video", () => {
  for (const [format, codec] of [
    ["mp4", "h264"],
    ["webm", "vp9"],
  ] as const) {
    it(`writes ${format.toUpperCase()} (${codec}) with the expected frames and size`, () => {
      const dir = scratch();
      const out = join(dir, `sweep.${format}`);
      const { code, stderr } = sweep(out, small);
      expect(code, stderr).toBe(0);
      expect(containerOf(readFileSync(out))).toBe(format);
      const probe = probeVideo(out);
      expect(probe).toMatchObject({ codec, pixelFormat: "yuv420p", width: 320, height: 240, frameCount: 12 });
      expect(probe.distinctFrames).toBeGreaterThan(6);
      expect(readdirSync(dir)).toEqual([`sweep.${format}`]);
    });
  }

  it("refuses an odd size for MP4 before rendering", () => {
    const dir = scratch();
    const result = sweep(join(dir, "odd.mp4"), ["--size", "321x240"]);
    expect(result.code).toBe(2);
    expect(result.stderr).toBe(
      "animlab: --size 321x240: MP4 (H.264, 4:2:0) needs an even width and height\n",
    );
    expect(readdirSync(dir)).toEqual([]);
  });

  it("exits 1 and leaves nothing when ffmpeg fails or is missing", () => {
    const dir = scratch();
    const out = join(dir, "broken.mp4");
    const failing = sweep(out, [...small, "-q"], {
      ANIMLAB_FFMPEG: "/bin/false",
    });
    expect(failing.code).toBe(1);
    expect(failing.stderr).toMatch(/^animlab: .*broken\.mp4: ffmpeg (stopped|exited with code 1)/);
    const missing = sweep(out, small, {
      ANIMLAB_FFMPEG: join(dir, "no-such-ffmpeg"),
    });
    expect(missing.code).toBe(1);
    expect(missing.stderr).toBe(
      `animlab: ANIMLAB_FFMPEG=${join(dir, "no-such-ffmpeg")}: not an executable file\n`,
    );
    expect(readdirSync(dir)).toEqual([]);
  });
});

describe("animlab render --animate tension: PNG sequence", () => {
  it("writes frame-0000.png … of the right size into a new directory", () => {
    const dir = scratch();
    const out = join(dir, "frames");
    const { code } = sweep(`${out}/`, [...small, "-q"]);
    expect(code).toBe(0);
    const files = readdirSync(out);
    expect(files).toEqual(Array.from({ length: 12 }, (_, i) => `frame-${String(i).padStart(4, "0")}.png`));
    for (const file of files)
      expect(pngSize(readFileSync(join(out, file)))).toEqual({ width: 320, height: 240 });
    expect(readFileSync(join(out, "frame-0000.png")).equals(readFileSync(join(out, "frame-0011.png")))).toBe(
      false,
    );
    expect(readdirSync(dir)).toEqual(["frames"]);
  });

  it("numbers a range's files by their frame in the animation", () => {
    const out = join(scratch(), "part");
    expect(sweep(`${out}/`, [...small, "--frames", "3:5"]).code).toBe(0);
    expect(readdirSync(out)).toEqual(["frame-0003.png", "frame-0004.png", "frame-0005.png"]);
  });

  it("gives the same bytes every time", () => {
    const dir = scratch();
    for (const name of ["a", "b"]) {
      sweep(`${join(dir, name)}/`, [...small, "-q"]);
    }
    for (const file of readdirSync(join(dir, "a"))) {
      expect(readFileSync(join(dir, "a", file)).equals(readFileSync(join(dir, "b", file)))).toBe(true);
    }
  });

  it("fills an existing empty directory, and replaces earlier frames only with --force", () => {
    const dir = scratch();
    const out = join(dir, "frames");
    mkdirSync(out);
    expect(sweep(out, [...small, "-q"]).code).toBe(0);
    expect(readdirSync(out).length).toBe(12);
    const refused = sweep(out, small);
    expect(refused.code).toBe(2);
    expect(refused.stderr).toBe(`animlab: ${out} is not empty; pass --force to replace its frames\n`);
    const replaced = sweep(out, ["--size", "64x48", "--fps", "2", "--duration", "1", "--force", "-q"]);
    expect(replaced.code).toBe(0);
    expect(readdirSync(out)).toEqual(["frame-0000.png", "frame-0001.png", "frame-0002.png"]);
    expect(pngSize(readFileSync(join(out, "frame-0002.png")))).toEqual({ width: 64, height: 48 });
    expect(readdirSync(dir)).toEqual(["frames"]);
  });

  it("never replaces a directory holding other files, even with --force", () => {
    const out = join(scratch(), "mine");
    mkdirSync(out);
    writeFileSync(join(out, "notes.txt"), "keep me");
    const result = sweep(out, [...small, "--force"]);
    expect(result.code).toBe(2);
    expect(result.stderr).toMatch(
      /holds "notes\.txt", not only frame-NNNN\.png files; it is not replaced even with --force/,
    );
    expect(readdirSync(out)).toEqual(["notes.txt"]);
  });
});

describe("animlab render --animate: progress and interruption", () => {
  it("prints one progress line per tenth when stderr is not a terminal, and nothing with --quiet", () => {
    const dir = scratch();
    const out = join(dir, "p.gif");
    const options = ["--size", "64x48", "--fps", "20", "--duration", "1.95"];
    const { code, stderr } = sweep(out, options);
    expect(code).toBe(0);
    const lines = stderr.trim().split("\n");
    expect(lines.length).toBe(11); // 40 frames: 4/40 … 40/40, then "wrote"
    expect(lines[0]).toMatch(new RegExp(`^rendering ${out}: 4/40 frames \\(10%\\)`));
    expect(lines[9]).toBe(`rendering ${out}: 40/40 frames (100%)`);
    expect(lines[10]).toBe(`wrote ${out} (40 frames, 64 × 48 px, 20 fps)`);
    const quiet = sweep(out, [...options, "--force", "--quiet"]);
    expect(quiet.code).toBe(0);
    expect(quiet.stderr).toBe("");
  });

  it("stops on Ctrl-C (SIGINT) with exit code 1 and leaves no partial output", async () => {
    const dir = scratch();
    const out = join(dir, "long.mp4");
    // Interrupted at the first progress line: frames are being encoded.
    const run = await startAnimlab([
      "render",
      reference,
      "--animate",
      "tension",
      "-o",
      out,
      "--duration",
      "60",
      "--size",
      "320x240",
    ]);
    const { code, stderr } = await run.interrupt();
    expect(code).toBe(1);
    expect(stderr.trim().split("\n").pop()).toBe("animlab: interrupted (SIGINT); nothing was written");
    expect(readdirSync(dir)).toEqual([]);
  });
});

describe("animlab render: bad animation options exit 2 with a one-line reason", () => {
  const cases: [string[], RegExp][] = [
    [["-o", "x.gif"], /a path scene is a still picture; animate it with --animate tension/],
    [
      ["--animate", "wobble", "-o", "x.gif"],
      /--animate: unknown animation "wobble"; a path scene offers --animate tension/,
    ],
    [
      ["--animate", "tension", "-o", "x.svg"],
      /--animate needs an animated output: \.gif, \.mp4, \.webm or a directory\//,
    ],
    [["--animate", "tension", "-o", "x.gif", "--fps", "fast"], /--fps: expected a number; got "fast"/],
    [
      ["--animate", "tension", "-o", "x.gif", "--fps", "0"],
      /--fps: fps must be a finite number in \(0, 240\]; got 0/,
    ],
    [
      ["--animate", "tension", "-o", "x.gif", "--duration", "-2"],
      /--duration: duration must be a finite number in \(0, 3600\]; got -2/,
    ],
    [
      ["--animate", "tension", "-o", "x.gif", "--frames", "9:99"],
      // Named as typed (issue 13 §2), not by core's field name lastFrame.
      /--frames 9:99: the last frame must be an integer in \[9, 72\]; got 99/,
    ],
    [
      ["--animate", "tension", "-o", "x.gif", "--frames", "two"],
      /--frames: expected first:last frame numbers like 0:23/,
    ],
    [
      ["--animate", "tension", "-o", "x.gif", "--size", "8x8"],
      /--size 8x8: the width must be an integer number of pixels in \[16, 8192\]; got 8/,
    ],
    [
      ["--animate", "tension", "-o", "x.gif", "--size", "wide"],
      /--size: expected WIDTHxHEIGHT in pixels, like 640x480; got "wide"/,
    ],
    [
      ["--animate", "tension", "-o", "x.gif", "--scale", "2"],
      /--scale applies to \.png pictures; use --size for an animation/,
    ],
    [["-o", "x.png", "--fps", "12"], /--fps applies to an animated output \(.*\) only/],
    [["-o", "x.png", "--loop"], /--loop applies to an animated output/],
  ];
  for (const [args, message] of cases) {
    it(args.join(" "), () => {
      const dir = scratch();
      const result = animlab(["render", reference, ...args.map((a) => (/^x\./.test(a) ? join(dir, a) : a))]);
      expect(result.code).toBe(2);
      expect(result.stderr).toMatch(message);
      expect(result.stderr.startsWith("animlab: ")).toBe(true);
      expect(result.stderr.trim().split("\n").length).toBe(1);
      expect(readdirSync(dir)).toEqual([]);
    });
  }

  it("lists the animation options in --help", () => {
    const { code, stdout } = animlab(["render", "--help"]);
    expect(code).toBe(0);
    for (const option of [
      "--animate",
      "--fps",
      "--duration",
      "--frames",
      "--size",
      "--loop",
      "--no-loop",
      "--quiet",
    ]) {
      expect(stdout).toContain(option);
    }
    expect(existsSync(join(root, "x.gif"))).toBe(false);
  });
});
