import { expect, test } from "./fixtures.js";
import { openMotionLab } from "./motionHelpers.js";

test("the Motion lab's left column: the Path group first, then Motion; collapsible, remembered; selecting a point opens Path", async ({
  studio: page,
}) => {
  await page.setViewportSize({ width: 1440, height: 900 });
  await openMotionLab(page);
  const path = page.getByTestId("motion-path-group");
  const motion = page.getByTestId("motion-settings-group");
  // Both group titles are at the top of the column, Path first.
  const pathBox = (await path.locator(":scope > summary").boundingBox())!;
  const motionBox = (await motion.locator(":scope > summary").boundingBox())!;
  expect(pathBox.y).toBeLessThan(motionBox.y);
  expect(motionBox.y).toBeLessThan(200);
  await expect(path).toContainText("curve, tension, grain, points");
  await expect(page.getByTestId("curve-type")).toBeHidden();
  await expect(page.getByTestId("duration-number")).toBeVisible();
  // Opening Path shows the curve type and grain; the choice survives a reload.
  await path.locator(":scope > summary").click();
  await expect(page.getByTestId("curve-type")).toBeVisible();
  await motion.locator(":scope > summary").click();
  await expect(page.getByTestId("duration-number")).toBeHidden();
  await page.reload();
  await openMotionLab(page);
  await expect(page.getByTestId("curve-type")).toBeVisible();
  await expect(page.getByTestId("duration-number")).toBeHidden();
  // Closed again, the group opens when a control point is selected in the view.
  await path.locator(":scope > summary").click();
  await expect(page.getByTestId("curve-type")).toBeHidden();
  await page.locator('circle.control-point[data-index="3"]').click();
  await expect(page.getByTestId("point-summary")).toBeVisible();
  await expect(page.getByTestId("point-summary")).toContainText("P3 selected");
  // The Explain panel's sections are collapsible too, and remembered.
  const inversion = page.getByTestId("motion-inversion");
  await expect(inversion).toHaveAttribute("open", "");
  await inversion.locator(":scope > summary").click();
  await expect(page.getByTestId("motion-trace-method")).toBeHidden();
  await page.reload();
  await openMotionLab(page);
  await expect(page.getByTestId("motion-trace-method")).toBeHidden();
});
