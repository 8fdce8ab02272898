/**
 * The 简体中文 figures catalog where scripts/subset-cjk-font.py and test/cjk-font.test.ts read
 * it: the CLI's `figures` namespace (i18n/locales/zh-CN/figures.ts).
 */
export { figures as zhCN } from "../../i18n/locales/zh-CN/figures.js";
