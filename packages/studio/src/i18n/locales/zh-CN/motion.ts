import type { Messages } from "../../messages.js";
import type { motion as en } from "../en/motion.js";

export const motion: Messages<typeof en> = {};
