/**
 * The English catalogs, one namespace per area of the studio. Adding a namespace (e.g. `ffd`):
 * write `en/ffd.ts` and `zh-CN/ffd.ts` (typed `Messages<typeof en.ffd>`), then add one export
 * line here and the same line in `zh-CN/index.ts`. Nothing else changes: i18n/index.ts reads
 * the namespaces from these two modules (catalogs.ts types zh-CN against en), and the catalog
 * test checks every namespace it finds.
 */
export { examples } from "./examples.js";
export { explain } from "./explain.js";
export { exportDialog as export } from "./export.js";
export { ffd } from "./ffd.js";
export { ffdGpu } from "./ffdGpu.js";
export { morph } from "./morph.js";
export { morphDraw } from "./morphDraw.js";
export { morphStyle } from "./morphStyle.js";
export { motion } from "./motion.js";
export { motionKeys } from "./motionKeys.js";
export { path } from "./path.js";
export { shell } from "./shell.js";
export { studio } from "./studio.js";
