import type { Messages } from "../../messages.js";
import type { exportDialog as en } from "../en/export.js";

export const exportDialog: Messages<typeof en> = {};
