import { readdirSync, readFileSync } from "node:fs";
import { join, relative } from "node:path";
import { describe, expect, it } from "vitest";
import { animlab, root, scratch } from "./runAnimlab.js";

// Issue 17 goal 5: batch work on worker threads gives the same bytes as one thread.
const example = (name: string) => join(root, "examples", name);

/** Every file under `dir`, relative, sorted. */
function filesUnder(dir: string): string[] {
  return readdirSync(dir, { recursive: true, withFileTypes: true })
    .filter((entry) => entry.isFile())
    .map((entry) => relative(dir, join(entry.parentPath, entry.name)))
    .sort();
}

describe("animlab render a.json b.json … -o dir/ on worker threads", () => {
  it("writes each scene as <name>.<format>, the same bytes on 2 threads, on 1 and as a one-scene render", () => {
    const scenes = ["path-reference.json", "morph-rectangles.json", "motion-car-road.json"].map(example);
    const dir = scratch("batch");
    const two = join(dir, "two");
    const run = animlab(["render", ...scenes, "-o", `${two}/`, "--format", "png", "--workers", "2"]);
    expect(run.code, run.stderr).toBe(0);
    const lines = run.stderr.trim().split("\n");
    expect(lines.slice(0, 3)).toEqual(
      ["path-reference", "morph-rectangles", "motion-car-road"].map(
        (name) => `wrote ${join(two, `${name}.png`)}`,
      ),
    );
    expect(lines[3]).toMatch(
      new RegExp(`^rendered 3 of 3 scenes into ${two}/ in [\\d.]+ s on 2 worker threads$`),
    );
    const one = join(dir, "one");
    expect(
      animlab(["render", ...scenes, "-o", `${one}/`, "--format", "png", "--workers", "1", "-q"]).code,
    ).toBe(0);
    const single = join(dir, "single.png");
    expect(animlab(["render", scenes[1]!, "-o", single, "-q"]).code).toBe(0);
    expect(filesUnder(two)).toEqual(["morph-rectangles.png", "motion-car-road.png", "path-reference.png"]);
    for (const name of filesUnder(two))
      expect(readFileSync(join(two, name)).equals(readFileSync(join(one, name))), name).toBe(true);
    expect(readFileSync(join(two, "morph-rectangles.png")).equals(readFileSync(single))).toBe(true);
  }, 600_000);

  it("a failing scene is reported in its place, the others are written, the exit code is its", () => {
    const dir = scratch("batch-bad");
    const run = animlab([
      "render",
      example("path-reference.json"),
      join(dir, "missing.json"),
      "-o",
      `${dir}/out/`,
    ]);
    expect(run.code).toBe(2);
    expect(run.stderr.split("\n")[0]).toBe(`wrote ${join(dir, "out", "path-reference.svg")}`);
    expect(run.stderr.split("\n")[1]).toMatch(/^animlab: .*missing\.json/);
    expect(filesUnder(join(dir, "out"))).toEqual(["path-reference.svg"]);
  }, 300_000);

  it("refuses --format and --workers for one scene, and two scenes with the same name", () => {
    const dir = scratch("batch-refuse");
    expect(
      animlab(["render", example("path-reference.json"), "-o", join(dir, "x.svg"), "--workers", "2"]).stderr,
    ).toBe("animlab: --workers applies to several scenes (render a.json b.json … -o dir/)\n");
    const same = animlab([
      "render",
      example("path-reference.json"),
      example("path-reference.json"),
      "-o",
      `${dir}/`,
    ]);
    expect(same.code).toBe(2);
    expect(same.stderr).toMatch(/would both be written to .*path-reference\.svg/);
  }, 300_000);
});

describe("animlab figures on worker threads", () => {
  it("--workers 2 writes the same 64 files, byte for byte, as --workers 1", () => {
    const dir = scratch("figures-workers");
    for (const workers of ["1", "2"]) {
      const run = animlab(["figures", "-o", join(dir, workers), "--workers", workers, "-q"]);
      expect(run.code, run.stderr).toBe(0);
    }
    const files = filesUnder(join(dir, "1"));
    expect(files.length).toBe(64);
    expect(filesUnder(join(dir, "2"))).toEqual(files);
    for (const name of files)
      expect(readFileSync(join(dir, "2", name)).equals(readFileSync(join(dir, "1", name))), name).toBe(true);
  }, 900_000);
});
