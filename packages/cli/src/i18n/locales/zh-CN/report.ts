import { courseTerms } from "@animlab/core";
import type { Messages } from "../../messages.js";
import type { report as en } from "../en/report.js";

/** The report skeleton in 简体中文: the guide's own headings and cover (浙江大学本科实验报告). */
export const report: Messages<typeof en> = {
  title: "浙江大学本科实验报告",
  madeBy:
    "<!-- 由 animlab 生成。请先填写封面，再把每个 _(…)_ 换成你自己的文字。指导书第 4 节要求的设计文档：实验报告封面、总体设计报告、模块设计报告、其他设计开发文档、源代码文件，打包为“学号姓名.rar”（animlab report 生成 .zip：RAR 格式只能用专有的 rar 程序生成）。 -->",
  coverHeading: "封面",
  cover: {
    course: "课程名称",
    name: "姓名",
    college: "学院",
    department: "系",
    major: "专业",
    studentNumber: "学号",
    instructor: "指导教师",
    date: "日期",
  },
  courseName: "计算机动画",
  overall: "1 总体设计报告",
  overallText: "_（同一个组里各同学该报告相同。说明程序的结构、数据流程和所用的工具。）_",
  division: "1.1 组内分工",
  divisionHeader: ["组员", "学号", "承担的模块"],
  structure: "1.2 系统结构与数据流程",
  tools: "1.3 开发环境与工具",
  module: "2 模块设计报告",
  moduleText:
    "_（本人承担的部分，各人不同：每个实验的算法、数据结构和主要函数。下面的插图由 animlab 根据内置示例和你的 --scene 场景生成；请用你自己程序的结果替换或补充。）_",
  labHeading: "2.{{number}} {{title}}",
  algorithm: "_（说明算法，以及你的代码如何实现它。）_",
  figureAlt: "图 {{n}}. {{title}}",
  figureCaption: "_图 {{n}}._ {{caption}}",
  tableCaption: "**表 {{n}}. {{title}}。** {{caption}}",
  discuss: "讨论：",
  toWrite: "_（…）_",
  other: "3 其他设计开发文档",
  tests: "3.1 测试报告",
  testsText: "_（测试了什么、用了哪些输入、预期结果与实际结果，例如退化输入、上表中的闭合误差和弧长误差。）_",
  experience: "3.2 开发体会",
  experienceText: "_（学到了什么、难点在哪里、下次会怎样做。）_",
  summary: "3.3 小结",
  summaryText: "_（对工作的简短总结。）_",
  sourceDirectory: "源代码",
  sources: `4 ${courseTerms.sourceFiles.zh}`,
  sourcesText: "_（组长提供全部源代码，其余同学只包含自己开发的模块的源代码。）_",
  sourcesListed: "打包在 `{{directory}}/` 下的 {{count}} 个源代码文件：",
  errors: {
    studentRequired: "缺少 --student：你的学号姓名，例如 --student 3200101234张三",
    studentPlain: "--student {{student}}：只能是学号姓名（不能含 / 或 \\）",
    sourceRequired: "缺少 --source：你的程序的源代码目录",
    sourceMissing: "--source {{source}}：没有这个文件或目录",
    sourceEmpty: "--source {{source}}：目录里没有源代码文件",
    outputExists: "-o {{output}}：文件已存在；加 --force 才会替换它",
    outputNotFile: "-o {{output}}：已存在且不是文件",
    failed: "report：{{message}}",
  },
  sourcesToList:
    "_（在此列出源代码文件；`animlab report --student 学号姓名 --source src/` 会列出并打包它们。）_",
};
