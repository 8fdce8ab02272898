/** 变形实验的绘制：新形状、钢笔与手绘工具、关键帧时间轴、特征点。 */
import type { Messages } from "../../messages.js";
import type { morphDraw as en } from "../en/morphDraw.js";

export const morphDraw: Messages<typeof en> = {
  title: "绘制",
};
