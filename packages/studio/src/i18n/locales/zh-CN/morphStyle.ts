/** 变形实验的画笔与画刷：每个关键帧的描边颜色、宽度和填充颜色。 */
import type { Messages } from "../../messages.js";
import type { morphStyle as en } from "../en/morphStyle.js";

export const morphStyle: Messages<typeof en> = {
  title: "画笔与画刷",
};
