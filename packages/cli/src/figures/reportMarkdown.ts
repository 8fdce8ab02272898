import type { FigureSection, FigureTable } from "./figureSet.js";
import { numbering } from "./indexHtml.js";

/** The cover fields of the course's report (实验报告封面), Chinese and English. */
export const COVER_FIELDS = [
  ["课程名称", "Course"],
  ["姓名", "Name"],
  ["学院", "College"],
  ["系", "Department"],
  ["专业", "Major"],
  ["学号", "Student number"],
  ["指导教师", "Instructor"],
  ["日期", "Date"],
] as const;

/** The report's sections after the cover, as the course guide lists them (§4 文档要求). */
export const REPORT_SECTIONS = [
  "1 总体设计 Overall design",
  "2 模块设计 Module design",
  "3 测试 Tests",
  "4 小结 Summary",
] as const;

const cell = (text: string) => text.replace(/\|/g, "\\|");

function tableMarkdown(table: FigureTable, number: number): string[] {
  return [
    `**Table ${number}. ${table.title}.** ${table.caption}`,
    "",
    `| ${table.header.map(cell).join(" | ")} |`,
    `| ${table.header.map(() => "---").join(" | ")} |`,
    ...table.rows.map((row) => `| ${row.map(cell).join(" | ")} |`),
    "",
  ];
}

/**
 * report.md: a skeleton of the course's lab report in Markdown — the cover fields, then overall
 * design, module design (one part per lab with its figures and tables already placed and the
 * questions to discuss), tests and summary — for the student to complete in their own words.
 * Figures are linked relative to the report, so it renders in place.
 */
export function reportMarkdown(sections: FigureSection[]): string {
  const { figure, table } = numbering(sections);
  const lines: string[] = [
    "# 计算机动画 实验报告 · Computer Animation lab report",
    "",
    "<!-- Made by `animlab figures`. Fill in the cover, then replace every _(…)_ with your own text. -->",
    "",
    "| 封面 Cover | |",
    "| --- | --- |",
    ...COVER_FIELDS.map(([zh, en]) =>
      zh === "课程名称" ? `| ${zh} ${en} | 计算机动画 Computer Animation |` : `| ${zh} ${en} | |`,
    ),
    "",
    `## ${REPORT_SECTIONS[0]}`,
    "",
    "_(The design of the whole system — the same for everyone in the group. State the division of work in the group (组内分工), the program's structure and data flow, and the tools used.)_",
    "",
    `## ${REPORT_SECTIONS[1]}`,
    "",
    "_(The part you built yourself: for each lab, the algorithm, the data structures and the main functions. The figures below were made by animlab from the built-in examples; replace or extend them with your own program's results.)_",
    "",
  ];
  sections.forEach((section, index) => {
    lines.push(`### 2.${index + 1} ${section.reportTitle}`, "");
    lines.push("_(Describe the algorithm and how your code implements it.)_", "");
    for (const f of section.figures) {
      const file = f.kind === "picture" ? `${f.name}.png` : `${f.name}.gif`;
      lines.push(
        `![Figure ${figure.get(f)}. ${f.title}](${file})`,
        "",
        `_Figure ${figure.get(f)}._ ${f.caption}`,
        "",
      );
    }
    for (const t of section.tables) lines.push(...tableMarkdown(t, table.get(t)!));
    lines.push("Discuss (讨论):", "");
    for (const point of section.discuss) lines.push(`- ${point} _(…)_`);
    lines.push("");
  });
  lines.push(
    `## ${REPORT_SECTIONS[2]}`,
    "",
    "_(The test report: what you tested, with which inputs, the expected and the observed results — for example the degenerate inputs, the closure gap, the arc-length error in the tables above.)_",
    "",
    `## ${REPORT_SECTIONS[3]}`,
    "",
    "_(开发体会、小结: what you learned, what was hard, what you would do differently.)_",
    "",
  );
  return lines.join("\n");
}
