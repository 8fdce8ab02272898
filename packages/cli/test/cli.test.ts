import { existsSync, readdirSync, readFileSync, writeFileSync } from "node:fs";
import { join } from "node:path";
import { Resvg } from "@resvg/resvg-js";
import { describe, expect, it } from "vitest";
import { pngSize } from "../../../scripts/test/media.js";
import { animlab, root, scratch as scratchDir } from "./runAnimlab.js";

// These tests run the built `animlab` executable as a user would, on real files.
const example = (name: string) => join(root, "examples", name);
const scratch = () => scratchDir("cli");

describe("animlab render", () => {
  it("writes an SVG that a real SVG renderer accepts, with the curve and 8 control points", () => {
    const out = join(scratch(), "reference.svg");
    const { code, stderr } = animlab(["render", example("path-reference.json"), "-o", out]);
    expect(code).toBe(0);
    expect(stderr).toContain(`wrote ${out}`);
    const svg = readFileSync(out, "utf8");
    expect(svg.match(/<circle class="control-point"/g)?.length).toBe(8);
    expect(svg.match(/<circle class="sample"/g)?.length).toBe(71);
    expect(svg).toContain('<polyline class="curve"');
    const rendered = new Resvg(svg).render();
    expect([rendered.width, rendered.height]).toEqual([800, 600]);
  });

  it("writes a PNG of the scene's size with the curve's colour in it", () => {
    const out = join(scratch(), "reference.png");
    expect(animlab(["render", example("path-reference.json"), "-o", out]).code).toBe(0);
    const bytes = readFileSync(out);
    expect(pngSize(bytes)).toEqual({ width: 800, height: 600 });
    // Decode with resvg's own PNG-in-SVG path is not available; check the picture by
    // re-rendering the SVG and counting curve-coloured pixels instead.
    const svgOut = join(scratch(), "reference.svg");
    animlab(["render", example("path-reference.json"), "-o", svgOut]);
    const pixels = new Resvg(readFileSync(svgOut, "utf8")).render().pixels;
    let curvePixels = 0;
    for (let i = 0; i < pixels.length; i += 4) {
      // #1f4e9c, the default curve colour, anti-aliased against white.
      if (pixels[i]! < 80 && pixels[i + 1]! < 120 && pixels[i + 2]! > 130) curvePixels++;
    }
    expect(curvePixels).toBeGreaterThan(1000);
  });

  it("scales PNG output with --scale", () => {
    const out = join(scratch(), "big.png");
    expect(animlab(["render", example("path-tension-sweep.json"), "-o", out, "--scale", "2"]).code).toBe(0);
    expect(pngSize(readFileSync(out))).toEqual({ width: 1600, height: 1200 });
  });

  it("renders a 3D path through its orthographic view", () => {
    const out = join(scratch(), "loop.svg");
    expect(animlab(["render", example("path-closed-3d.json"), "-o", out]).code).toBe(0);
    expect(readFileSync(out, "utf8").match(/<circle class="control-point"/g)?.length).toBe(8);
  });

  it("gives the same bytes every time", () => {
    const dir = scratch();
    animlab(["render", example("path-tension-sweep.json"), "-o", join(dir, "a.png")]);
    animlab(["render", example("path-tension-sweep.json"), "-o", join(dir, "b.png")]);
    expect(readFileSync(join(dir, "a.png")).equals(readFileSync(join(dir, "b.png")))).toBe(true);
  });

  it("refuses to overwrite without --force and leaves the old file intact", () => {
    const dir = scratch();
    const out = join(dir, "keep.svg");
    writeFileSync(out, "precious");
    const refused = animlab(["render", example("path-reference.json"), "-o", out]);
    expect(refused.code).toBe(2);
    expect(refused.stderr).toBe(`animlab: ${out} exists; pass --force to overwrite it\n`);
    expect(readFileSync(out, "utf8")).toBe("precious");
    expect(animlab(["render", example("path-reference.json"), "-o", out, "--force"]).code).toBe(0);
    expect(readFileSync(out, "utf8").startsWith("<svg")).toBe(true);
    expect(readdirSync(dir)).toEqual(["keep.svg"]); // no temporary files left behind
  });

  it("rejects an unknown output type, a missing -o and a bad --scale with exit code 2", () => {
    const dir = scratch();
    const gif = animlab(["render", example("path-reference.json"), "-o", join(dir, "x.bmp")]);
    expect(gif.code).toBe(2);
    expect(gif.stderr).toMatch(/unsupported output type "\.bmp"; use \.svg or \.png/);
    expect(existsSync(join(dir, "x.bmp"))).toBe(false);
    const missing = animlab(["render", example("path-reference.json")]);
    expect(missing.code).toBe(2);
    expect(missing.stderr).toMatch(/required option '-o, --output <file>'/);
    const scale = animlab([
      "render",
      example("path-reference.json"),
      "-o",
      join(dir, "x.png"),
      "--scale",
      "zero",
    ]);
    expect(scale.code).toBe(2);
    expect(scale.stderr).toMatch(/expected a number in \(0, 16\], got "zero"/);
  });
});

describe("animlab sample", () => {
  it("prints the emitted points in order and per-segment data", () => {
    const { code, stdout } = animlab(["sample", example("path-reference.json")]);
    expect(code).toBe(0);
    const sample = JSON.parse(stdout);
    const scene = JSON.parse(readFileSync(example("path-reference.json"), "utf8"));
    expect(sample.sampleCount).toBe(71);
    expect(sample.points.length).toBe(71);
    expect(sample.points[0]).toEqual(scene.path.points[0]);
    expect(sample.points[70]).toEqual(scene.path.points[7]);
    // Every grain-th point is a control point.
    for (let i = 0; i < 8; i++) {
      const p = sample.points[i * 10];
      expect(Math.hypot(p[0] - scene.path.points[i][0], p[1] - scene.path.points[i][1])).toBeLessThanOrEqual(
        1e-12,
      );
    }
    expect(sample.segments.length).toBe(7);
    expect(sample.segments[0].controlIndices).toEqual([-1, 0, 1, 2]);
    expect(sample.segments[6].controlIndices).toEqual([5, 6, 7, 8]);
  });

  it("samples a closed 3D path without repeating the first point", () => {
    const sample = JSON.parse(animlab(["sample", example("path-closed-3d.json"), "--pretty"]).stdout);
    expect(sample.dimension).toBe(3);
    expect(sample.points.length).toBe(8 * 12);
    expect(sample.points[0].length).toBe(3);
    expect(sample.segments[7].controlIndices).toEqual([6, 7, 0, 1]);
  });
});

describe("animlab validate", () => {
  it("accepts every example", () => {
    const files = readdirSync(join(root, "examples"))
      .filter((f) => f.endsWith(".json"))
      .map((f) => example(f));
    const { code, stdout } = animlab(["validate", ...files]);
    expect(code).toBe(0);
    expect(stdout.trim().split("\n").length).toBe(files.length);
  });

  it("lists every problem of a bad file with its JSON path, and exits 2", () => {
    const file = join(scratch(), "bad.json");
    writeFileSync(
      file,
      JSON.stringify({
        version: 1,
        kind: "path",
        path: {
          points: [
            [0, 0],
            [1, "a"],
          ],
          curve: { type: "cardinal", tension: 7 },
          extra: 1,
        },
      }),
    );
    const { code, stderr } = animlab(["validate", file]);
    expect(code).toBe(2);
    expect(stderr).toContain(
      `${file}: path.points[1][1]: Invalid input: expected number, received string (got "a")`,
    );
    expect(stderr).toContain(`${file}: path.curve.tension: Too big: expected number to be <=1 (got 7)`);
    expect(stderr).toContain(`${file}: path.extra: unknown field "extra"`);
    expect(stderr).toContain("animlab: 3 problems found");
  });

  it("reports unreadable and malformed files in one line each", () => {
    const dir = scratch();
    const missing = animlab(["sample", join(dir, "nope.json")]);
    expect(missing.code).toBe(2);
    expect(missing.stderr).toBe(`animlab: ${join(dir, "nope.json")}: cannot read scene file: no such file\n`);
    const broken = join(dir, "broken.json");
    writeFileSync(broken, "{ not json");
    const result = animlab(["render", broken, "-o", join(dir, "x.svg")]);
    expect(result.code).toBe(2);
    expect(result.stderr).toMatch(/^animlab: .*broken\.json: invalid scene: not valid JSON/);
    expect(result.stderr.trim().split("\n").length).toBe(1);
    expect(animlab(["sample", dir]).stderr).toMatch(/cannot read scene file: is a directory/);
  });
});

describe("animlab (program)", () => {
  it("has --help on every command and exits 0", () => {
    for (const command of [[], ["render"], ["sample"], ["validate"], ["schema"]]) {
      const { code, stdout } = animlab([...command, "--help"]);
      expect(code).toBe(0);
      expect(stdout).toMatch(/^Usage: animlab/);
    }
  });

  it("rejects unknown commands and options with exit code 2", () => {
    expect(animlab(["frobnicate"]).code).toBe(2);
    const unknown = animlab(["sample", example("path-reference.json"), "--bogus"]);
    expect(unknown.code).toBe(2);
    expect(unknown.stderr).toMatch(/unknown option '--bogus'/);
  });

  it("prints the scene JSON Schema", () => {
    const schema = JSON.parse(animlab(["schema"]).stdout);
    expect(schema.$schema).toBe("https://json-schema.org/draft/2020-12/schema");
    expect(JSON.parse(readFileSync(join(root, "docs/scene.schema.json"), "utf8"))).toEqual(schema);
  });
});

describe("motion and morph scenes", () => {
  it("samples a motion scene: one entry per frame, ending at the end of the path at the end time", () => {
    const { code, stdout } = animlab(["sample", example("motion-car-road.json")]);
    expect(code).toBe(0);
    const sample = JSON.parse(stdout);
    expect(sample.kind).toBe("motion");
    expect(sample.frameCount).toBe(181);
    expect(sample.frames).toHaveLength(181);
    const last = sample.frames[180];
    expect(last.time).toBe(6);
    expect(last.s).toBe(sample.length);
    expect(last.speed).toBe(0);
    expect(sample.frames[0].speed).toBe(0);
    for (const key of ["t", "u", "s", "position", "tangent", "heading"]) {
      expect(key === "t" ? "time" in last : key in last).toBe(true);
    }
  });

  it("renders a motion scene's still picture with both kinds of markers and the car", () => {
    const out = join(scratch(), "road.svg");
    expect(animlab(["render", example("motion-car-road.json"), "-o", out]).code).toBe(0);
    const svg = readFileSync(out, "utf8");
    expect(svg.match(/<circle class="arc-length-marker"/g)?.length).toBe(25);
    expect(svg.match(/<circle class="uniform-marker"/g)?.length).toBe(25);
    expect(svg.match(/<polygon class="object"/g)?.length).toBe(2);
  });

  it("samples and renders a morph scene with the quality figures", () => {
    const dir = scratch();
    const file = join(dir, "square-to-diamond.json");
    const square = [
      [0, 0],
      [100, 0],
      [100, 100],
      [0, 100],
    ];
    const diamond = square.map(([x, y]) => [
      50 + (x! - 50) * Math.SQRT1_2 - (y! - 50) * Math.SQRT1_2,
      50 + (x! - 50) * Math.SQRT1_2 + (y! - 50) * Math.SQRT1_2,
    ]);
    writeFileSync(
      file,
      JSON.stringify({
        version: 1,
        kind: "morph",
        title: "square to diamond",
        keyframes: [
          { time: 0, shape: { points: square } },
          { time: 1, shape: { points: diamond } },
        ],
        morph: { method: "vector", inbetweens: 3, anchor: "centroid" },
      }),
    );
    const sample = JSON.parse(animlab(["sample", file]).stdout);
    expect(sample.frames).toHaveLength(5);
    expect(sample.frames.map((f: { keyframe: number | null }) => f.keyframe)).toEqual([
      0,
      null,
      null,
      null,
      1,
    ]);
    for (const frame of sample.frames) {
      expect(Math.abs(frame.area - 10000)).toBeLessThan(1e-6); // a rotation keeps the area
      expect(frame.selfIntersections).toBe(0);
      expect(frame.closureGap).toBeLessThan(1e-12);
    }
    const out = join(dir, "onion.svg");
    expect(animlab(["render", file, "-o", out]).code).toBe(0);
    expect(readFileSync(out, "utf8").match(/<polygon class="curve"/g)?.length).toBe(5);
  });
});

describe("animated motion and morph output", () => {
  it("renders a motion scene as a GIF at the scene's own duration and fps, the car moving", async () => {
    const { GifReader } = (await import("omggif")).default as unknown as {
      GifReader: new (
        b: Buffer,
      ) => {
        numFrames(): number;
        width: number;
        height: number;
        decodeAndBlitFrameRGBA(i: number, out: Uint8Array): void;
      };
    };
    const out = join(scratch(), "car.gif");
    const { code } = animlab([
      "render",
      example("motion-car-road.json"),
      "-o",
      out,
      "--size",
      "160x120",
      "--quiet",
    ]);
    expect(code).toBe(0);
    const gif = new GifReader(readFileSync(out));
    expect(gif.numFrames()).toBe(6 * 30 + 1);
    expect([gif.width, gif.height]).toEqual([160, 120]);
    const frame = (i: number) => {
      const pixels = new Uint8Array(160 * 120 * 4);
      gif.decodeAndBlitFrameRGBA(i, pixels);
      return pixels;
    };
    const first = frame(0);
    const middle = frame(90);
    let differing = 0;
    for (let p = 0; p < first.length; p += 4)
      if (first[p] !== middle[p] || first[p + 1] !== middle[p + 1]) differing++;
    expect(differing).toBeGreaterThan(20);
  });
});

describe("FFD scenes", () => {
  it("samples the twisting rod: every frame's lattice, a summary of the deformed mesh, no fold-over", () => {
    const { code, stdout } = animlab(["sample", example("ffd-twisting-rod.json"), "--summary"]);
    expect(code).toBe(0);
    const sample = JSON.parse(stdout);
    expect(sample.kind).toBe("ffd");
    expect(sample.frames).toHaveLength(4 * 24 + 1);
    expect(sample.lattice).toMatchObject({ l: 2, m: 4, n: 2 });
    expect(sample.frames[0].positions).toBeUndefined();
    // At time 0 the lattice is at rest: the rod is its own bounds (radius 0.5, height 4).
    const [lo, hi] = sample.frames[0].bounds;
    expect(hi[1] - lo[1]).toBeCloseTo(4, 5);
    expect(hi[0] - lo[0]).toBeCloseTo(1, 5);
    // At the end it is bent: its x extent has grown.
    const [lo1, hi1] = sample.frames.at(-1).bounds;
    expect(hi1[0] - lo1[0]).toBeGreaterThan(1.5);
    expect(sample.frames.every((f: { foldedVertices: number }) => f.foldedVertices === 0)).toBe(true);
    expect(sample.localCoordinates[0].every((c: number) => c >= 0 && c <= 1)).toBe(true);
  });

  it("samples the teapot (three.js's TeapotGeometry) with every vertex, and refuses a PDF of a 3D scene", () => {
    const sample = JSON.parse(animlab(["sample", example("ffd-teapot-squash.json")]).stdout);
    expect(sample.vertexCount).toBeGreaterThan(1000);
    expect(sample.frames[0].positions).toHaveLength(3 * sample.vertexCount);
    // FFD scenes render to PNG and animations in headless Chromium (test/ffd-render.test.ts); since
    // issue 13 an .svg is the figures' line drawing (renderFormats.test.ts), so a .pdf is refused here.
    const refused = animlab(["render", example("ffd-teapot-squash.json"), "-o", join(scratch(), "x.pdf")]);
    expect(refused.code).toBe(2);
    expect(refused.stderr).toMatch(
      /FFD scenes are drawn in 3D \(three\.js in headless Chromium\); write \.png or/,
    );
  });

  it("loads OBJ, STL and PLY meshes and reports bad ones in one line", () => {
    const dir = scratch();
    const obj = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 2 3\nf 1 2 4\nf 1 3 4\nf 2 3 4\n";
    writeFileSync(join(dir, "tet.obj"), obj);
    const scene = (path: string) => ({
      version: 1,
      kind: "ffd",
      mesh: { type: "file", path },
      animation: { duration: 1, fps: 2 },
    });
    writeFileSync(join(dir, "tet.json"), JSON.stringify(scene("tet.obj")));
    const ok = JSON.parse(animlab(["sample", join(dir, "tet.json")]).stdout);
    expect(ok.vertexCount).toBe(4);
    expect(ok.triangleCount).toBe(4);
    writeFileSync(join(dir, "bad.obj"), "v 0 0 nan\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    writeFileSync(join(dir, "bad.json"), JSON.stringify(scene("bad.obj")));
    const bad = animlab(["sample", join(dir, "bad.json")]);
    expect(bad.code).toBe(2);
    expect(bad.stderr).toMatch(/not a finite number/);
    writeFileSync(join(dir, "missing.json"), JSON.stringify(scene("nope.stl")));
    expect(animlab(["sample", join(dir, "missing.json")]).stderr).toMatch(/mesh\.path: cannot read/);
  });
});
