/**
 * The English report catalog where scripts/subset-cjk-font.py and test/cjk-font.test.ts read
 * it: the CLI's `report` namespace (i18n/locales/en/report.ts).
 */
export { report as en } from "../../i18n/locales/en/report.js";
