/**
 * 工作室的视图与存储：二维、三维路径视图的标签和提示，自动保存、标签页同步与版本历史的消息（state/），
 * 以及导入 SVG 时的拒绝理由（morph/svgShape.ts、svgShapeImport.ts）。
 */
import { courseTerms } from "@animlab/core";
import type { Messages } from "../../messages.js";
import type { studio as en } from "../en/studio.js";

const { controlPoint } = courseTerms;

export const studio: Messages<typeof en> = {
  view2d: {
    ariaLabel: `路径视图。单击或轻触添加${controlPoint.zh}，Shift+单击在最近的线段中插入一个，拖动点可移动它，双指捏合可缩放和平移，方向键微移选中的点。`,
    deletePoint: "删除 P{{index}}",
    deletePointTitle: `删除选中的${controlPoint.zh} P{{index}}（Delete / Backspace）`,
    tooltipSegment: "曲线段 i",
  },
  view3d: {
    ariaLabel: `三维路径视图：拖动旋转视角，滚轮缩放，单击${controlPoint.zh}后可移动它`,
    legend: "图例",
    hint: "拖动：旋转视角 · 右键拖动：平移 · 滚轮：缩放 · 单击一个点，再拖动它的箭头",
    contextLost: "三维视图失去了 WebGL 上下文；请重新载入页面以恢复。",
  },
  storage: {
    autosavedScene: "自动保存的场景",
    autosaveNotJson: "自动保存的场景不是有效的 JSON：{{message}}",
    localStorageFailed: "写入 localStorage 失败：{{message}}",
    revisionUnreadable: "{{lab}}存储的修订号无法读取；将重新保存。",
    otherTabNotJson: "另一个标签页的{{lab}}场景不是 JSON：{{message}}",
    otherTabRefused: "另一个标签页的{{lab}}场景被拒绝：{{message}}",
    viewFailed: "保存视图失败：{{message}}",
    indexedDbFailed: "写入 IndexedDB 失败：{{message}}",
    indexedDbTimeout: "IndexedDB 在 {{ms}} 毫秒内没有打开",
    versionFailed: "保留版本失败：{{message}}",
    closedTabKept: "另一个标签页在回答{{lab}}的问题之前被关闭：它未保存的修改已保留在“版本…”中。",
    transactionAborted: "事务被中止",
  },
  versionLabels: {
    olderCopy: "启动时未恢复（较早的副本）",
    mineWhenTheySaved: "另一个标签页保存时此标签页的修改",
    theirsKept: "另一个标签页的版本（你保留了自己的）",
    yourCopy: "你的副本（两者都保留）",
    closedTab: "已关闭标签页的未保存修改",
  },
  svgImport: {
    tooLarge: "文件有 {{bytes}} 字节，超过允许的 {{limit}} 字节",
    tooManyElements: "元素超过 {{limit}} 个",
    tooDeep: "元素嵌套超过 {{limit}} 层",
    script: "文件含有 <script> 元素（不导入活动内容）",
    handler: "<{{tag}}> 带有事件处理属性（{{handler}}）；不导入活动内容",
    missing: "缺少 {{name}}",
    notFinite: '{{name}}="{{value}}" 不是有限的数',
    emptyPoints: "points 为空",
    pointNotFinite: 'points："{{value}}" 不是有限的数',
    oddPoints: "points：数的个数为奇数（{{count}}）",
    emptyPath: "路径为空（没有 d）",
    rectSize: "宽 {{width}}、高 {{height}} 的 rect",
    radius: "半径为 {{rx}} × {{ry}} 的 {{tag}}",
    notShape: "<{{tag}}> 不是形状",
    transform: 'transform="{{value}}" 无法读取（{{message}}）',
    pathData: "路径数据：{{message}}",
    coordinate: "{{command}} 线段的一个坐标不是有限的数（{{value}}）",
    noSegments: "路径为空（没有可画的线段）",
    tooManyPoints: "展平曲线后超过 {{limit}} 个点",
    tooFewPoints: "路径为空（不同的点少于 2 个）",
    noShapes: "其中没有 <path>、<polygon>、<polyline>、<rect>、<circle>、<ellipse> 或 <line>",
    inElement: "{{label}}：{{message}}",
    notXml: "不是格式正确的 XML（{{line}}）",
    notSvg: "根元素是 <{{tag}}>，不是 <svg>",
    labelWithId: '<{{tag}} id="{{id}}">',
    labelNumbered: "第 {{number}} 个 <{{tag}}>",
  },
  coreTexts: {
    uniformMarkers: "u 等间隔（朴素做法）",
    arcLengthMarkers: `等时间间隔处的物体（${courseTerms.arcLength.zh}）`,
  },
};
