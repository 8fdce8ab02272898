import { readFileSync } from "node:fs";
import type { Page } from "@playwright/test";
import { expect, openSceneFile, test } from "./fixtures.js";

// The status line never pushes the layout (issue 12): a long one-line message (a file name of
// 400 characters, with spaces or without) ellipsizes inside the status box, and a long error
// wraps there, up to four lines, then scrolls; at 390×844, 1024×768 and 1440×900 the page never
// scrolls sideways, the stage keeps its width, and for an info message the canvas keeps its size.
// (At 1024 px a long info message widened the stage's column, canvas included, to 2,428 px.)

const SIZES = [
  [390, 844],
  [1024, 768],
  [1440, 900],
] as const;

interface Layout {
  scrollWidth: number;
  viewport: number;
  stage: { width: number; height: number };
  view: { width: number; height: number };
  status: { width: number; height: number; right: number };
  toast: { scrollWidth: number; clientWidth: number } | null;
}

function layout(page: Page): Promise<Layout> {
  return page.evaluate(() => {
    const box = (selector: string) => {
      const rect = document.querySelector(selector)!.getBoundingClientRect();
      return { width: rect.width, height: rect.height, right: rect.right };
    };
    const toast = document.querySelector<HTMLElement>('[data-testid="toast"]:not([hidden])');
    return {
      scrollWidth: document.documentElement.scrollWidth,
      viewport: document.documentElement.clientWidth,
      stage: box(".stage"),
      view: box(".stage > .lab-stage"),
      status: box(".stage > .status"),
      toast: toast ? { scrollWidth: toast.scrollWidth, clientWidth: toast.clientWidth } : null,
    };
  });
}

const example = (id: string) =>
  readFileSync(new URL(`../../../examples/${id}.json`, import.meta.url), "utf8");
const EXAMPLES = { path: example("path-reference"), morph: example("morph-pencil") } as const;
const longName = (word: string) => `${word.repeat(Math.ceil(400 / word.length)).slice(0, 400)}.json`;

for (const [width, height] of SIZES) {
  test.describe(`at ${width}×${height}`, () => {
    test.use({ viewport: { width, height } });

    for (const lab of ["path", "morph"] as const) {
      test(`the ${lab} lab: a long message stays inside the status box`, async ({ studio: page }) => {
        if (lab === "morph") {
          await page.getByTestId("lab-morph").click();
          await expect(page.getByTestId("morph-stage")).toBeVisible();
        }
        const before = await layout(page);
        expect(before.scrollWidth).toBeLessThanOrEqual(before.viewport);

        // Info: one line, ellipsized; nothing moves (the file is one of this lab's scenes).
        for (const word of ["a-very-long-scene-file-name-", "a very long scene file name "]) {
          const name = longName(word);
          await openSceneFile(page, name, EXAMPLES[lab]);
          await expect(page.getByTestId("toast")).toHaveAttribute("data-kind", "info");
          await expect(page.getByTestId("toast-text")).toContainText(name.slice(0, 40));
          const shown = await layout(page);
          expect(shown.scrollWidth, "no sideways scroll").toBeLessThanOrEqual(shown.viewport);
          expect(shown.stage.width).toBeCloseTo(before.stage.width, 0);
          expect(shown.status.width).toBeCloseTo(before.stage.width, 0);
          expect(shown.status.right).toBeLessThanOrEqual(shown.viewport + 0.5);
          expect(shown.status.height, "the status box keeps its height").toBeCloseTo(before.status.height, 0);
          expect(shown.toast!.scrollWidth).toBeLessThanOrEqual(shown.toast!.clientWidth + 1);
          expect(shown.view.width, "the lab's views keep their width").toBeCloseTo(before.view.width, 0);
          expect(shown.view.height, "and their height").toBeCloseTo(before.view.height, 0);
        }

        // Error: it wraps inside the box (four lines at most, then it scrolls), never wider.
        await openSceneFile(page, longName("not-a-scene-"), "{ not json");
        await expect(page.getByTestId("toast")).toHaveAttribute("data-kind", "error");
        const error = await layout(page);
        expect(error.scrollWidth, "no sideways scroll").toBeLessThanOrEqual(error.viewport);
        expect(error.stage.width).toBeCloseTo(before.stage.width, 0);
        expect(error.status.width).toBeCloseTo(before.stage.width, 0);
        expect(error.status.height).toBeLessThanOrEqual(before.status.height + 5 * 19);
      });
    }
  });
}
