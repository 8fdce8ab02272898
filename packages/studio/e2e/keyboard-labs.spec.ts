import type { Locator, Page } from "@playwright/test";
import { controlPoint, openFfdExample } from "./ffdHelpers.js";
import { expect, type Point, test } from "./fixtures.js";

/**
 * Issue 12, point 9, in every lab: Delete removes the selected point, Ctrl+Z / Ctrl+Shift+Z undo
 * and redo it, and Escape leaves any mode: a selection, a drag in progress (the point goes back),
 * a menu, a dialog, the Morph lab's hint placing.
 */

test.use({ viewport: { width: 1440, height: 900 } });

/** The centres of `view`'s control points in page coordinates (CSS px). */
async function pointsOnPage(view: Locator): Promise<Point[]> {
  return view.evaluate((svg) => {
    const matrix = (svg as SVGSVGElement).getScreenCTM()!;
    return [...svg.querySelectorAll("circle.control-point")].map((c) => {
      const p = new DOMPoint(Number(c.getAttribute("cx")), Number(c.getAttribute("cy"))).matrixTransform(
        matrix,
      );
      return [p.x, p.y] as Point;
    });
  });
}

/** The control points' centres in drawing coordinates (cx, cy). */
async function drawingPoints(view: Locator): Promise<Point[]> {
  return view
    .locator("circle.control-point")
    .evaluateAll((circles) =>
      circles.map((c) => [Number(c.getAttribute("cx")), Number(c.getAttribute("cy"))]),
    );
}

/** Focus on nothing in particular, so the keys go to the studio's shortcuts. */
async function blur(page: Page): Promise<void> {
  await page.evaluate(() => (document.activeElement as HTMLElement | null)?.blur());
}

/**
 * In `view`: select point `index` with a click, Escape clears the selection (Delete then
 * deletes nothing), select it again, Delete removes it, Ctrl+Z brings it back, Ctrl+Shift+Z
 * removes it again, Ctrl+Z once more.
 */
async function deleteUndoRedo(page: Page, view: Locator, index: number): Promise<void> {
  const points = view.locator("circle.control-point");
  const count = await points.count();
  const before = await drawingPoints(view);
  const [x, y] = (await pointsOnPage(view))[index]!;
  await page.mouse.click(x, y);
  await blur(page);
  await page.keyboard.press("Escape");
  await page.keyboard.press("Delete");
  await expect(points).toHaveCount(count);
  await page.mouse.click(x, y);
  await blur(page);
  await page.keyboard.press("Delete");
  await expect(points).toHaveCount(count - 1);
  await page.keyboard.press("Control+z");
  await expect(points).toHaveCount(count);
  expect(await drawingPoints(view)).toEqual(before);
  await page.keyboard.press("Control+Shift+z");
  await expect(points).toHaveCount(count - 1);
  await page.keyboard.press("Control+z");
  await expect(points).toHaveCount(count);
  expect(await drawingPoints(view)).toEqual(before);
}

/**
 * In `view`: press on point `index`, drag it 50 px, press Escape: the point goes back where it
 * was; the pointer's further moves and its release change nothing, and there is no edit left to
 * see (the scene's points are as before).
 */
async function escapeCancelsDrag(page: Page, view: Locator, index: number): Promise<void> {
  const before = await drawingPoints(view);
  const [x, y] = (await pointsOnPage(view))[index]!;
  await page.mouse.move(x, y);
  await page.mouse.down();
  await page.mouse.move(x + 30, y + 25, { steps: 4 });
  await page.mouse.move(x + 50, y + 40, { steps: 4 });
  await expect.poll(async () => (await drawingPoints(view))[index]).not.toEqual(before[index]);
  await page.keyboard.press("Escape");
  await expect.poll(async () => (await drawingPoints(view))[index]).toEqual(before[index]);
  await page.mouse.move(x + 90, y + 70, { steps: 4 });
  await page.mouse.up();
  expect(await drawingPoints(view)).toEqual(before);
  await expect(view).not.toHaveClass(/dragging/);
}

test("Path lab: Delete, Ctrl+Z / Ctrl+Shift+Z, and Escape clears the selection and cancels a drag", async ({
  studio: page,
}) => {
  const view = page.getByTestId("path-view");
  await deleteUndoRedo(page, view, 3);
  // The view's own Delete button goes with the selection.
  const [x, y] = (await pointsOnPage(view))[2]!;
  await page.mouse.click(x, y);
  await expect(page.getByTestId("view-delete-point")).toBeVisible();
  await page.keyboard.press("Escape");
  await expect(page.getByTestId("view-delete-point")).toBeHidden();
  await escapeCancelsDrag(page, view, 5);
});

test("Motion lab: the path's points answer the same keys, Escape cancels a drag", async ({
  studio: page,
}) => {
  await page.getByTestId("lab-motion").click();
  await expect(page.getByTestId("motion-stage")).toBeVisible();
  const view = page.getByTestId("path-view");
  await expect(view.locator("circle.control-point").first()).toBeVisible();
  await deleteUndoRedo(page, view, 4);
  await escapeCancelsDrag(page, view, 3);
});

test("Morph lab: Delete, Ctrl+Z / Ctrl+Shift+Z, Escape cancels a drag and leaves hint placing", async ({
  studio: page,
}) => {
  await page.getByTestId("lab-morph").click();
  await expect(page.getByTestId("morph-stage")).toBeVisible();
  await page.getByTestId("examples").selectOption("morph-rectangles");
  const view = page.getByTestId("morph-view");
  // The rectangles' four corners, not the handles of the scene shown before (the example
  // loads asynchronously: counting too early counted the previous scene's 11 points).
  await expect(view.locator("circle.control-point")).toHaveCount(4);
  await deleteUndoRedo(page, view, 1);
  await escapeCancelsDrag(page, view, 2);
  // Hint placing is a mode: Escape leaves it (the edit handles come back).
  await page.getByTestId("morph-place-hint").click();
  await expect(view).toHaveAttribute("data-mode", "hint");
  await view.focus();
  await page.keyboard.press("Escape");
  await expect(view).toHaveAttribute("data-mode", "edit");
});

test("FFD lab: Escape clears the selection, Delete says what to do instead, Ctrl+Z / Ctrl+Shift+Z", async ({
  studio: page,
}) => {
  await page.getByTestId("lab-ffd").click();
  await openFfdExample(page, "ffd-twisting-rod");
  const selection = page.getByTestId("ffd-selection");
  const none = (await selection.textContent()) ?? "";
  const [x, y] = await controlPoint(page, 32);
  await page.mouse.click(x, y);
  await expect(selection).toHaveText("Selected: P202");
  await blur(page);
  await page.keyboard.press("Delete");
  await expect(page.getByTestId("status")).toContainText("cannot be deleted");
  await expect(page.getByTestId("status")).toContainText("divisions");
  await page.keyboard.press("Escape");
  await expect(selection).toHaveText(none);

  // An edit (one more division along S), undone and redone from the keyboard.
  const l = page.getByTestId("ffd-div-l");
  const summary = page.getByTestId("ffd-lattice-summary");
  const divisions = await l.inputValue();
  const original = (await summary.textContent()) ?? "";
  await l.fill(String(Number(divisions) + 1));
  await l.press("Enter");
  await expect(summary).not.toHaveText(original);
  const changed = (await summary.textContent()) ?? "";
  await blur(page);
  await page.keyboard.press("Control+z");
  await expect(l).toHaveValue(divisions);
  await expect(summary).toHaveText(original);
  await page.keyboard.press("Control+Shift+z");
  await expect(l).toHaveValue(String(Number(divisions) + 1));
  await expect(summary).toHaveText(changed);
});

test("Escape closes what is open: the More menu, the shortcuts sheet, the Export animation dialog", async ({
  studio: page,
}) => {
  // The More menu exists below 1280 px.
  await page.setViewportSize({ width: 1024, height: 768 });
  await page.getByTestId("toolbar-more").click();
  await expect(page.getByTestId("export-svg")).toBeVisible();
  await page.keyboard.press("Escape");
  await expect(page.getByTestId("export-svg")).toBeHidden();
  await page.setViewportSize({ width: 1440, height: 900 });

  await blur(page);
  await page.keyboard.press("?");
  await expect(page.getByTestId("shortcuts")).toBeVisible();
  await page.keyboard.press("Escape");
  await expect(page.getByTestId("shortcuts")).toBeHidden();

  await page.getByTestId("export-animation").click();
  await expect(page.getByTestId("animation-dialog")).toBeVisible();
  await page.keyboard.press("Escape");
  await expect(page.getByTestId("animation-dialog")).toBeHidden();
});
