/** 自由变形实验的 GPU 变形路径：由哪条路径变形模型以及原因。 */
import type { Messages } from "../../messages.js";
import type { ffdGpu as en } from "../en/ffdGpu.js";

export const ffdGpu: Messages<typeof en> = {
  title: "GPU 变形",
};
