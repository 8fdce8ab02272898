/** 变形实验的画笔与画刷：每个关键帧的描边颜色、宽度和填充颜色。 */
import { courseTerms } from "@animlab/core";
import type { Messages } from "../../messages.js";
import type { morphStyle as en } from "../en/morphStyle.js";

const { keyframe, inbetween, pen, brush } = courseTerms;

export const morphStyle: Messages<typeof en> = {
  title: `${pen.zh}与${brush.zh}`,
  forKeyframe: `${keyframe.zh} {{number}}（t = {{time}}）`,
  stroke: `${pen.zh}颜色`,
  strokeTitle: `此${keyframe.zh}轮廓线的颜色`,
  strokeDefault: "角色颜色",
  strokeDefaultTitle: `恢复此${keyframe.zh}的角色颜色（起始粉色、中间紫色、终止蓝色）`,
  width: `${pen.zh}宽度（像素）`,
  fill: `用${brush.zh}填充`,
  fillColour: `${brush.zh}颜色`,
  fillColourTitle: `此${keyframe.zh}闭合轮廓内部的颜色`,
  openNoFill: "开放轮廓不填充。",
  hint: `${inbetween.zh}在 OKLab（感知均匀的颜色空间）中混合颜色，宽度按线性插值，随变形的时间进度变化。没有填充的${keyframe.zh}会让另一端的颜色渐显。`,
  edits: {
    stroke: `${keyframe.zh} {{number}} 的${pen.zh}颜色`,
    strokeDefault: `${keyframe.zh} {{number}} 的${pen.zh}颜色：角色颜色`,
    width: `${keyframe.zh} {{number}} 的${pen.zh}宽度`,
    fillOn: `填充${keyframe.zh} {{number}}`,
    fillOff: `${keyframe.zh} {{number}} 不填充`,
    fillColour: `${keyframe.zh} {{number}} 的${brush.zh}颜色`,
  },
};
