/**
 * The studio's message catalogs (issue 13 §1): every namespace has exactly the same keys in
 * English and 简体中文, with the same interpolation variables ({{name}}) in each message, and the
 * Chinese messages are Chinese. That no user-visible literal is left outside the catalogs is
 * i18nHardcoded.test.ts's check (a scan of every source file's syntax tree; it replaced this
 * file's older scan of literals by regular expressions, whose sinks it covers: text properties,
 * DOM text setters, shown attributes, status and dialog calls, errors, svgText, sentences).
 */
import { describe, expect, it } from "vitest";
import { enCatalogs, zhCatalogs } from "../src/i18n/catalogs.js";

type Tree = { readonly [key: string]: string | Tree };

/** "a.b.c" -> message, for every leaf of a catalog. */
function flatten(tree: Tree, prefix = ""): Map<string, string> {
  const out = new Map<string, string>();
  for (const [key, value] of Object.entries(tree)) {
    const path = prefix ? `${prefix}.${key}` : key;
    if (typeof value === "string") out.set(path, value);
    else for (const [k, v] of flatten(value, path)) out.set(k, v);
  }
  return out;
}

/** The interpolation variables of a message, sorted: "{{a}} of {{b}}" -> ["a", "b"]. */
function variables(message: string): string[] {
  return [...new Set([...message.matchAll(/\{\{\s*([\w.]+)\s*(?:,[^}]*)?\}\}/g)].map((m) => m[1]!))].sort();
}

describe("catalogs: en and zh-CN", () => {
  const namespaces = Object.keys(enCatalogs) as (keyof typeof enCatalogs)[];

  it("have the same namespaces", () => {
    expect(Object.keys(zhCatalogs).sort()).toEqual([...namespaces].sort());
    expect(namespaces.length).toBeGreaterThanOrEqual(6);
  });

  for (const ns of namespaces) {
    it(`${ns}: the same keys, each with the same interpolation variables, none empty`, () => {
      const en = flatten(enCatalogs[ns] as Tree);
      const zh = flatten(zhCatalogs[ns] as Tree);
      expect([...zh.keys()].sort()).toEqual([...en.keys()].sort());
      for (const [key, message] of en) {
        expect({ key, vars: variables(zh.get(key)!) }).toEqual({ key, vars: variables(message) });
        expect(message.trim(), `en ${ns}:${key}`).not.toBe("");
        expect(zh.get(key)!.trim(), `zh-CN ${ns}:${key}`).not.toBe("");
      }
    });
  }

  it("zh-CN messages are Chinese: each has a CJK character unless it is a formula, symbol or name", () => {
    // Messages that are the same in both languages on purpose (symbols, product and format names).
    const sameInBoth = new Set([
      "shell:brand",
      "shell:language.label",
      "shell:language.short",
      "shell:toolbar.help",
      "shell:shortcuts.keys.arrows",
      "shell:shortcuts.keys.homeEnd",
      "shell:shortcuts.keys.undo",
      "shell:shortcuts.keys.help",
      "shell:labs.ffd.name",
      "shell:toast.titled",
      "shell:status.fromError",
      "path:parameters.kbEdit",
      "path:parameters.pointEdit",
      "motion:settings.sliderEdit",
      "motion:speed.presets.constant.formula",
      "motion:speed.presets.sine.formula",
      "morph:paneTitle",
      "morph:percent",
      "morph:explain.percent",
      "explain:morphPaths.at",
      "export:formats.gif",
      "export:formats.webm",
      "export:formats.avi",
      "path:parameters.curveTypes.catmull-rom",
      "path:parameters.curveTypes.kochanek-bartels",
      "shell:shortcuts.keys.escape",
      "shell:shortcuts.keys.penClose",
      "shell:shortcuts.keys.penBack",
      "path:explain.segmentValue",
      // The FFD lab's two deform paths are named by their processors, and the number keys by the keyboard's.
      "ffdGpu:paths.cpu",
      "ffdGpu:paths.gpu",
      "shell:shortcuts.keys.gestureNumber",
    ]);
    const latinOnly: string[] = [];
    for (const ns of namespaces) {
      for (const [key, message] of flatten(zhCatalogs[ns] as Tree)) {
        const id = `${ns}:${key}`;
        if (sameInBoth.has(id)) continue;
        const text = message.replace(/\{\{[^}]*\}\}/g, "");
        if (/[A-Za-z]{3,}/.test(text) && !/[\u3400-\u9fff]/.test(text)) latinOnly.push(`${id} = ${message}`);
      }
    }
    expect(latinOnly).toEqual([]);
  });
});
