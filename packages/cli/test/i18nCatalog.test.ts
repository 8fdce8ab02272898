import { readdirSync, readFileSync, statSync } from "node:fs";
import { join, relative } from "node:path";
import { courseTerms } from "@animlab/core";
import fc from "fast-check";
import ts from "typescript";
import { beforeAll, describe, expect, it } from "vitest";
import { boxWrap, displayWidth } from "../src/i18n/commanderText.js";
import { enCatalogs, setLanguage, t, zhCatalogs } from "../src/i18n/index.js";
import {
  langArgument,
  languageOfEnvironment,
  languageOfLocale,
  languageOfOption,
} from "../src/i18n/language.js";
import { suggestSimilar } from "../src/i18n/suggestSimilar.js";

// Issue 13 §1 for the CLI: the two languages' catalogs agree, and no user-visible text is left
// in the CLI's source outside them.

const src = join(__dirname, "../src");

/** Every leaf of a catalog as "namespace:key.path" → text. */
function leaves(catalogs: Record<string, unknown>): Map<string, string> {
  const out = new Map<string, string>();
  const walk = (node: unknown, path: string) => {
    if (typeof node === "string") out.set(path, node);
    else
      for (const [key, value] of Object.entries(node as object))
        walk(value, path.endsWith(":") ? `${path}${key}` : `${path}.${key}`);
  };
  for (const [namespace, catalog] of Object.entries(catalogs)) walk(catalog, `${namespace}:`);
  return out;
}

/** The interpolation variables of a text (`{{name}}`, `{{count, number}}`), sorted. */
function variables(text: string): string[] {
  return [...new Set([...text.matchAll(/\{\{\s*([^,}\s]+)/g)].map((m) => m[1]!))].sort();
}

/** The keys a text nests (`$t(terms:tension)`), without dynamic ones (`{{code}}` inside). */
function nested(text: string): string[] {
  return [...text.matchAll(/\$t\(([^)]+)\)/g)].map((m) => m[1]!).filter((key) => !key.includes("{{"));
}

const en = leaves(enCatalogs);
const zh = leaves(zhCatalogs);

describe("the CLI's catalogs", () => {
  it("en and zh-CN have the same namespaces and keys", () => {
    expect(Object.keys(zhCatalogs).sort()).toEqual(Object.keys(enCatalogs).sort());
    expect([...zh.keys()].sort()).toEqual([...en.keys()].sort());
    expect(en.size).toBeGreaterThan(250);
  });

  it("every key has the same interpolation variables in both languages", () => {
    const differing = [...en].filter(
      ([key, text]) => variables(text).join() !== variables(zh.get(key)!).join(),
    );
    expect(differing).toEqual([]);
  });

  it("every nested key exists, and every plural has its _one and _other forms", () => {
    for (const catalog of [en, zh])
      for (const [key, text] of catalog)
        for (const target of nested(text)) expect([key, en.has(target)]).toEqual([key, true]);
    for (const key of en.keys()) {
      if (key.endsWith("_one")) expect(en.has(`${key.slice(0, -4)}_other`)).toBe(true);
      if (key.endsWith("_other")) expect(en.has(`${key.slice(0, -6)}_one`)).toBe(true);
    }
  });

  it("no zh-CN text is left in English (every message has Chinese in it, but for pure syntax)", () => {
    const english = [...zh].filter(
      ([key, text]) =>
        !/[\u4e00-\u9fff]/.test(text) &&
        /[a-z]{3,} [a-z]{3,}/i.test(text.replace(/\$t\([^)]*\)|\{\{[^}]*\}\}|\{[a-z_]+\}/g, "")) &&
        !key.startsWith("terms:"),
    );
    expect(english).toEqual([]);
  });

  it("the course's terms are the core glossary's, in both languages", () => {
    for (const [key, term] of Object.entries(courseTerms)) {
      expect(en.get(`terms:${key}`)).toBe(term.en);
      expect(zh.get(`terms:${key}`)).toBe(term.zh);
    }
  });

  it("types its keys: a wrong key or a missing variable is a type error (tsc checks the tests)", () => {
    const wrong = () => [
      // @ts-expect-error: there is no such key
      t("messages:render.wrotte", { file: "x" }),
      // @ts-expect-error: the variable is `file`, not `path`
      t("messages:render.wrote", { path: "x" }),
      // @ts-expect-error: a namespace the catalogs do not have
      t("figures:caption"),
    ];
    expect(wrong).toBeTypeOf("function");
  });

  it("translates with nesting, plurals and per-locale numbers", () => {
    setLanguage("zh-CN");
    expect(t("help:check.tension")).toBe(
      `path、arclength：用这个 Cardinal ${courseTerms.tension.zh} τ 代替场景中的值`,
    );
    expect(t("messages:validate.problems", { count: 1 })).toBe("发现 1 个问题");
    expect(t("check:diagnosisItem", { code: "last-point-missing", message: "M" })).toBe(
      "  - last-point-missing（漏掉了最后一个点）：M",
    );
    setLanguage("en");
    expect(t("messages:validate.problems", { count: 1 })).toBe("1 problem found");
    expect(t("messages:validate.problems", { count: 3 })).toBe("3 problems found");
    // No digit grouping: the English output scripts read stays as it was.
    expect(t("messages:validate.problems", { count: 24001 })).toBe("24001 problems found");
  });
});

describe("the language", () => {
  it("reads POSIX locale names (zh_TW and the other zh locales are 简体中文; C, POSIX and the rest none)", () => {
    for (const zhName of [
      "zh_CN.UTF-8",
      "zh_CN",
      "zh-CN",
      "zh",
      "zh_SG.GB2312",
      "zh_TW.UTF-8",
      "zh_HK",
      "zh-Hans",
    ])
      expect(languageOfLocale(zhName)).toBe("zh-CN");
    for (const enName of ["en_US.UTF-8", "en", "en_GB@euro"]) expect(languageOfLocale(enName)).toBe("en");
    for (const other of ["C", "C.UTF-8", "POSIX", "", "fr_FR.UTF-8", "ja_JP"])
      expect(languageOfLocale(other)).toBeNull();
  });

  it("takes LC_ALL over LC_MESSAGES over LANG, skips empty values, and falls back to English", () => {
    expect(languageOfEnvironment({ LC_ALL: "en_US.UTF-8", LANG: "zh_CN.UTF-8" })).toBe("en");
    expect(languageOfEnvironment({ LC_ALL: "", LC_MESSAGES: "zh_CN", LANG: "C" })).toBe("zh-CN");
    expect(languageOfEnvironment({ LANG: "zh_CN.UTF-8" })).toBe("zh-CN");
    expect(languageOfEnvironment({ LC_ALL: "fr_FR", LANG: "zh_CN" })).toBe("en");
    expect(languageOfEnvironment({})).toBe("en");
  });

  it("finds --lang in argv (both spellings, the last one wins, nothing after --)", () => {
    expect(langArgument(["render", "--lang", "zh-CN", "a.json"])).toBe("zh-CN");
    expect(langArgument(["--lang=en", "render"])).toBe("en");
    expect(langArgument(["--lang", "en", "--lang", "zh-CN"])).toBe("zh-CN");
    expect(langArgument(["render", "--", "--lang", "zh-CN"])).toBeUndefined();
    expect(languageOfOption("zh-CN")).toBe("zh-CN");
    expect(languageOfOption("zh_CN")).toBeNull();
  });
});

describe("commander's text in the CLI's language", () => {
  it("suggests as commander 14 does", () => {
    expect(suggestSimilar("--scal", ["--scale", "--size", "--help"])).toEqual(["--scale"]);
    expect(suggestSimilar("--fram", ["--frames", "--frame", "--fps"])).toEqual(["--frame"]);
    expect(suggestSimilar("rendr", ["render", "sample", "export"])).toEqual(["render"]);
    expect(suggestSimilar("--zzzzzz", ["--scale"])).toEqual([]);
  });

  it("counts a CJK character as two columns", () => {
    expect(displayWidth("张力参数 τ")).toBe(10);
    expect(displayWidth("\u001b[1mab\u001b[0m")).toBe(2);
    fc.assert(
      fc.property(fc.string({ unit: "grapheme-ascii" }), (text) => displayWidth(text) === text.length),
    );
  });

  it("wraps Chinese text between characters, within the width, losing nothing but spaces at breaks", () => {
    const pieces = fc.constantFrom(
      "张力参数",
      "，",
      "控制点",
      "（τ）",
      " ",
      "spline",
      "--grain",
      "。",
      "a",
      "；",
    );
    fc.assert(
      fc.property(fc.array(pieces, { maxLength: 60 }), fc.integer({ min: 40, max: 100 }), (parts, width) => {
        const text = parts.join("");
        const wrapped = boxWrap(text, width);
        expect(wrapped.replace(/\s/g, "")).toBe(text.replace(/\s/g, ""));
        for (const [index, line] of wrapped.split("\n").entries()) {
          // A line is too wide only when it is one unbreakable chunk.
          if (displayWidth(line) > width)
            expect(line.trim()).not.toMatch(/\s|[\u4e00-\u9fff].*[\u4e00-\u9fff]/);
          if (index > 0) expect(line).not.toMatch(/^[，。、：；）]/);
        }
      }),
    );
  });
});

/**
 * Folders whose user-visible text is not yet in the catalogs (none: figures/ and report/ speak
 * through the `figures` and `report` namespaces). This list may only shrink.
 */
const NOT_YET_CONVERTED: readonly string[] = [];

/**
 * Errors that no input can cause (a broken invariant of the CLI's own code, never shown for a
 * user's mistake), by file and text; they stay English like a stack trace.
 */
const ALLOWED: ReadonlyArray<readonly [file: string, text: string]> = [
  ["render3d/ffdPage.ts", "setup() first"],
  ["render3d/ffdBrowser.ts", "this frame was drawn without its PNG"],
  ["ffd/gltfExport.ts", "a glTF export needs at least one frame"],
  ["batch/workerQueue.ts", "this module runs as a worker thread of animlab"],
  ["check/checkWorker.ts", "checkWorker.js runs as a worker thread of animlab check"],
  ["figures/figuresWorker.ts", "no figure "],
  ["figures/figuresWorker.ts", " (the set has "],
];

/** Calls whose arguments reach the user, and the arguments that are not text (flags, names). */
const OUTPUT_CALLS: Record<string, { skip: number }> = {
  write: { skip: 0 },
  writeError: { skip: 0 },
  say: { skip: 0 },
  log: { skip: 0 },
  error: { skip: 0 },
  warn: { skip: 0 },
  info: { skip: 0 },
  description: { skip: 0 },
  summary: { skip: 0 },
  usage: { skip: 0 },
  showHelpAfterError: { skip: 0 },
  option: { skip: 1 },
  requiredOption: { skip: 1 },
  argument: { skip: 1 },
  helpOption: { skip: 1 },
  helpCommand: { skip: 1 },
  version: { skip: 2 },
  badOption: { skip: 2 },
  failure: { skip: 0 },
  progressReporter: { skip: 2 },
};
const OUTPUT_CONSTRUCTORS: Record<string, { skip: number }> = {
  CliError: { skip: 0 },
  Error: { skip: 0 },
  InvalidArgumentError: { skip: 0 },
  Option: { skip: 1 },
  Argument: { skip: 1 },
};

function sourceFiles(directory: string): string[] {
  return readdirSync(directory).flatMap((name) => {
    const path = join(directory, name);
    if (statSync(path).isDirectory()) return sourceFiles(path);
    return name.endsWith(".ts") && !name.endsWith(".d.ts") ? [path] : [];
  });
}

/**
 * Text with words in it: two words (letters, a space, letters) or any Chinese. A single token
 * (an option name "--fps", an error code "ENOENT", an encoding "base64", a command name) is not
 * a sentence; the catalogs hold every sentence.
 */
const WORDS = /[A-Za-z]{2,}\S*[^\S\n]+[A-Za-z(]|[\u4e00-\u9fff]/;

/**
 * Object properties whose value is shown: a figure's title and caption, a table's header, a
 * drawing's text shape, a legend entry, the report's headings.
 */
const TEXT_PROPERTIES = new Set([
  "title",
  "caption",
  "reportTitle",
  "label",
  "text",
  "header",
  "discuss",
  "legend",
  "alt",
  "heading",
  "message",
]);

/** Calls whose arguments are keys and values, not text: t() and the fixed-language m() / r(). */
const CATALOG_CALLS = new Set(["t", "m", "r"]);

/** The literal texts in `node` (outside catalog calls, whose arguments are keys and values). */
function literalTexts(node: ts.Node, found: ts.Node[]): void {
  if (
    ts.isCallExpression(node) &&
    ts.isIdentifier(node.expression) &&
    CATALOG_CALLS.has(node.expression.text)
  )
    return;
  if (ts.isStringLiteral(node) || ts.isNoSubstitutionTemplateLiteral(node)) found.push(node);
  else if (ts.isTemplateExpression(node)) {
    found.push(node.head);
    for (const span of node.templateSpans) {
      literalTexts(span.expression, found);
      found.push(span.literal);
    }
    return;
  }
  ts.forEachChild(node, (child) => literalTexts(child, found));
}

/**
 * Whether a literal is text: two words or Chinese (WORDS), or a word written next to a template's
 * value (`writing ${out}`: a one-word sentence around a value). An option name (`--out ${out}`)
 * or a file extension is not a word.
 */
function isText(literal: ts.Node, value: string): boolean {
  if (WORDS.test(value)) return true;
  const inTemplate = ts.isTemplateHead(literal) || ts.isTemplateMiddle(literal) || ts.isTemplateTail(literal);
  return inTemplate && /(^|[^-.\w])[A-Za-z]{3,}\b/.test(value.replace(/--[\w-]+/g, ""));
}

function textOf(node: ts.Node): string {
  return (node as ts.LiteralLikeNode).text;
}

/** `name:line: text` for every user-visible literal passed to an output call in a source text. */
function untranslatedIn(name: string, text: string): string[] {
  const source = ts.createSourceFile(name, text, ts.ScriptTarget.Latest, true);
  const out: string[] = [];
  const visit = (node: ts.Node) => {
    let skip = -1;
    let args: readonly ts.Expression[] = [];
    if (ts.isCallExpression(node)) {
      const callee = ts.isPropertyAccessExpression(node.expression)
        ? node.expression.name.text
        : ts.isIdentifier(node.expression)
          ? node.expression.text
          : "";
      const known = OUTPUT_CALLS[callee];
      if (known) [skip, args] = [known.skip, node.arguments];
    } else if (ts.isNewExpression(node) && ts.isIdentifier(node.expression)) {
      const known = OUTPUT_CONSTRUCTORS[node.expression.text];
      if (known) [skip, args] = [known.skip, node.arguments ?? []];
    } else if (
      ts.isPropertyAssignment(node) &&
      (ts.isIdentifier(node.name) || ts.isStringLiteral(node.name)) &&
      TEXT_PROPERTIES.has(node.name.text)
    ) {
      [skip, args] = [0, [node.initializer]];
    }
    args.forEach((arg, index) => {
      if (index < skip) return;
      const texts: ts.Node[] = [];
      literalTexts(arg, texts);
      for (const literal of texts) {
        const value = textOf(literal);
        if (isText(literal, value) && !ALLOWED.some(([f, a]) => f === name && a === value)) {
          const { line } = source.getLineAndCharacterOfPosition(literal.getStart(source));
          out.push(`${name}:${line + 1}: ${JSON.stringify(value)}`);
        }
      }
    });
    ts.forEachChild(node, visit);
  };
  visit(source);
  return [...new Set(out)];
}

function untranslated(file: string): string[] {
  return untranslatedIn(relative(src, file), readFileSync(file, "utf8"));
}

describe("no user-visible text outside the catalogs", () => {
  let files: string[] = [];
  beforeAll(() => {
    files = sourceFiles(src).filter((file) => {
      const name = relative(src, file);
      return (
        !name.startsWith("i18n/locales/") && !NOT_YET_CONVERTED.some((dir) => name.startsWith(`${dir}/`))
      );
    });
  });

  it("scans the CLI's sources, figures/ and report/ included", () => {
    expect(files.length).toBeGreaterThan(40);
    const names = files.map((f) => relative(src, f).replaceAll("\\", "/"));
    expect(names).toContain("main.ts");
    expect(names).toContain("figures/pathFigures.ts");
    expect(names).toContain("report/reportCommand.ts");
    for (const dir of NOT_YET_CONVERTED) expect(statSync(join(src, dir)).isDirectory()).toBe(true);
  });

  it("finds no literal text passed to an output, an error or commander's help", () => {
    expect(files.flatMap(untranslated)).toEqual([]);
  });

  it("would find one (the scanner is not blind)", () => {
    const probe = [
      // biome-ignore lint/suspicious/noTemplateCurlyInString: the source text of a probe file
      "throw new CliError(`${x} is bad`, 2);",
      // biome-ignore lint/suspicious/noTemplateCurlyInString: the source text of a probe file
      'writeError(`${t("messages:render.wrote", { file })}\\n`);',
      'writeError(quiet ? "" : "all done\\n");',
      'program.option("-q, --quiet", "print nothing");',
      'new Option("--scale <f>", t("help:render.scale"));',
      'throw new Error("setup() first");',
      'figures.push({ title: "Grain from coarse to fine", caption: m("path.grainCaption", { grains }) });',
      'shapes.push({ type: "text", text: quiet ? m("coreTexts.arcLengthMarkers") : "the object at equal time steps" });',
      'const table = { header: ["粒度", r("divisionHeader", { returnObjects: true }).join(" | ")] };',
      // biome-ignore lint/suspicious/noTemplateCurlyInString: the source text of a probe file
      "const progress = progressReporter(mode, writeError, `writing ${out}`);",
      // biome-ignore lint/suspicious/noTemplateCurlyInString: the source text of a probe file
      "throw new CliError(`--out ${out}: ${message}`, 2);",
    ].join("\n");
    expect(untranslatedIn("probe.ts", probe)).toEqual([
      'probe.ts:1: " is bad"',
      'probe.ts:3: "all done\\n"',
      'probe.ts:4: "print nothing"',
      'probe.ts:6: "setup() first"',
      'probe.ts:7: "Grain from coarse to fine"',
      'probe.ts:8: "the object at equal time steps"',
      'probe.ts:9: "粒度"',
      'probe.ts:10: "writing "',
    ]);
  });

  it("keeps the allowlist small and true (each allowed text is still in its file)", () => {
    expect(ALLOWED.length).toBeLessThanOrEqual(7);
    for (const [file, text] of ALLOWED) expect(readFileSync(join(src, file), "utf8")).toContain(text);
  });
});
