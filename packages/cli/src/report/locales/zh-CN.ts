/**
 * The 简体中文 report catalog where scripts/subset-cjk-font.py and test/cjk-font.test.ts read
 * it: the CLI's `report` namespace (i18n/locales/zh-CN/report.ts).
 */
export { report as zhCN } from "../../i18n/locales/zh-CN/report.js";
