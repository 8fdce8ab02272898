import { describe, expect, it } from "vitest";
import type { FigureSection } from "../src/figures/figureSet.js";
import { reportMarkdown } from "../src/figures/reportMarkdown.js";
import { splitStudent } from "../src/report/reportCommand.js";

// The report skeleton (reportMarkdown.ts) in both languages, from a one-figure, one-table set.

const sections: FigureSection[] = [
  {
    id: "path",
    title: "Path curves",
    reportTitle: "路径控制曲线 Path curves",
    discuss: ["What τ does."],
    figures: [
      {
        kind: "picture",
        name: "path/my curve",
        title: "My [curve]",
        caption: "The curve.",
        draw: () => ({ width: 1, height: 1, background: "#fff", shapes: [] }),
      },
    ],
    tables: [
      { id: "t", title: "Lengths", caption: "L per path.", header: ["path", "L"], rows: [["a|b", "1"]] },
    ],
  },
];

describe("reportMarkdown", () => {
  it("English: the guide's parts with both languages' headings, the cover filled from the student", () => {
    const report = reportMarkdown(sections, {
      language: "en",
      ...splitStudent("3200101234 Li Lei"),
      figuresPrefix: "figures/",
      sources: { directory: "source", files: ["main.cpp", "lab 1/spline.cpp"] },
    });
    const lines = report.split("\n");
    expect(lines[0]).toBe("# Zhejiang University undergraduate lab report · 浙江大学本科实验报告");
    expect(report).toContain("| 姓名 Name | Li Lei |");
    expect(report).toContain("| 学号 Student number | 3200101234 |");
    expect(report).toContain("| 课程名称 Course | 计算机动画 Computer Animation |");
    expect(report).toContain("| Li Lei | 3200101234 | |");
    expect([...report.matchAll(/^## (.+)$/gm)].map((m) => m[1])).toEqual([
      "1 总体设计报告 Overall design report",
      "2 模块设计报告 Module design report",
      "3 其他设计开发文档 Other design documents",
      "4 源代码文件 Source files",
    ]);
    expect(lines).toContain("### 2.1 路径控制曲线 Path curves");
    // The figure: alt text without brackets, the path escaped, the caption numbered.
    expect(lines).toContain("![Figure 1. My curve](figures/path/my%20curve.png)");
    expect(lines).toContain("_Figure 1._ The curve.");
    expect(lines).toContain("**Table 1. Lengths.** L per path.");
    expect(lines).toContain("| a\\|b | 1 |");
    expect(lines).toContain("- What τ does. _(…)_");
    expect(lines).toContain("The 2 source files packed under `source/`:");
    expect(lines).toContain("- [`lab 1/spline.cpp`](source/lab%201/spline.cpp)");
  });

  it("简体中文: 浙江大学本科实验报告 with the guide's headings; without sources it says how to list them", () => {
    const report = reportMarkdown(sections, { language: "zh-CN" });
    expect(report.split("\n")[0]).toBe("# 浙江大学本科实验报告");
    for (const field of [
      "课程名称 | 计算机动画",
      "姓名 | ",
      "学院 | ",
      "系 | ",
      "专业 | ",
      "学号 | ",
      "指导教师 | ",
      "日期 | ",
    ])
      expect(report).toContain(`| ${field}`);
    expect(report).toContain("![图 1. My curve](path/my%20curve.png)");
    expect(report).toContain("**表 1. Lengths。** L per path.");
    expect(report).toContain("`animlab report --student 学号姓名 --source src/`");
  });

  it("splitStudent: 学号 is the leading digits, 姓名 the rest", () => {
    expect(splitStudent("3200101234张三")).toEqual({ studentNumber: "3200101234", name: "张三" });
    expect(splitStudent("3200101234")).toEqual({ studentNumber: "3200101234" });
    expect(splitStudent("张三")).toEqual({ name: "张三" });
  });
});
