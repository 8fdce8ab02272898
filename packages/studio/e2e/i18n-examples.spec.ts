import type { Page } from "@playwright/test";
import { enCatalogs, zhCatalogs } from "../src/i18n/catalogs.js";
import { expect, test } from "./fixtures.js";

// The examples' titles and the SVG import's refusals in the studio's language (issue 13 §1): a
// 简体中文 studio names every example in Chinese in the Examples menu and in the message that
// one was opened, and says in Chinese why an SVG file's shape was not imported. Every expected
// text is read from the catalogs (src/i18n/locales/*/examples.ts, studio.ts).

/** Every option of the Examples menu but its placeholder, as [value, label]. */
async function menuOptions(page: Page): Promise<[string, string][]> {
  return page
    .getByTestId("examples")
    .locator("option[value]:not([value=''])")
    .evaluateAll((options) => options.map((o) => [(o as HTMLOptionElement).value, o.textContent ?? ""]));
}

/** `{{name}}` of a catalog message replaced by `values.name`. */
function filled(message: string, values: Record<string, string>): string {
  return message.replace(/\{\{(\w+)\}\}/g, (_, name: string) => values[name] ?? `{{${name}}}`);
}

test.describe("a 简体中文 studio", () => {
  test.use({ locale: "zh-CN" });

  test("names the examples in Chinese in the menu and in the message that one was opened", async ({
    studio: page,
  }) => {
    const titles: Readonly<Record<string, string>> = zhCatalogs.examples.titles;
    const options = await menuOptions(page);
    expect(options.length).toBe(Object.keys(titles).length);
    for (const [id, label] of options) expect(label, id).toBe(titles[id]);

    await page.getByTestId("examples").selectOption("morph-hand");
    await expect(page.getByTestId("morph-stage")).toBeVisible();
    const from = filled(zhCatalogs.shell.toolbar.exampleFrom, { title: titles["morph-hand"]! });
    await expect(page.getByTestId("toast-text")).toHaveText(filled(zhCatalogs.shell.status.loaded, { from }));
    await expect(page.getByTestId("toast-text")).not.toContainText(enCatalogs.examples.titles["morph-hand"]);
  });

  test("says in Chinese why an SVG file's shape is not imported", async ({ studio: page }) => {
    await page.getByTestId("lab-morph").click();
    await expect(page.getByTestId("morph-stage")).toBeVisible();
    const refused: [string, string, string][] = [
      ["script.svg", "<svg><script>alert(1)</script></svg>", zhCatalogs.studio.svgImport.script],
      [
        "circle.svg",
        '<svg xmlns="http://www.w3.org/2000/svg"><circle r="NaN"/></svg>',
        filled(zhCatalogs.studio.svgImport.inElement, {
          label: filled(zhCatalogs.studio.svgImport.labelNumbered, { tag: "circle", number: "1" }),
          message: filled(zhCatalogs.studio.svgImport.notFinite, { name: "r", value: "NaN" }),
        }),
      ],
      [
        "empty.svg",
        '<svg xmlns="http://www.w3.org/2000/svg"><g/></svg>',
        zhCatalogs.studio.svgImport.noShapes,
      ],
    ];
    for (const [name, svg, reason] of refused) {
      await page.getByTestId("morph-import-svg-input").setInputFiles({
        name,
        mimeType: "image/svg+xml",
        buffer: Buffer.from(svg, "utf8"),
      });
      await expect(page.getByTestId("toast-text")).toHaveText(
        filled(zhCatalogs.morph.actions.fileError, { name, message: reason }),
      );
    }
  });
});

test("an English studio names the examples by their files' titles", async ({ studio: page }) => {
  const options = await menuOptions(page);
  expect(options.length).toBe(Object.keys(enCatalogs.examples.titles).length);
  const titles: Readonly<Record<string, string>> = enCatalogs.examples.titles;
  for (const [id, label] of options) expect(label, id).toBe(titles[id]);
});
