/**
 * The example scenes' titles in both languages (issue 13 §1: a 简体中文 studio names the examples
 * in Chinese in the Examples menu and in the message that one was opened): every examples/*.json
 * has a title in the `examples` catalog of each language, keyed by its id (the file name), the
 * English one being the file's own title, and the studio's Example list carries the catalog's.
 */
import { readdirSync, readFileSync } from "node:fs";
import { fileURLToPath } from "node:url";
import { describe, expect, it } from "vitest";
import { exampleTitle } from "../src/examples.js";
import { enCatalogs, zhCatalogs } from "../src/i18n/catalogs.js";

const EXAMPLES = fileURLToPath(new URL("../../../examples/", import.meta.url));
const files = readdirSync(EXAMPLES)
  .filter((name) => name.endsWith(".json"))
  .map((name) => ({
    id: name.slice(0, -".json".length),
    title: (JSON.parse(readFileSync(`${EXAMPLES}${name}`, "utf8")) as { title?: string }).title,
  }));
const en: Readonly<Record<string, string>> = enCatalogs.examples.titles;
const zh: Readonly<Record<string, string>> = zhCatalogs.examples.titles;
const HAN = /\p{Script=Han}/u;

describe("example titles: en and zh-CN", () => {
  it("finds the examples, each with a title of its own", () => {
    expect(files.length).toBeGreaterThanOrEqual(20);
    for (const file of files) expect(typeof file.title, file.id).toBe("string");
  });

  it("names every example file in both catalogs, and no example that is not there", () => {
    const ids = files.map((file) => file.id).sort();
    expect(Object.keys(en).sort()).toEqual(ids);
    expect(Object.keys(zh).sort()).toEqual(ids);
  });

  it("keeps the English title the file's own, and gives each a Chinese one", () => {
    for (const file of files) {
      expect(en[file.id], file.id).toBe(file.title);
      expect(zh[file.id], file.id).toMatch(HAN);
      expect(zh[file.id], file.id).not.toBe(en[file.id]);
    }
    expect(new Set(Object.values(zh)).size).toBe(files.length);
  });

  it("titles an example from the catalog, and one the catalog does not name by its file", () => {
    // The unit tests run in English (no navigator): the catalog's title is the file's.
    expect(exampleTitle("morph-hand", "ignored")).toBe(en["morph-hand"]);
    expect(exampleTitle("path-reference", "")).toBe(en["path-reference"]);
    expect(exampleTitle("not-an-example", "A title of its own")).toBe("A title of its own");
  });
});
