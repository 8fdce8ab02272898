import { controlPoints, openFfdExample } from "./ffdHelpers.js";
import { exampleScene, expect, openSceneFile, savedScene, test } from "./fixtures.js";

/**
 * Issue 15, lattice placement: the Lattice section's presets (the course's example l = 1, m = 2,
 * n = 3, and the cubes of 2³ … 5³ control points) set the divisions in one undo step, and "Fit to
 * mesh" replaces an explicit frame X0, S, T, U with the mesh's box plus the margin.
 */

test.use({ viewport: { width: 1440, height: 900 } });

interface SavedLattice {
  lattice: { divisions: number[]; frame?: unknown; fit?: { margin: number } };
}

test("presets set l, m, n in one step (the course's 2 × 3 × 4 and the cubes); Fit to mesh drops the frame", async ({
  studio: page,
}) => {
  await page.getByTestId("lab-ffd").click();
  await openFfdExample(page, "ffd-twisting-rod");
  const summary = page.getByTestId("ffd-lattice-summary");
  await expect(summary).toHaveText("3 x 5 x 3 = 45 control points");

  await page.getByTestId("ffd-preset").selectOption("course");
  await expect(summary).toHaveText("2 x 3 x 4 = 24 control points");
  await expect.poll(async () => (await controlPoints(page)).length).toBe(24);
  expect((await savedScene<SavedLattice>(page)).lattice.divisions).toEqual([1, 2, 3]);
  // The menu shows the preset the lattice is; a division typed by hand leaves none shown.
  await expect(page.getByTestId("ffd-preset")).toHaveValue("course");

  for (const [preset, side] of [
    ["cube2", 2],
    ["cube3", 3],
    ["cube4", 4],
    ["cube5", 5],
  ] as const) {
    await page.getByTestId("ffd-preset").selectOption(preset);
    await expect(summary).toHaveText(`${side} x ${side} x ${side} = ${side ** 3} control points`);
  }
  await expect.poll(async () => (await controlPoints(page)).length).toBe(125);
  // One undo step per preset: back to the 4³ cube, then to the 3³ one.
  await page.evaluate(() => (document.activeElement as HTMLElement | null)?.blur());
  await page.keyboard.press("Control+z");
  await expect(summary).toHaveText("4 x 4 x 4 = 64 control points");
  await page.keyboard.press("Control+z");
  await expect(summary).toHaveText("3 x 3 x 3 = 27 control points");

  // A scene whose lattice is an explicit parallelepiped: Fit to mesh makes it the mesh's box.
  const framed = exampleScene("ffd-twisting-rod") as { lattice: Record<string, unknown> };
  const { fit: _fit, ...lattice } = framed.lattice;
  await openSceneFile(page, "framed.json", {
    ...framed,
    lattice: { ...lattice, frame: { origin: [-2, -1, -2], s: [4, 0, 0], t: [0, 6, 0], u: [0, 0, 4] } },
  });
  await expect.poll(async () => (await savedScene<SavedLattice>(page)).lattice.frame).toBeTruthy();
  await page.getByTestId("ffd-fit").click();
  const fitted = await savedScene<SavedLattice>(page);
  expect(fitted.lattice.frame).toBeUndefined();
  expect(fitted.lattice.fit).toEqual({ margin: 0.05 });
});
