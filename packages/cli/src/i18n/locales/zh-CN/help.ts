import type { Messages } from "../../messages.js";
import type * as en from "../en/index.js";

/**
 * `animlab` 的帮助（简体中文）。课程术语取自核心术语表（`$t(terms:…)`），选项名、文件扩展名和
 * 命令名保持原样（用户照样输入）。
 */
export const help: Messages<typeof en.help> = {
  program: {
    description: "渲染、采样和校验 animlab 场景文件。",
    lang: "消息和帮助的语言：en 或 zh-CN（默认取自 LC_ALL、LC_MESSAGES 或 LANG；zh_CN.UTF-8 等 zh 区域设置为 zh-CN，其余为 en）",
    version: "显示版本号",
    help: "显示命令的帮助",
    helpCommand: "显示某个命令的帮助",
  },
  headings: {
    usage: "用法：",
    options: "选项：",
    arguments: "参数：",
    commands: "命令：",
    globalOptions: "全局选项：",
  },
  extra: {
    default: "默认：{{value}}",
    choices: "可选值：{{values}}",
    preset: "预设：{{value}}",
    env: "环境变量：{{name}}",
  },
  commander: {
    afterError: "（用 --help 查看用法）",
    unknownOption: "错误：未知选项 '{{flag}}'",
    unknownCommand: "错误：未知命令 '{{name}}'",
    didYouMean_one: "（你是不是想用 {{candidates}}？）",
    didYouMean_other: "（你是不是想用 {{candidates}}？）",
    missingArgument: "错误：缺少必需的参数 '{{name}}'",
    optionMissingArgument: "错误：选项 '{{flags}}' 缺少取值",
    missingMandatoryOptionValue: "错误：未给出必需的选项 '{{flags}}'",
    excessArguments_one: "错误：参数过多{{where}}。应为 {{expected}} 个参数，实际给了 {{count}} 个。",
    excessArguments_other: "错误：参数过多{{where}}。应为 {{expected}} 个参数，实际给了 {{count}} 个。",
    excessArgumentsFor: "（'{{name}}' 命令）",
    invalidOptionArgument: "错误：选项 '{{flags}}' 的取值 '{{value}}' 无效。{{reason}}",
    invalidArgument: "错误：参数 '{{name}}' 的取值 '{{value}}' 无效。{{reason}}",
  },
  render: {
    description:
      "把场景画成 SVG 或 PNG 图片（与工作室导出的图相同），或把它的动画渲染为 GIF、MP4、WebM、AVI（Motion JPEG）或 PNG 序列。FFD（$t(terms:freeFormDeformation)）场景由 three.js 在无界面 Chromium 中以 3D 绘制（CHROMIUM_PATH，默认 /usr/bin/chromium）：.png（时刻 0，或 --frames N）或动画；FFD 的 .svg 是 `animlab figures` 的线框图（网格模型的边、$t(terms:lattice)；时刻 0 或 --frames N）。",
    scenes: "场景文件（.json）；多个场景写入 -o 指定的目录（见 --format）",
    output: "输出：图片（.svg 或 .png）或动画（$t(messages:animationOutputs)）；多个场景时为目录",
    format: "多个场景：每个写成 <目录>/<名称>.<类型>，类型为 {{formats}} 之一（默认 svg）",
    workers: "多个场景：工作线程数（默认每个 CPU 核一个）",
    scale: "每个 SVG 像素对应的 PNG 像素数",
    animate: "让路径动起来：tension（Cardinal $t(terms:tension) τ 从 0 扫到 1）；运动和变形场景默认就是动画",
    fps: "动画：每秒帧数（默认取场景自己的，否则 {{fps}}）",
    duration: "动画：时长，单位秒（默认取场景自己的，否则 {{duration}}）",
    frames: "动画：只输出这些帧（编号从 0 起，含两端）",
    size: "动画：帧的像素尺寸（默认为场景的显示尺寸）",
    loop: "动画：循环播放；省去最后一帧，GIF 无限重复",
    noLoop: "动画：只播放一次，首尾两帧都显示（默认）",
    quiet: "不显示进度，也不显示结束时的一行",
    force: "覆盖已有的输出文件",
  },
  sample: {
    description:
      "以 JSON 输出场景求值后的几何数据：路径输出的点、各段数据及其弧长，运动的每一帧（t、u、s、位置、切向或标架），变形的每个$t(terms:inbetween)及其质量指标，FFD 每一帧的$t(terms:lattice)和变形后的$t(terms:vertex)。",
    scene: "场景文件（.json）",
    pretty: "缩进 JSON",
    summary: "FFD：每帧只给出包围盒和翻折数，不列出每个$t(terms:vertex)",
    atT: "路径或运动：只给出这些全局参数 t = i + u 处的点（逗号分隔，取值于 [0, 段数]），并给出长度",
    atS: "路径或运动：只给出这些$t(terms:arcLength) s 处的点（逗号分隔，取值于 [0, L]），并给出长度",
    digits: "把每个数四舍五入到 n 位有效数字（默认：能读回同一个双精度数的最短十进制写法）",
    points:
      "FFD：变形这个点列表（.json [[x,y,z],...] 或每行 x,y,z 的 .csv；不需要面）或网格模型文件，而不是场景自带的网格模型",
    weld: "FFD：合并距离小于此值的$t(terms:vertex)（场景单位）；默认不合并，但三角形集合（STL、glTF）会合并相同的角点",
  },
  export: {
    description:
      "写出 FFD 场景在某一时刻变形后的网格模型（OBJ、GLB 或 glTF，含法向），或把整段动画写成每帧一个形变目标的 glTF。变形或运动场景：把动画写成自包含的 SVG 动画（.svg，SMIL，无脚本）或 glTF 动画（.glb/.gltf：运动的平移和旋转通道，变形的形变目标）。",
    scene: "FFD、变形或运动场景文件（.json）",
    output: "输出：$t(messages:export.formats)（变形或运动：.svg、.glb 或 .gltf）",
    time: "取这一时刻变形后的网格模型（默认 0）",
    frame: "取这一帧变形后的网格模型（从 0 起，按场景的 fps 或 --fps）",
    animation: "把每一帧写成 glTF 动画（.glb 或 .gltf）：形变目标由 STEP 权重通道逐个显示",
    fps: "--animation 和 --frame 的每秒帧数（默认取场景的）",
    duration: "--animation 和 --frame 的时长（默认取场景的）",
    interpolation: "运动的 glTF 平移通道：LINEAR（默认）或 CUBICSPLINE（带每一帧的运动速度）",
    quiet: "不显示结束时的一行",
    force: "覆盖已有的输出文件",
  },
  validate: {
    description: "按场景格式校验场景文件；列出每个问题及其 JSON 路径。",
    scenes: "场景文件（.json）",
  },
  figures: {
    description:
      "用内置示例写出$t(terms:report)所需的全部插图、动画和表格（SVG + PNG 图片、GIF 动画），并附 index.html 和 Markdown 报告框架。",
    out: "输出目录",
    quiet: "不显示进度，也不显示结束时的一行",
    force: "写入已有的非空目录（替换这套插图的文件）",
    workers: "写插图的工作线程数（默认每个 CPU 核一个；1 表示在本线程中写）",
    scene: "加入你自己的场景（它的插图、动画和表格，以文件名命名）；可重复",
  },
  report: {
    description:
      "把$t(terms:report)打包成一个压缩包：报告框架（report.md，指导书的封面和各节）、插图（同 `animlab figures`，含你用 --scene 给出的场景）以及你的源代码目录。指导书要求 学号姓名.rar；RAR 只能由专有的 rar 程序写出，所以这里生成 .zip（保留中文文件名，UTF-8）。",
    student: "你的学号和姓名，例如 3200101234张三（用作压缩包的名字）",
    source: "你的程序的源代码目录（放在 源代码/ 下）",
    scene: "加入插图的你自己的场景；可重复",
    output: "压缩包（默认 <学号姓名>.zip）",
    workers: "写插图的工作线程数（默认每个 CPU 核一个）",
    quiet: "不显示进度，也不显示结束时的一行",
    force: "替换已有的压缩包",
  },
  check: {
    description:
      "把学生自己的程序的输出与 animlab 的参考结果比较：path（按$t(terms:grain)输出的点）、morph（$t(terms:inbetween)）、ffd（变形后的$t(terms:vertex)）、arclength（长度、A(u) 表、等$t(terms:arcLength)处的点）。给出在容差下通过与否、第一处不符和常见的错误原因；通过时退出码为 0，未通过为 1。见 docs/check.md。",
    kind: "{{kinds}}",
    scene: "带参数的场景文件（.json）",
    output: "学生程序的输出：C 程序打印的空白或 CSV 分隔的列，或 JSON",
    tolerance: "每一项允许的最大距离，场景单位（默认 0.001）",
    tension: "path、arclength：用这个 Cardinal $t(terms:tension) τ 代替场景中的值",
    grain: "path：用这个每段点数（$t(terms:grain)）代替场景中的值",
    endpoints: "path：虚拟端点用 duplicate（复制）或 reflect（反射），代替场景中的设置",
    time: "ffd：比较的那一帧的时刻（默认为动画的结束时刻）",
    figure: "写出参考结果与输出的叠加图（.svg 或 .png）",
    submissions: "用工作线程检查一个目录中的每个文件；输出 CSV 汇总",
    csv: "与 --submissions 同用：把 CSV 汇总写入此文件",
    workers: "与 --submissions 同用：工作线程数（默认每个 CPU 核一个）",
    json: "以 JSON 输出报告",
    quiet: "不显示结束时的一行",
    force: "覆盖已有的 --figure 或 --csv 文件",
  },
  schema: {
    description: "输出场景文件的 JSON Schema（供编辑器使用）。",
  },
};
