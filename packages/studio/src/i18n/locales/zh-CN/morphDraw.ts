/** 变形实验的绘制：新形状、钢笔与手绘工具、关键帧时间轴、特征点。 */
import { courseTerms } from "@animlab/core";
import type { Messages } from "../../messages.js";
import type { morphDraw as en } from "../en/morphDraw.js";

const { keyframe, featurePoint } = courseTerms;

export const morphDraw: Messages<typeof en> = {
  title: "绘制",
  viewLabel:
    "变形视图。拖动正在编辑的关键帧的点移动它；在轮廓附近点击把点插入那条边，Shift+点击插入最近的边。用钢笔时点击放置点、按 Enter 闭合；手绘时按住指针绘制；用特征点工具时点击一个点标记它。",
  newTitle: "未命名变形",
  bar: {
    new: "新建",
    newTitle: `新建场景：空白画布；先画${keyframe.zh} 1，再画${keyframe.zh} 2`,
    tools: "绘制工具",
    budget: "手绘点数",
    keyframe: `正在编辑的${keyframe.zh}`,
    keyLabel: `${keyframe.zh} {{key}} / {{count}}`,
    draftSceneLabel: `新建场景：${keyframe.zh} {{key}} / 2`,
    draftKeyLabel: `{{time}} 秒处的新${keyframe.zh}`,
    newKey: `+ ${keyframe.zh}`,
    newKeyTitle: `在时间轴当前时刻新建${keyframe.zh}，用钢笔或手绘画出空白轮廓`,
    duplicate: "复制",
    duplicateTitle: `把正在编辑的${keyframe.zh}的轮廓复制为时间轴当前时刻的新${keyframe.zh}`,
    delete: "删除",
    deleteTitle: `删除正在编辑的${keyframe.zh}（变形至少保留两个）`,
    earlierTitle: `把正在编辑的${keyframe.zh}的轮廓前移一位（时刻不变）`,
    laterTitle: `把正在编辑的${keyframe.zh}的轮廓后移一位（时刻不变）`,
    time: "时刻（秒）",
  },
  tools: {
    edit: "编辑",
    pen: "钢笔",
    freehand: "手绘",
    features: featurePoint.zh,
  },
  toolTitles: {
    edit: "编辑：拖动点，在轮廓附近点击添加点",
    pen: "钢笔：点击放置点，点击第一个点或按 Enter 闭合，按 Escape 取消",
    freehand: "手绘：按住指针绘制；笔画按点数上限简化",
    features: `${featurePoint.zh}：点击一个点标记或取消标记`,
  },
  hints: {
    edit: `拖动${keyframe.zh} {{key}} 的点移动它；在轮廓附近点击添加点。`,
    pen: `钢笔：点击放置点（至少 {{minimum}} 个），点击第一个点或按 Enter 闭合；Backspace 撤回最后一个点，Escape 取消。画完的轮廓替换${keyframe.zh} {{key}} 的轮廓。`,
    freehand: `手绘：按住指针绘制；松开后笔画简化为最多 {{budget}} 个点，并替换${keyframe.zh} {{key}} 的轮廓。`,
    features: `${featurePoint.zh}：点击${keyframe.zh} {{key}} 的点标记它（按轮廓顺序编号）或取消标记。每个${keyframe.zh}的第 n 个${featurePoint.zh}与下一个${keyframe.zh}的第 n 个插值。`,
    penDraft:
      "钢笔：点击放置点（至少 {{minimum}} 个），点击第一个点或按 Enter 闭合；Backspace 撤回最后一个点，Escape 取消。",
    freehandDraft: "手绘：按住指针绘制；松开后笔画简化为最多 {{budget}} 个点。",
    drawingScene: `新建场景，${keyframe.zh} {{key}} / 2 — {{how}}`,
    drawingKey: `t = {{time}} 秒处的新${keyframe.zh} — {{how}}`,
  },
  titles: {
    newScene: `新建场景：画${keyframe.zh} {{key}}`,
    noFeatures: `{{method}}：只显示${keyframe.zh}，请标记${featurePoint.zh}`,
  },
  marks: {
    label: `${keyframe.zh} {{key}}，{{time}} 秒：拖动改时刻，点击编辑它`,
  },
  features: {
    none: `${featurePoint.zh} + 样条方法只对${featurePoint.zh}插值，但还没有标记任何${featurePoint.zh}。请选择“${featurePoint.zh}”工具，在每个${keyframe.zh}上按对应顺序点击至少 {{minimum}} 个点，各${keyframe.zh}数目相同。`,
    few: `${featurePoint.zh} + 样条方法要求每个${keyframe.zh}至少有 {{minimum}} 个${featurePoint.zh}：请用“${featurePoint.zh}”工具在${keyframe.zh} {{keys}} 上再标记一些。`,
    mismatch: `${featurePoint.zh} + 样条方法把每个${keyframe.zh}的第 n 个${featurePoint.zh}与下一个${keyframe.zh}的第 n 个配对，所以各${keyframe.zh}的数目必须相同：{{counts}}。请用“${featurePoint.zh}”工具标记或取消标记，直到数目一致。`,
    count: `${keyframe.zh} {{key}} 有 {{count}} 个`,
    separator: "，",
  },
  edits: {
    newScene: "新建场景",
    addKeyframe: `在 t = {{time}} 秒添加${keyframe.zh}`,
    redraw: `重画${keyframe.zh} {{key}}`,
    duplicate: `在 t = {{time}} 秒复制${keyframe.zh} {{key}}`,
    delete: `删除${keyframe.zh} {{key}}`,
    move: `把${keyframe.zh} {{key}} 的轮廓移到第 {{to}} 位`,
    retime: `调整${keyframe.zh} {{key}} 的时刻`,
    mark: `把${keyframe.zh} {{key}} 的点 {{index}} 标记为${featurePoint.zh}`,
    unmark: `取消${keyframe.zh} {{key}} 的${featurePoint.zh} {{index}}`,
  },
  notes: {
    "correspondence-auto": `对应方式改为自动（各${keyframe.zh}的点数现在不同）`,
    "hints-dropped": "已删除指向轮廓中不再存在的点的对应提示",
    importHintsDropped: "已删除对应提示（它们指向旧轮廓的点）",
  },
  status: {
    newScene: `新建场景：请画${keyframe.zh} 1。`,
    draftResumed_one: `你正在绘制的新场景已恢复（{{count}} 个轮廓）：请画${keyframe.zh} {{key}}。`,
    draftResumed_other: `你正在绘制的新场景已恢复（{{count}} 个轮廓）：请画${keyframe.zh} {{key}}。`,
    drawKey: `正在绘制新场景：请画${keyframe.zh} {{key}}。`,
    newKeyframe: `t = {{time}} 秒处的新${keyframe.zh}：请画出它的轮廓。`,
    draftCancelled: "已取消绘制；场景保持原样。",
    penCancelled: "已取消轮廓。",
    tooFewPen: "轮廓至少需要 {{minimum}} 个点；目前放置了 {{count}} 个。",
    tooShortStroke: "这一笔太短，构不成轮廓（至少 {{minimum}} 个不同的点）；请重画。",
    placed: "{{count}} 个点",
    simplified: "从画出的 {{samples}} 个点中保留 {{count}} 个（上限 {{budget}}）",
    firstDrawn: `${keyframe.zh} 1 已画好（{{drawn}}）；现在画${keyframe.zh} 2。`,
    sceneMade: `新场景已建立：t = 0 和 1 秒处的 2 个${keyframe.zh}（最后一个 {{drawn}}）。`,
    done: "{{what}}{{details}}",
    keepTwo: `变形至少需要两个${keyframe.zh}：这个不能删除。`,
    timeRange: `${keyframe.zh} {{key}} 不能位于 {{time}} 秒：${keyframe.zh}的时刻必须递增（在相邻两帧之间）。`,
    marked: `{{what}}：${keyframe.zh} {{key}} 有 {{count}} 个${featurePoint.zh}。`,
  },
};
