import type { Page } from "@playwright/test";
import { enCatalogs, zhCatalogs } from "../src/i18n/catalogs.js";
import { controlPoint, controlPoints } from "./ffdHelpers.js";
import { expect, test } from "./fixtures.js";

// The FFD lab in 简体中文 (issue 13 §1): a zh-CN browser (navigator.languages) opens the lab and
// sees its panels — Lattice, Keyframes, Deformers, Mesh, the status line, the timeline and the
// Explain panel — in the catalogs' Chinese, with none of their English. Every check reads the
// catalogs themselves, never a copy of their text.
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

/** The text of a message around its {{variables}}: the pieces a page shows verbatim. */
function pieces(text: string): string[] {
  return text
    .split(/\{\{[^}]*\}\}/)
    .map((piece) => piece.trim())
    .filter((piece) => piece.length > 0);
}

/** The namespaces whose text the FFD lab shows. */
const SHOWN: Namespace[] = ["shell", "ffd"];

/** Every Chinese message, to recognise text both languages share (names, formulas). */
const ZH_TEXT = SHOWN.flatMap((ns) => flatten(zhCatalogs[ns] as Tree).map(([, m]) => m)).join("\n");

/**
 * The English pieces to look for: each catalogued message cut at its {{variables}}, keeping the
 * pieces that have an English word (four letters or more) and that no Chinese message contains
 * too (names such as "Bernstein" or "WebAssembly SIMD").
 */
const ENGLISH = [
  ...new Set(
    SHOWN.flatMap((ns) =>
      flatten(enCatalogs[ns] as Tree).flatMap(([key, m]) =>
        pieces(m)
          .filter((piece) => /[A-Za-z]{4,}/.test(piece) && !ZH_TEXT.includes(piece))
          .map((piece) => ({ id: `${ns}:${key}`, piece })),
      ),
    ),
  ),
];

/**
 * The Latin words the Chinese FFD lab may show: those its Chinese catalogs write themselves
 * (names: Bernstein, WebAssembly, Hsu, Barr; formats: glTF; keys: Shift).
 */
const LATIN_IN_CHINESE = new Set(
  // Not {{variables}}, nor field paths (mesh.path, animation.keyframes[0]): they are not words.
  ZH_TEXT.replace(/\{\{[^}]*\}\}/g, "")
    .replace(/\w+(?:\.\w+|\[[^\]]*\])+/g, "")
    .match(/[A-Za-z]{4,}/g) ?? [],
);

/**
 * The text of the elements matching `selector` (collapsed sections, closed menus and hidden
 * hints included) and their title, aria-label, placeholder, alt and aria-valuetext; the
 * elements matching `skipped` are left out.
 */
async function textOf(page: Page, selector: string, skipped = "none"): Promise<string> {
  return page.evaluate(
    ([selector, skipped]) => {
      const parts: string[] = [];
      const skip = (node: Element) => node.closest(skipped!) !== null;
      for (const root of document.querySelectorAll(selector!)) {
        const walker = document.createTreeWalker(root, NodeFilter.SHOW_TEXT);
        for (let node = walker.nextNode(); node; node = walker.nextNode()) {
          const parent = node.parentElement;
          if (parent && !skip(parent) && parent.tagName !== "SCRIPT" && parent.tagName !== "STYLE")
            parts.push(node.textContent ?? "");
        }
        for (const element of [root, ...root.querySelectorAll("*")]) {
          if (skip(element)) continue;
          for (const name of ["title", "aria-label", "placeholder", "alt", "aria-valuetext"]) {
            const value = element.getAttribute(name);
            if (value) parts.push(value);
          }
        }
      }
      return parts.join("\n");
    },
    [selector, skipped],
  );
}

/** The FFD lab's own panels: parameters, the canvas, the timeline, the tooltip, Explain, the hint. */
const FFD_PANELS = [
  '[data-testid="ffd-settings"]',
  '[data-testid="ffd-canvas"]',
  '[data-testid="ffd-timeline"]',
  '[data-testid="ffd-tooltip"]',
  '[data-testid="ffd-explain"]',
  '[data-testid="status"]',
  '[data-testid="status-hint"]',
].join(", ");

/** Messages the lab must show in Chinese (by key: their text comes from the catalog). */
const SHOWN_MESSAGES = [
  "ffd:hint",
  "ffd:settings.heading",
  "ffd:settings.sections.lattice",
  "ffd:settings.sections.drag",
  "ffd:settings.sections.mesh",
  "ffd:settings.sections.display",
  "ffd:settings.sections.export",
  "ffd:settings.divisionsHint",
  "ffd:settings.basis",
  "ffd:settings.bases.bernstein",
  "ffd:settings.outside",
  "ffd:settings.reset",
  "ffd:settings.dragModes.points",
  "ffd:settings.directHint",
  "ffd:settings.openMesh",
  "ffd:settings.meshes.cylinder",
  "ffd:settings.showFoldOver",
  "ffd:settings.exportGlb",
  "ffd:keyframes.title",
  "ffd:keyframes.add",
  "ffd:keyframes.timingSmooth",
  "ffd:keyframes.ease",
  "ffd:keyframes.eases.ease-in-out",
  "ffd:keyframes.copy",
  "ffd:keyframes.hint",
  "ffd:deformers.title",
  "ffd:deformers.types.twist",
  "ffd:deformers.keyAdd",
  "ffd:deformers.axis",
  "ffd:performance.title",
  "ffd:performance.measure",
  "ffd:explain.heading",
  "ffd:explain.sections.lattice",
  "ffd:explain.sections.vertex",
  "ffd:explain.sections.weights",
  "ffd:explain.weight",
  "ffd:timeline.play",
  "ffd:timeline.playTitle",
  "ffd:view.ariaLabel",
];

test("a zh-CN browser: the FFD lab's panels, keyframes, deformers, mesh figures and status in Chinese, none of their English", async ({
  studio: page,
}) => {
  await expect(page.locator("html")).toHaveAttribute("lang", "zh-CN");
  expect(ENGLISH.length).toBeGreaterThan(150);
  await page.getByTestId("lab-ffd").click();
  // The switcher's tab: the lab's name and the word for lab ("FFD" + "实验").
  await expect(page.getByTestId("lab-ffd")).toHaveText(
    message(zhCatalogs, "shell:labs.ffd.name") + message(zhCatalogs, "shell:labs.suffix"),
  );
  await expect(page.getByTestId("status-hint")).toHaveText(message(zhCatalogs, "ffd:hint"));

  // The mesh's figures, with the Chinese counts: "1839 个顶点，3552 个三角形，0 个折叠".
  const stats = page.getByTestId("ffd-mesh-stats");
  await expect(stats).toContainText(pieces(message(zhCatalogs, "ffd:counts.vertices_other"))[0]!);
  await expect(stats).toContainText(pieces(message(zhCatalogs, "ffd:counts.triangles_other"))[0]!);
  await expect(page.getByTestId("ffd-bounds")).toContainText(
    pieces(message(zhCatalogs, "ffd:settings.bounds"))[0]!,
  );
  // "3 × 3 × 3 = 27 个控制点" (the lattice summary's plural message with count 27).
  const [l, m, n] = await Promise.all(
    ["l", "m", "n"].map(async (axis) => Number(await page.getByTestId(`ffd-div-${axis}`).inputValue())),
  );
  const points = message(zhCatalogs, "ffd:counts.controlPoints_other").replace(
    "{{count}}",
    String((l! + 1) * (m! + 1) * (n! + 1)),
  );
  await expect(page.getByTestId("ffd-lattice-summary")).toHaveText(
    message(zhCatalogs, "ffd:settings.summary")
      .replace("{{a}}", String(l! + 1))
      .replace("{{b}}", String(m! + 1))
      .replace("{{c}}", String(n! + 1))
      .replace("{{points}}", points),
  );

  // A lattice key, a twist with a keyed amount: their rows and labels appear.
  await page.getByTestId("ffd-key-add").click();
  await expect(page.getByTestId("ffd-key-0")).toBeVisible();
  await page.getByTestId("ffd-deformer-add-twist").click();
  await expect(page.getByTestId("ffd-deformer-0")).toBeVisible();
  await page.getByTestId("ffd-deformer-key-add-0").click();
  await expect(page.getByTestId("ffd-deformer-key-0-0")).toBeVisible();
  await expect(page.getByTestId("ffd-deformer-0")).toContainText(
    message(zhCatalogs, "ffd:deformers.units.angle"),
  );
  await expect(page.getByTestId("ffd-key-mark-0")).toHaveAttribute(
    "title",
    new RegExp(`^${pieces(message(zhCatalogs, "ffd:timeline.latticeKey"))[0]!}`),
  );
  // The edits were refused nowhere: the status line shows no error.
  await expect(page.getByTestId("status")).not.toHaveAttribute("data-kind", "error");

  // The timeline's readout: "t = 0.00 秒 / 4.00 秒", "第 0 帧，共 96 帧".
  await expect(page.getByTestId("ffd-time-readout")).toContainText(
    pieces(message(zhCatalogs, "ffd:timeline.readout"))[1]!,
  );
  await expect(page.getByTestId("ffd-frame-readout")).toContainText(
    pieces(message(zhCatalogs, "ffd:timeline.frame"))[0]!,
  );

  // A control point clicked: the selection line and the tooltip over it in Chinese.
  const selection = page.getByTestId("ffd-selection");
  await expect(selection).toHaveText(message(zhCatalogs, "ffd:lab.noSelection"));
  const corner = (await controlPoints(page)).length - 1;
  const [x, y] = await controlPoint(page, corner);
  await page.mouse.click(x, y);
  await expect(selection).toContainText(pieces(message(zhCatalogs, "ffd:lab.selected"))[0]!);
  // Over a control point (the clicked one, or one drawn over it): what a click does, in Chinese.
  await page.mouse.move(x + 1, y);
  const tooltips = ["ffd:view.pointSelected", "ffd:view.pointClick"].map((id) => message(zhCatalogs, id));
  await expect
    .poll(async () => tooltips.includes((await page.getByTestId("ffd-tooltip-body").textContent()) ?? ""))
    .toBe(true);

  // Delete (a control point cannot be deleted): the Chinese message in the status line.
  await page.evaluate(() => (document.activeElement as HTMLElement | null)?.blur());
  await page.keyboard.press("Delete");
  await expect(page.getByTestId("status")).toContainText(message(zhCatalogs, "ffd:lab.cannotDelete"));

  // The whole page: no catalogued English of the shell or the FFD lab (the Examples menu is
  // left out: its scenes' own titles are content, not the studio's words).
  const body = await textOf(page, "body", '[data-testid="examples"]');
  const english = ENGLISH.filter(({ piece }) => body.includes(piece)).map(
    ({ id, piece }) => `${id}: ${piece}`,
  );
  expect(english, "catalogued English on the page").toEqual([]);

  // The FFD panels: every message above in Chinese, and no Latin word the Chinese catalogs lack.
  const panels = await textOf(page, FFD_PANELS);
  for (const id of SHOWN_MESSAGES) expect(panels, id).toContain(pieces(message(zhCatalogs, id))[0]!);
  const latin = [...new Set(panels.match(/[A-Za-z]{4,}/g) ?? [])].filter(
    (word) => !LATIN_IN_CHINESE.has(word),
  );
  expect(latin, "Latin words in the FFD panels that no Chinese message has").toEqual([]);
  console.log(
    `ffd: ${ENGLISH.length} English pieces absent, ${SHOWN_MESSAGES.length} Chinese messages shown, Latin names allowed: ${[...LATIN_IN_CHINESE].join(" ")}`,
  );
});
