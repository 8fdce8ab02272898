import { readFile } from "node:fs/promises";
import { countPixels, decodeImage } from "./canvasPixels.js";
import { curvePoints, exampleScene, expect, openSceneFile, test } from "./fixtures.js";

/** The shapes of an SVG document as (tag, class, geometry) rows, for comparing pictures. */
// The view's own pointer overlay (the hover dot on P(u)) is not part of the picture.
const shapeRows = (root: Element) =>
  [...root.querySelectorAll("polyline, polygon, circle, text")]
    .filter((node) => !node.classList.contains("hover-point"))
    .map((node) =>
      [
        node.tagName,
        node.getAttribute("class"),
        node.getAttribute("points") ??
          `${node.getAttribute("cx") ?? node.getAttribute("x")},${node.getAttribute("cy") ?? node.getAttribute("y")}`,
        node.getAttribute("stroke") ?? node.getAttribute("fill"),
        node.tagName === "text" ? node.textContent : "",
      ].join("|"),
    );

test("Export SVG downloads the picture on screen", async ({ studio: page }) => {
  const [download] = await Promise.all([
    page.waitForEvent("download"),
    page.getByTestId("export-svg").click(),
  ]);
  expect(download.suggestedFilename()).toBe("cardinal-spline-through-eight-control-points-tau-0-5.svg");
  const svg = await readFile((await download.path())!, "utf8");
  const parsed = await page.evaluate(
    ({ text, rowsSource }) => {
      const rows = new Function(`return ${rowsSource}`)() as (root: Element) => string[];
      const doc = new DOMParser().parseFromString(text, "image/svg+xml");
      const root = doc.documentElement;
      const screen = document.querySelector('[data-testid="path-view"]')!;
      return {
        error: doc.querySelector("parsererror")?.textContent ?? null,
        tag: root.tagName,
        width: root.getAttribute("width"),
        height: root.getAttribute("height"),
        title: doc.querySelector("title")?.textContent,
        curve: doc.querySelector("polyline.curve")?.getAttribute("points") ?? null,
        exported: rows(root),
        onScreen: rows(screen),
      };
    },
    { text: svg, rowsSource: shapeRows.toString() },
  );
  expect(parsed.error).toBeNull();
  expect(parsed.tag).toBe("svg");
  expect([parsed.width, parsed.height]).toEqual(["800", "600"]);
  expect(parsed.title).toBe("Cardinal spline through eight control points (tau = 0.5)");
  expect(parsed.curve).toBe(await page.locator("polyline.curve").getAttribute("points"));
  expect((await curvePoints(page)).length).toBeGreaterThan(100);
  // Same shapes, same order, same geometry and colours as the live view.
  expect(parsed.exported.length).toBe(1 + 1 + 71 + 8 + 8); // polygon, curve, samples, points, labels
  expect(parsed.exported).toEqual(parsed.onScreen);
});

test("Export PNG downloads a PNG of the drawing's size with the picture in it", async ({ studio: page }) => {
  const [download] = await Promise.all([
    page.waitForEvent("download"),
    page.getByTestId("export-png").click(),
  ]);
  expect(download.suggestedFilename()).toMatch(/\.png$/);
  const png = await readFile((await download.path())!);
  expect([...png.subarray(0, 8)]).toEqual([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a]);
  expect(png.subarray(12, 16).toString("ascii")).toBe("IHDR");
  expect([png.readUInt32BE(16), png.readUInt32BE(20)]).toEqual([800, 600]);

  const { rgba } = await decodeImage(page, `data:image/png;base64,${png.toString("base64")}`);
  const pixels = {
    ink: countPixels(rgba, (r, g, b) => r < 240 || g < 240 || b < 240),
    red: countPixels(rgba, (r, g, b) => r > 180 && g < 80 && b < 80), // control points #d62728
    blue: countPixels(rgba, (r, g, b) => b > 120 && r < 60 && g < 110), // curve #1f4e9c
  };
  expect(pixels.ink).toBeGreaterThan(2000);
  expect(pixels.red).toBeGreaterThan(200);
  expect(pixels.blue).toBeGreaterThan(300);
});

test("Save downloads the scene as <title>.json, which opens again", async ({ studio: page }) => {
  await page.getByTestId("title").fill("Lab 2: figure 3 / τ sweep");
  const [download] = await Promise.all([page.waitForEvent("download"), page.getByTestId("save").click()]);
  expect(download.suggestedFilename()).toBe("lab-2-figure-3-τ-sweep.json");
  const scene = JSON.parse(await readFile((await download.path())!, "utf8"));
  // Version 2: the scene format since issue 13 (morph.steps, the course's M).
  expect(scene).toMatchObject({ version: 2, kind: "path", title: "Lab 2: figure 3 / τ sweep" });
  expect(scene.path.points).toHaveLength(8);
  // The examples' relative "$schema" would not resolve beside the saved file: it is left out.
  expect(scene).not.toHaveProperty("$schema");

  // Load another example, then open the saved file: the saved scene comes back.
  await page.getByTestId("examples").selectOption("path-uneven-centripetal");
  await expect(page.locator("circle.control-point")).toHaveCount(7);
  await page.getByTestId("open-file").setInputFiles((await download.path())!);
  await expect(page.locator("circle.control-point")).toHaveCount(8);
  await expect(page.getByTestId("title")).toHaveValue("Lab 2: figure 3 / τ sweep");
});

test("opening an invalid scene shows the error and leaves the scene untouched", async ({ studio: page }) => {
  const before = await page.locator("polyline.curve").getAttribute("points");
  const bad = exampleScene("path-reference");
  (bad.path as { curve: { tension: number } }).curve.tension = 7;
  await openSceneFile(page, "tension-seven.json", bad);
  const status = page.getByTestId("status");
  await expect(status).toHaveAttribute("data-kind", "error");
  await expect(status).toContainText("tension-seven.json");
  await expect(status).toContainText("path.curve.tension");
  await expect(status).toContainText("7");
  expect(await page.locator("polyline.curve").getAttribute("points")).toBe(before);
  await expect(page.getByTestId("tau-number")).toHaveValue("0.5");
  await expect(page.getByTestId("undo")).toBeDisabled();

  await openSceneFile(page, "broken.json", '{"version": 1, "kind": ');
  await expect(status).toContainText("broken.json");
  await expect(status).toContainText("not valid JSON");
  expect(await page.locator("polyline.curve").getAttribute("points")).toBe(before);
});

test("file names and titles are never injected as HTML", async ({ studio: page }) => {
  const evil = "<img src=x onerror=window.__pwned=1>";
  const scene = { ...exampleScene("path-reference"), title: evil };
  await openSceneFile(page, `${evil}.json`, scene);
  await expect(page.getByTestId("title")).toHaveValue(evil);
  await expect(page.getByTestId("status")).toContainText(evil);
  // And a file with that name that fails validation.
  await openSceneFile(page, `${evil}.json`, { ...scene, version: 999 }); // an unknown format version
  await expect(page.getByTestId("status")).toHaveAttribute("data-kind", "error");
  await expect(page.getByTestId("status")).toContainText(evil);
  const [download] = await Promise.all([
    page.waitForEvent("download"),
    page.getByTestId("export-svg").click(),
  ]);
  expect(download.suggestedFilename()).toBe("img-src-x-onerror-window-pwned-1.svg");
  expect(await page.evaluate(() => (window as { __pwned?: unknown }).__pwned)).toBeUndefined();
  await expect(page.locator("img")).toHaveCount(0);
  expect(await page.title()).toContain(evil);
});

test("a scene file dropped on the page opens", async ({ studio: page }) => {
  const text = JSON.stringify(exampleScene("path-uneven-centripetal"));
  const transfer = await page.evaluateHandle((json) => {
    const data = new DataTransfer();
    data.items.add(new File([json], "dropped.json", { type: "application/json" }));
    return data;
  }, text);
  await page.dispatchEvent('[data-testid="path-view"]', "dragover", { dataTransfer: transfer });
  await page.dispatchEvent('[data-testid="path-view"]', "drop", { dataTransfer: transfer });
  await expect(page.locator("circle.control-point")).toHaveCount(7);
  await expect(page.getByTestId("curve-type")).toHaveValue("catmull-rom");
  await expect(page.getByTestId("status")).toContainText("dropped.json");
});
