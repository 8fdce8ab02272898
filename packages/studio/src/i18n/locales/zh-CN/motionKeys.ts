/** 运动实验的时间关键帧：绑定在路径上的关键帧、缓动、运动物体。 */
import type { Messages } from "../../messages.js";
import type { motionKeys as en } from "../en/motionKeys.js";

export const motionKeys: Messages<typeof en> = {
  title: "时间关键帧",
};
