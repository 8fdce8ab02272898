import { readFile } from "node:fs/promises";
import type { Page } from "@playwright/test";
import { enCatalogs, zhCatalogs } from "../src/i18n/catalogs.js";
import { circleCentre, dragInDrawing, expect, test } from "./fixtures.js";
import { openStudio, setTau, storedTau, tauOf } from "./persistenceHelpers.js";

// The studio in 简体中文 (issue 13 §1). A zh-CN browser (navigator.languages) gets the Chinese
// catalogs; every check here reads the catalogs themselves, never a copy of their text.
test.use({ locale: "zh-CN" });

type Tree = { readonly [key: string]: string | Tree };
type Namespace = keyof typeof enCatalogs;

function flatten(tree: Tree, prefix = ""): [string, string][] {
  return Object.entries(tree).flatMap(([key, value]) =>
    typeof value === "string" ? [[`${prefix}${key}`, value]] : flatten(value, `${prefix}${key}.`),
  );
}

/** The message `ns:key.path` of a catalog. */
function message(catalogs: typeof enCatalogs | typeof zhCatalogs, id: string): string {
  const [ns, path] = id.split(":") as [Namespace, string];
  let node: string | Tree = catalogs[ns] as Tree;
  for (const part of path.split(".")) node = (node as Tree)[part]!;
  if (typeof node !== "string") throw new Error(`${id} is not a message`);
  return node;
}

/** The namespaces whose text the Path, Motion and Morph labs show. */
const SHOWN: Namespace[] = ["shell", "path", "motion", "morph", "explain", "studio"];

/**
 * Every Chinese message (of every namespace), to recognise text that both languages share (names,
 * formulas, a key such as "Escape" named in a Chinese sentence).
 */
const ZH_TEXT = (Object.keys(zhCatalogs) as Namespace[])
  .flatMap((ns) => flatten(zhCatalogs[ns] as Tree).map(([, m]) => m))
  .join("\n");

/**
 * The English pieces to look for: each catalogued message cut at its {{variables}}, keeping the
 * pieces that have an English word (four letters or more) and that no Chinese message contains
 * too (product names such as "Catmull-Rom", or "中文 / English").
 */
const ENGLISH = [
  ...new Set(
    SHOWN.flatMap((ns) =>
      flatten(enCatalogs[ns] as Tree).flatMap(([key, m]) =>
        m
          .split(/\{\{[^}]*\}\}/)
          .map((piece) => piece.trim())
          .filter((piece) => /[A-Za-z]{4,}/.test(piece) && !ZH_TEXT.includes(piece))
          .map((piece) => ({ id: `${ns}:${key}`, piece })),
      ),
    ),
  ),
];

/**
 * Elements whose words are not in the catalogs yet: they belong to folders another engineer is
 * changing now (morph/morphView.ts), listed in test/i18nHardcoded.test.ts as converted by other
 * helpers this session. This list may only shrink.
 */
const NOT_YET_CONVERTED = [
  '[data-testid="morph-view"]', // morph/morphView.ts: the view's aria-label
];

/**
 * The user-visible text of the page: every element's text (collapsed sections and closed menus
 * included) and its title, aria-label, placeholder, alt and aria-valuetext. Left out: the
 * Examples menu (the example scenes' own titles are content, not the studio's words) and the
 * elements not yet converted.
 */
async function pageText(page: Page): Promise<string> {
  return page.evaluate((skipped) => {
    const parts: string[] = [];
    const selector = ['[data-testid="examples"]', ...skipped].join(", ");
    const skip = (node: Element) => node.closest(selector) !== null;
    const walker = document.createTreeWalker(document.body, NodeFilter.SHOW_TEXT);
    for (let node = walker.nextNode(); node; node = walker.nextNode()) {
      const parent = node.parentElement;
      if (parent && !skip(parent) && parent.tagName !== "SCRIPT" && parent.tagName !== "STYLE")
        parts.push(node.textContent ?? "");
    }
    for (const element of document.body.querySelectorAll("*")) {
      if (skip(element)) continue;
      for (const name of ["title", "aria-label", "placeholder", "alt", "aria-valuetext"]) {
        const value = element.getAttribute(name);
        if (value) parts.push(value);
      }
    }
    return parts.join("\n");
  }, NOT_YET_CONVERTED);
}

/** Messages each lab must show in Chinese (by key: their text comes from the catalog). */
const SHOWN_IN: Record<"path" | "motion" | "morph", string[]> = {
  path: [
    "shell:toolbar.undo",
    "shell:toolbar.open",
    "shell:labs.path.name",
    "path:hint",
    "path:parameters.heading",
    "path:parameters.sections.curve",
    "path:parameters.sections.sampling",
    "path:parameters.tau",
    "path:parameters.closed",
    "path:explain.matrixSection",
    "path:explain.phantomsSection",
    "path:explain.hoverHint",
  ],
  motion: [
    "motion:hint",
    "motion:motionGroup",
    "motion:settings.sections.timing",
    "motion:settings.duration",
    "motion:settings.inversion",
    "motion:timeline.loop",
    "motion:speed.preset",
    "motion:explain.timeToPosition",
    "motion:explain.now",
    "explain:inversion.section",
    "explain:arcLength.section",
  ],
  morph: [
    "morph:hint",
    "morph:atTime",
    "morph:settings.sections.keyframes",
    "morph:settings.method",
    "morph:settings.steps",
    "morph:settings.placeHint",
    "morph:explain.quality",
    "morph:explain.why",
    "explain:morphPaths.section",
  ],
};

async function openLab(page: Page, lab: "path" | "motion" | "morph"): Promise<void> {
  await page.getByTestId(`lab-${lab}`).click();
  if (lab === "path") await expect(page.locator("circle.control-point")).toHaveCount(8);
  if (lab === "motion") await expect(page.locator("circle.arc-length-marker").first()).toBeVisible();
  if (lab === "morph") await expect(page.locator(".morph-view").first()).toBeVisible();
}

/** The 中文 / English control (in the toolbar, or in its More menu on narrow screens). */
async function switchLanguage(page: Page): Promise<void> {
  const button = page.getByTestId("language");
  if (!(await button.isVisible())) await page.getByTestId("toolbar-more").click();
  await expect(button).toHaveAttribute("aria-label", message(zhCatalogs, "shell:language.label"));
  await Promise.all([page.waitForEvent("load"), button.click()]);
  await expect(page.locator("circle.control-point")).toHaveCount(8);
}

test("a zh-CN browser: <html lang>, and in the Path, Motion and Morph labs the catalogs' Chinese and none of their English", async ({
  studio: page,
}) => {
  expect(await page.evaluate(() => navigator.languages)).toContain("zh-CN");
  await expect(page.locator("html")).toHaveAttribute("lang", "zh-CN");
  expect(ENGLISH.length).toBeGreaterThan(300);
  for (const lab of ["path", "motion", "morph"] as const) {
    await openLab(page, lab);
    const text = await pageText(page);
    const english = ENGLISH.filter(({ piece }) => text.includes(piece)).map(
      ({ id, piece }) => `${id}: ${piece}`,
    );
    expect(english, `${lab}: catalogued English on the page`).toEqual([]);
    for (const id of SHOWN_IN[lab]) expect(text, `${lab}: ${id}`).toContain(message(zhCatalogs, id));
    await expect(page.getByTestId(`lab-${lab}`)).toHaveText(message(zhCatalogs, `shell:labs.${lab}.title`));
    await expect(page.getByTestId("status-hint")).toHaveText(message(zhCatalogs, `${lab}:hint`));
    console.log(
      `${lab}: ${ENGLISH.length} English pieces absent, ${SHOWN_IN[lab].length} Chinese messages shown`,
    );
  }
});

test("中文 / English: switching keeps the moved control point, is remembered across a reload, and switches back", async ({
  studio: page,
}) => {
  await expect(page.getByTestId("undo")).toHaveText(message(zhCatalogs, "shell:toolbar.undo"));
  const circle = page.locator('circle.control-point[data-index="2"]');
  const original = await circleCentre(circle);
  await dragInDrawing(page, original, [original[0] + 40, original[1] - 30]);
  await expect.poll(async () => circleCentre(circle)).not.toEqual(original);
  const moved = await circleCentre(circle);

  // To English: the page reloads in English, with the moved point where it was.
  await switchLanguage(page);
  await expect(page.locator("html")).toHaveAttribute("lang", "en");
  await expect(page.getByTestId("undo")).toHaveText(message(enCatalogs, "shell:toolbar.undo"));
  await expect(page.getByTestId("lab-path")).toHaveText(message(enCatalogs, "shell:labs.path.title"));
  expect(await page.evaluate(() => localStorage.getItem("animlab.language"))).toBe("en");
  expect(await circleCentre(page.locator('circle.control-point[data-index="2"]'))).toEqual(moved);

  // Remembered: a plain reload of a zh-CN browser stays in English.
  await page.reload();
  await expect(page.locator("circle.control-point")).toHaveCount(8);
  await expect(page.locator("html")).toHaveAttribute("lang", "en");
  await expect(page.getByTestId("parameters").locator("h2")).toHaveText(
    message(enCatalogs, "path:parameters.heading"),
  );
  expect(await circleCentre(page.locator('circle.control-point[data-index="2"]'))).toEqual(moved);

  // And back to 简体中文, the point still moved.
  await switchLanguage(page);
  await expect(page.locator("html")).toHaveAttribute("lang", "zh-CN");
  await expect(page.getByTestId("undo")).toHaveText(message(zhCatalogs, "shell:toolbar.undo"));
  await expect(page.getByTestId("parameters").locator("h2")).toHaveText(
    message(zhCatalogs, "path:parameters.heading"),
  );
  expect(await circleCentre(page.locator('circle.control-point[data-index="2"]'))).toEqual(moved);
});

test("plurals follow the language: the point summary is the catalog's Chinese plural message", async ({
  studio: page,
}) => {
  const summary = page.getByTestId("point-summary");
  // "8 个控制点。…" is the catalog's plural message with count 8.
  const other = message(zhCatalogs, "path:parameters.pointsNone_other").replace("{{count}}", "8");
  await expect(summary).toHaveText(other);
  const grainNote = page.getByTestId("grain-note");
  await expect(grainNote).toContainText(
    message(zhCatalogs, "path:parameters.grainNote").split("{{samples}}")[1]!,
  );
});

/** The catalogued English found in `text`, as "ns:key: piece" (none is expected). */
function englishIn(text: string): string[] {
  return ENGLISH.filter(({ piece }) => text.includes(piece)).map(({ id, piece }) => `${id}: ${piece}`);
}

/**
 * The user-visible text of one part of the page (its text, titles and accessible names), but for
 * the Examples menu (the example scenes' titles are content, not the studio's words) and the
 * elements not yet converted.
 */
async function textOf(page: Page, testId: string): Promise<string> {
  return page.getByTestId(testId).evaluate((root, skipped) => {
    const selector = ['[data-testid="examples"]', ...skipped].join(", ");
    const parts: string[] = [];
    const walker = document.createTreeWalker(root, NodeFilter.SHOW_TEXT);
    for (let node = walker.nextNode(); node; node = walker.nextNode())
      if (!node.parentElement?.closest(selector)) parts.push(node.textContent ?? "");
    for (const element of [root, ...root.querySelectorAll("*")]) {
      if (element.closest(selector)) continue;
      for (const name of ["title", "aria-label", "placeholder", "alt", "aria-valuetext"]) {
        const value = element.getAttribute(name);
        if (value) parts.push(value);
      }
    }
    return parts.join("\n");
  }, NOT_YET_CONVERTED);
}

test("the views, the toolbar, the status bar and Versions… speak Chinese in the Path, Motion and Morph labs", async ({
  studio: page,
}) => {
  test.setTimeout(90_000);
  // The Path lab's 2D view: its accessible name, and the selected point's Delete button.
  await expect(page.getByTestId("path-view")).toHaveAttribute(
    "aria-label",
    message(zhCatalogs, "studio:view2d.ariaLabel"),
  );
  await page.locator('circle.control-point[data-index="3"]').click();
  const deletePoint = page.getByTestId("view-delete-point");
  await expect(deletePoint).toHaveText(
    message(zhCatalogs, "studio:view2d.deletePoint").replace("{{index}}", "3"),
  );
  await expect(deletePoint).toHaveAttribute(
    "title",
    message(zhCatalogs, "studio:view2d.deletePointTitle").replace("{{index}}", "3"),
  );
  for (const lab of ["path", "motion", "morph"] as const) {
    await openLab(page, lab);
    for (const part of ["toolbar", "view-host", "status"]) {
      const text = await textOf(page, part);
      expect(englishIn(text), `${lab}: ${part}`).toEqual([]);
      expect(text, `${lab}: ${part} has Chinese`).toMatch(/[\u4e00-\u9fff]/);
    }
    await expect(page.getByTestId("status-hint")).toHaveText(message(zhCatalogs, `${lab}:hint`));
    // Versions…: the panel names the lab in Chinese; its summary is the catalog's plural.
    await page.getByTestId("versions-button").click();
    const panel = page.getByTestId("versions");
    await expect(panel).toBeVisible();
    const labTitle = message(zhCatalogs, `shell:labs.${lab}.title`);
    await expect(panel).toContainText(
      message(zhCatalogs, "shell:versions.titleOf").replace("{{lab}}", labTitle),
    );
    const panelText = await textOf(page, "versions");
    expect(englishIn(panelText), `${lab}: versions`).toEqual([]);
    await page.getByTestId("versions-close").click();
    await expect(panel).toBeHidden();
  }
  // The 3D path view: its accessible name, legend and hint.
  await openLab(page, "path");
  await page.getByTestId("examples").selectOption("path-closed-3d");
  await expect(page.getByTestId("path-canvas-3d")).toBeVisible();
  await expect(page.getByTestId("path-canvas-3d")).toHaveAttribute(
    "aria-label",
    message(zhCatalogs, "studio:view3d.ariaLabel"),
  );
  await expect(page.getByTestId("legend-3d")).toHaveAttribute(
    "aria-label",
    message(zhCatalogs, "studio:view3d.legend"),
  );
  await expect(page.getByTestId("path-view-3d").locator(".overlay-hint")).toHaveText(
    message(zhCatalogs, "studio:view3d.hint"),
  );
  expect(englishIn(await textOf(page, "view-host")), "3D view").toEqual([]);
});

test("the tab-conflict dialog and the copy it keeps are in Chinese", async ({ browser }) => {
  test.setTimeout(120_000);
  const context = await browser.newContext({ locale: "zh-CN" });
  await context.clock.install();
  const a = await openStudio(context);
  const b = await openStudio(context);
  await setTau(a, 0.3);
  await expect.poll(() => tauOf(b)).toBe(0.3);
  await context.clock.pauseAt((await a.evaluate(() => Date.now())) + 1000);
  // An edit in progress in each tab; B completes its own (saved at once) while A's is unsaved.
  await b.getByTestId("tau-number").fill("0.5");
  await a.getByTestId("tau-number").fill("0.7");
  await b.getByTestId("tau-number").blur();
  await context.clock.resume();
  const dialogs = async () =>
    (await a.getByTestId("conflict-dialog").count()) + 2 * (await b.getByTestId("conflict-dialog").count());
  await expect.poll(dialogs, { timeout: 20_000 }).not.toBe(0);
  const mine = (await dialogs()) === 1 ? a : b;
  const dialog = mine.getByTestId("conflict-dialog");
  const labTitle = message(zhCatalogs, "shell:labs.path.title");
  await expect(dialog).toContainText(
    message(zhCatalogs, "shell:conflict.title").replaceAll("{{lab}}", labTitle),
  );
  await expect(mine.getByTestId("conflict-both")).toHaveText(message(zhCatalogs, "shell:conflict.both"));
  await expect(mine.getByTestId("conflict-mine")).toHaveText(message(zhCatalogs, "shell:conflict.mine"));
  await expect(mine.getByTestId("conflict-theirs")).toHaveText(message(zhCatalogs, "shell:conflict.theirs"));
  expect(englishIn(await textOf(mine, "conflict-dialog")), "conflict dialog").toEqual([]);
  await mine.getByTestId("conflict-both").click();
  await expect(dialog).toHaveCount(0);
  await expect.poll(() => storedTau(mine)).not.toBeNull();
  // The copy Keep both kept is named in Chinese in Versions….
  await mine.getByTestId("versions-button").click();
  const copy = mine
    .getByTestId("version-row")
    .filter({ hasText: message(zhCatalogs, "studio:versionLabels.yourCopy") });
  await expect(copy).toHaveCount(1);
  expect(englishIn(await textOf(mine, "versions")), "versions after Keep both").toEqual([]);
  await context.close();
});

test("the Motion lab's legend (core's English drawing texts) is Chinese on screen and in Export SVG", async ({
  studio: page,
}) => {
  await openLab(page, "motion");
  const legend = Object.values(zhCatalogs.studio.coreTexts);
  const english = Object.values(enCatalogs.studio.coreTexts);
  const view = page.getByTestId("view-host");
  for (const text of legend) await expect(view.locator("text", { hasText: text })).toHaveCount(1);
  const exportSvg = page.getByTestId("export-svg");
  if (!(await exportSvg.isVisible())) await page.getByTestId("toolbar-more").click();
  const [download] = await Promise.all([page.waitForEvent("download"), exportSvg.click()]);
  const svg = await readFile((await download.path())!, "utf8");
  for (const text of legend) expect(svg).toContain(`>${text}</text>`);
  for (const text of english) expect(svg).not.toContain(text);
});
