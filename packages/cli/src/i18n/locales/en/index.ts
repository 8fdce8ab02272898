/**
 * The English catalogs of the `animlab` CLI, one namespace per area (`figures` and `report`: the
 * texts of the files those commands write). Adding a namespace (e.g. `gltf`): write `en/gltf.ts`
 * and `zh-CN/gltf.ts` (typed `Messages<typeof en.gltf>`),
 * then add one export line here and the same line in `zh-CN/index.ts`. Nothing else changes:
 * i18n/index.ts reads the namespaces from these two objects, and the catalog test
 * (test/i18nCatalog.test.ts) checks every namespace it finds.
 */
export { check } from "./check.js";
export { figures } from "./figures.js";
export { help } from "./help.js";
export { messages } from "./messages.js";
export { report } from "./report.js";
export { terms } from "./terms.js";
