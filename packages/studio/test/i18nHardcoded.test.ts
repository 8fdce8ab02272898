/**
 * No user-visible string literal in the studio's sources outside the catalogs (issue 13 §1).
 * The sources are read with the TypeScript parser (i18nHardcodedScan.ts says what counts as
 * reaching the user); a finding names file:line and the literal's text.
 */
import { readdirSync, readFileSync, statSync } from "node:fs";
import { join, relative } from "node:path";
import { fileURLToPath } from "node:url";
import { describe, expect, it } from "vitest";
import { type Finding, hardcodedTexts } from "./i18nHardcodedScan.js";

const SRC = fileURLToPath(new URL("../src/", import.meta.url));

/**
 * Texts that reach the page but are not for the user: a broken invariant of the studio's own
 * code (no input can cause it), by file and text. They stay English like a stack trace.
 */
const ALLOWED: ReadonlyArray<readonly [file: string, text: string]> = [
  ["main.ts", "animlab studio: #app element missing from index.html"],
  ["app/studioCommands.ts", "animlab studio: no labs"],
  // biome-ignore lint/suspicious/noTemplateCurlyInString: a template literal's text as the scanner writes it
  ["labs/labSet.ts", 'animlab studio: no lab opens "${…}" scenes'],
  ["labs/labSet.ts", "animlab studio: a lab was built before the studio started"],
];

function sources(dir: string): string[] {
  return readdirSync(dir).flatMap((name) => {
    const path = join(dir, name);
    if (statSync(path).isDirectory()) return sources(path);
    return name.endsWith(".ts") && !name.endsWith(".d.ts") ? [path] : [];
  });
}

function relativePath(file: string): string {
  return relative(SRC, file).replaceAll("\\", "/");
}

/** Only the catalogs themselves are left out: every other source file is scanned. */
function excluded(rel: string): boolean {
  return rel.startsWith("i18n/");
}

function findingsIn(file: string): Finding[] {
  const rel = relativePath(file);
  return hardcodedTexts(rel, readFileSync(file, "utf8"), (text) =>
    ALLOWED.some(([f, allowed]) => f === rel && allowed === text),
  );
}

function describeFinding(finding: Finding): string {
  return `${finding.file}:${finding.line}: ${JSON.stringify(finding.text)}`;
}

describe("no user-visible string literal in the studio outside the catalogs", () => {
  const files = sources(SRC).filter((file) => !excluded(relativePath(file)));

  it("scans every folder of the studio's sources but the catalogs", () => {
    const folders = new Set(files.map((file) => relativePath(file).split("/")[0]));
    for (const folder of [
      "app",
      "ui",
      "labs",
      "explain",
      "export",
      "io",
      "render",
      "state",
      "view2d",
      "view3d",
      "morph",
      "motion",
      "ffd",
    ])
      expect(folders.has(folder), folder).toBe(true);
    expect(files.map(relativePath)).toEqual(
      expect.arrayContaining(["main.ts", "morph/svgShape.ts", "morph/svgShapeImport.ts"]),
    );
    expect(files.length).toBeGreaterThan(100);
  });

  it("finds none: every text goes through t(…)", () => {
    expect(files.flatMap(findingsIn).map(describeFinding)).toEqual([]);
  });

  it("would find one in each kind of place (the scanner is not blind)", () => {
    const probe = [
      'el("p", { text: "Drag to orbit" });',
      'el("button", { attrs: { "aria-label": "Close", title: cond ? t("a") : "Later" } });',
      'el("li", {}, [t("x"), "Fit view", el("b", { text: t("y") })]);',
      'node.textContent = "Loading";',
      // biome-ignore lint/suspicious/noTemplateCurlyInString: the source text of a probe file
      "node.title = `Point ${index}`;",
      'node.setAttribute("aria-label", "Legend");',
      'status.error("Export failed: " + message);',
      'toast.show("info", "Saved");',
      // biome-ignore lint/suspicious/noTemplateCurlyInString: the source text of a probe file
      "throw new Error(`Cannot read ${name}`);",
      'const label = "Delete point"; button(label);',
      'svgText("Time", { "text-anchor": "middle" });',
      'hint.setHint("路径视图");',
      'rows.push({ name: "segment i", value: String(segment) });',
      'el("p", { text: t("studio:view3d.hint", { lab: "Path" }) });',
      'presets.push({ formula: "ease in" });',
      'el("div", {}, ["Formula"]); throw new RangeError("Bad range");',
    ].join("\n");
    expect(hardcodedTexts("probe.ts", probe).map(describeFinding)).toEqual([
      'probe.ts:1: "Drag to orbit"',
      'probe.ts:2: "Close"',
      'probe.ts:2: "Later"',
      'probe.ts:3: "Fit view"',
      'probe.ts:4: "Loading"',
      // biome-ignore lint/suspicious/noTemplateCurlyInString: a template literal's text as the scanner writes it
      'probe.ts:5: "Point ${…}"',
      'probe.ts:6: "Legend"',
      'probe.ts:7: "Export failed: "',
      'probe.ts:8: "Saved"',
      // biome-ignore lint/suspicious/noTemplateCurlyInString: a template literal's text as the scanner writes it
      'probe.ts:9: "Cannot read ${…}"',
      'probe.ts:10: "Delete point"',
      'probe.ts:11: "Time"',
      'probe.ts:12: "路径视图"',
      'probe.ts:13: "segment i"',
      'probe.ts:15: "ease in"',
      'probe.ts:16: "Formula"',
      'probe.ts:16: "Bad range"',
    ]);
  });

  it("leaves alone what is not text: keys, classes, ids, tags, kinds, comparisons, types, imports", () => {
    const probe = [
      'import { x } from "./some module.js";',
      'type Kind = "Info box" | "warning";',
      'el("div", { className: "toolbar-group panel open", testId: "fit-view" }, [el("span")]);',
      'if (kind === "Not text") node.textContent = t("shell:toolbar.fitView");',
      'switch (key) { case "Arrow Left": break; }',
      'svgEl("g", { class: "plot labels", transform: "translate(9 4) rotate(-90)" });',
      'document.querySelector(".Some panel");',
      'console.warn("Debug output for developers");',
      'const map = { "Some key": 1 }; map["Other key"];',
      'status.info(t("path:parameters.title", { count: 2 }));',
      'node.textContent = "×";',
      'const mesh = ffdMesh({ type: "builtin", name: "teapot" });',
      'new Tooltip({ root: "ffd-tooltip", title: "ffd-tooltip-title", note: "ffd-tooltip-body" });',
      'el("span", { text: "u = A⁻¹(s),  A(u) = ∫ |Q′(v)| dv" });',
    ].join("\n");
    expect(hardcodedTexts("probe.ts", probe).map(describeFinding)).toEqual([]);
  });

  it("keeps the allowlist small and true (each allowed text is still found in its file)", () => {
    expect(ALLOWED.length).toBeLessThanOrEqual(4);
    for (const [file, text] of ALLOWED) {
      const found = hardcodedTexts(file, readFileSync(join(SRC, file), "utf8")).map((f) => f.text);
      expect(found, file).toContain(text);
    }
  });
});
