/**
 * The English figures catalog where scripts/subset-cjk-font.py and test/cjk-font.test.ts read
 * it: the CLI's `figures` namespace (i18n/locales/en/figures.ts).
 */
export { figures as en } from "../../i18n/locales/en/figures.js";
