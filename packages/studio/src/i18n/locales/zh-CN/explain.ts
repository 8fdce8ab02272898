import type { Messages } from "../../messages.js";
import type { explain as en } from "../en/explain.js";

export const explain: Messages<typeof en> = {};
