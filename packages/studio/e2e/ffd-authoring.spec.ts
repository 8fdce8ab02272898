import { execFileSync } from "node:child_process";
import { readFileSync, writeFileSync } from "node:fs";
import { tmpdir } from "node:os";
import { join, resolve } from "node:path";
import type { Page } from "@playwright/test";
import { controlPoint, controlPoints } from "./ffdHelpers.js";
import { expect, test } from "./fixtures.js";

// The FFD lab's authoring controls end to end: from the default scene made blank (Reset
// lattice), two lattice keys, an ease and a keyed twist made with the Keyframes and Deformers
// panels only; the saved file is validated and sampled by the CLI, whose vertices must equal
// the studio's at three times; a key retimed by dragging its timeline mark; undo and redo of
// each gesture; a reload keeps it all.

const root = resolve(import.meta.dirname, "../../..");
const cli = join(root, "packages/cli/dist/bin.js");

interface Shown {
  time: number;
  shown: number[];
  exact: number[];
}

type SavedFfd = {
  animation: {
    keyframes: { time: number; ease?: string; moves: unknown[] }[];
    deformers: { type: string; keys?: { time: number; amount: number; ease?: string }[] }[];
  };
};

/** Seeks the FFD lab to `time` with the slider and waits for the view to show it. */
async function seek(page: Page, time: number): Promise<void> {
  await page.getByTestId("ffd-time").fill(String(time));
  await expect(page.getByTestId("ffd-time-readout")).toContainText(`t = ${time.toFixed(2)} s`);
}

/** The studio's vertices at its shown time (the canvas's ffdTestHooks), once no deform step is out. */
async function shownPositions(page: Page, time: number): Promise<Shown> {
  const canvas = page.getByTestId("ffd-canvas");
  await expect
    .poll(async () =>
      canvas.evaluate((node, t) => {
        const hooks = (node as unknown as { ffdTestHooks: { pending(): boolean; shownPositions(): Shown } })
          .ffdTestHooks;
        return !hooks.pending() && hooks.shownPositions().time === t;
      }, time),
    )
    .toBe(true);
  return canvas.evaluate((node) =>
    (node as unknown as { ffdTestHooks: { shownPositions(): Shown } }).ffdTestHooks.shownPositions(),
  );
}

/** Clicks Save and returns the downloaded file's path and parsed scene. */
async function save(page: Page): Promise<{ path: string; scene: SavedFfd }> {
  const [download] = await Promise.all([page.waitForEvent("download"), page.getByTestId("save").click()]);
  const path = join(tmpdir(), `ffd-authoring-${process.pid}-${Date.now()}.json`);
  writeFileSync(path, readFileSync((await download.path())!));
  return { path, scene: JSON.parse(readFileSync(path, "utf8")) as SavedFfd };
}

/** The exact time a timeline mark shows (its data-time). */
async function markTime(page: Page, testId: string): Promise<number> {
  return Number(await page.getByTestId(testId).getAttribute("data-time"));
}

test("two keys, an ease and a keyed twist from the panels round-trip through animlab sample", async ({
  studio: page,
}) => {
  test.setTimeout(240_000);
  await page.getByTestId("lab-ffd").click();
  await expect.poll(async () => (await controlPoints(page)).length).toBe(45);
  // The default scene made blank: no keyframes, no deformers.
  await page.getByTestId("ffd-reset").click();
  await expect(page.getByTestId("ffd-deformer-0")).toHaveCount(0);
  await expect(page.locator(".ffd-key-mark")).toHaveCount(0);

  // Key 1 at t = 0 (the rest lattice), eased in and out.
  await page.getByTestId("ffd-key-add").click();
  await expect(page.getByTestId("ffd-key-0")).toBeVisible();
  await page.getByTestId("ffd-key-ease-0").selectOption("ease-in-out");
  // Key 2 at t = 2, then a control point dragged there (stored in key 2).
  await seek(page, 2);
  await page.getByTestId("ffd-key-add").click();
  await expect(page.getByTestId("ffd-key-1")).toBeVisible();
  await expect(page.getByTestId("ffd-key-mark-1")).toHaveAttribute("data-time", "2");
  const [x, y] = await controlPoint(page, 28);
  await page.mouse.click(x, y);
  await expect(page.getByTestId("ffd-selection")).toContainText("Selected: P");
  await page.waitForTimeout(100);
  await page.mouse.move(x, y);
  await page.mouse.down();
  await page.mouse.move(x + 60, y, { steps: 6 });
  await page.mouse.up();
  await expect.poll(async () => (await save(page)).scene.animation.keyframes[1]!.moves.length).toBe(1);

  // A twist, keyed at t = 2 with 1.2 rad.
  await page.getByTestId("ffd-deformer-add-twist").click();
  await expect(page.getByTestId("ffd-deformer-0")).toBeVisible();
  await page.getByTestId("ffd-deformer-key-add-0").click();
  await expect(page.getByTestId("ffd-deformer-key-amount-0-1")).toBeVisible();
  // Focused first: the number box shows its full value on focus (ui/fields.ts NumberField).
  await page.getByTestId("ffd-deformer-key-amount-0-1").focus();
  await page.getByTestId("ffd-deformer-key-amount-0-1").fill("1.2");
  await page.getByTestId("ffd-deformer-key-amount-0-1").press("Enter");
  await page.getByTestId("ffd-deformer-key-ease-0-1").selectOption("ease-out");

  const { path, scene } = await save(page);
  expect(scene.animation.keyframes.map((k) => k.time)).toEqual([0, 2]);
  expect(scene.animation.keyframes[0]!.ease).toBe("ease-in-out");
  expect(scene.animation.deformers[0]!.keys).toEqual([
    { time: 0, amount: 0 },
    { time: 2, amount: 1.2, ease: "ease-out" },
    { time: 4, amount: 1.570796 },
  ]);
  expect(execFileSync("node", [cli, "validate", path], { encoding: "utf8" })).toMatch(/^ok /);
  const sampled = JSON.parse(
    execFileSync("node", [cli, "sample", path], { encoding: "utf8", maxBuffer: 1 << 30 }),
  ) as { frames: { time: number; positions: number[] }[] };
  for (const time of [1, 2.5, 3.5]) {
    await seek(page, time);
    const studio = await shownPositions(page, time);
    const frame = sampled.frames.find((f) => Math.abs(f.time - time) < 1e-9)!;
    expect(frame.positions.length).toBe(studio.exact.length);
    let exactError = 0;
    let shownError = 0;
    for (let i = 0; i < frame.positions.length; i++) {
      exactError = Math.max(exactError, Math.abs(frame.positions[i]! - studio.exact[i]!));
      shownError = Math.max(shownError, Math.abs(Math.fround(frame.positions[i]!) - studio.shown[i]!));
    }
    console.log(
      `t = ${time}: ${studio.exact.length / 3} vertices, |CLI - studio (double)| ≤ ${exactError}, |CLI (float32) - shown| ≤ ${shownError}`,
    );
    expect(exactError).toBeLessThanOrEqual(1e-9);
    // The view shows float32 vertices: the CLI's, rounded to float32, to a few float32 steps.
    expect(shownError).toBeLessThanOrEqual(1e-6);
  }

  // Retime key 2 by dragging its mark to t ≈ 3: one undo step for the whole drag.
  const marks = (await page.getByTestId("ffd-key-marks").boundingBox())!;
  const mark = (await page.getByTestId("ffd-key-mark-1").boundingBox())!;
  const targetX = marks.x + 8 + (marks.width - 16) * 0.75;
  await page.mouse.move(mark.x + mark.width / 2, mark.y + mark.height / 2);
  await page.mouse.down();
  await page.mouse.move(targetX, mark.y + mark.height / 2, { steps: 8 });
  await page.mouse.up();
  const retimed = await markTime(page, "ffd-key-mark-1");
  expect(Math.abs(retimed - 3)).toBeLessThan(0.05);
  await page.getByTestId("undo").click();
  await expect.poll(() => markTime(page, "ffd-key-mark-1")).toBe(2);
  await page.getByTestId("redo").click();
  await expect.poll(() => markTime(page, "ffd-key-mark-1")).toBe(retimed);

  // Undo and redo the twist's amount entry and its ease (one step each).
  await page.getByTestId("undo").click(); // the retime again
  await page.getByTestId("undo").click(); // the ease
  await expect(page.getByTestId("ffd-deformer-key-ease-0-1")).toHaveValue("smooth");
  await page.getByTestId("undo").click(); // the typed amount
  await expect
    .poll(async () => (await save(page)).scene.animation.deformers[0]!.keys![1]!.amount)
    .not.toBe(1.2);
  await page.getByTestId("redo").click();
  await page.getByTestId("redo").click();
  await page.getByTestId("redo").click();
  await expect(page.getByTestId("ffd-deformer-key-ease-0-1")).toHaveValue("ease-out");
  await expect.poll(() => markTime(page, "ffd-key-mark-1")).toBe(retimed);
  const before = (await save(page)).scene;
  expect(before.animation.deformers[0]!.keys![1]!.amount).toBe(1.2);

  // A reload keeps it (autosaved).
  await page.reload();
  await expect(page.getByTestId("ffd-key-mark-1")).toHaveAttribute("data-time", String(retimed));
  await expect(page.getByTestId("ffd-deformer-key-mark-0-2")).toHaveAttribute("data-time", "4");
  expect((await save(page)).scene).toEqual(before);
});
