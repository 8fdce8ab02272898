/**
 * The 简体中文 catalogs of the `animlab` CLI: the same namespaces as `en/index.ts` (one export
 * line each; i18n/index.ts types this object against the English one, so a missing namespace or
 * key is a type error).
 */
export { check } from "./check.js";
export { figures } from "./figures.js";
export { help } from "./help.js";
export { messages } from "./messages.js";
export { report } from "./report.js";
export { terms } from "./terms.js";
