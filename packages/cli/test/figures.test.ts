import {
  existsSync,
  mkdirSync,
  mkdtempSync,
  readdirSync,
  readFileSync,
  statSync,
  writeFileSync,
} from "node:fs";
import { tmpdir } from "node:os";
import { join, relative } from "node:path";
import { Resvg } from "@resvg/resvg-js";
import { beforeAll, describe, expect, it } from "vitest";
import { animlab, root, startAnimlab } from "./runAnimlab.js";

// `animlab figures` run as a user would: the built executable, into fresh directories.

interface Gif {
  numFrames(): number;
  width: number;
  height: number;
  decodeAndBlitFrameRGBA(i: number, out: Uint8Array): void;
}
let GifReader: new (bytes: Buffer) => Gif;

/** Every file under `dir`, relative to it, sorted. */
function listFiles(dir: string): string[] {
  const out: string[] = [];
  const walk = (d: string) => {
    for (const entry of readdirSync(d, { withFileTypes: true })) {
      const path = join(d, entry.name);
      if (entry.isDirectory()) walk(path);
      else out.push(relative(dir, path));
    }
  };
  walk(dir);
  return out.sort();
}

// What issue 6 §1 lists, by file.
const MORPH_PAIRS = [
  "rectangles",
  "car",
  "pencil",
  "pencil-flipped",
  "convex-concave",
  "arm",
  // The course's input shapes and its hand (issue 15).
  "apple-jar",
  "stool",
  "elephant",
  "horse",
  "hand",
];
const PROFILES = ["constant", "sine", "sine-cruise", "accelerate-cruise-decelerate", "velocity-curve"];
const PICTURES = [
  "path/reference",
  "path/tension-sweep",
  "path/catmull-rom-alpha",
  "path/grain",
  ...MORPH_PAIRS.map((p) => `morph/${p}-onion`),
  "ffd/twisting-rod-before-after",
  "ffd/teapot-before-after",
  "arclength/uniform-vs-arclength",
  "arclength/arc-length-function",
  ...PROFILES.map((p) => `arclength/speed-${p}`),
];
// GIFs and their frame counts: morph 2 s at 8 fps, the rod 4 s and the teapot 3 s at 6 fps, the car 6 s at 8 fps (both ends shown).
const GIFS: Record<string, number> = {
  ...Object.fromEntries(MORPH_PAIRS.map((p) => [`morph/${p}.gif`, 17])),
  "ffd/twisting-rod.gif": 25,
  "ffd/teapot.gif": 19,
  "arclength/car.gif": 49,
};
const EXPECTED = [
  ...PICTURES.flatMap((p) => [`${p}.svg`, `${p}.png`]),
  ...Object.keys(GIFS),
  "index.html",
  "report.md",
].sort();

let first: string;
let second: string;
let firstRun: ReturnType<typeof animlab>;

beforeAll(async () => {
  GifReader = ((await import("omggif")).default as unknown as { GifReader: typeof GifReader }).GifReader;
  const scratch = mkdtempSync(join(tmpdir(), "animlab-figures-"));
  first = join(scratch, "first");
  second = join(scratch, "nested", "second");
  firstRun = animlab(["figures", "--out", first]);
  expect(animlab(["figures", "--out", second, "--quiet"]).code).toBe(0);
}, 240_000);

describe("animlab figures", () => {
  it("writes exactly the listed files, each non-empty, with progress and a closing line (not a TTY: lines)", () => {
    expect(firstRun.code).toBe(0);
    expect(firstRun.stderr).toMatch(/writing .*first: \d+\/\d+ frames \(10%\)/);
    expect(firstRun.stderr).toContain(`wrote ${EXPECTED.length} files to ${first}`);
    expect(listFiles(first)).toEqual(EXPECTED);
    for (const file of EXPECTED) expect(statSync(join(first, file)).size, file).toBeGreaterThan(0);
    // Nothing is left beside the output (the build directory was moved into place).
    expect(readdirSync(join(first, "..")).filter((name) => name.startsWith("."))).toEqual([]);
  });

  it("every SVG is a real SVG document (resvg parses and renders it) and its PNG has its size", () => {
    for (const picture of PICTURES) {
      const svg = readFileSync(join(first, `${picture}.svg`), "utf8");
      const rendered = new Resvg(svg).render();
      const png = readFileSync(join(first, `${picture}.png`));
      expect(png.subarray(1, 4).toString("ascii"), picture).toBe("PNG");
      expect([png.readUInt32BE(16), png.readUInt32BE(20)], picture).toEqual([
        rendered.width,
        rendered.height,
      ]);
      expect(svg, picture).toMatch(/<title id="animlab-title">[^<]+<\/title>/);
    }
  });

  it("the figures draw what they say: control points, compared curves, three morph panels, both lattices", () => {
    const svg = (name: string) => readFileSync(join(first, `${name}.svg`), "utf8");
    const count = (text: string, pattern: RegExp) => text.match(pattern)?.length ?? 0;
    expect(count(svg("path/reference"), /<circle class="control-point"/g)).toBe(8);
    expect(count(svg("path/tension-sweep"), /<polyline class="compare-curve"/g)).toBe(5);
    expect(count(svg("path/catmull-rom-alpha"), /<polyline class="compare-curve"/g)).toBe(3);
    // Grain 1, 3, 6, 12 on 7 segments: 8, 22, 43, 85 emitted points.
    expect(count(svg("path/grain"), /<circle class="sample"/g)).toBe(8 + 22 + 43 + 85);
    for (const pair of MORPH_PAIRS) {
      const text = svg(`morph/${pair}-onion`);
      for (const method of ["linear", "vector (polar)", "intrinsic"])
        expect(text).toContain(`>${method}</text>`);
    }
    // The rod's 3 × 5 × 3 lattice before and after; the teapot's 3 × 3 × 3.
    expect(count(svg("ffd/twisting-rod-before-after"), /<circle class="control-point"/g)).toBe(2 * 45);
    expect(count(svg("ffd/teapot-before-after"), /<circle class="control-point"/g)).toBe(2 * 27);
    // A(U) rises monotonically (y in pixels falls) from 0 to L, beside the straight line of a uniform u.
    const arcFunction = svg("arclength/arc-length-function");
    const lines = [...arcFunction.matchAll(/<polyline class="curve" data-tag="([^"]+)" points="([^"]+)"/g)];
    expect(lines.map((m) => m[1])).toEqual([
      "A(U), adaptive Gauss–Legendre",
      "L·U / n (if u were arc length)",
    ]);
    const ys = lines[0]![2]!.split(" ").map((p) => Number(p.split(",")[1]));
    expect(ys.length).toBe(6 * 64 + 1);
    for (let i = 1; i < ys.length; i++) expect(ys[i]!).toBeLessThanOrEqual(ys[i - 1]!);
    for (const profile of PROFILES) {
      const text = svg(`arclength/speed-${profile}`);
      expect(count(text, /<polyline class="curve"/g)).toBe(3);
      for (const label of ["s(t)", "v(t): speed", "a(t): acceleration"]) expect(text).toContain(label);
    }
  });

  it("every GIF decodes with its expected frame count, and the animation moves", () => {
    for (const [file, frames] of Object.entries(GIFS)) {
      const gif = new GifReader(readFileSync(join(first, file)));
      expect(gif.numFrames(), file).toBe(frames);
      const pixels = (i: number) => {
        const out = new Uint8Array(gif.width * gif.height * 4);
        gif.decodeAndBlitFrameRGBA(i, out);
        return out;
      };
      const a = pixels(0);
      const b = pixels(frames - 1);
      let differing = 0;
      for (let p = 0; p < a.length; p += 4)
        if (a[p] !== b[p] || a[p + 1] !== b[p + 1] || a[p + 2] !== b[p + 2]) differing++;
      expect(differing, file).toBeGreaterThan(100);
    }
  });

  it("index.html links every file, every link exists, and it loads nothing from elsewhere", () => {
    const html = readFileSync(join(first, "index.html"), "utf8");
    const links = [...html.matchAll(/(?:href|src)="([^"#]+)"/g)].map((m) => m[1]!);
    for (const link of links) expect(existsSync(join(first, link)), link).toBe(true);
    for (const file of EXPECTED.filter((f) => f !== "index.html")) expect(links, file).toContain(file);
    expect(html).not.toMatch(/<script|<link |https?:\/\/|url\(/);
    expect(html).toContain("@media print");
    // Captions and the tables are in it.
    expect(html.match(/<figcaption><b>Figure \d+\.<\/b>/g)?.length).toBe(
      PICTURES.length + Object.keys(GIFS).length,
    );
    expect(html.match(/<table id=/g)?.length).toBe(4);
  });

  it("report.md has the cover fields and the report's sections, with every figure placed", () => {
    const report = readFileSync(join(first, "report.md"), "utf8");
    for (const field of ["课程名称", "姓名", "学院", "系", "专业", "学号", "指导教师", "日期"]) {
      expect(report).toMatch(new RegExp(`^\\| ${field} [A-Za-z ]+ \\|`, "m"));
    }
    for (const field of [
      "Course",
      "Name",
      "College",
      "Department",
      "Major",
      "Student number",
      "Instructor",
      "Date",
    ])
      expect(report).toContain(` ${field} |`);
    const headings = [...report.matchAll(/^## (.+)$/gm)].map((m) => m[1]);
    // The course guide's parts (§4 文档要求): overall design, module design, other documents, sources.
    expect(headings).toEqual([
      "1 总体设计报告 Overall design report",
      "2 模块设计报告 Module design report",
      "3 其他设计开发文档 Other design documents",
      "4 源代码文件 Source files",
    ]);
    const subheadings = [...report.matchAll(/^### (\d\.\d) (.+)$/gm)].map((m) => m[2]);
    expect(subheadings).toContain("组内分工 Division of work in the group");
    for (const part of ["测试报告 Test report", "开发体会 Development notes", "小结 Summary"])
      expect(subheadings).toContain(part);
    const images = [...report.matchAll(/!\[[^\]]*\]\(([^)]+)\)/g)].map((m) => m[1]!);
    expect(images.sort()).toEqual([...PICTURES.map((p) => `${p}.png`), ...Object.keys(GIFS)].sort());
    for (const image of images) expect(existsSync(join(first, image))).toBe(true);
  });

  it("the tables hold the computed figures: linear collapses the flipped pencil, the inversions are exact", () => {
    const report = readFileSync(join(first, "report.md"), "utf8");
    const rows = (prefix: string) =>
      report
        .split("\n")
        .filter((line) => line.startsWith(`| ${prefix}`))
        .map((line) => line.slice(2, -2).split(" | "));
    const number = (cell: string) => Number(cell.replace("−", "-"));
    // Pencil turned 180°: linear interpolation passes every point through the centre (area 0 at t = ½);
    // vector and intrinsic keep the area (8178) and vector/intrinsic edge lengths exact.
    const flipped = rows("Pencil facing the other way");
    expect(flipped.map((r) => r[1])).toEqual(["linear", "vector (polar)", "intrinsic"]);
    expect(number(flipped[0]![4]!)).toBe(0);
    expect(number(flipped[1]![4]!)).toBe(8178);
    expect(number(flipped[2]![2]!)).toBeLessThan(1e-12);
    // Arc length: every inversion returns s to within 1e-9 of L.
    const arcRows = rows("A car on a winding road");
    expect(arcRows).toHaveLength(1);
    const cells = arcRows[0]!;
    expect(number(cells[1]!)).toBeGreaterThan(700);
    for (const cell of cells.slice(-3)) expect(number(cell)).toBeLessThan(1e-9);
    // Chord tables converge towards L from below (error ~ 1/n²: 4 → 16 chords cuts it more than 10×).
    expect(number(cells[3]!)).toBeGreaterThan(10 * number(cells[4]!));
    // FFD: local coordinates in [0, 1] for a fitted lattice.
    // FFD: vertex 0 of the rod (the first local-coordinate table) is (0.5, 0, 0); its (s, t, u) lie in
    // [0, 1] (the lattice is fitted around the mesh) and s = (x − x0) / |S| with the 5% margin.
    const ffdRows = rows("0 | (");
    expect(ffdRows.length).toBe(2);
    expect(ffdRows[0]![1]).toBe("(0.5, 0, 0)");
    const stu = ffdRows[0]![2]!.slice(1, -1).split(", ").map(number);
    for (const c of stu) expect(c >= 0 && c <= 1).toBe(true);
  });

  it("is deterministic: a second run into another directory gives byte-identical files", () => {
    expect(listFiles(second)).toEqual(EXPECTED);
    for (const file of EXPECTED) {
      expect(readFileSync(join(second, file)).equals(readFileSync(join(first, file))), file).toBe(true);
    }
  });

  it("the docs' committed figures are those of a fresh run", () => {
    const docs = join(root, "docs/images/figures");
    const committed = readdirSync(docs).filter((f) => f.endsWith(".svg"));
    expect(committed.length).toBeGreaterThanOrEqual(6);
    for (const file of committed) {
      // docs/images/figures/<section>-<name>.svg is <section>/<name>.svg of the set.
      const [section, ...rest] = file.split("-");
      const fresh = readFileSync(join(first, section!, rest.join("-")), "utf8");
      expect(
        readFileSync(join(docs, file), "utf8"),
        `docs/images/figures/${file} is not what animlab figures draws now; copy ${section}/${rest.join("-")} from a fresh \`animlab figures\` run`,
      ).toBe(fresh);
    }
  });

  it("stops on Ctrl-C (SIGINT) with exit code 1 and leaves nothing behind", async () => {
    const dir = mkdtempSync(join(tmpdir(), "animlab-figures-int-"));
    // Interrupted at the first progress line: figures are being written.
    const run = await startAnimlab(["figures", "--out", join(dir, "set")]);
    const { code, stderr } = await run.interrupt();
    expect(code).toBe(1);
    expect(stderr.trim().split("\n").pop()).toBe("animlab: interrupted (SIGINT); nothing was written");
    expect(readdirSync(dir)).toEqual([]);
  }, 120_000);

  it("refuses a non-empty output directory without --force (exit 2) and writes into it with --force", () => {
    const dir = mkdtempSync(join(tmpdir(), "animlab-figures-busy-"));
    writeFileSync(join(dir, "notes.txt"), "mine");
    const refused = animlab(["figures", "--out", dir, "--quiet"]);
    expect(refused.code).toBe(2);
    expect(refused.stderr).toContain("not empty; pass --force");
    expect(readdirSync(dir)).toEqual(["notes.txt"]);
    const file = join(mkdtempSync(join(tmpdir(), "animlab-figures-file-")), "plain-file");
    writeFileSync(file, "x");
    expect(animlab(["figures", "--out", file, "--quiet"]).code).toBe(2);
    // Something in the way of one of the set's files: refused before any file is moved (exit 1).
    const blocked = mkdtempSync(join(tmpdir(), "animlab-figures-blocked-"));
    mkdirSync(join(blocked, "report.md"));
    const refusedBlocked = animlab(["figures", "--out", blocked, "--force", "--quiet"]);
    expect(refusedBlocked.code).toBe(1);
    expect(refusedBlocked.stderr).toMatch(/report\.md is in the way/);
    expect(listFiles(blocked)).toEqual([]);
    expect(readdirSync(join(blocked, ".."))).not.toContainEqual(expect.stringMatching(/figures\.tmp$/));
    const forced = animlab(["figures", "--out", dir, "--force", "--quiet"]);
    expect(forced.code).toBe(0);
    expect(forced.stderr).toBe("");
    expect(listFiles(dir)).toEqual([...EXPECTED, "notes.txt"].sort());
    expect(readFileSync(join(dir, "notes.txt"), "utf8")).toBe("mine");
    expect(readFileSync(join(dir, "morph/car.gif")).equals(readFileSync(join(first, "morph/car.gif")))).toBe(
      true,
    );
  }, 240_000);
});

describe("animlab figures: usage", () => {
  it("has --help naming --out, --force and --quiet; unknown options and stray arguments exit 2", () => {
    const help = animlab(["figures", "--help"]);
    expect(help.code).toBe(0);
    expect(help.stdout).toMatch(/^Usage: animlab figures/);
    for (const option of ["--out <dir>", "--force", "--quiet"]) expect(help.stdout).toContain(option);
    expect(animlab(["figures", "--bogus"]).code).toBe(2);
    expect(animlab(["figures", "stray.json"]).code).toBe(2);
  });
});
