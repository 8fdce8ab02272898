import { copyFileSync, existsSync, mkdirSync, readFileSync, writeFileSync } from "node:fs";
import { join } from "node:path";
import { unzipSync } from "fflate";
import { beforeAll, describe, expect, it } from "vitest";
import { decodePng } from "./decodePng.js";
import { animlab, root, scratch } from "./runAnimlab.js";

// Issue 13 §4: `animlab report --student 学号姓名 --source src/` packs the report skeleton, the
// figures and the sources into 学号姓名.zip. Run as a user would; the archive is listed and opened.

const STUDENT = "3200101234张三";
let dir: string;
let archive: string;
let run: ReturnType<typeof animlab>;
let entries: Record<string, Uint8Array>;

/** Each entry's name and general-purpose flags, from the archive's central directory. */
function centralDirectory(zip: Uint8Array): { name: string; flags: number }[] {
  const bytes = Buffer.from(zip);
  const out: { name: string; flags: number }[] = [];
  for (let at = bytes.indexOf(Buffer.from([0x50, 0x4b, 0x01, 0x02])); at >= 0 && at < bytes.length; ) {
    if (bytes.readUInt32LE(at) !== 0x02014b50) break;
    const flags = bytes.readUInt16LE(at + 8);
    const nameLength = bytes.readUInt16LE(at + 28);
    const extra = bytes.readUInt16LE(at + 30);
    const comment = bytes.readUInt16LE(at + 32);
    out.push({ name: bytes.subarray(at + 46, at + 46 + nameLength).toString("utf8"), flags });
    at += 46 + nameLength + extra + comment;
  }
  return out;
}

beforeAll(() => {
  dir = scratch("report");
  const src = join(dir, "src");
  mkdirSync(join(src, "路径"), { recursive: true });
  mkdirSync(join(src, ".git"), { recursive: true });
  writeFileSync(join(src, "main.cpp"), "int main() { return 0; }\n");
  writeFileSync(join(src, "路径", "cardinal 样条.cpp"), "// P(u) = U^T M B\n");
  writeFileSync(join(src, ".git", "config"), "[core]\n");
  copyFileSync(join(root, "examples/motion-velocity-curve.json"), join(dir, "我的运动.json"));
  archive = join(dir, "out", `${STUDENT}.zip`);
  mkdirSync(join(dir, "out"));
  run = animlab([
    "report",
    "--student",
    STUDENT,
    "--source",
    src,
    "--scene",
    join(dir, "我的运动.json"),
    "-o",
    archive,
    "--lang",
    "zh-CN",
    "--workers",
    "2",
    "--quiet",
  ]);
  entries = existsSync(archive) ? unzipSync(readFileSync(archive)) : {};
}, 600_000);

describe("animlab report", () => {
  it("writes 学号姓名.zip: the report, the figures with the student's scene, the sources with their paths", () => {
    expect(run.stderr).toBe("");
    expect(run.code).toBe(0);
    const names = Object.keys(entries);
    expect(names[0]).toBe(`${STUDENT}/report.md`);
    for (const name of [
      "report.md",
      "figures/index.html",
      "figures/path/reference.png",
      "figures/path/reference.svg",
      "figures/arclength/car.gif",
      "figures/arclength/我的运动.png",
      "figures/arclength/我的运动-speed.svg",
      "figures/arclength/我的运动-motion.gif",
      "源代码/main.cpp",
      "源代码/路径/cardinal 样条.cpp",
    ])
      expect(names, name).toContain(`${STUDENT}/${name}`);
    // Hidden directories (.git) are not sources; the set's own report.md is replaced by the student's.
    expect(names.filter((n) => n.includes(".git"))).toEqual([]);
    expect(names).not.toContain(`${STUDENT}/figures/report.md`);
    expect(Buffer.from(entries[`${STUDENT}/源代码/路径/cardinal 样条.cpp`]!).toString()).toBe(
      "// P(u) = U^T M B\n",
    );
  });

  it("every entry's name is UTF-8 and flagged as such (bit 11), so Chinese names survive", () => {
    const central = centralDirectory(readFileSync(archive));
    expect(central.map((e) => e.name)).toEqual(Object.keys(entries));
    for (const entry of central) expect(entry.flags & 0x800, entry.name).toBe(0x800);
  });

  it("the report has the cover with the student's number and name, the guide's sections and the figures", () => {
    const report = Buffer.from(entries[`${STUDENT}/report.md`]!).toString("utf8");
    expect(report.split("\n")[0]).toBe("# 浙江大学本科实验报告");
    expect(report).toContain("| 课程名称 | 计算机动画 |");
    expect(report).toContain("| 姓名 | 张三 |");
    expect(report).toContain("| 学号 | 3200101234 |");
    for (const field of ["学院", "系", "专业", "指导教师", "日期"])
      expect(report).toContain(`| ${field} |  |`);
    for (const heading of [
      "## 1 总体设计报告",
      "### 1.1 组内分工",
      "## 2 模块设计报告",
      "## 3 其他设计开发文档",
      "### 3.1 测试报告",
      "### 3.2 开发体会",
      "### 3.3 小结",
      "## 4 源代码文件",
    ])
      expect(report).toContain(`\n${heading}\n`);
    expect(report).toContain("打包在 `源代码/` 下的 2 个源代码文件：");
    expect(report).toContain("- [`路径/cardinal 样条.cpp`](源代码/路径/cardinal%20样条.cpp)");
    // Every figure the report shows is in the archive, with its caption under it.
    const images = [...report.matchAll(/^!\[图 (\d+)\. [^\]]*\]\(([^)]+)\)$/gm)];
    expect(images.length).toBeGreaterThan(25);
    for (const [, n, file] of images) {
      expect(entries[`${STUDENT}/${decodeURIComponent(file!)}`], file).toBeDefined();
      expect(report).toContain(`_图 ${n}._ `);
    }
    expect(report).toContain("](figures/arclength/我的运动-motion.gif)");
  });

  it("its PNGs decode to their pictures' size", () => {
    const png = decodePng(entries[`${STUDENT}/figures/arclength/我的运动-speed.png`]!);
    const svg = Buffer.from(entries[`${STUDENT}/figures/arclength/我的运动-speed.svg`]!).toString("utf8");
    expect(svg).toContain("t（秒）");
    const [, width, height] = /<svg[^>]* width="(\d+)" height="(\d+)"/.exec(svg)!;
    expect([png.width, png.height]).toEqual([Number(width), Number(height)]);
    // Not blank: the plot's curves and text are drawn.
    let ink = 0;
    for (let p = 0; p < png.rgba.length; p += 4) if (png.rgba[p]! < 128) ink++;
    expect(ink).toBeGreaterThan(1000);
  });
});

describe("animlab report: refusals", () => {
  it("names the option and value: no --student, a --source that does not exist, an existing output", () => {
    const src = join(dir, "src");
    const noStudent = animlab(["report", "--source", src]);
    expect(noStudent.code).toBe(2);
    expect(noStudent.stderr).toContain("--student is required");
    const noSource = animlab(["report", "--student", STUDENT, "--source", join(dir, "nowhere")]);
    expect(noSource.code).toBe(2);
    expect(noSource.stderr).toContain(`--source ${join(dir, "nowhere")}: no such file or directory`);
    const exists = animlab(["report", "--student", STUDENT, "--source", src, "-o", archive]);
    expect(exists.code).toBe(2);
    expect(exists.stderr).toContain(`-o ${archive}: the file exists; pass --force to replace it`);
    const badScene = animlab([
      "report",
      "--student",
      STUDENT,
      "--source",
      src,
      "-o",
      join(dir, "x.zip"),
      "--scene",
      join(dir, "none.json"),
    ]);
    expect(badScene.code).toBe(2);
    expect(badScene.stderr).toContain(`--scene ${join(dir, "none.json")}: cannot read scene file`);
    expect(existsSync(join(dir, "x.zip"))).toBe(false);
  });

  it("--help says the guide asks for .rar and a .zip is made", () => {
    const help = animlab(["report", "--help"]);
    expect(help.code).toBe(0);
    expect(help.stdout).toMatch(/\.rar/);
    expect(help.stdout).toMatch(/\.zip/);
    for (const option of ["--student", "--source", "--scene", "--output", "--force"])
      expect(help.stdout).toContain(option);
  });
});
