import type { Messages } from "../../messages.js";
import type { path as en } from "../en/path.js";

export const path: Messages<typeof en> = {};
