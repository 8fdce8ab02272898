import { execFileSync } from "node:child_process";
import { mkdirSync, readFileSync, writeFileSync } from "node:fs";
import { tmpdir } from "node:os";
import { join, resolve } from "node:path";
import { type DistanceTimeKey, keySpeed } from "@animlab/core";
import type { Locator, Page } from "@playwright/test";
import { expect, test } from "./fixtures.js";
import { dragOnPage, openMotionLab, scrubTo } from "./motionHelpers.js";

// Issue 15, "the speed graph v(t) editable by dragging, with a monotone (Fritsch–Carlson)
// option": on the bundled velocity-curve example, drag a key of the v(t) plot up; the saved
// file's keys keep their times and both ends, give core's speed at that key what the studio
// shows, never run backwards, and the built CLI's `animlab sample` of the file has the object
// where the studio has it at two times (to 1e-9 of the path's length).

const root = resolve(import.meta.dirname, "../../..");
const cli = join(root, "packages/cli/dist/bin.js");

type SavedMotion = {
  motion: {
    duration: number;
    profile: { type: string; keys: DistanceTimeKey[]; interpolation?: string; tension: number };
  };
};
type Sampled = { length: number; frames: { time: number; s: number; position: number[] }[] };

const EXAMPLE_TIMES = [0, 0.25, 0.45, 0.6, 1];

async function save(page: Page): Promise<{ path: string; scene: SavedMotion }> {
  const [download] = await Promise.all([page.waitForEvent("download"), page.getByTestId("save").click()]);
  const path = join(tmpdir(), `motion-velocity-keys-${process.pid}-${Date.now()}.json`);
  writeFileSync(path, readFileSync((await download.path())!));
  return { path, scene: JSON.parse(readFileSync(path, "utf8")) as SavedMotion };
}

const speedOf = async (key: Locator) => Number(await key.getAttribute("data-speed"));
const readout = async (page: Page, id: string) =>
  Number(await page.getByTestId(`motion-${id}`).getAttribute("data-value"));

async function centre(locator: Locator): Promise<[number, number]> {
  await locator.scrollIntoViewIfNeeded();
  const box = (await locator.boundingBox())!;
  return [box.x + box.width / 2, box.y + box.height / 2];
}

test("drag a key of v(t) up: one undo step, the saved keys keep times and ends, the CLI agrees to 1e-9 of L", async ({
  studio: page,
}) => {
  test.setTimeout(120_000);
  await page.setViewportSize({ width: 1440, height: 900 });
  await openMotionLab(page);
  await page.getByTestId("examples").selectOption("motion-velocity-curve");
  await expect(page.getByTestId("velocity-keys").locator(".velocity-key")).toHaveCount(5);
  await page.getByTestId("velocity-interpolation").selectOption("monotone");
  await expect(page.getByTestId("velocity-keys-hint")).toBeVisible();

  const key = page.getByTestId("velocity-key-2");
  const before = await speedOf(key);
  expect(before).toBeGreaterThan(0);
  // The key sits on the drawn v(t) curve: at its time, the plot's curve is at its height.
  const from = await centre(key);
  await dragOnPage(page, from, [from[0], from[1] - 12], 6);
  await expect.poll(() => speedOf(key)).toBeGreaterThan(before + 1);
  const after = await speedOf(key);
  // The key's time did not move; the drag was one undo step.
  await expect(key).toHaveAttribute("data-time", String(0.45 * 6));
  await expect(page.getByTestId("speed-warning")).toBeHidden();
  await page.getByTestId("undo").click();
  await expect.poll(() => speedOf(key)).toBeCloseTo(before, 9);
  await expect(page.getByTestId("velocity-interpolation")).toHaveValue("monotone");
  await page.getByTestId("redo").click();
  await expect.poll(() => speedOf(key)).toBeCloseTo(after, 9);

  // The studio's distance at two times.
  const studio: [number, number][] = [];
  for (const time of [1.5, 4]) {
    await scrubTo(page, time);
    studio.push([time, await readout(page, "s")]);
  }

  const { path, scene } = await save(page);
  const { profile, duration } = scene.motion;
  expect(profile.type).toBe("velocity-curve");
  expect(profile.interpolation).toBe("monotone");
  expect(profile.keys.map((k) => k.t)).toEqual(EXAMPLE_TIMES);
  expect(profile.keys[0]).toEqual({ t: 0, s: 0 });
  expect(profile.keys[4]).toEqual({ t: 1, s: 1 });
  for (let i = 1; i < profile.keys.length; i++)
    expect(profile.keys[i]!.s).toBeGreaterThanOrEqual(profile.keys[i - 1]!.s);
  // Core's speed at key 2 of the saved keys, in real units (v = (ds/dt) L / T: the example runs
  // the whole path), is the dragged value the studio shows (rounded to 0.01 units/s).
  const L = await readout(page, "length");
  const v = (keySpeed(profile.keys, 2, "monotone") * L) / duration;
  expect(Math.abs(v - after)).toBeLessThan(1e-9 * L);
  // What the drag asked for was a speed of 0.01 units/s steps; core gives it to rounding.
  expect(Math.abs(after * 100 - Math.round(after * 100))).toBeLessThan(1e-9);

  expect(execFileSync("node", [cli, "validate", path], { encoding: "utf8" })).toMatch(/^ok /);
  const sampled = JSON.parse(
    execFileSync("node", [cli, "sample", path], { encoding: "utf8", maxBuffer: 1 << 28 }),
  ) as Sampled;
  expect(Math.abs(sampled.length - L)).toBeLessThan(1e-9 * L);
  for (const [time, s] of studio) {
    const frame = sampled.frames.find((f) => Math.abs(f.time - time) < 1e-12);
    expect(frame, `a frame at t = ${time} s`).toBeDefined();
    expect(Math.abs(frame!.s - s)).toBeLessThan(1e-9 * L);
  }
});

test("v(t) keys: arrow keys nudge a key; a double click adds one; two keys refuse with a message", async ({
  studio: page,
}) => {
  await page.setViewportSize({ width: 1440, height: 900 });
  await openMotionLab(page);
  await page.getByTestId("examples").selectOption("motion-velocity-curve");
  const keys = page.getByTestId("velocity-keys").locator(".velocity-key");
  await expect(keys).toHaveCount(5);
  const key = page.getByTestId("velocity-key-1");
  const before = await speedOf(key);
  await key.focus();
  await page.keyboard.press("ArrowUp");
  await expect.poll(() => speedOf(key)).toBeGreaterThan(before);
  await page.keyboard.press("ArrowDown");
  await page.keyboard.press("ArrowDown");
  await expect.poll(() => speedOf(key)).toBeLessThan(before);

  // A double click on the plot between two keys adds a key there, on the curve.
  const plot = page.getByTestId("plot-v");
  const k3 = await centre(page.getByTestId("velocity-key-3"));
  const k4 = await centre(page.getByTestId("velocity-key-4"));
  await page.mouse.dblclick((k3[0] + k4[0]) / 2, (k3[1] + k4[1]) / 2);
  await expect(keys).toHaveCount(6);
  await expect(page.locator(".speed-key")).toHaveCount(6);
  await page.getByTestId("undo").click();
  await expect(keys).toHaveCount(5);

  // Keys 1 … 3 removed leaves two: no other interval can take up a change, and core says so.
  for (const index of [3, 2, 1]) {
    await page.getByTestId(`speed-key-${index}`).click();
    await page.getByTestId("delete-speed-key").click();
  }
  await expect(keys).toHaveCount(2);
  await page.getByTestId("velocity-key-0").focus();
  await page.keyboard.press("ArrowUp");
  await expect(page.getByTestId("speed-error")).toContainText("add a key");
  await expect(plot).toBeVisible();
});

test("v(t) keys screens at 390x844, 1024x768 and 1440x900", async ({ studio: page }) => {
  const out = join(tmpdir(), "motion-velocity-keys-screens");
  mkdirSync(out, { recursive: true });
  await openMotionLab(page);
  await page.getByTestId("examples").selectOption("motion-velocity-curve");
  await page.getByTestId("velocity-interpolation").selectOption("monotone");
  for (const [width, height] of [
    [390, 844],
    [1024, 768],
    [1440, 900],
  ] as const) {
    await page.setViewportSize({ width, height });
    const plot = page.getByTestId("plot-v");
    await plot.scrollIntoViewIfNeeded();
    await expect(page.getByTestId("velocity-keys").locator(".velocity-key")).toHaveCount(5);
    // Every key inside the plot's box.
    const box = (await plot.boundingBox())!;
    for (const handle of await page.locator(".velocity-key").all()) {
      const h = (await handle.boundingBox())!;
      expect(h.x).toBeGreaterThanOrEqual(box.x - 1);
      expect(h.x + h.width).toBeLessThanOrEqual(box.x + box.width + 1);
    }
    await page.screenshot({ path: join(out, `velocity-keys-${width}x${height}.png`) });
  }
});
