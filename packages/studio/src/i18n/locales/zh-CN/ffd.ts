/** 自由变形实验：面板、控制格、关键帧、变形器、网格文件和消息。 */
import type { Messages } from "../../messages.js";
import type { ffd as en } from "../en/ffd.js";

export const ffd: Messages<typeof en> = {
  title: "自由变形实验",
};
