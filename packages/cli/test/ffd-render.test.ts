import { spawnSync } from "node:child_process";
import { existsSync, readdirSync, readFileSync, writeFileSync } from "node:fs";
import { join } from "node:path";
import { inflateSync } from "node:zlib";
import { describe, expect, it } from "vitest";
import { decodeGif, distinctFrames } from "../../../scripts/test/media.js";
import { animlab, root, scratch as scratchDir, startAnimlab } from "./runAnimlab.js";

// `animlab render` of FFD scenes: three.js in headless Chromium (/usr/bin/chromium here), run
// through the built executable. Small pictures and few frames keep it fast.
const rod = join(root, "examples", "ffd-twisting-rod.json");
const teapot = join(root, "examples", "ffd-teapot-squash.json");

const scratch = () => scratchDir("ffd-render");

/**
 * A PNG decoder for 8-bit RGB or RGBA, non-interlaced (what Chromium writes): the IDAT chunks
 * inflated with node:zlib and each row unfiltered (PNG spec §9: None, Sub, Up, Average, Paeth).
 */
function decodePng(bytes: Buffer): { width: number; height: number; rgba: Uint8Array } {
  expect(bytes.subarray(0, 8)).toEqual(Buffer.from([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a]));
  let offset = 8;
  let width = 0;
  let height = 0;
  let channels = 0;
  const data: Buffer[] = [];
  while (offset < bytes.length) {
    const length = bytes.readUInt32BE(offset);
    const type = bytes.subarray(offset + 4, offset + 8).toString("ascii");
    const body = bytes.subarray(offset + 8, offset + 8 + length);
    if (type === "IHDR") {
      width = body.readUInt32BE(0);
      height = body.readUInt32BE(4);
      expect(body[8]).toBe(8); // bit depth
      expect([2, 6]).toContain(body[9]); // RGB or RGBA
      expect(body[12]).toBe(0); // not interlaced
      channels = body[9] === 6 ? 4 : 3;
    } else if (type === "IDAT") data.push(body);
    offset += 12 + length;
  }
  const raw = inflateSync(Buffer.concat(data));
  const stride = width * channels;
  const rows = new Uint8Array(height * stride);
  for (let y = 0; y < height; y++) {
    const filter = raw[y * (stride + 1)]!;
    for (let x = 0; x < stride; x++) {
      const value = raw[y * (stride + 1) + 1 + x]!;
      const a = x >= channels ? rows[y * stride + x - channels]! : 0;
      const b = y > 0 ? rows[(y - 1) * stride + x]! : 0;
      const c = x >= channels && y > 0 ? rows[(y - 1) * stride + x - channels]! : 0;
      const p = a + b - c;
      const paeth =
        Math.abs(p - a) <= Math.abs(p - b) && Math.abs(p - a) <= Math.abs(p - c)
          ? a
          : Math.abs(p - b) <= Math.abs(p - c)
            ? b
            : c;
      const predictor = [0, a, b, (a + b) >> 1, paeth][filter]!;
      rows[y * stride + x] = (value + predictor) & 0xff;
    }
  }
  const rgba = new Uint8Array(width * height * 4);
  for (let i = 0; i < width * height; i++) {
    rgba.set(rows.subarray(i * channels, i * channels + 3), 4 * i);
    rgba[4 * i + 3] = channels === 4 ? rows[i * channels + 3]! : 255;
  }
  return { width, height, rgba };
}

/** Pixels of the lit mesh (#8fb3d9: blue above red, not the grey background) and of the red lattice (#d62728). */
function meshAndLattice(rgba: Uint8Array): { mesh: number; lattice: number } {
  let mesh = 0;
  let lattice = 0;
  for (let i = 0; i < rgba.length; i += 4) {
    const [r, g, b] = [rgba[i]!, rgba[i + 1]!, rgba[i + 2]!];
    if (b > r + 30 && b > g) mesh++;
    if (r > 150 && g < 90 && b < 90) lattice++;
  }
  return { mesh, lattice };
}

describe("animlab render of an FFD scene (three.js in headless Chromium)", { timeout: 120_000 }, () => {
  it("writes a PNG of the requested size showing the lit mesh and the lattice", () => {
    const out = join(scratch(), "rod.png");
    const run = animlab(["render", rod, "-o", out, "--size", "320x240"]);
    expect(run.stderr).toBe(`wrote ${out} (320 × 240 px)\n`);
    expect(run.code).toBe(0);
    const { width, height, rgba } = decodePng(readFileSync(out));
    expect([width, height]).toEqual([320, 240]);
    const { mesh, lattice } = meshAndLattice(rgba);
    // The rod covers about a tenth of the picture; the lattice's spheres and edges a little.
    expect(mesh).toBeGreaterThan(2000);
    expect(lattice).toBeGreaterThan(200);
    // The background is the scene's #f4f5f7.
    expect(Array.from(rgba.subarray(0, 3))).toEqual([0xf4, 0xf5, 0xf7]);
  });

  it("writes a PNG of one frame with --frames N: the bent rod at t = 4 s differs from t = 0", () => {
    const dir = scratch();
    const start = join(dir, "start.png");
    const end = join(dir, "end.png");
    expect(animlab(["render", rod, "-o", start, "--size", "160x120", "-q"]).code).toBe(0);
    expect(animlab(["render", rod, "-o", end, "--size", "160x120", "--frames", "96", "-q"]).code).toBe(0);
    const a = decodePng(readFileSync(start));
    const b = decodePng(readFileSync(end));
    expect([b.width, b.height]).toEqual([160, 120]);
    let differing = 0;
    for (let i = 0; i < a.rgba.length; i += 4)
      if (a.rgba[i] !== b.rgba[i] || a.rgba[i + 2] !== b.rgba[i + 2]) differing++;
    expect(differing).toBeGreaterThan(500);
    expect(meshAndLattice(b.rgba).mesh).toBeGreaterThan(150);
  });

  it("writes a GIF with every frame at the scene's timing (or --fps); the teapot squashes, so frames differ", () => {
    const out = join(scratch(), "teapot.gif");
    const run = animlab(["render", teapot, "-o", out, "--size", "160x120", "--fps", "2", "-q"]);
    expect(run.code).toBe(0);
    expect(run.stderr).toBe("");
    const gif = decodeGif(new Uint8Array(readFileSync(out)));
    expect([gif.width, gif.height]).toEqual([160, 120]);
    // 3 s at 2 fps, both ends shown: 7 frames.
    expect(gif.frames).toHaveLength(7);
    expect(distinctFrames(gif.frames)).toBeGreaterThanOrEqual(6);
    for (const frame of [gif.frames[0]!, gif.frames[3]!])
      expect(meshAndLattice(frame).mesh).toBeGreaterThan(300);
  });

  it("writes a PNG sequence of a frame range, numbered by animation frame", () => {
    const out = join(scratch(), "frames");
    const run = animlab(["render", rod, "-o", `${out}/`, "--size", "96x64", "--frames", "47:48", "-q"]);
    expect(run.code).toBe(0);
    expect(readdirSync(out).sort()).toEqual(["frame-0047.png", "frame-0048.png"]);
    const first = decodePng(readFileSync(join(out, "frame-0047.png")));
    const second = decodePng(readFileSync(join(out, "frame-0048.png")));
    expect([first.width, first.height]).toEqual([96, 64]);
    expect(Buffer.from(first.rgba).equals(Buffer.from(second.rgba))).toBe(false);
  });

  it("colours the vertices where the mesh folds over (Jacobian <= 0) red when display.showFoldOver is on", () => {
    const dir = scratch();
    // A 2 x 2 x 2 lattice whose two top corners are pulled down through the rod: the top folds.
    const scene = (showFoldOver: boolean) => ({
      version: 1,
      kind: "ffd",
      mesh: { type: "builtin", name: "cylinder", resolution: 24 },
      lattice: { divisions: [1, 1, 1] },
      animation: {
        duration: 1,
        fps: 1,
        keyframes: [
          {
            time: 0,
            moves: [
              { point: [1, 1, 1], offset: [-2.5, -6, -2.5] },
              { point: [1, 1, 0], offset: [-2.5, -6, 0] },
            ],
          },
        ],
      },
      display: { showLattice: false, showFoldOver },
    });
    writeFileSync(join(dir, "fold.json"), JSON.stringify(scene(true)));
    writeFileSync(join(dir, "plain.json"), JSON.stringify(scene(false)));
    const summary = JSON.parse(animlab(["sample", join(dir, "fold.json"), "--summary"]).stdout);
    expect(summary.frames[0].foldedVertices).toBeGreaterThan(100);
    const red = (file: string) => {
      const { rgba } = decodePng(readFileSync(file));
      let count = 0;
      for (let i = 0; i < rgba.length; i += 4)
        if (rgba[i]! > 120 && rgba[i + 1]! < 60 && rgba[i + 2]! < 60) count++;
      return count;
    };
    for (const name of ["fold", "plain"])
      expect(
        animlab(["render", join(dir, `${name}.json`), "-o", join(dir, `${name}.png`), "--size", "320x240"])
          .code,
      ).toBe(0);
    expect(red(join(dir, "fold.png"))).toBeGreaterThan(300);
    expect(red(join(dir, "plain.png"))).toBe(0);
  });

  it("stops on Ctrl-C (SIGINT) with exit 1, leaves no partial output and no Chromium running", async () => {
    const dir = scratch();
    const out = join(dir, "long.gif");
    // Interrupted at the first progress line: frames are being drawn in Chromium.
    const run = await startAnimlab(["render", rod, "-o", out, "--size", "96x64", "--duration", "60"]);
    // Chromium, started by the CLI (playwright-core), is its child while frames are drawn.
    const browsers = spawnSync("ps", ["-o", "pid=,comm=", "--ppid", String(run.child.pid)], {
      encoding: "utf8",
    })
      .stdout.trim()
      .split("\n")
      .filter((line) => /chrom/i.test(line))
      .map((line) => Number(line.trim().split(/\s+/)[0]));
    expect(browsers.length).toBeGreaterThan(0);
    const { code, stderr } = await run.interrupt();
    expect(code).toBe(1);
    expect(stderr.trim().split("\n").pop()).toBe("animlab: interrupted (SIGINT); nothing was written");
    expect(readdirSync(dir)).toEqual([]);
    // The CLI closed the browser before exiting.
    const alive = (pid: number) => {
      try {
        process.kill(pid, 0);
        return true;
      } catch {
        return false;
      }
    };
    expect(browsers.filter(alive)).toEqual([]);
  });

  it("exits 1 with how to install Chromium when there is none, and writes nothing", () => {
    const out = join(scratch(), "rod.png");
    const run = animlab(["render", rod, "-o", out], { CHROMIUM_PATH: "/nonexistent" });
    expect(run.code).toBe(1);
    expect(run.stderr).toBe(
      "animlab: FFD scenes are rendered by three.js in headless Chromium, and there is no Chromium at CHROMIUM_PATH=/nonexistent: install it (apt-get install chromium, or npx playwright install chromium) and set CHROMIUM_PATH to its executable\n",
    );
    expect(existsSync(out)).toBe(false);
  });

  it("refuses other picture types, --animate, --scale and animation options on a PNG before starting Chromium (exit 2)", () => {
    const dir = scratch();
    const cases: [string[], RegExp][] = [
      [
        // .svg is the line drawing since issue 13 (renderFormats.test.ts); a .pdf is still refused.
        ["-o", join(dir, "x.pdf")],
        /FFD scenes are drawn in 3D \(three\.js in headless Chromium\); write \.png or \.gif/,
      ],
      [
        ["-o", join(dir, "x.gif"), "--animate", "tension"],
        /--animate: an FFD scene is animated by its own lattice/,
      ],
      [["-o", join(dir, "x.png"), "--scale", "2"], /--scale applies to 2D pictures; use --size/],
      [
        ["-o", join(dir, "x.png"), "--fps", "5"],
        /--fps applies to an animated output .* or to a \.png with --frames N only/,
      ],
      [
        ["-o", join(dir, "x.png"), "--frames", "0:3"],
        /--frames 0:3: a \.png is one frame; give one frame number/,
      ],
      [
        ["-o", join(dir, "x.png"), "--frames", "97"],
        // Named as typed (issue 13 §2), not by core's field name firstFrame.
        /--frames 97: the first frame must be an integer in \[0, 96\]; got 97/,
      ],
      [
        ["-o", join(dir, "x.mp4"), "--size", "321x240"],
        /MP4 \(H\.264, 4:2:0\) needs an even width and height/,
      ],
      [["-o", join(dir, "x.gif"), "--frames", "0:500"], /--frames 0:500: the last frame must be/],
    ];
    for (const [args, message] of cases) {
      // Chromium missing too: these are found first.
      const run = animlab(["render", rod, ...args], { CHROMIUM_PATH: "/nonexistent" });
      expect(run.code, args.join(" ")).toBe(2);
      expect(run.stderr).toMatch(message);
    }
    // A bad mesh file is bad input (exit 2) even without Chromium.
    writeFileSync(join(dir, "bad.obj"), "v 0 0 nan\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    writeFileSync(
      join(dir, "bad.json"),
      JSON.stringify({ version: 1, kind: "ffd", mesh: { type: "file", path: "bad.obj" } }),
    );
    const bad = animlab(["render", join(dir, "bad.json"), "-o", join(dir, "bad.png")], {
      CHROMIUM_PATH: "/nonexistent",
    });
    expect(bad.code).toBe(2);
    expect(bad.stderr).toMatch(/bad\.obj: .*not a finite number/);
    expect(readdirSync(dir).sort()).toEqual(["bad.json", "bad.obj"]);
  });
});
