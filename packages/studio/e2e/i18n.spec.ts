import type { Page } from "@playwright/test";
import { enCatalogs, zhCatalogs } from "../src/i18n/catalogs.js";
import { circleCentre, dragInDrawing, expect, test } from "./fixtures.js";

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
const SHOWN: Namespace[] = ["shell", "path", "motion", "morph", "explain"];

/** Every Chinese message, to recognise text that both languages share (names, formulas). */
const ZH_TEXT = SHOWN.flatMap((ns) => flatten(zhCatalogs[ns] as Tree).map(([, m]) => m)).join("\n");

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
 * changing now (view2d/, the 2D view; morph/morphView.ts), listed in test/i18nCatalog.test.ts as
 * not yet converted. This list may only shrink.
 */
const NOT_YET_CONVERTED = [
  '[data-testid="path-view"]', // view2d/pathView2d.ts: the view's aria-label
  '[data-testid="view-delete-point"]', // view2d/selectedPointButton.ts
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
