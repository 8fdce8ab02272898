/** 内置示例场景（examples/*.json）的标题，按文件名索引。 */
import type { Messages } from "../../messages.js";
import type { examples as en } from "../en/examples.js";

export const examples: Messages<typeof en> = {
  title: "示例",
};
