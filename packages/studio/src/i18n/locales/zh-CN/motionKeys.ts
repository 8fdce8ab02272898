/** 运动实验的时间关键帧：绑定在路径上的关键帧、缓动、运动物体。 */
import { courseTerms } from "@animlab/core";
import type { Messages } from "../../messages.js";
import type { motionKeys as en } from "../en/motionKeys.js";

const { controlPoint, keyframe } = courseTerms;

export const motionKeys: Messages<typeof en> = {
  title: `时间${keyframe.zh}`,
  hintNone: `没有时间${keyframe.zh}：由速度曲线决定时间。添加${keyframe.zh}，可把物体在当前时刻绑定到离它最近的${controlPoint.zh}。`,
  hintKeys_one: "{{count}} 个关键帧：物体在该时刻位于该处，之前和之后都停在那里。",
  hintKeys_other:
    "{{count}} 个关键帧：物体在每个关键帧的时刻位于其位置；每个关键帧的缓动决定到下一个关键帧的运动方式。",
  add: "在 {{time}} s 添加关键帧",
  addTitle: "在当前时刻、离物体最近的控制点处添加关键帧（该时刻已有关键帧时，把它移到该点）",
  addEdit: "在 {{time}} s、控制点 {{point}} 处的时间关键帧",
  key: "关键帧 {{index}}",
  time: "t（s）",
  place: "位置",
  point: `${controlPoint.zh} {{index}}`,
  distance: "距离",
  distanceValue: "s",
  distanceFraction: "s（占 L 的比例）",
  ease: "到下一帧的缓动",
  lastEase: "最后一个关键帧不开始任何区间：后面有关键帧时才用到它的缓动。",
  delete: "删除",
  deleteTitle: "删除关键帧 {{index}}",
  deleteEdit: "删除时间关键帧 {{index}}",
  timeEdit: "时间关键帧 {{index}}：t = {{value}} s",
  pointEdit: "时间关键帧 {{index}}：位于控制点 {{point}}",
  distanceEdit: "时间关键帧 {{index}}：s = {{value}}",
  easeEdit: "时间关键帧 {{index}}：缓动 {{ease}}",
  lastKey: "路径关键帧至少要有一个关键帧；要去掉它们，请选择其他速度曲线。",
  current: "物体此刻在这里",
  distanceNote: "由时间关键帧决定物体的位置（不使用起止距离）；L = {{total}}。",
  eases: {
    linear: "线性",
    smooth: "平滑（正弦）",
    ease: "缓动（ease）",
    "ease-in": "缓入（ease-in）",
    "ease-out": "缓出（ease-out）",
    "ease-in-out": "缓入缓出（ease-in-out）",
  },
  presetEase: "缓动",
  presetEaseEdit: "速度曲线缓动：{{ease}}",
  interpolation: "插值",
  interpolationEdit: "速度曲线插值：{{label}}",
  interpolations: {
    cardinal: "Cardinal 样条（τ）",
    monotone: "单调（Fritsch–Carlson）：绝不后退",
  },
  keyMarksLabel: "时间轴上的时间关键帧",
  keyMark: "时间关键帧 {{index}}，{{time}} s",
  explainProfile_one:
    "{{count}} 个时间关键帧：sₖ 是其控制点的弧长（core 的 A）或其距离，eₖ 是其缓动。L = {{L}}，T = {{T}} s。",
  explainProfile_other:
    "{{count}} 个时间关键帧：sₖ 是关键帧 k 的控制点的弧长（core 的 A）或其距离，eₖ 是其缓动；第一个关键帧之前和最后一个之后物体停着。L = {{L}}，T = {{T}} s。",
  axisDistance: "s / L（距离）",
  speedKeys: {
    key: "关键帧 {{index}}，{{time}} s：v = {{speed}}",
    edit: "关键帧 {{index}} 处的速度：v = {{value}} {{unit}}/s",
    hint: "在 v(t) 图上上下拖动关键帧，设定该处的速度（时刻与起止不变，由其余区间补偿）；双击 v(t) 添加关键帧。",
  },
  objects: {
    custom: "自定义（SVG 文件）…",
    svgInput: "以其中最大图形作为物体的 SVG 文件（车头朝右）",
    openSvg: "打开 SVG…",
    openSvgTitle: "用 SVG 文件中最大的图形替换物体轮廓（车头朝右绘制）",
    svgEdit: "来自 {{name}} 的物体轮廓",
    svgError: "{{name}}：{{message}}",
    followersHint: "同一路径上的更多物体，每个比第一个晚一段时间。",
    add: "添加物体",
    addTitle: "路径上跟随第一个物体的另一个物体",
    addEdit: "添加晚 {{offset}} s 的物体",
    follower: "物体 {{index}}",
    offset: "晚（s）",
    offsetEdit: "物体 {{index}}：晚 {{value}} s",
    deleteTitle: "移除物体 {{index}}",
    deleteEdit: "移除物体 {{index}}",
  },
};
