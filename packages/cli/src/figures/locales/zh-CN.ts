import { type CourseTermKey, courseTerms } from "@animlab/core";
import type { FiguresMessages } from "./en.js";

/** The course's word for `key`, as the guide writes it (core's glossary). */
const t = (key: CourseTermKey): string => courseTerms[key].zh;

/** The examples' titles in Chinese (a student's own scene keeps its title). */
const EXAMPLE_TITLES: Record<string, string> = {
  "Cardinal spline through eight control points (tau = 0.5)": `经过八个${t("controlPoint")}的 ${t("cardinalSpline")}（τ = 0.5）`,
  "Tension sweep: tau = 0, 0.25, 0.5, 0.75, 1": `${t("tension")}对比：τ = 0、0.25、0.5、0.75、1`,
  "Unevenly spaced points: centripetal Catmull-Rom": "间距不均的控制点：向心 Catmull–Rom",
  "Two rectangles: 200 x 100 at 0° to 120 x 160 at 60°": "两个矩形：0° 的 200 × 100 到 60° 的 120 × 160",
  "A car moved and rotated by 40°": "平移并旋转 40° 的汽车",
  "A pencil rotated by 90°": "旋转 90° 的铅笔",
  "A pencil turned to face the opposite way (rotated 180°)": "掉转方向的铅笔（旋转 180°）",
  "A convex octagon to a concave four-pointed star": "凸八边形到凹四角星",
  "An arm bending at the elbow (open polyline, forearm turned 100°)":
    "在肘部弯曲的手臂（开折线，前臂转 100°）",
  "A rod that twists and bends (design a simple animation with FFD)":
    "扭转并弯曲的杆（用 FFD 设计一个简单动画）",
  "A teapot that squashes, stretches and leans": "压扁、拉伸并倾斜的茶壶",
  "Equal u steps are not equal distances": "u 的等间隔不是等距离",
  "A car on a winding road: accelerate, cruise, decelerate": "弯曲道路上的汽车：加速、匀速、减速",
  "A drawn distance-time curve": `手绘的距离–时间曲线（${t("velocityCurve")}）`,
  "A 3D flight loop with banking": "带倾侧的三维飞行环线",
};

/** `animlab figures --lang zh-CN`: the texts of en.ts in 简体中文, with the course's terms. */
export const zhCN: FiguresMessages = {
  htmlLang: "zh-CN",
  sceneTitle: (title) => EXAMPLE_TITLES[title] ?? title,
  path: {
    title: `${t("pathCurve")}：${t("cardinalSpline")}`,
    reportTitle: t("pathCurve"),
    discuss: [
      `${t("cardinalSpline")}的矩阵 M(τ) 如何对应到代码（哪个元素乘以哪个${t("controlPoint")}）。`,
      `${t("tension")} τ 对形状的影响：τ = 0 得到直线段，τ 越大曲线越圆、切线越长。`,
      `为什么要复制首尾${t("controlPoint")}（虚拟控制点），${t("grain")}改变了什么。`,
    ],
    alphaUniform: "均匀（α = 0）",
    alphaCentripetal: "向心（α = 0.5）",
    alphaChordal: "弦长（α = 1）",
    referenceCaption: (tau, points, grain) =>
      `参考曲线：${t("tension")} τ = ${tau} 的 ${t("cardinalSpline")}，经过 ${points} 个${t("controlPoint")}（红色，带编号）；${t("grain")} = ${grain}，即算法每段输出的点数（黑点）；虚线为控制多边形。`,
    sweepCaption: (taus) =>
      `${t("tension")}对比：同一组${t("controlPoint")}上叠画 τ = ${taus} 的 ${t("cardinalSpline")}。τ = 0 时各点以直线段相连；τ 越大，切线越长，曲线越圆。`,
    catmullRomTitle: "间距不均的控制点上的均匀、向心与弦长 Catmull–Rom 样条",
    catmullRomCaption: `经过间距不均的${t("controlPoint")}的 Catmull–Rom 样条，节点指数 α = 0（均匀：点密集处冲过头并打圈）、α = 0.5（向心：无尖点、无自交）和 α = 1（弦长）。`,
    grainTitle: `${t("grain")}由粗到细`,
    grainCaption: (grains) =>
      `参考曲线以${t("grain")} = ${grains}（每段输出的点数）输出：同一条样条，采样越来越密；${t("grain")}粗时可见程序所画的折线。`,
    grainPanel: (grain) => `${t("grain")} = ${grain}`,
    sceneCaption: (title, curve, points, grain) =>
      `${title}：经过 ${points} 个${t("controlPoint")}（红色，带编号）的${curve}，${t("grain")} = ${grain}（每段输出的点数）。`,
    cardinalCurve: (tau) => `${t("tension")} τ = ${tau} 的 ${t("cardinalSpline")}`,
    catmullRomCurve: (alpha) => `α = ${alpha} 的 Catmull–Rom 样条`,
    kochanekBartelsCurve: "Kochanek–Bartels 样条",
  },
  morph: {
    title: `关键帧插值：${t("linearInterpolation")}、${t("vectorInterpolation")}与内蕴插值`,
    reportTitle: `关键帧动画系统（${t("linearInterpolation")}与${t("vectorInterpolation")}）`,
    discuss: [
      `为什么${t("linearInterpolation")}会使旋转的形状收缩（t = 0.5 时铅笔只剩 cos 45° 倍长；转 180° 时缩成一点）。`,
      `${t("vectorInterpolation")}（极坐标）保持了什么（边的${t("edgeLength")}和${t("edgeAngle")}），为什么它的边链可能不闭合（闭合误差）。`,
      "内蕴插值如何使轮廓精确闭合，质量表对每组形状说明了什么。",
    ],
    pairRectangles: "两个角度的矩形",
    pairCar: "汽车",
    pairPencil: "铅笔",
    pairPencilFlipped: "掉转方向的铅笔",
    pairConvexConcave: "凸多边形与凹多边形",
    pairArm: "转动的手臂",
    methodLinear: t("linearInterpolation"),
    methodVector: `${t("vectorInterpolation")}（极坐标）`,
    methodIntrinsic: "内蕴插值",
    onionTitle: (label) => `${label}：${t("linearInterpolation")}、${t("vectorInterpolation")}与内蕴插值`,
    onionCaption: (label, title, inbetweens, steps) =>
      `${label}（${title}）：${t("initialShape")}（粉色）、t = j/M（M = ${steps}）处的 M − 1 = ${inbetweens} 个${t("inbetween")}（灰色）和${t("finalShape")}（蓝色），按${t("linearInterpolation")}、${t("vectorInterpolation")}与内蕴插值并排画出，比例相同。`,
    gifTitle: (label) => `${label}：三种方法的动画`,
    gifCaption: (label, methods, duration, fps) =>
      `${label}：三种方法（从左到右：${methods}）在每一帧的${t("intermediateShape")}，${t("keyframe")}为虚线；${duration} 秒，每秒 ${fps} 帧。`,
    listSeparator: "、",
    qualityTitle: `${t("inbetween")}的质量`,
    qualityCaption: `每组形状、每种方法在其${t("inbetween")}上的：最大闭合误差（插值后的边链离起点有多远，占周长的比例）、最大边长偏差（|L_i − ((1 − t) L_Ai + t L_Bi)| 除以平均边长）、t = ½ 时的面积与插值面积 (1 − t) A_A + t A_B 的对比，以及任一${t("inbetween")}的最多自交数。`,
    qualityHeader: [
      "形状",
      "方法",
      "闭合误差（最大）",
      "边长偏差（最大）",
      "t = ½ 时的面积",
      "t = ½ 时的插值面积",
      "自交数（最多）",
    ],
    open: "—（开折线）",
  },
  ffd: {
    title: t("freeFormDeformation"),
    reportTitle: "三维 Free Form Deformation (FFD)",
    discuss: [
      `顶点的${t("localCoordinates")} (s, t, u) 如何由${t("lattice")}坐标系 X0 + sS + tT + uU 求得。`,
      `变形后的${t("vertex")}如何是移动后${t("latticeControlPoint")}的 Bernstein 加权和，为什么 s, t, u 在 [0, 1] 内的顶点留在控制点的凸包内。`,
      "动画是如何设计的（哪些控制点在何时移动）。",
    ],
    exampleTwistingRod: "扭转的杆",
    exampleTeapot: "茶壶",
    bernstein: "Bernstein",
    bspline: "B 样条",
    beforeAfterTitle: (label) => `${label}：变形前后的${t("lattice")}与网格模型`,
    beforeAfterCaption: (title, lattice, basis, end, azimuth, elevation) =>
      `${title}：${lattice} 的 ${basis} ${t("lattice")}（红色）与模型的线框（蓝色），静止时（t = 0）与变形后（t = ${end} 秒）；正交投影，方位角 ${azimuth}°，仰角 ${elevation}°。`,
    before: "变形前（t = 0）",
    after: (end) => `变形后（t = ${end} 秒）`,
    gifTitle: (label) => `${label}：FFD 动画`,
    gifCaption: (title, end, fps) =>
      `${title}：示例动画，${end} 秒，每秒 ${fps} 帧；${t("lattice")}移动，模型随之变形。`,
    frameCaption: (time) => `t = ${time} 秒`,
    localTitle: (label, count) => `${label}：${count} 个${t("vertex")}的${t("localCoordinates")}`,
    localCaption: (label, count, end) =>
      `${label}（${count} 个${t("vertex")}）：静止位置 X、满足 X = X0 + sS + tT + uU 的${t("localCoordinates")} (s, t, u)，以及 t = ${end} 秒时变形后的位置。`,
    localHeader: (end) => [t("vertex"), "静止位置 X (x, y, z)", "(s, t, u)", `t = ${end} 秒时变形后`],
  },
  arclength: {
    title: `${t("arcLengthParameterization")}与速度控制`,
    reportTitle: `路径曲线${t("arcLengthParameterization")}`,
    discuss: [
      `为什么曲线参数 u 的等间隔不是等距离（曲线对 u 变化慢的地方标记挤在一起）。`,
      `s = A(u) 如何用${t("numericalIntegration")}（自适应 Gauss–Legendre）计算、如何求逆（${t("bisection")}或牛顿法），并改正指导书公式中的符号错误。`,
      "每种速度曲线对 s(t)、v(t)、a(t) 的影响，以及弧长误差有多大。",
    ],
    profileConstant: "匀速",
    profileSine: "正弦缓入缓出",
    profileSineCruise: "带匀速段的正弦缓动（0.2, 0.8）",
    profileAccelerate: "加速、匀速、减速（0.25, 0.75）",
    profileDrawn: "手绘的距离–时间曲线",
    uniformCaption: (title, markers) =>
      `${title}：同一路径上，u 等间隔处的 ${markers} 个标记（橙色圆圈），以及匀速运动时 ${markers} 个等时间间隔处的物体，即弧长等间隔（蓝点）。`,
    functionTitle: `${t("arcLengthFunction")} A(u) 与曲线参数 u 的关系`,
    functionCaption: (title) =>
      `${title}：从起点起的${t("arcLength")} A(U) 随全局曲线参数 U = i + u（第 i 段）的变化，由 animlab 的自适应 Gauss–Legendre ${t("numericalIntegration")}求得；直线 A = L·U/n 是 u 等间隔所需的关系。A 比直线陡的地方，u 的一步走过的距离更长。`,
    speedTitle: (label) => `s(t)、v(t)、a(t)：${label}`,
    speedCaption: (label, duration, samples) =>
      `汽车道路上的速度曲线“${label}”（${duration} 秒）：距离 s(t)、速度 v(t) 与加速度 a(t)，取自 animlab 计算的运动（${samples} 个采样）。`,
    carCaption: (title, duration, fps, width, height) =>
      `${title}：汽车动画，${duration} 秒，每秒 ${fps} 帧（${width} × ${height} 像素）。`,
    plotDistance: (label) => `s(t)：沿路径的距离 — ${label}`,
    plotSpeed: "v(t)：速度",
    plotAcceleration: "a(t)：加速度",
    axisTime: "t（秒）",
    axisDistance: "s（单位）",
    axisSpeed: "v（单位/秒）",
    axisAcceleration: "a（单位/秒²）",
    functionPlotTitle: `A(U)：${t("arcLength")}与曲线参数的关系`,
    functionAxisU: (segments) => `U = i + u（共 ${segments} 段中的第 i 段）`,
    functionAxisA: "A（单位）",
    functionSeries: "A(U)，自适应 Gauss–Legendre",
    functionLine: `L·U / n（假如 u 就是${t("arcLength")}）`,
    errorTitle: `${t("arcLength")}误差`,
    errorCaption: (chords, checks) =>
      `每条示例路径：自适应 Gauss–Legendre 求积得到的长度 L = A(1) 及其误差估计；弦表（每段 ${chords} 条弦的折线）的相对误差 (L − L_table) / L；以及用每种方法求逆 u = A⁻¹(s) 时，在 ${checks} 个均匀分布的 s 上 |A(u(s)) − s| / L 的最大值。`,
    errorHeaderStart: ["路径", "L（自适应 GL）", "L 的误差估计"],
    errorHeaderChord: (n) => `弦表，每段 ${n} 条：(L − L_n) / L`,
    errorHeaderInversion: (mode) => `max |A(u(s)) − s| / L，${mode}`,
    sceneCaption: (title, duration, markers) =>
      `${title}：路径、物体在 ${duration} 秒内 ${markers} 个等时间间隔处的位置（蓝点），以及场景显示的 u 等间隔标记（橙色圆圈）。`,
    sceneSpeedCaption: (title, duration, samples) =>
      `${title}：场景运动在 ${duration} 秒内的距离 s(t)、速度 v(t) 与加速度 a(t)，取自 animlab 计算的运动（${samples} 个采样）。`,
    sceneGifCaption: (title, duration, fps) => `${title}：运动动画，${duration} 秒，每秒 ${fps} 帧。`,
  },
  scene: {
    morphLabel: (file) => `你的场景 ${file}`,
    ffdGifCaption: (title, end, fps) =>
      `${title}：场景的动画，${end} 秒，每秒 ${fps} 帧；${t("lattice")}移动，模型随之变形。`,
  },
  coreTexts: {
    "equal steps of u (naive)": "u 等间隔（朴素做法）",
    "the object at equal time steps (arc length)": `等时间间隔处的物体（${t("arcLength")}）`,
  },
  errors: {
    language: (option) => `--lang ${option}：应为 en 或 zh-CN`,
    notDirectory: (out) => `--out ${out}：已存在且不是目录`,
    notEmpty: (out) => `--out ${out}：目录不为空；加 --force 才会把插图写进去`,
    interrupted: (signal) => `已中断（${signal}）；没有写出任何文件`,
    failed: (message) => `figures：${message}`,
    inTheWayFile: (out, file) => `--out ${out}：${file} 挡住了去路（不是文件）`,
    inTheWayDirectory: (out, directory) => `--out ${out}：${directory} 挡住了去路（不是目录）`,
    cannotWrite: (out, message) => `--out ${out}：无法写出插图：${message}`,
    sceneClash: (file, name, other) => `--scene ${file}：它的插图 ${name} 与${other}的插图同名；请给文件改名`,
    builtInExamples: "内置示例",
    otherScene: (file) => ` --scene ${file} `,
  },
  index: {
    title: "animlab figures：实验报告的插图",
    intro:
      '四个计算机动画实验的全部插图、动画和表格，由 <code>animlab figures</code> 根据内置示例场景生成。图片为 SVG（矢量），每张旁边附 PNG；动画为 GIF。同一命令每次写出相同的文件。报告框架见 <a href="report.md">report.md</a>。',
    allFiles: "全部文件",
    discuss: "报告中请讨论：",
    figure: (n) => `图 ${n}.`,
    table: (n, title) => `表 ${n}. ${title}。`,
  },
};
