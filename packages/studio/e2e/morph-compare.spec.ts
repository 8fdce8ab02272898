import { buildSceneMorph, type MorphMethodName, type MorphScene, parseSceneOfKind } from "@animlab/core";
import type { Locator, Page } from "@playwright/test";
import { exampleScene, expect, setRange, test } from "./fixtures.js";

// Morph compare on the flipped pencil (the lab's default example) and the apple turning into a
// jar: the intrinsic method shown beside the vector method. The two panes fill the stage's view at every size, each titled inside its
// own box; the Explain panel gives both methods' quality figures in two columns, equal to
// core's Morph.qualityAt for each method; every caption names the method it describes; and the
// timeline's relation to "Show the in-between at the timeline's time" is stated, not silent.

const SIZES = [
  { width: 1440, height: 900 },
  { width: 1024, height: 768 },
  { width: 390, height: 844 },
] as const;

type Box = { x: number; y: number; width: number; height: number };

async function box(locator: Locator): Promise<Box> {
  const b = await locator.boundingBox();
  if (!b) throw new Error("not rendered");
  return b;
}

/** The host's content box (inside its padding). */
async function contentBox(locator: Locator): Promise<Box> {
  return locator.evaluate((element) => {
    const r = element.getBoundingClientRect();
    const s = getComputedStyle(element);
    const [top, right, bottom, left] = [s.paddingTop, s.paddingRight, s.paddingBottom, s.paddingLeft].map(
      Number.parseFloat,
    ) as [number, number, number, number];
    return { x: r.x + left, y: r.y + top, width: r.width - left - right, height: r.height - top - bottom };
  });
}

const inside = (inner: Box, outer: Box) =>
  inner.x >= outer.x - 0.5 &&
  inner.y >= outer.y - 0.5 &&
  inner.x + inner.width <= outer.x + outer.width + 0.5 &&
  inner.y + inner.height <= outer.y + outer.height + 0.5;

async function openCompare(
  page: Page,
  method: MorphMethodName,
  compare: MorphMethodName,
  example?: string,
): Promise<void> {
  await page.getByTestId("lab-morph").click();
  await expect(page.getByTestId("morph-stage")).toBeVisible();
  if (example) await page.getByTestId("examples").selectOption(example);
  await page.getByTestId("morph-method").selectOption(method);
  await page.getByTestId("morph-compare").selectOption(compare);
  await expect(page.getByTestId("morph-compare-pane")).toBeVisible();
}

/** Opens the Explain panel where it is a tab (below 1280 px). */
async function showExplain(page: Page): Promise<void> {
  const tab = page.getByTestId("panel-tab-explain");
  if (await tab.isVisible()) await tab.click();
  await expect(page.getByTestId("morph-quality")).toBeVisible();
}

/** Core's quality figures of the apple and the jar morphed by `method` at `time`. */
function coreQuality(method: MorphMethodName, time: number) {
  const scene = parseSceneOfKind(exampleScene("morph-apple-jar"), "morph") as MorphScene;
  return buildSceneMorph({ ...scene, morph: { ...scene.morph, method } }).qualityAt(time);
}

for (const size of SIZES) {
  test.describe(`at ${size.width}×${size.height}`, () => {
    test.use({ viewport: { width: size.width, height: size.height } });

    test("the two panes fill the stage's view and carry their titles inside", async ({ studio: page }) => {
      await openCompare(page, "intrinsic", "vector");
      const host = await contentBox(page.locator('[data-testid="morph-stage"] [data-testid="view-host"]'));
      const panes = [
        await box(page.getByTestId("morph-main-pane")),
        await box(page.getByTestId("morph-compare-pane")),
      ];
      const views = [
        await box(page.getByTestId("morph-view")),
        await box(page.getByTestId("morph-compare-view")),
      ];
      // Each picture fills its pane.
      views.forEach((view, i) => {
        expect(Math.abs(view.width - panes[i]!.width)).toBeLessThan(1);
        expect(Math.abs(view.height - panes[i]!.height)).toBeLessThan(1);
      });
      // Side by side or stacked, never overlapping; together they cover at least 85 % of the
      // view's width and of its height.
      const [a, b] = views as [Box, Box];
      const apart = a.x + a.width <= b.x + 0.5 || a.y + a.height <= b.y + 0.5;
      expect(apart, "the panes do not overlap").toBe(true);
      const left = Math.min(a.x, b.x);
      const top = Math.min(a.y, b.y);
      const right = Math.max(a.x + a.width, b.x + b.width);
      const bottom = Math.max(a.y + a.height, b.y + b.height);
      expect((right - left) / host.width).toBeGreaterThanOrEqual(0.85);
      expect((bottom - top) / host.height).toBeGreaterThanOrEqual(0.85);
      // Each pane spans the whole view across the direction they are laid out in.
      const stacked = a.y + a.height <= b.y + 0.5;
      for (const view of views) {
        if (stacked) expect(view.width / host.width).toBeGreaterThanOrEqual(0.85);
        else expect(view.height / host.height).toBeGreaterThanOrEqual(0.85);
      }
      // The titles sit inside their panes.
      expect(inside(await box(page.getByTestId("morph-main-title")), views[0]!)).toBe(true);
      expect(inside(await box(page.getByTestId("morph-compare-title")), views[1]!)).toBe(true);
      await expect(page.getByTestId("morph-main-title")).toContainText("Intrinsic");
      await expect(page.getByTestId("morph-compare-title")).toContainText("Vector");

      // Without a compared method the one pane fills the view.
      await page.getByTestId("morph-compare").selectOption("none");
      await expect(page.getByTestId("morph-compare-pane")).toBeHidden();
      const single = await box(page.getByTestId("morph-view"));
      expect(single.width / host.width).toBeGreaterThanOrEqual(0.99);
      expect(single.height / host.height).toBeGreaterThanOrEqual(0.99);
      expect(inside(await box(page.getByTestId("morph-main-title")), single)).toBe(true);
    });
  });
}

test("both methods' quality figures side by side, equal to core's; every caption names its method", async ({
  studio: page,
}) => {
  await openCompare(page, "intrinsic", "vector", "morph-apple-jar");
  await setRange(page.getByTestId("scrubber"), [0.5]);
  await showExplain(page);
  await expect(page.getByTestId("morph-time")).toHaveAttribute("data-value", "0.5");
  await expect(page.getByTestId("morph-quality")).toHaveAttribute("data-columns", "2");
  await expect(page.getByTestId("morph-quality-method")).toHaveText("Intrinsic");
  await expect(page.getByTestId("morph-quality-compare-method")).toHaveText("Vector");

  const rows = [
    ["closure-gap", "closureGap"],
    ["edge-deviation", "edgeLengthDeviation"],
    ["area", "area"],
    ["interpolated-area", "interpolatedArea"],
    ["self-intersections", "selfIntersections"],
  ] as const;
  for (const [method, prefix] of [
    ["intrinsic", "morph-"],
    ["vector", "morph-compare-"],
  ] as const) {
    const q = coreQuality(method, 0.5);
    for (const [id, field] of rows) {
      const cell = page.getByTestId(`${prefix}${id}`);
      await expect(cell).toBeVisible();
      const shown = Number(await cell.getAttribute("data-value"));
      const expected = Math.abs(q[field]);
      expect(Math.abs(shown - expected), `${method} ${id}`).toBeLessThanOrEqual(
        1e-12 * Math.max(1, expected),
      );
    }
  }
  // The two methods differ where they should: vector leaves a gap that intrinsic closes.
  expect(
    Number(await page.getByTestId("morph-compare-closure-gap").getAttribute("data-value")),
  ).toBeGreaterThan(1e-4);
  expect(Number(await page.getByTestId("morph-closure-gap").getAttribute("data-value"))).toBeLessThan(1e-9);

  // The explanations follow the method shown, and the compared one.
  await expect(page.getByTestId("morph-why")).toContainText("Intrinsic:");
  await expect(page.getByTestId("morph-compare-why")).toContainText("Vector:");
  await expect(page.getByTestId("morph-gap-explained")).toContainText(
    "Intrinsic method (shown) at t = 0.500",
  );
  await expect(page.getByTestId("morph-gap-explained")).not.toContainText("Vector method at t");
  await expect(page.getByTestId("morph-main-title")).toHaveText(
    "Intrinsic (closed by least squares) · at t = 0.500",
  );

  await page.getByTestId("morph-method").selectOption("linear");
  await expect(page.getByTestId("morph-quality-method")).toHaveText("Linear");
  await expect(page.getByTestId("morph-why")).toContainText("Linear:");
  await expect(page.getByTestId("morph-gap-explained")).toContainText("Linear method (shown) at t = 0.500");
  await expect(page.getByTestId("morph-main-title")).toContainText("Linear");
  const linear = coreQuality("linear", 0.5);
  await expect(page.getByTestId("morph-area")).toHaveAttribute("data-value", /./);
  const linearArea = Number(await page.getByTestId("morph-area").getAttribute("data-value"));
  expect(Math.abs(linearArea - Math.abs(linear.area))).toBeLessThanOrEqual(1e-9);

  await page.getByTestId("morph-method").selectOption("vector");
  await expect(page.getByTestId("morph-gap-explained")).toContainText("Vector method at t = 0.500");

  // One method again: one column.
  await page.getByTestId("morph-compare").selectOption("none");
  await expect(page.getByTestId("morph-quality")).toHaveAttribute("data-columns", "1");
  await expect(page.getByTestId("morph-quality-compare-method")).toBeHidden();
  await expect(page.getByTestId("morph-compare-area")).toBeHidden();
  await expect(page.getByTestId("morph-compare-why")).toBeHidden();
});

test("scrubbing turns the in-between view on and says so; once turned off, the onion skin stays", async ({
  studio: page,
}) => {
  await page.getByTestId("lab-morph").click();
  const view = page.getByTestId("morph-view");
  const inbetweens = view.locator('polygon.curve[data-tag^="t = "]');
  await expect(inbetweens).toHaveCount(8);
  await expect(page.getByTestId("morph-at-time")).not.toBeChecked();
  await expect(page.getByTestId("morph-at-time-note")).toContainText("scrubbing the timeline turns this on");

  await setRange(page.getByTestId("scrubber"), [0.25]);
  await expect(page.getByTestId("morph-at-time")).toBeChecked();
  await expect(page.getByTestId("status")).toContainText("Scrubbing: the view shows one in-between");
  await expect(inbetweens).toHaveCount(1);
  await expect(view.locator('polygon.curve[data-tag="t = 0.25"]')).toHaveCount(1);
  await expect(page.getByTestId("morph-main-title")).toContainText("at t = 0.250");

  await page.getByTestId("morph-at-time").uncheck();
  await expect(inbetweens).toHaveCount(8);
  await expect(page.getByTestId("morph-main-title")).toContainText("onion skin");
  await expect(page.getByTestId("morph-at-time-note")).toContainText("Onion skin");

  // Scrubbing again moves the quality figures' time and keeps the onion skin.
  await setRange(page.getByTestId("scrubber"), [0.75]);
  await showExplain(page);
  await expect(page.getByTestId("morph-time")).toHaveAttribute("data-value", "0.75");
  await expect(page.getByTestId("morph-at-time")).not.toBeChecked();
  await expect(inbetweens).toHaveCount(8);
});
