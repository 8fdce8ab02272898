import { readFileSync, writeFileSync } from "node:fs";
import { join } from "node:path";
import { validateScene } from "@animlab/core";
import { afterAll, describe, expect, it } from "vitest";
import { setLanguage, t } from "../src/i18n/index.js";
import { animlab, root, scratch } from "./runAnimlab.js";

// The built `animlab` in 简体中文 and English (issue 13 §1). Expected texts come from the catalogs
// (through the CLI's own i18next instance), never copied: a catalog change keeps these tests true.
const zhEnv = { LANG: "zh_CN.UTF-8", LC_ALL: "", LC_MESSAGES: "" };
const cEnv = { LANG: "C", LC_ALL: "", LC_MESSAGES: "" };
const example = (name: string) => join(root, "examples", name);

/** Text without its white space: commander wraps help lines (between CJK characters too). */
const squash = (text: string) => text.replace(/\s+/g, "");

/** The catalog text in `language`. */
function inLanguage<T>(language: "en" | "zh-CN", read: () => T): T {
  setLanguage(language);
  try {
    return read();
  } finally {
    setLanguage("en");
  }
}
const zh = <T>(read: () => T) => inLanguage("zh-CN", read);
afterAll(() => setLanguage("en"));

describe("animlab under LANG=zh_CN.UTF-8", { timeout: 300_000 }, () => {
  it("--help is in Chinese: commander's headings, the program's and every command's description", () => {
    const { code, stdout } = animlab(["--help"], zhEnv);
    expect(code).toBe(0);
    const expected = zh(() => [
      `${t("help:headings.usage")} animlab [options] [command]`,
      t("help:program.description"),
      t("help:headings.options"),
      t("help:headings.commands"),
      t("help:program.lang"),
      t("help:program.version"),
      t("help:program.help"),
      t("help:program.helpCommand"),
      ...(["render", "sample", "export", "validate", "figures", "report", "check", "schema"] as const).map(
        (c) => t(`help:${c}.description`),
      ),
    ]);
    for (const line of expected) expect(squash(stdout)).toContain(squash(line));
    expect(stdout).toContain("用法：");
    expect(stdout).not.toContain("Usage:");
    expect(stdout).toContain("自由变形"); // the glossary's term, nested into render's description
  });

  it("render --help is in Chinese: arguments, options, and commander's (默认：…) note", () => {
    const { code, stdout } = animlab(["render", "--help"], zhEnv);
    expect(code).toBe(0);
    const expected = zh(() => [
      t("help:headings.arguments"),
      t("help:render.scenes"),
      t("help:render.output"),
      `${t("help:render.scale")} (${t("help:extra.default", { value: "1" })})`,
      t("help:render.noLoop"),
      t("help:render.fps", { fps: 30 }).split("30")[0]!,
    ]);
    for (const line of expected) expect(squash(stdout)).toContain(squash(line));
    expect(stdout).toContain("（Motion JPEG）"); // the nested output list, in Chinese
    expect(stdout).toContain("张力参数"); // the glossary's term, nested into --animate's
  });

  it("an invalid scene: a Chinese frame with the file and the field path, core's English detail after it", () => {
    const file = join(scratch("i18n"), "bad.json");
    const document = {
      version: 1,
      kind: "path",
      path: {
        points: [
          [0, 0],
          [1, "x"],
        ],
      },
    };
    writeFileSync(file, JSON.stringify(document));
    const [issue] = validateScene(document);
    const render = animlab(["render", file, "-o", join(scratch("i18n"), "x.svg")], zhEnv);
    expect(render.code).toBe(2);
    const line = zh(() =>
      t("messages:prefix", {
        message: t("messages:core.invalidScene", {
          file,
          issue: t("messages:core.issue", { path: issue!.path, detail: issue!.message }),
          more: "",
        }),
      }),
    );
    expect(render.stderr).toBe(`${line}\n`);
    expect(render.stderr).toContain("场景无效：字段 path.points[1][1]：");
    const validate = animlab(["validate", file], zhEnv);
    expect(validate.code).toBe(2);
    expect(validate.stderr).toContain(zh(() => t("messages:validate.problems", { count: 1 })));
  });

  it("an unknown option: commander's error, suggestion and hint in Chinese (exit 2)", () => {
    const { code, stderr } = animlab(
      ["render", example("path-reference.json"), "-o", "x.svg", "--scal", "2"],
      zhEnv,
    );
    expect(code).toBe(2);
    const expected = zh(
      () =>
        `${t("help:commander.unknownOption", { flag: "--scal" })}\n${t("help:commander.didYouMean", { count: 1, candidates: "--scale" })}\n${t("help:commander.afterError")}\n`,
    );
    expect(stderr).toBe(expected);
    expect(stderr).toContain("未知选项 '--scal'");
  });

  it("an option's refused value and a missing option: in Chinese, naming the option as typed", () => {
    const scale = animlab(["render", example("path-reference.json"), "-o", "x.png", "--scale", "99"], zhEnv);
    expect(scale.code).toBe(2);
    expect(scale.stderr.split("\n")[0]).toBe(
      zh(() =>
        t("help:commander.invalidOptionArgument", {
          flags: "--scale <factor>",
          value: "99",
          reason: t("messages:options.scale", { value: "99" }),
        }),
      ),
    );
    const missing = animlab(["render", example("path-reference.json")], zhEnv);
    expect(missing.code).toBe(2);
    expect(missing.stderr).toContain(
      zh(() => t("help:commander.missingMandatoryOptionValue", { flags: "-o, --output <file>" })),
    );
  });

  it("a check report: verdict, first mismatch and diagnosis in Chinese (with the diagnosis's name)", () => {
    const { code, stdout } = animlab(
      ["check", "path", example("path-reference.json"), example("check/path-reference-student.txt")],
      zhEnv,
    );
    expect(code).toBe(1);
    const [verdict, diagnosis, heading, name] = zh(() => [
      t("check:fail"),
      t("check:diagnosisHeading"),
      t("check:firstMismatch", { label: "" }),
      t("check:diagnosis.last-point-missing"),
    ]);
    expect(stdout).toContain(verdict);
    expect(stdout).toContain(diagnosis);
    expect(stdout).toContain(heading);
    expect(stdout).toContain(`last-point-missing（${name}）：`);
  });

  it("a batch's worker threads speak the language --lang chose (LANG=C), and its closing line is Chinese", () => {
    const dir = scratch("i18n-batch");
    const bad = join(dir, "bad.json");
    writeFileSync(bad, "{");
    const out = join(dir, "out");
    const { code, stderr } = animlab(
      ["--lang", "zh-CN", "render", example("path-reference.json"), bad, "-o", `${out}/`, "--workers", "2"],
      cEnv,
    );
    expect(code).toBe(2);
    // The failed scene's line was written in the worker thread.
    expect(stderr).toContain(
      zh(() => t("messages:core.invalidScene", { file: bad, issue: "", more: "" })).split("：")[0]!,
    );
    expect(stderr).toMatch(/场景无效/);
    expect(stderr).toContain(zh(() => t("messages:render.wrote", { file: join(out, "path-reference.svg") })));
    expect(stderr).toMatch(/已在 [\d.]+ 秒内用 2 个工作线程把 2 个场景中的 1 个渲染到/);
    expect(readFileSync(join(out, "path-reference.svg"), "utf8").startsWith("<svg")).toBe(true);
  });
});

describe("animlab's language choice", { timeout: 300_000 }, () => {
  it("--lang en overrides LANG=zh_CN.UTF-8", () => {
    const { code, stdout } = animlab(["--lang", "en", "--help"], zhEnv);
    expect(code).toBe(0);
    expect(stdout).toContain("Usage: animlab [options] [command]");
    expect(stdout).toContain(t("help:program.description"));
    expect(stdout).not.toMatch(/[\u4e00-\u9fff]{2}.*场景/);
  });

  it("LANG=C is English, and LC_ALL wins over LANG", () => {
    for (const env of [cEnv, { LANG: "zh_CN.UTF-8", LC_ALL: "en_US.UTF-8" }]) {
      const { stdout } = animlab(["render", "--help"], env);
      expect(stdout).toContain("Usage: animlab render [options] <scenes...>");
      expect(squash(stdout)).toContain(squash(t("help:render.scenes")));
      expect(stdout).toContain("PNG pixels per SVG pixel (default: 1)");
    }
    const unknown = animlab(["render", "x.json", "-o", "x.svg", "--scal", "2"], cEnv);
    expect(unknown.stderr).toBe(
      "error: unknown option '--scal'\n(Did you mean --scale?)\n(run with --help for usage)\n",
    );
  });

  it("LC_MESSAGES=zh_CN with LANG=C is Chinese; --lang=zh-CN works in its = spelling", () => {
    expect(animlab(["--help"], { ...cEnv, LC_MESSAGES: "zh_CN" }).stdout).toContain("用法：");
    expect(animlab(["--lang=zh-CN", "--help"], cEnv).stdout).toContain("用法：");
  });

  it("an unknown --lang is exit 2 naming the value and the choices", () => {
    const { code, stderr } = animlab(["--lang", "fr", "--help"], cEnv);
    expect(code).toBe(2);
    expect(stderr).toBe("animlab: --lang fr: unknown language; use one of en, zh-CN\n");
    const inChinese = animlab(["--lang", "zh_CN", "schema"], zhEnv);
    expect(inChinese.code).toBe(2);
    expect(inChinese.stderr).toBe(
      `${zh(() => t("messages:prefix", { message: t("messages:lang.unknown", { value: "zh_CN", choices: "en, zh-CN" }) }))}\n`,
    );
  });
});
