import type { Page } from "@playwright/test";
import { exampleScene, expect, type Point, savedScene, test } from "./fixtures.js";

// Importing a keyframe's outline from an SVG file into the Morph lab (default example: the
// flipped pencil, keyframe 1 edited): a path with a cubic curve under nested transforms, checked
// point by point in the saved scene; hostile files refused with the file's name, nothing run,
// the scene unchanged.

type Scene = {
  keyframes: { shape: { points: Point[]; features?: number[]; name?: string } }[];
  morph: { correspondence: { mode: string } };
};

async function openMorphLab(page: Page): Promise<void> {
  await page.getByTestId("lab-morph").click();
  await expect(page.getByTestId("morph-stage")).toBeVisible();
}

async function importSvg(page: Page, name: string, svg: string): Promise<void> {
  await page.getByTestId("morph-import-svg-input").setInputFiles({
    name,
    mimeType: "image/svg+xml",
    buffer: Buffer.from(svg, "utf8"),
  });
}

// The path, before transforms: M 0 0, a cubic to (50, 0) with controls (0, 50), (50, 50), a line
// to (50, -30), closed. Under scale(2) then the group's translate(10 20): x -> 2x + 10, y -> 2y + 20.
const CURVE_SVG = `<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 200 200">
  <rect width="5" height="5"/>
  <g transform="translate(10 20)"><path id="drop" transform="scale(2)" d="M0 0 C 0 50 50 50 50 0 L 50 -30 Z"/></g>
</svg>`;

test("imports a path with a curve and transforms into the edited keyframe, fitted and mirrored; one undo", async ({
  studio: page,
}) => {
  await openMorphLab(page);
  const pencil = (exampleScene("morph-pencil-flipped") as unknown as Scene).keyframes[0]!.shape.points;
  await importSvg(page, "drop.svg", CURVE_SVG);
  const status = page.getByTestId("status");
  await expect(status).toContainText(
    'Imported <path id="drop"> (the largest of 2 shapes) from drop.svg into keyframe 1',
  );
  await expect(status).toContainText("correspondence switched to automatic");
  const scene = await savedScene<Scene>(page);
  expect(scene.morph.correspondence.mode).toBe("auto");
  const { points, features } = scene.keyframes[0]!.shape;

  // Expected map: SVG (after transforms) has x in [10, 110], y in [-40, 95] (the curve's top,
  // y = 150 t (1 - t) at t = 1/2, is 37.5 -> 95). Fitted into the pencil's box, centred, y mirrored.
  const xs = pencil.map((p) => p[0]);
  const ys = pencil.map((p) => p[1]);
  const box = { minX: Math.min(...xs), maxX: Math.max(...xs), minY: Math.min(...ys), maxY: Math.max(...ys) };
  const s = Math.min((box.maxX - box.minX) / 100, (box.maxY - box.minY) / 135);
  const toLab = ([x, y]: Point): Point => [
    (box.minX + box.maxX) / 2 + s * (x - 60),
    (box.minY + box.maxY) / 2 - s * (y - 27.5),
  ];
  const near = (a: Point, b: Point) => Math.hypot(a[0] - b[0], a[1] - b[1]) < 1e-6 * (1 + s * 100);
  // The three segment ends are the feature points, at their exact places.
  expect(features).toHaveLength(3);
  const corners = features!.map((f) => points[f]!);
  expect(near(corners[0]!, toLab([10, 20]))).toBe(true);
  expect(near(corners[1]!, toLab([110, 20]))).toBe(true);
  expect(near(corners[2]!, toLab([110, -40]))).toBe(true);
  // Between the first two, the flattened curve: SVG x = 10 + 2 (150 t^2 - 100 t^3), y = 20 + 2 (150 t (1 - t)).
  const curve = points.slice(features![0]! + 1, features![1]!);
  expect(curve.length).toBeGreaterThan(4);
  for (const p of curve) {
    // Invert x(t) (increasing on [0, 1]) by bisection, then compare y.
    const svgX = (p[0] - (box.minX + box.maxX) / 2) / s + 60;
    let lo = 0;
    let hi = 1;
    for (let k = 0; k < 60; k++) {
      const t = (lo + hi) / 2;
      if (10 + 2 * (150 * t * t - 100 * t * t * t) < svgX) lo = t;
      else hi = t;
    }
    const t = (lo + hi) / 2;
    expect(near(p, toLab([10 + 2 * (150 * t * t - 100 * t * t * t), 20 + 300 * t * (1 - t)]))).toBe(true);
  }
  // The drawn handles are the new points.
  await expect(page.locator('[data-testid="morph-view"] circle.control-point')).toHaveCount(points.length);

  // One undo step restores the pencil and index correspondence.
  await page.getByTestId("undo").click();
  await expect(page.locator('[data-testid="morph-view"] circle.control-point')).toHaveCount(pencil.length);
  const undone = await savedScene<Scene>(page);
  expect(undone.keyframes[0]!.shape.points).toEqual(pencil);
  expect(undone.morph.correspondence.mode).toBe("index");
});

test("another shape of the file can be chosen instead, fitted into the same box; one more undo step", async ({
  studio: page,
}) => {
  await openMorphLab(page);
  const pencil = (exampleScene("morph-pencil-flipped") as unknown as Scene).keyframes[0]!.shape.points;
  await importSvg(page, "drop.svg", CURVE_SVG);
  const choice = page.getByTestId("morph-import-choice");
  await expect(choice).toBeVisible();
  await expect(choice.locator("option")).toHaveText([
    /^<rect> #1 \(4 points\)$/,
    /^<path id="drop"> \(\d+ points\)$/,
  ]);
  await expect(choice).toHaveValue("1");
  await choice.selectOption("0");
  await expect(page.getByTestId("status")).toContainText(
    "Imported <rect> #1 (shape 1 of 2) from drop.svg into keyframe 1: 4 points",
  );
  // The 5 x 5 square fitted into the pencil's box: side = the box's smaller side, centred, y mirrored.
  const xs = pencil.map((p) => p[0]);
  const ys = pencil.map((p) => p[1]);
  const [cx, cy] = [(Math.min(...xs) + Math.max(...xs)) / 2, (Math.min(...ys) + Math.max(...ys)) / 2];
  const side = Math.min(Math.max(...xs) - Math.min(...xs), Math.max(...ys) - Math.min(...ys));
  const scene = await savedScene<Scene>(page);
  const expected: Point[] = [
    [cx - side / 2, cy + side / 2],
    [cx + side / 2, cy + side / 2],
    [cx + side / 2, cy - side / 2],
    [cx - side / 2, cy - side / 2],
  ];
  const points = scene.keyframes[0]!.shape.points;
  expect(points).toHaveLength(4);
  points.forEach((p, i) => {
    expect(p[0]).toBeCloseTo(expected[i]![0], 9);
    expect(p[1]).toBeCloseTo(expected[i]![1], 9);
  });
  // Undo goes back to the path, then to the pencil.
  await page.getByTestId("undo").click();
  await expect(page.locator('[data-testid="morph-view"] circle.control-point')).not.toHaveCount(4);
  expect((await savedScene<Scene>(page)).keyframes[0]!.shape.name).toBe('drop.svg <path id="drop">');
  await page.getByTestId("undo").click();
  expect((await savedScene<Scene>(page)).keyframes[0]!.shape.points).toEqual(pencil);
});

test("an .svg file dropped on the view is imported into the edited keyframe, and autosaved", async ({
  studio: page,
}) => {
  await openMorphLab(page);
  await page.getByTestId("morph-keyframe").selectOption("1");
  const dataTransfer = await page.evaluateHandle(() => {
    const transfer = new DataTransfer();
    const svg = '<svg xmlns="http://www.w3.org/2000/svg"><polygon points="0,0 30,0 30,10 0,10 -5,5"/></svg>';
    transfer.items.add(new File([svg], "five.svg", { type: "image/svg+xml" }));
    return transfer;
  });
  await page.getByTestId("morph-view").dispatchEvent("dragover", { dataTransfer });
  await page.getByTestId("morph-view").dispatchEvent("drop", { dataTransfer });
  await expect(page.getByTestId("status")).toContainText(
    "Imported <polygon> #1 from five.svg into keyframe 2: 5 points",
  );
  await expect(page.locator('[data-testid="morph-view"] circle.control-point')).toHaveCount(5);
  // Autosaved like any edit: a reload brings it back.
  await page.reload();
  await expect(page.getByTestId("morph-stage")).toBeVisible();
  await page.getByTestId("morph-keyframe").selectOption("1");
  await expect(page.locator('[data-testid="morph-view"] circle.control-point')).toHaveCount(5);
});

test("hostile SVG files are refused with the file and the reason; nothing in them runs; the scene is unchanged", async ({
  studio: page,
}) => {
  await openMorphLab(page);
  const before = await savedScene<Scene>(page);
  const status = page.getByTestId("status");
  const refused = async (name: string, svg: string, reason: RegExp) => {
    await importSvg(page, name, svg);
    await expect(status).toHaveAttribute("data-kind", "error");
    await expect(status).toContainText(name);
    await expect(status).toContainText(reason);
  };
  await refused(
    "script.svg",
    `<svg xmlns="http://www.w3.org/2000/svg" onload="window.__ran = 'onload'">
      <script>window.__ran = 'script'</script>
      <image href="missing.png" onerror="window.__ran = 'onerror'"/>
      <path d="M 0 0 L NaN 10 L 5 5 Z"/>
    </svg>`,
    /has an event handler \(onload\); active content is not imported/,
  );
  await refused(
    "script.svg",
    '<svg xmlns="http://www.w3.org/2000/svg"><script>window.__ran = "script"</script><path d="M0 0 L9 0 L9 9 Z"/></svg>',
    /contains a <script> element/,
  );
  await refused(
    "handler.svg",
    '<svg xmlns="http://www.w3.org/2000/svg"><image href="missing.png" onerror="window.__ran = 1"/><path d="M0 0 L9 0 L9 9 Z"/></svg>',
    /<image> has an event handler \(onerror\)/,
  );
  await refused(
    "nan-path.svg",
    '<svg xmlns="http://www.w3.org/2000/svg"><path d="M 0 0 L NaN 10 L 5 5 Z"/></svg>',
    /<path> #1: path data/,
  );
  await refused(
    "deep.svg",
    `<svg xmlns="http://www.w3.org/2000/svg">${"<g>".repeat(10_000)}<path d="M0 0 L1 0 L1 1 Z"/>${"</g>".repeat(10_000)}</svg>`,
    /nested deeper than 64 levels/,
  );
  await refused(
    "nan.svg",
    '<svg xmlns="http://www.w3.org/2000/svg"><polygon points="0,0 NaN,3 4,4"/></svg>',
    /"NaN" is not a finite number/,
  );
  await refused("empty.svg", '<svg xmlns="http://www.w3.org/2000/svg"><path d=""/></svg>', /empty path/);
  await refused("broken.svg", "<svg><path d='M0 0'></svg>", /not well-formed XML/);
  await refused(
    "huge.svg",
    `<svg xmlns="http://www.w3.org/2000/svg"><!--${"x".repeat(2_100_000)}--></svg>`,
    /more than the 2000000 allowed/,
  );
  // Give any handler time to have fired, then check none did.
  await page.waitForTimeout(200);
  expect(await page.evaluate(() => (window as { __ran?: string }).__ran)).toBeUndefined();
  expect(await savedScene<Scene>(page)).toEqual(before);
});
