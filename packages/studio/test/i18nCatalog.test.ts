/**
 * The studio's message catalogs (issue 13 §1):
 * (a) every namespace has exactly the same keys in English and 简体中文, with the same
 *     interpolation variables ({{name}}) in each message;
 * (b) no user-visible English string literal is left in the converted folders: the TypeScript
 *     sources there pass text to the page only through the catalogs (`t("ns:key")`).
 * The folders and files not yet converted are listed by name below; the list may only shrink.
 */
import { readdirSync, readFileSync, statSync } from "node:fs";
import { join, relative } from "node:path";
import { fileURLToPath } from "node:url";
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

const SRC = fileURLToPath(new URL("../src/", import.meta.url));

/**
 * Not yet converted (owned by other work in progress); this list may only shrink. Everything
 * else under src/ outside i18n/ is checked.
 */
const NOT_YET_CONVERTED = [
  "morph/svgShape.ts", // the SVG import's error details
  "morph/svgShapeImport.ts",
] as const;

/** Literals that reach the page but are not language (or are programmer errors, not user text). */
const ALLOWED = new Set([
  "animlab studio: #app element missing from index.html",
  // Test ids of the FFD tooltip's parts, passed as Tooltip's { title, note } (not text).
  "ffd-tooltip-title",
  "ffd-tooltip-body",
  "animlab studio: no labs",
  'animlab studio: no lab opens "" scenes',
  "animlab studio: a lab was built before the studio started",
]);

function sources(dir: string): string[] {
  const out: string[] = [];
  for (const name of readdirSync(dir)) {
    const path = join(dir, name);
    if (statSync(path).isDirectory()) out.push(...sources(path));
    else if (name.endsWith(".ts") && !name.endsWith(".d.ts")) out.push(path);
  }
  return out;
}

function stripComments(code: string): string {
  // Block comments, then line comments that are not inside a string (a // at line start or after code whitespace).
  return code.replace(/\/\*[\s\S]*?\*\//g, "").replace(/(^|[^:"'`\\])\/\/.*$/gm, "$1");
}

/** A literal's text with its ${…} substitutions removed. */
function literalText(literal: string): string {
  return literal.replace(/\$\{[^}]*\}/g, "");
}

/** Text for a person to read: a Latin word of three or more letters. */
function isText(text: string): boolean {
  return /[A-Za-z]{3,}/.test(text) && !ALLOWED.has(text);
}

const LITERAL = String.raw`("(?:[^"\\\n]|\\.)*"|'(?:[^'\\\n]|\\.)*'|\x60(?:[^\x60\\]|\\.)*\x60)`;
/** Where a string becomes text on the page: properties, DOM setters, attributes, status lines, errors. */
const SINKS: RegExp[] = [
  new RegExp(
    String.raw`(?:\b(?:text|title|label|hint|ariaLabel|alt|placeholder|summary|problem|reason|note|what|description|formula)|"aria-label"|"aria-valuetext")\s*:\s*${LITERAL}`,
    "g",
  ),
  new RegExp(String.raw`\.(?:textContent|title|placeholder|innerText)\s*\+?=\s*${LITERAL}`, "g"),
  new RegExp(
    String.raw`setAttribute\(\s*"(?:aria-label|aria-valuetext|title|alt|placeholder)"\s*,\s*${LITERAL}`,
    "g",
  ),
  new RegExp(String.raw`\.(?:info|warning|error)\(\s*${LITERAL}`, "g"),
  new RegExp(String.raw`new (?:Error|RangeError|TypeError)\(\s*${LITERAL}`, "g"),
  new RegExp(String.raw`svgText\(\s*${LITERAL}`, "g"),
  new RegExp(String.raw`(?:confirm|alert|prompt)\(\s*${LITERAL}`, "g"),
  // A sentence anywhere else (a child of el(…), a positional label): two words with a space.
  new RegExp(LITERAL, "g"),
];

function leftovers(file: string): string[] {
  const code = stripComments(readFileSync(file, "utf8"))
    .split("\n")
    .filter((line) => !/^\s*(import|export \{|export \*|\} from)\b/.test(line))
    .join("\n");
  const found: string[] = [];
  SINKS.forEach((sink, index) => {
    const sentenceOnly = index === SINKS.length - 1;
    for (const match of code.matchAll(sink)) {
      const literal = match[1]!;
      const text = literalText(literal.slice(1, -1));
      if (sentenceOnly) {
        // Class lists, selectors, ids, event names and i18n keys have no "word word" with a space.
        if (!/[A-Za-z]{3,}[,.:;!?)]?\s+\(?[A-Za-z]{2,}/.test(text) || ALLOWED.has(text)) continue;
        if (/^[a-z0-9]+(-[a-z0-9]+)*( [a-z0-9]+(-[a-z0-9]+)*)*$/.test(text) && text.includes("-")) continue; // a class list
        const before = code.slice(Math.max(0, match.index! - 40), match.index!);
        if (/(className|class|querySelector(All)?|closest|matchMedia|testId)\s*[:(]\s*$/.test(before))
          continue;
      } else if (!isText(text)) continue;
      found.push(`${relative(SRC, file)}: ${literal.length > 90 ? `${literal.slice(0, 90)}…` : literal}`);
    }
  });
  return [...new Set(found)];
}

describe("no user-visible string literal outside the catalogs", () => {
  const files = sources(SRC).filter((file) => {
    const rel = relative(SRC, file).replaceAll("\\", "/");
    if (rel.startsWith("i18n/")) return false;
    return !NOT_YET_CONVERTED.some((skip) => (skip.endsWith("/") ? rel.startsWith(skip) : rel === skip));
  });

  it("checks the converted folders (app, ui, labs, explain, motion, morph, export, io)", () => {
    const folders = new Set(files.map((file) => relative(SRC, file).split(/[\\/]/)[0]));
    for (const folder of ["app", "ui", "labs", "explain", "motion", "morph", "export", "io"]) {
      expect(folders.has(folder), folder).toBe(true);
    }
    expect(files.length).toBeGreaterThan(60);
  });

  it("finds no English text literal in them", () => {
    expect(files.flatMap(leftovers)).toEqual([]);
  });

  it("the not-yet-converted list names only paths that exist", () => {
    for (const path of NOT_YET_CONVERTED) {
      expect(() => statSync(join(SRC, path)), path).not.toThrow();
    }
  });
});
