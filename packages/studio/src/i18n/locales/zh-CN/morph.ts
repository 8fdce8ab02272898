import type { Messages } from "../../messages.js";
import type { morph as en } from "../en/morph.js";

export const morph: Messages<typeof en> = {};
