/**
 * The texts of the report skeleton (report.md of `animlab figures` and `animlab report`) in
 * English; zh-CN.ts has the same keys. A namespace of the CLI's catalogs (i18n/index.ts), as the figures'.
 */
export const report = {
  title: "Zhejiang University undergraduate lab report · 浙江大学本科实验报告",
  madeBy:
    "<!-- Made by animlab. Fill in the cover, then replace every _(…)_ with your own text. The course guide (§4) asks for these parts: the cover, the overall design report, the module design report, the other design documents and the source files, packed as 学号姓名.rar (animlab report writes a .zip: RAR needs the proprietary rar program). -->",
  coverHeading: "Cover 封面",
  /** The cover's fields in the guide's order, with the Chinese field names of the printed cover. */
  cover: {
    course: "课程名称 Course",
    name: "姓名 Name",
    college: "学院 College",
    department: "系 Department",
    major: "专业 Major",
    studentNumber: "学号 Student number",
    instructor: "指导教师 Instructor",
    date: "日期 Date",
  },
  courseName: "计算机动画 Computer Animation",
  overall: "1 总体设计报告 Overall design report",
  overallText:
    "_(The design of the whole system — the same for everyone in the group. State the program's structure and data flow, and the tools used.)_",
  division: "1.1 组内分工 Division of work in the group",
  divisionHeader: ["Member", "Student number", "Modules"],
  structure: "1.2 Structure and data flow",
  tools: "1.3 Development environment and tools",
  module: "2 模块设计报告 Module design report",
  moduleText:
    "_(The part you built yourself (different for each member): for each lab, the algorithm, the data structures and the main functions. The figures below were made by animlab from the built-in examples and your --scene files; replace or extend them with your own program's results.)_",
  labHeading: "2.{{number}} {{title}}",
  algorithm: "_(Describe the algorithm and how your code implements it.)_",
  figureAlt: "Figure {{n}}. {{title}}",
  figureCaption: "_Figure {{n}}._ {{caption}}",
  tableCaption: "**Table {{n}}. {{title}}.** {{caption}}",
  discuss: "Discuss (讨论):",
  toWrite: "_(…)_",
  other: "3 其他设计开发文档 Other design documents",
  tests: "3.1 测试报告 Test report",
  testsText:
    "_(What you tested, with which inputs, the expected and the observed results — for example the degenerate inputs, the closure gap, the arc-length error in the tables above.)_",
  experience: "3.2 开发体会 Development notes",
  experienceText: "_(What you learned, what was hard, what you would do differently.)_",
  summary: "3.3 小结 Summary",
  summaryText: "_(A short summary of the work.)_",
  /** The archive's directory of the student's source files. */
  sourceDirectory: "source",
  sources: "4 源代码文件 Source files",
  sourcesText:
    "_(The group leader hands in all the source code; every other member only the modules they wrote.)_",
  sourcesListed: "The {{count}} source files packed under `{{directory}}/`:",
  sourcesToList:
    "_(List your source files here; `animlab report --student 学号姓名 --source src/` lists and packs them.)_",
  /** `animlab report`'s refusals and failures. */
  errors: {
    studentRequired:
      "--student is required: your 学号姓名 (student number and name), e.g. --student 3200101234张三",
    studentPlain: "--student {{student}}: must be a plain name (no / or \\)",
    sourceRequired: "--source is required: the directory of your program's source files",
    sourceMissing: "--source {{source}}: no such file or directory",
    sourceEmpty: "--source {{source}}: the directory holds no source files",
    outputExists: "-o {{output}}: the file exists; pass --force to replace it",
    outputNotFile: "-o {{output}}: exists and is not a file",
    failed: "report: {{message}}",
  },
};
