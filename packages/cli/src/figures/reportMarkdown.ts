import type { Language } from "@animlab/core";
import type { report } from "../i18n/locales/en/report.js";
import { type ReportMessages, reportMessages } from "../report/locales/index.js";
import type { FigureSection, FigureTable } from "./figureSet.js";
import { numbering } from "./indexHtml.js";

/** The cover fields of 浙江大学本科实验报告, in the printed cover's order. */
export const COVER_FIELDS = [
  "course",
  "name",
  "college",
  "department",
  "major",
  "studentNumber",
  "instructor",
  "date",
] as const satisfies readonly (keyof typeof report.cover)[];

/** What the report knows of the student and their work (`animlab report`); all optional. */
export interface ReportDetails {
  language: Language;
  /** 学号 and 姓名, written into the cover. */
  studentNumber?: string;
  name?: string;
  /** Where the figures are, relative to the report ("figures/"); default beside it. */
  figuresPrefix?: string;
  /** The source files (relative, `/`-separated) under `sourceDirectory`, listed in section 4. */
  sources?: { directory: string; files: readonly string[] };
}

const cell = (text: string) => text.replace(/\|/g, "\\|");
/** A file path as a Markdown link target (spaces and brackets escaped; CJK kept as is). */
const target = (path: string) => path.replace(/[ ()<>]/g, (c) => encodeURIComponent(c));

function tableMarkdown(table: FigureTable, number: number, r: ReportMessages): string[] {
  return [
    r("tableCaption", { n: String(number), title: table.title, caption: table.caption }),
    "",
    `| ${table.header.map(cell).join(" | ")} |`,
    `| ${table.header.map(() => "---").join(" | ")} |`,
    ...table.rows.map((row) => `| ${row.map(cell).join(" | ")} |`),
    "",
  ];
}

/**
 * report.md: the skeleton of the course's lab report in Markdown, in the guide's structure (§4
 * 文档要求): the cover of 浙江大学本科实验报告, 1 总体设计报告 (with 组内分工), 2 模块设计报告
 * (one part per lab with its figures and tables already placed and the questions to discuss),
 * 3 其他设计开发文档 (测试报告, 开发体会, 小结) and 4 源代码文件 — for the student to complete in
 * their own words. Figures are linked relative to the report, so it renders in place.
 */
export function reportMarkdown(sections: FigureSection[], details: ReportDetails): string {
  const r = reportMessages(details.language);
  const prefix = details.figuresPrefix ?? "";
  const { figure, table } = numbering(sections);
  const value = (field: (typeof COVER_FIELDS)[number]): string => {
    if (field === "course") return r("courseName");
    if (field === "name") return details.name ?? "";
    if (field === "studentNumber") return details.studentNumber ?? "";
    return "";
  };
  const lines: string[] = [
    `# ${r("title")}`,
    "",
    r("madeBy"),
    "",
    `| ${r("coverHeading")} | |`,
    "| --- | --- |",
    ...COVER_FIELDS.map((field) => `| ${r(`cover.${field}`)} | ${cell(value(field))} |`),
    "",
    `## ${r("overall")}`,
    "",
    r("overallText"),
    "",
    `### ${r("division")}`,
    "",
    `| ${r("divisionHeader", { returnObjects: true }).join(" | ")} |`,
    `| ${r("divisionHeader", { returnObjects: true })
      .map(() => "---")
      .join(" | ")} |`,
    `| ${cell(details.name ?? "")} | ${cell(details.studentNumber ?? "")} | |`,
    "| | | |",
    "",
    `### ${r("structure")}`,
    "",
    r("toWrite"),
    "",
    `### ${r("tools")}`,
    "",
    r("toWrite"),
    "",
    `## ${r("module")}`,
    "",
    r("moduleText"),
    "",
  ];
  sections.forEach((section, index) => {
    lines.push(`### ${r("labHeading", { number: String(index + 1), title: section.reportTitle })}`, "");
    lines.push(r("algorithm"), "");
    for (const f of section.figures) {
      const file = f.kind === "picture" ? `${f.name}.png` : `${f.name}.gif`;
      const n = String(figure.get(f));
      lines.push(
        `![${r("figureAlt", { n, title: f.title }).replace(/[[\]]/g, "")}](${target(prefix + file)})`,
        "",
        r("figureCaption", { n, caption: f.caption }),
        "",
      );
    }
    for (const t of section.tables) lines.push(...tableMarkdown(t, table.get(t)!, r));
    lines.push(r("discuss"), "");
    for (const point of section.discuss) lines.push(`- ${point} ${r("toWrite")}`);
    lines.push("");
  });
  lines.push(
    `## ${r("other")}`,
    "",
    `### ${r("tests")}`,
    "",
    r("testsText"),
    "",
    `### ${r("experience")}`,
    "",
    r("experienceText"),
    "",
    `### ${r("summary")}`,
    "",
    r("summaryText"),
    "",
    `## ${r("sources")}`,
    "",
    r("sourcesText"),
    "",
  );
  if (details.sources) {
    const { directory, files } = details.sources;
    lines.push(r("sourcesListed", { directory, count: String(files.length) }), "");
    for (const file of files) lines.push(`- [\`${file}\`](${target(`${directory}/${file}`)})`);
    lines.push("");
  } else {
    lines.push(r("sourcesToList"), "");
  }
  return lines.join("\n");
}
