import type { Page } from "@playwright/test";
import { curvePoints, expect, test } from "./fixtures.js";

test("loads on the default scene: 8 control points, the curve, 7 × 10 + 1 grain points", async ({
  studio: page,
}) => {
  await expect(page.locator('[data-testid="path-view"]')).toBeVisible();
  await expect(page.locator("circle.control-point")).toHaveCount(8);
  await expect(page.locator("circle.sample")).toHaveCount(71);
  const curve = await curvePoints(page);
  expect(curve.length).toBeGreaterThan(100);
  // The curve starts and ends on the first and last control points (duplicated end points).
  const first = page.locator('circle.control-point[data-index="0"]');
  const last = page.locator('circle.control-point[data-index="7"]');
  expect(curve[0]).toEqual([Number(await first.getAttribute("cx")), Number(await first.getAttribute("cy"))]);
  expect(curve.at(-1)).toEqual([
    Number(await last.getAttribute("cx")),
    Number(await last.getAttribute("cy")),
  ]);
  await expect(page.locator("text.label")).toHaveCount(8);
  await expect(page.locator("polyline.control-polygon")).toHaveCount(1);
  await expect(page.locator('[data-testid="tau-number"]')).toHaveValue("0.5");
  await expect(page.locator('[data-testid="grain-number"]')).toHaveValue("10");
  await expect(page.locator('[data-testid="curve-type"]')).toHaveValue("cardinal");
  await expect(page.locator('[data-testid="explain-matrix"] td')).toHaveCount(16);
  await expect(page.locator('[data-testid="status"]')).not.toHaveAttribute("data-kind", "error");
});

test("every control has an accessible name", async ({ studio: page }) => {
  const unnamed = await page.locator("input, select, button").evaluateAll((controls) =>
    controls
      .filter((c) => !(c as HTMLElement).hidden && (c as HTMLInputElement).type !== "hidden")
      .filter((c) => {
        const labelled = (c as HTMLInputElement).labels?.length ?? 0;
        const aria = c.getAttribute("aria-label") ?? "";
        const text = (c.textContent ?? "").trim();
        return labelled === 0 && aria === "" && text === "";
      })
      .map((c) => c.outerHTML),
  );
  expect(unnamed).toEqual([]);
});

/**
 * The lab chunks (`pathLab-….js`, `motionLab-….js`, …) the page fetches, by lab, and its console
 * errors and page errors (a catalog namespace looked up before it was loaded is one).
 */
function watch(page: Page): { fetched: Map<string, number>; problems: string[] } {
  const fetched = new Map<string, number>();
  const problems: string[] = [];
  page.on("response", (response) => {
    const lab = /\/assets\/(path|motion|morph|ffd)Lab-[^/]*\.js$/.exec(response.url())?.[1];
    if (lab) fetched.set(lab, (fetched.get(lab) ?? 0) + 1);
  });
  page.on("console", (message) => {
    if (message.type() === "error") problems.push(message.text());
  });
  page.on("pageerror", (error) => problems.push(error.message));
  return { fetched, problems };
}

test("each lab is fetched and built when first opened, and switching back shows its work as it was left", async ({
  page,
}) => {
  const { fetched, problems } = watch(page);
  await page.goto("./");
  await expect(page.locator("circle.control-point")).toHaveCount(8);
  expect([...fetched.keys()]).toEqual(["path"]);

  await page.getByTestId("tau-number").fill("0.2");
  await page.getByTestId("tau-number").press("Enter");
  await expect(page.getByTestId("undo")).toBeEnabled();
  await page.getByTestId("lab-motion").click();
  await expect(page.locator(".studio")).toHaveAttribute("data-lab", "motion");
  await expect(page.locator("circle.arc-length-marker").first()).toBeVisible();
  expect([...fetched.keys()]).toEqual(["path", "motion"]);
  await page.getByTestId("inversion").selectOption("bisection");

  await page.getByTestId("lab-path").click();
  await expect(page.locator(".studio")).toHaveAttribute("data-lab", "path");
  await expect(page.getByTestId("tau-number")).toHaveValue("0.2");
  // The lab was kept, undo history and all: one undo gives the default τ back.
  await page.getByTestId("undo").click();
  await expect(page.getByTestId("tau-number")).toHaveValue("0.5");
  await page.getByTestId("lab-motion").click();
  await expect(page.getByTestId("inversion")).toHaveValue("bisection");
  // Each lab's code was fetched once.
  expect(Object.fromEntries(fetched)).toEqual({ path: 1, motion: 1 });
  expect(problems).toEqual([]);
});

test("an example of a lab not opened yet builds that lab and opens the example in it", async ({ page }) => {
  const { fetched, problems } = watch(page);
  await page.goto("./");
  await expect(page.locator("circle.control-point")).toHaveCount(8);
  await page.getByTestId("examples").selectOption("morph-rectangles");
  await expect(page.locator(".studio")).toHaveAttribute("data-lab", "morph");
  await expect(page).toHaveTitle(/^Two rectangles.*Morph lab/);
  await expect(page.locator(".morph-view").first()).toBeVisible();
  expect([...fetched.keys()].sort()).toEqual(["morph", "path"]);
  await expect(page.getByTestId("status")).not.toHaveAttribute("data-kind", "error");
  expect(problems).toEqual([]);
});
