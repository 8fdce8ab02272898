import { copyFileSync, existsSync, readFileSync, writeFileSync } from "node:fs";
import { join } from "node:path";
import { beforeAll, describe, expect, it } from "vitest";
import { rasterizeSvg } from "../src/rasterize.js";
import { decodePng } from "./decodePng.js";
import { animlab, root, scratch } from "./runAnimlab.js";

// Issue 13 §1 and §4: `animlab figures --scene mine.json …` adds the student's scenes to the set,
// and LANG=zh_CN.UTF-8 (or --lang zh-CN) writes the set in 简体中文. Run as a user would.

const examples = join(root, "examples");
let dir: string;
let out: string;
let run: ReturnType<typeof animlab>;

beforeAll(() => {
  dir = scratch("figures-scene");
  copyFileSync(join(examples, "path-closed-3d.json"), join(dir, "我的曲线.json"));
  copyFileSync(join(examples, "morph-house-star.json"), join(dir, "house star.json"));
  copyFileSync(join(examples, "ffd-twisting-rod.json"), join(dir, "rod.json"));
  out = join(dir, "set");
  run = animlab(
    [
      "figures",
      "--out",
      out,
      "--quiet",
      "--workers",
      "2",
      "--scene",
      join(dir, "我的曲线.json"),
      "--scene",
      join(dir, "house star.json"),
      "--scene",
      join(dir, "rod.json"),
    ],
    { LANG: "zh_CN.UTF-8", LC_ALL: "", LC_MESSAGES: "" },
  );
}, 600_000);

describe("animlab figures --scene, in 简体中文 from LANG", () => {
  it("writes the scenes' figures, animations and tables beside the examples', named after the files", () => {
    expect(run.stderr).toBe("");
    expect(run.code).toBe(0);
    for (const file of [
      "path/我的曲线.svg",
      "path/我的曲线.png",
      "morph/house-star-onion.svg",
      "morph/house-star-onion.png",
      "morph/house-star.gif",
      "ffd/rod-before-after.svg",
      "ffd/rod-before-after.png",
      "ffd/rod.gif",
      // The examples' are still there.
      "path/reference.svg",
      "arclength/car.gif",
    ])
      expect(existsSync(join(out, file)), file).toBe(true);
    const report = readFileSync(join(out, "report.md"), "utf8");
    expect(report).toContain("](path/我的曲线.png)");
    expect(report).toContain("](morph/house-star.gif)");
    expect(report).toContain("](ffd/rod.gif)");
    // The scenes' tables: the morph's quality rows and the FFD's local coordinates.
    expect(report).toMatch(/^\| house star\.json \| 线性插值 \|/m);
    expect(report).toContain("**表 ");
    expect(report).toMatch(/rod\.json：6 个顶点的局部坐标/);
    // The 3D path scene's picture has its 8 control points and a Chinese caption.
    const svg = readFileSync(join(out, "path/我的曲线.svg"), "utf8");
    expect(svg.match(/<circle class="control-point"/g)?.length).toBeGreaterThan(3);
    const png = decodePng(readFileSync(join(out, "path/我的曲线.png")));
    expect(png.width).toBeGreaterThan(100);
  });

  it("the SVGs carry the Chinese captions, legends and axis titles, and the PNGs draw them", () => {
    const svg = (name: string) => readFileSync(join(out, `${name}.svg`), "utf8");
    expect(svg("path/grain")).toContain(">粒度 = 1</text>");
    expect(svg("path/catmull-rom-alpha")).toContain(">向心（α = 0.5）</text>");
    expect(svg("morph/pencil-onion")).toContain(">矢量线性插值（极坐标）</text>");
    expect(svg("ffd/teapot-before-after")).toContain(">变形前（t = 0）</text>");
    expect(svg("arclength/speed-sine")).toContain(">t（秒）</text>");
    expect(svg("arclength/uniform-vs-arclength")).toContain(">u 等间隔（朴素做法）</text>");
    expect(svg("arclength/arc-length-function")).toContain("A(U)：弧长与曲线参数的关系");
    // The picture's title (its <title>) is the Chinese title of the example.
    expect(svg("path/reference")).toContain("经过八个控制点的 Cardinal 样条曲线");
    // The PNG is the SVG drawn with the CJK font: exactly what the rasteriser gives now.
    const png = decodePng(readFileSync(join(out, "path/grain.png")));
    const again = rasterizeSvg(svg("path/grain"));
    expect([png.width, png.height]).toEqual([again.width, again.height]);
    expect(Buffer.from(png.rgba).equals(Buffer.from(again.pixels))).toBe(true);
  });

  it("index.html and report.md are Chinese: lang, figure numbers, the guide's headings and cover", () => {
    const html = readFileSync(join(out, "index.html"), "utf8");
    expect(html).toContain('<html lang="zh-CN">');
    expect(html).toContain("<figcaption><b>图 1.</b>");
    expect(html).toContain("张力参数");
    const report = readFileSync(join(out, "report.md"), "utf8");
    expect(report.split("\n")[0]).toBe("# 浙江大学本科实验报告");
    for (const field of ["课程名称", "姓名", "学院", "系", "专业", "学号", "指导教师", "日期"])
      expect(report).toMatch(new RegExp(`^\\| ${field} \\|`, "m"));
    const headings = [...report.matchAll(/^## (.+)$/gm)].map((m) => m[1]);
    expect(headings).toEqual(["1 总体设计报告", "2 模块设计报告", "3 其他设计开发文档", "4 源代码文件"]);
    for (const part of ["1.1 组内分工", "3.1 测试报告", "3.2 开发体会", "3.3 小结"])
      expect(report).toContain(`### ${part}`);
    expect(report).toMatch(/^!\[图 1\. [^\]]+\]\(path\/reference\.png\)$/m);
    expect(report).toMatch(/^_图 1\._ 参考曲线：张力参数 τ = 0\.5 的 Cardinal 样条曲线/m);
  });
});

describe("animlab figures --scene: refusals", () => {
  it("an invalid scene names the file and the field; a missing file and a name clash are named too", () => {
    const bad = join(scratch("figures-bad"), "mine.json");
    writeFileSync(bad, JSON.stringify({ version: 1, kind: "path", path: { points: "nope" } }));
    const invalid = animlab(["figures", "--out", join(dir, "never"), "--scene", bad]);
    expect(invalid.code).toBe(2);
    expect(invalid.stderr).toContain(`--scene ${bad}`);
    expect(invalid.stderr).toMatch(/path\.points/);
    const missing = animlab(["figures", "--out", join(dir, "never"), "--scene", join(dir, "nothing.json")]);
    expect(missing.code).toBe(2);
    expect(missing.stderr).toContain(
      `--scene ${join(dir, "nothing.json")}: cannot read scene file: no such file`,
    );
    const clash = join(scratch("figures-clash"), "reference.json");
    copyFileSync(join(examples, "path-reference.json"), clash);
    const clashed = animlab(["figures", "--out", join(dir, "never"), "--scene", clash]);
    expect(clashed.code).toBe(2);
    expect(clashed.stderr).toContain(
      `--scene ${clash}: its figure path/reference has the same name as one of the built-in examples; rename the file`,
    );
    const lang = animlab(["figures", "--out", join(dir, "never"), "--lang", "fr"]);
    expect(lang.code).toBe(2);
    expect(lang.stderr).toMatch(/--lang fr: .*en.*zh-CN/);
    expect(existsSync(join(dir, "never"))).toBe(false);
  });
});
