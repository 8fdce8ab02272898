/** 工作室的视图与存储：二维、三维路径视图的标签和提示，自动保存、标签页同步与版本历史的消息（state/）。 */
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
    transactionAborted: "事务被中止",
  },
  versionLabels: {
    olderCopy: "启动时未恢复（较早的副本）",
    mineWhenTheySaved: "另一个标签页保存时此标签页的修改",
    theirsKept: "另一个标签页的版本（你保留了自己的）",
    yourCopy: "你的副本（两者都保留）",
  },
  coreTexts: {
    uniformMarkers: "u 等间隔（朴素做法）",
    arcLengthMarkers: `等时间间隔处的物体（${courseTerms.arcLength.zh}）`,
  },
};
