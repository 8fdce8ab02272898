import { execFileSync } from "node:child_process";
import { mkdirSync, readFileSync, writeFileSync } from "node:fs";
import { tmpdir } from "node:os";
import { join, resolve } from "node:path";
import type { Page } from "@playwright/test";
import { controlPoints, expect, test } from "./fixtures.js";
import { carPose, openMotionLab, scrubTo } from "./motionHelpers.js";

// Issue 15's round trip for the Motion lab: from the default motion scene (the car road), tie
// the car to control point 2 at t = 2 s with the Timing keys panel, save the scene file, and
// check that the built CLI's `animlab sample` puts the car on that control point at t = 2 s to
// 1e-9 of the path's length, and that the studio shows it there too. Each edit is one undo
// step; a reload keeps the keys (autosave).

const root = resolve(import.meta.dirname, "../../..");
const cli = join(root, "packages/cli/dist/bin.js");

type Key = { time: number; point?: number; distance?: number; ease?: string };
type SavedMotion = {
  path: { points: number[][] };
  motion: { fps: number; profile: { type: string; keys?: Key[] } };
};
type Sampled = { length: number; frames: { time: number; s: number; position: number[] }[] };

/** Clicks Save and returns the downloaded file's path and parsed scene. */
async function save(page: Page): Promise<{ path: string; scene: SavedMotion }> {
  const [download] = await Promise.all([page.waitForEvent("download"), page.getByTestId("save").click()]);
  const path = join(tmpdir(), `motion-timing-keys-${process.pid}-${Date.now()}.json`);
  writeFileSync(path, readFileSync((await download.path())!));
  return { path, scene: JSON.parse(readFileSync(path, "utf8")) as SavedMotion };
}

const readoutValue = async (page: Page, id: string) =>
  Number(await page.getByTestId(`motion-${id}`).getAttribute("data-value"));

test("tie the car to control point 2 at t = 2 s: the CLI puts it there at t = 2 s (to 1e-9 of L), as the studio shows", async ({
  studio: page,
}) => {
  test.setTimeout(180_000);
  await page.setViewportSize({ width: 1440, height: 900 });
  await openMotionLab(page);
  await expect(page.getByTestId("timing-keys-hint")).toContainText("No timing keys");
  await expect(page.getByTestId("speed-preset")).toHaveValue("accelerate-cruise-decelerate");

  // Add a key at the current time (2 s): the profile becomes timing keys, seeded with the
  // motion's start (t = 0, point 0) and end (t = 6, the last point), the new key between them.
  await scrubTo(page, 2);
  await expect(page.getByTestId("timing-key-add")).toHaveText("Add key at 2 s");
  await page.getByTestId("timing-key-add").click();
  await expect(page.getByTestId("speed-preset")).toHaveValue("path-keys");
  await expect(page.locator('[data-testid^="timing-key-time-"]')).toHaveCount(3);
  await expect(page.getByTestId("timing-key-0")).toHaveAttribute("data-point", "0");
  await expect(page.getByTestId("timing-key-1")).toHaveAttribute("data-time", "2");
  await expect(page.getByTestId("timing-key-2")).toHaveAttribute("data-point", "9");
  const nearest = Number(await page.getByTestId("timing-key-1").getAttribute("data-point"));

  // Tie key 1 to control point 2 (one undo step), and give it an ease-out (another).
  await page.getByTestId("timing-key-place-1").selectOption("2");
  await expect(page.getByTestId("timing-key-1")).toHaveAttribute("data-point", "2");
  await page.getByTestId("timing-key-ease-1").selectOption("ease-out");
  await page.getByTestId("undo").click();
  await expect(page.getByTestId("timing-key-ease-1")).toHaveValue("ease-in-out");
  await expect(page.getByTestId("timing-key-1")).toHaveAttribute("data-point", "2");
  await page.getByTestId("undo").click();
  await expect(page.getByTestId("timing-key-1")).toHaveAttribute("data-point", String(nearest));
  await page.getByTestId("redo").click();
  await page.getByTestId("redo").click();
  await expect(page.getByTestId("timing-key-1")).toHaveAttribute("data-point", "2");
  await expect(page.getByTestId("timing-key-ease-1")).toHaveValue("ease-out");
  await expect(page.getByTestId("timing-key-1")).toHaveClass(/here/);
  // The keys are marked on the timeline; a mark seeks to its key's time.
  await expect(page.locator(".timeline-mark")).toHaveCount(3);
  await page.getByTestId("timeline-key-mark-2").click();
  await expect(page.getByTestId("time-display")).toHaveAttribute("data-value", "6");
  await page.getByTestId("timeline-key-mark-1").click();
  await expect(page.getByTestId("time-display")).toHaveAttribute("data-value", "2");

  // The studio shows the car on control point 2 at t = 2 s (within a pixel of the drawing).
  const points = await controlPoints(page);
  const car = (await carPose(page)).centre;
  expect(Math.hypot(car[0] - points[2]![0], car[1] - points[2]![1])).toBeLessThan(1);
  const studioS = await readoutValue(page, "s");

  // Save, validate and sample with the built CLI.
  const { path, scene } = await save(page);
  expect(scene.motion.profile).toEqual({
    type: "path-keys",
    keys: [
      { time: 0, point: 0, ease: "ease-in-out" },
      { time: 2, point: 2, ease: "ease-out" },
      { time: 6, point: 9, ease: "ease-in-out" },
    ],
  });
  expect(execFileSync("node", [cli, "validate", path], { encoding: "utf8" })).toMatch(/^ok /);
  const sampled = JSON.parse(
    execFileSync("node", [cli, "sample", path], { encoding: "utf8", maxBuffer: 1 << 28 }),
  ) as Sampled;
  const frame = sampled.frames.find((f) => f.time === 2);
  expect(frame, "a frame at t = 2 s (frame 60 at 30 fps)").toBeDefined();
  const point2 = scene.path.points[2]!;
  const L = sampled.length;
  expect(Math.hypot(frame!.position[0]! - point2[0]!, frame!.position[1]! - point2[1]!)).toBeLessThan(
    1e-9 * L,
  );
  // The studio's distance at 2 s is the CLI's (both are core's).
  expect(Math.abs(frame!.s - studioS)).toBeLessThan(1e-9 * L);
  // And the ends: the car leaves point 0 at t = 0 and stops on the last point at t = 6.
  const last = scene.path.points[9]!;
  const end = sampled.frames.at(-1)!;
  expect(end.time).toBe(6);
  expect(Math.hypot(end.position[0]! - last[0]!, end.position[1]! - last[1]!)).toBeLessThan(1e-9 * L);

  // A reload keeps the keys (autosaved).
  await page.reload();
  await openMotionLab(page);
  await expect(page.getByTestId("timing-key-1")).toHaveAttribute("data-point", "2");
  await expect(page.getByTestId("timing-key-ease-1")).toHaveValue("ease-out");
});

test("timing keys: edit a key's time and distance, refusals name the problem, delete is one undo step", async ({
  studio: page,
}) => {
  await page.setViewportSize({ width: 1440, height: 900 });
  await openMotionLab(page);
  await scrubTo(page, 3);
  await page.getByTestId("timing-key-add").click();
  await expect(page.locator('[data-testid^="timing-key-time-"]')).toHaveCount(3);

  // A time past the next key is refused by core, with the key's field named.
  await page.getByTestId("timing-key-time-1").fill("7");
  await expect(page.getByTestId("timing-keys-error")).toBeVisible();
  await expect(page.getByTestId("timing-keys-error")).toContainText("motion.profile.keys[1].time");
  await page.getByTestId("timing-key-time-1").fill("2.5");
  await page.getByTestId("timing-key-time-1").press("Enter");
  await expect(page.getByTestId("timing-keys-error")).toBeHidden();
  await expect(page.getByTestId("timing-key-1")).toHaveAttribute("data-time", "2.5");

  // Place key 1 at a distance: half the path, reached at 2.5 s.
  await page.getByTestId("timing-key-place-1").selectOption("distance");
  await expect(page.getByTestId("timing-key-distance-1")).toBeVisible();
  // Focus first: the field shows its full value once focused (ui/fields.ts NumberField).
  await page.getByTestId("timing-key-distance-1").click();
  await page.getByTestId("timing-key-distance-1").fill("0.5");
  await page.getByTestId("timing-key-distance-1").press("Enter");
  await scrubTo(page, 2.5);
  const L = await readoutValue(page, "length");
  expect(Math.abs((await readoutValue(page, "s")) - 0.5 * L)).toBeLessThan(1e-9 * L);

  await page.getByTestId("timing-key-delete-1").click();
  await expect(page.locator('[data-testid^="timing-key-time-"]')).toHaveCount(2);
  await page.getByTestId("undo").click();
  await expect(page.locator('[data-testid^="timing-key-time-"]')).toHaveCount(3);
  await expect(page.getByTestId("timing-key-distance-1")).toHaveValue("0.5");
});

test("timing keys screens at 390x844, 1024x768 and 1440x900", async ({ studio: page }) => {
  const out = join(tmpdir(), "motion-timing-keys-screens");
  mkdirSync(out, { recursive: true });
  await openMotionLab(page);
  await scrubTo(page, 2);
  await page.getByTestId("timing-key-add").click();
  await expect(page.locator('[data-testid^="timing-key-time-"]')).toHaveCount(3);
  await page.getByTestId("follower-add").click();
  await expect(page.getByTestId("follower-0")).toBeVisible();
  for (const [width, height] of [
    [390, 844],
    [1024, 768],
    [1440, 900],
  ] as const) {
    await page.setViewportSize({ width, height });
    const panel = page.getByTestId("motion-timing-keys-group");
    if (!(await panel.isVisible())) {
      const toggle = page.getByTestId("panels-toggle");
      if (await toggle.isVisible()) await toggle.click();
    }
    await panel.scrollIntoViewIfNeeded();
    await expect(panel).toBeVisible();
    const box = (await panel.boundingBox())!;
    // The panel's cards fit its column (nothing cut off at the right).
    const list = await page.getByTestId("timing-key-list").boundingBox();
    expect(list!.x + list!.width).toBeLessThanOrEqual(box.x + box.width + 1);
    await page.screenshot({ path: join(out, `timing-keys-${width}x${height}.png`) });
    const objects = page.getByTestId("followers-panel");
    await objects.scrollIntoViewIfNeeded();
    const objectsBox = (await objects.boundingBox())!;
    const followers = (await page.getByTestId("follower-list").boundingBox())!;
    expect(followers.x + followers.width).toBeLessThanOrEqual(objectsBox.x + objectsBox.width + 1);
    await page.screenshot({ path: join(out, `objects-${width}x${height}.png`) });
    // The key marks sit under the scrubber, inside the timeline.
    const timeline = page.getByTestId("timeline");
    await timeline.scrollIntoViewIfNeeded();
    const bar = (await timeline.boundingBox())!;
    for (const mark of await page.locator(".timeline-mark").all()) {
      const m = (await mark.boundingBox())!;
      expect(m.y + m.height).toBeLessThanOrEqual(bar.y + bar.height + 1);
      expect(m.x).toBeGreaterThanOrEqual(bar.x);
    }
    await timeline.screenshot({ path: join(out, `timeline-${width}x${height}.png`) });
  }
});

test("several objects: a follower 0.6 s behind, and the user's own SVG shape as the object; the file validates", async ({
  studio: page,
}) => {
  await page.setViewportSize({ width: 1440, height: 900 });
  await openMotionLab(page);
  await scrubTo(page, 3);
  // The car: body and windscreen.
  await expect(page.locator("polygon.object")).toHaveCount(2);
  await page.getByTestId("follower-add").click();
  await expect(page.getByTestId("follower-0")).toHaveAttribute("data-offset", "0.6");
  await expect(page.locator("polygon.object")).toHaveCount(4);
  // The follower is where the car was 0.6 s before.
  const follower = await page.locator("polygon.object").nth(2).getAttribute("points");
  await page.getByTestId("undo").click();
  await expect(page.locator("polygon.object")).toHaveCount(2);
  await scrubTo(page, 2.4);
  const earlier = await page.locator("polygon.object").first().getAttribute("points");
  expect(follower).toBe(earlier);
  await page.getByTestId("redo").click();
  await expect(page.locator("polygon.object")).toHaveCount(4);

  // The user's own shape: a triangle from an SVG file (y down in SVG, nose to the right).
  await page.getByTestId("object-svg-input").setInputFiles({
    name: "dart.svg",
    mimeType: "image/svg+xml",
    buffer: Buffer.from(
      '<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 40 20"><polygon points="0,0 40,10 0,20 8,10"/></svg>',
    ),
  });
  await expect(page.getByTestId("object-model")).toHaveValue("custom");
  // The dart (one outline) and the follower's car (two).
  await expect(page.locator("polygon.object")).toHaveCount(3);
  await expect(page.locator("polygon.object").first()).toHaveAttribute("points", /^(\S+\s){3}\S+$/);

  const { path, scene } = await save(page);
  const motion = scene.motion as unknown as {
    object: { outline?: number[][] };
    followers?: { offset: number; model: string }[];
  };
  expect(motion.object.outline).toEqual([
    [0, 0],
    [40, -10],
    [0, -20],
    [8, -10],
  ]);
  expect(motion.followers).toEqual([{ model: "car", size: 0, offset: 0.6 }]);
  expect(execFileSync("node", [cli, "validate", path], { encoding: "utf8" })).toMatch(/^ok /);
});

test("a timing key dragged along t on the s(t) graph is retimed (one undo step for the drag)", async ({
  studio: page,
}) => {
  await page.setViewportSize({ width: 1440, height: 900 });
  await openMotionLab(page);
  await scrubTo(page, 2);
  await page.getByTestId("timing-key-add").click();
  const dot = page.getByTestId("speed-timing-key-1");
  await expect(dot).toBeVisible();
  const box = (await dot.boundingBox())!;
  const graph = (await page.getByTestId("speed-editor").boundingBox())!;
  const x = box.x + box.width / 2;
  const y = box.y + box.height / 2;
  await page.mouse.move(x, y);
  await page.mouse.down();
  // About a quarter of the graph's width to the right, in several moves: t grows by ~1.5 s of 6.
  for (let i = 1; i <= 5; i++) await page.mouse.move(x + (i * graph.width) / 20, y);
  await page.mouse.up();
  const retimed = Number(await page.getByTestId("timing-key-1").getAttribute("data-time"));
  expect(retimed).toBeGreaterThan(2.5);
  expect(retimed).toBeLessThan(4);
  // The place is still the key's control point: only the time changed.
  const point = await page.getByTestId("timing-key-1").getAttribute("data-point");
  await page.getByTestId("undo").click();
  await expect(page.getByTestId("timing-key-1")).toHaveAttribute("data-time", "2");
  await expect(page.getByTestId("timing-key-1")).toHaveAttribute("data-point", point!);
});
