import { spawnSync } from "node:child_process";
import { existsSync, mkdirSync, readFileSync, writeFileSync } from "node:fs";
import { join } from "node:path";
import { beforeAll, describe, expect, it } from "vitest";
import { animlab, root, scratch } from "./runAnimlab.js";

// `animlab check` against C programs compiled here with the system compiler: the course's
// algorithms written correctly, each usual mistake behind a -D switch, and the guide's sample
// code as printed (fixtures/check/*.c). Build first: npm run build -w @animlab/core -w @animlab/cli.
// Each test spawns animlab up to six times (4 to 12 s each on a loaded 2-core machine): 300 s each.
const fixtures = join(root, "packages/cli/test/fixtures/check");
const work = scratch("check");

function requireCompiler(): void {
  const probe = spawnSync("cc", ["--version"], { encoding: "utf8" });
  if (probe.error || probe.status !== 0) {
    throw new Error(
      "animlab check's tests compile C programs with `cc`, which is not on PATH: install a C compiler (sudo apt-get install -y gcc). These tests are never skipped.",
    );
  }
}

/** Compiles fixtures/check/<source> with the -D flags into the scratch directory; returns the binary. */
function compile(source: string, defines: string[] = []): string {
  const name = [source.replace(/\.c$/, ""), ...defines.map((d) => d.toLowerCase())].join("-");
  const binary = join(work, name);
  const result = spawnSync(
    "cc",
    ["-O0", "-w", ...defines.map((d) => `-D${d}`), "-o", binary, join(fixtures, source), "-lm"],
    {
      encoding: "utf8",
    },
  );
  if (result.status !== 0) throw new Error(`cc ${source} ${defines.join(" ")} failed:\n${result.stderr}`);
  return binary;
}

/** Runs a compiled program with `input` on stdin; writes its stdout to <name>.txt and returns that path. */
function run(binary: string, input: string, name: string): string {
  const result = spawnSync(binary, [], { input, encoding: "utf8", maxBuffer: 64 * 1024 * 1024 });
  if (result.status !== 0) throw new Error(`${binary} exited with ${result.status}: ${result.stderr}`);
  const file = join(work, `${name}.txt`);
  writeFileSync(file, result.stdout);
  return file;
}

function sceneJson(name: string): Record<string, unknown> {
  return JSON.parse(readFileSync(join(fixtures, name), "utf8"));
}

function check(args: string[]): { code: number | null; stdout: string; stderr: string; codes: string[] } {
  const result = animlab(["check", ...args]);
  const codes = [...result.stdout.matchAll(/^ {2}- ([a-z-]+):/gm)].map((m) => m[1]!);
  return { ...result, codes };
}

const pathScene = join(fixtures, "path.json");
const path = sceneJson("path.json") as { path: { points: number[][]; grain: number } };
const pathInput = (tension: number): string =>
  `${path.path.points.length} ${path.path.grain} ${tension}\n${path.path.points.map((p) => p.join(" ")).join("\n")}\n`;

beforeAll(() => requireCompiler());

describe("animlab check path (C programs)", { timeout: 300_000 }, () => {
  it("passes the correct program", () => {
    const out = run(compile("cardinal.c"), pathInput(0.3), "cardinal");
    const result = check(["path", pathScene, out]);
    expect(result.stdout).toMatch(
      /^check path .*cardinal.txt: PASS at tolerance 0.001 \(71 expected, 71 got, max error /,
    );
    expect(result.code).toBe(0);
  });

  it("fails the guide's sample code as printed: one segment read past the points", () => {
    const out = run(compile("cardinal_guide.c"), pathInput(0.3), "guide");
    const result = check(["path", pathScene, out]);
    expect(result.code).toBe(1);
    expect(result.stdout).toMatch(/FAIL at tolerance 0.001 \(71 expected, 80 got/);
    expect(result.codes).toEqual(["read-past-array"]);
    expect(result.stderr).toMatch(/animlab: the output does not match the reference/);
  });

  it.each([
    ["MISSING_LAST", ["last-point-missing"], /first mismatch: point 70 \(the last control point\)/],
    ["REFLECT", ["phantom-reflected"], /first mismatch: point 1 \(segment 0, u = 1\/10\)/],
    [
      "ONE_MINUS_TAU",
      ["tension-convention"],
      /τ = 0\.7, the scene's τ is 0\.3; 1 − τ = 0\.7: c = 1 − τ is not the conversion/,
    ],
    ["TAU_FROM_C", ["tension-convention"], /τ = 0\.35, the scene's τ is 0\.3; \(1 − τ\)\/2 = 0\.35/],
  ])("diagnoses -D%s", (define, codes, text) => {
    const out = run(compile("cardinal.c", [define]), pathInput(0.3), `cardinal-${define}`);
    const result = check(["path", pathScene, out]);
    expect(result.code).toBe(1);
    expect(result.codes).toEqual(codes);
    expect(result.stdout).toMatch(text);
  });

  it("takes parameters from flags: the same program at τ = 0.5 passes with --tension 0.5", () => {
    const out = run(compile("cardinal.c"), pathInput(0.5), "cardinal-half");
    expect(check(["path", pathScene, out]).codes).toEqual(["tension-convention"]);
    expect(check(["path", pathScene, out, "--tension", "0.5"]).code).toBe(0);
    const bad = check(["path", pathScene, out, "--tension", "2"]);
    expect(bad.code).toBe(2);
    expect(bad.stderr).toMatch(/--tension expects a number in \[0, 1\] \(the course's τ\), got "2"/);
    const misplaced = check(["morph", join(fixtures, "morph-rectangles.json"), out, "--grain", "3"]);
    expect(misplaced.code).toBe(2);
    expect(misplaced.stderr).toMatch(/--grain applies to check path/);
  });

  it("reads CSV and JSON, prints --json, and writes the overlay as SVG and PNG", () => {
    const binary = compile("cardinal.c", ["REFLECT"]);
    const text = readFileSync(run(binary, pathInput(0.3), "reflect-csv"), "utf8");
    const csv = join(work, "reflect.csv");
    writeFileSync(csv, `x,y\n${text.replaceAll(" ", ",")}`);
    expect(check(["path", pathScene, csv]).codes).toEqual(["phantom-reflected"]);
    const json = join(work, "reflect.json");
    writeFileSync(
      json,
      JSON.stringify({
        points: text
          .trim()
          .split("\n")
          .map((l) => l.split(" ").map(Number)),
      }),
    );
    const report = JSON.parse(check(["path", pathScene, json, "--json"]).stdout);
    expect(report).toMatchObject({
      kind: "path",
      pass: false,
      expectedCount: 71,
      gotCount: 71,
      tolerance: 0.001,
    });
    expect(report.diagnoses[0].code).toBe("phantom-reflected");
    expect(report.firstMismatch.index).toBe(1);
    const svg = join(work, "overlay.svg");
    const png = join(work, "overlay.png");
    expect(check(["path", pathScene, json, "--figure", svg]).stderr).toMatch(/wrote .*overlay.svg/);
    expect(check(["path", pathScene, json, "--figure", png]).stderr).toMatch(/wrote .*overlay.png/);
    const picture = readFileSync(svg, "utf8");
    expect(picture).toMatch(/^<svg /);
    expect(picture).toContain("path: FAIL at tolerance 0.001");
    expect(readFileSync(png).subarray(1, 4).toString()).toBe("PNG");
    expect(check(["path", pathScene, json, "--figure", svg]).stderr).toMatch(/exists; pass --force/);
  });

  it("names a bad line of the output", () => {
    const bad = join(work, "bad.txt");
    writeFileSync(bad, "40 120\n41 oops\n");
    const result = check(["path", pathScene, bad]);
    expect(result.code).toBe(2);
    expect(result.stderr).toMatch(
      /bad.txt line 2 must be numbers separated by spaces, tabs, commas or semicolons; got "oops"/,
    );
  });
});

describe("animlab check morph (C programs)", { timeout: 300_000 }, () => {
  const scene = join(fixtures, "morph-rectangles.json");
  const json = sceneJson("morph-rectangles.json") as { keyframes: { shape: { points: number[][] } }[] };
  const [a, b] = json.keyframes.map((k) => k.shape.points.map((p) => p.join(" ")).join("\n"));
  // The course's M: the scene's in-betweens are at t = j/M, j = 1 … M − 1.
  const sampled = JSON.parse(animlab(["sample", scene]).stdout) as { frames: { keyframe: number | null }[] };
  const M = sampled.frames.filter((f) => f.keyframe === null).length + 1;
  const input = `4 ${M} 1\n${a}\n${b}\n`;

  it("passes the correct vector program (M = 9 from the scene)", () => {
    expect(M).toBe(9);
    const result = check(["morph", scene, run(compile("morph.c"), input, "morph")]);
    expect(result.stdout).toMatch(/PASS at tolerance 0.001 \(8 expected, 8 got/);
    expect(result.code).toBe(0);
  });

  it("passes the correct linear program on the linear scene", () => {
    const linear = join(fixtures, "morph-linear.json");
    expect(check(["morph", linear, run(compile("morph.c", ["LINEAR"]), input, "morph-linear")]).code).toBe(0);
  });

  it("fails the guide's loops as printed: the last point missing, the end keyframe noted", () => {
    // The guide's vector loop (i < N − 1 over the N − 1 vectors) never places the last point; the
    // edge it leaves out is the one at θ = π, so its missing unwrapping does not show here.
    const result = check(["morph", scene, run(compile("morph.c", ["GUIDE"]), input, "morph-guide")]);
    expect(result.code).toBe(1);
    expect(result.codes).toEqual(["last-point-missing"]);
    expect(result.stdout).toMatch(/note: the last frame is the end keyframe/);
  });

  it("fails the guide's loops on the shapes listed from the θ = π edge: θ not unwrapped and the last point missing", () => {
    const turned = join(fixtures, "morph-rectangles-turned.json");
    const keys = (sceneJson("morph-rectangles-turned.json") as typeof json).keyframes;
    const [c, d] = keys.map((k) => k.shape.points.map((p) => p.join(" ")).join("\n"));
    const out = run(compile("morph.c", ["GUIDE"]), `4 ${M} 1\n${c}\n${d}\n`, "morph-guide-turned");
    const result = check(["morph", turned, out]);
    expect(result.codes).toEqual(["angle-not-unwrapped", "last-point-missing"]);
    expect(
      check(["morph", turned, run(compile("morph.c"), `4 ${M} 1\n${c}\n${d}\n`, "morph-turned")]).code,
    ).toBe(0);
  });

  it.each([
    ["M_PLUS_1", ["frame-times"]],
    ["NO_UNWRAP", ["angle-not-unwrapped"]],
    ["DEGREES", ["degrees-radians"]],
  ])("diagnoses -D%s", (define, codes) => {
    const result = check(["morph", scene, run(compile("morph.c", [define]), input, `morph-${define}`)]);
    expect(result.code).toBe(1);
    expect(result.codes).toEqual(codes);
    expect(result.stdout).toMatch(/first mismatch: frame 1 \(t = 0\.1\d*\) point \d/);
  });
});

describe("animlab check ffd (C programs)", { timeout: 300_000 }, () => {
  const scene = join(fixtures, "ffd.json");
  const sample = JSON.parse(animlab(["sample", scene]).stdout) as {
    lattice: { origin: number[]; s: number[]; t: number[]; u: number[]; l: number; m: number; n: number };
    frames: { time: number; controlPoints: number[]; positions: number[] }[];
  };
  const { lattice } = sample;
  const rest = sample.frames[0]!.positions; // time 0: no control point moved, the rest mesh
  const last = sample.frames[sample.frames.length - 1]!;
  const triples = (flat: number[]): string =>
    Array.from({ length: flat.length / 3 }, (_, i) => flat.slice(3 * i, 3 * i + 3).join(" ")).join("\n");
  const input = [
    lattice.origin.join(" "),
    lattice.s.join(" "),
    lattice.t.join(" "),
    lattice.u.join(" "),
    `${lattice.l} ${lattice.m} ${lattice.n}`,
    triples(last.controlPoints),
    String(rest.length / 3),
    triples(rest),
    "",
  ].join("\n");

  it("passes the correct program at the end of the animation", () => {
    expect(last.time).toBe(2);
    const result = check(["ffd", scene, run(compile("ffd.c"), input, "ffd")]);
    expect(result.stdout).toMatch(/PASS at tolerance 0.001 \(74 expected, 74 got/);
    expect(result.code).toBe(0);
  });

  it("diagnoses -DWRONG_CROSS: s with its cross product reversed", () => {
    const out = run(compile("ffd.c", ["WRONG_CROSS"]), input, "ffd-wrong-cross");
    const result = check(["ffd", scene, out]);
    expect(result.code).toBe(1);
    expect(result.codes).toEqual(["cross-product-order"]);
    expect(result.stdout).toMatch(/- cross-product-order: s has the wrong sign/);
    expect(check(["ffd", scene, out, "--time", "2", "--tolerance", "1e-9"]).codes).toEqual([
      "cross-product-order",
    ]);
  });
});

describe("animlab check arclength (C programs)", { timeout: 300_000 }, () => {
  const input = `${path.path.points.length} 0.3 20\n${path.path.points.map((p) => p.join(" ")).join("\n")}\n`;

  it("passes the correct program: the length, 29 rows of A(u) and 21 points", () => {
    const result = check(["arclength", pathScene, run(compile("arclength.c"), input, "arclength")]);
    expect(result.stdout).toMatch(/PASS at tolerance 0.001 \(51 expected, 51 got/);
    expect(result.code).toBe(0);
  });

  it("diagnoses -DEARLY: a bisection of 6 halvings", () => {
    const result = check([
      "arclength",
      pathScene,
      run(compile("arclength.c", ["EARLY"]), input, "arclength-early"),
    ]);
    expect(result.code).toBe(1);
    expect(result.codes).toEqual(["bisection-early"]);
    expect(result.stdout).toMatch(/first mismatch: the point at s = /);
  });
});

describe("animlab check --submissions", { timeout: 300_000 }, () => {
  it("checks a class's outputs on worker threads and writes the CSV summary in file order", () => {
    const dir = join(work, "class");
    mkdirSync(dir, { recursive: true });
    const outputs: [string, string[]][] = [
      ["01-correct.txt", []],
      ["02-missing.txt", ["MISSING_LAST"]],
      ["03-reflect.txt", ["REFLECT"]],
      ["04-tau.txt", ["TAU_FROM_C"]],
    ];
    for (const [name, defines] of outputs) {
      writeFileSync(
        join(dir, name),
        readFileSync(run(compile("cardinal.c", defines), pathInput(0.3), `class-${name}`)),
      );
    }
    writeFileSync(
      join(dir, "05-guide.txt"),
      readFileSync(run(compile("cardinal_guide.c"), pathInput(0.3), "class-guide")),
    );
    writeFileSync(join(dir, "06-broken.txt"), "segmentation fault\n1 2 3 4\n");
    const csv = join(work, "summary.csv");
    const result = animlab([
      "check",
      "path",
      pathScene,
      "--submissions",
      dir,
      "--csv",
      csv,
      "--workers",
      "2",
    ]);
    expect(result.code).toBe(0);
    expect(result.stderr).toMatch(
      /checked 6 files on 2 worker threads: 1 passed, 4 failed, 1 unreadable; wrote /,
    );
    const rows = readFileSync(csv, "utf8").trim().split("\n");
    expect(rows[0]).toBe(
      "file,result,expected_count,got_count,max_error,first_mismatch,expected,got,diagnoses,message",
    );
    const cells = rows.slice(1).map((row) =>
      row
        .split(",")
        .slice(0, 2)
        .concat(row.match(/,([a-z -]*),(?:"[^"]*"|[^,]*)$/)?.[1] ?? ""),
    );
    expect(cells).toEqual([
      ["01-correct.txt", "pass", ""],
      ["02-missing.txt", "fail", "last-point-missing"],
      ["03-reflect.txt", "fail", "phantom-reflected"],
      ["04-tau.txt", "fail", "tension-convention"],
      ["05-guide.txt", "fail", "read-past-array"],
      ["06-broken.txt", "error", ""],
    ]);
    expect(rows[6]).toMatch(/06-broken.txt line 2 must be 2 coordinates per line/);
    expect(existsSync(csv)).toBe(true);
  });
});
