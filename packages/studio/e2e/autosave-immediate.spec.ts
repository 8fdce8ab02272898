import type { Page } from "@playwright/test";
import { expect, test } from "./fixtures.js";

// Issue 18, point 3: a tab killed in the middle of an autosave loses at most the edit being
// saved. A complete edit (a click, a key, the end of a drag) is written at once; only the moves
// inside a gesture wait for the 250 ms timer. Shown with the page's timers stopped
// (Playwright's clock, paused): what is stored then cannot have come from the timer.

/** The autosaved Path scene's points (the localStorage mirror, written with IndexedDB's save). */
function storedPoints(page: Page): Promise<number[][] | null> {
  return page.evaluate(() => {
    const text = localStorage.getItem("animlab.scene.v1");
    return text === null ? null : (JSON.parse(text) as { path: { points: number[][] } }).path.points;
  });
}

/** The same from IndexedDB (the copy a reopened studio prefers). */
function idbPoints(page: Page): Promise<number[][] | null> {
  return page.evaluate(
    () =>
      new Promise<number[][] | null>((resolve, reject) => {
        const open = indexedDB.open("animlab");
        open.onerror = () => reject(open.error);
        open.onsuccess = () => {
          const request = open.result.transaction("studio").objectStore("studio").get("animlab.scene.v1");
          request.onsuccess = () => {
            open.result.close();
            const text = request.result as string | undefined;
            resolve(
              text === undefined ? null : (JSON.parse(text) as { path: { points: number[][] } }).path.points,
            );
          };
          request.onerror = () => reject(request.error);
        };
      }),
  );
}

test("a complete edit is saved at once, a drag when it ends: no timer needed", async ({ studio: page }) => {
  await page.clock.install();
  const circles = page.locator("circle.control-point");
  const before = await circles.count();
  // Stop the page's timers: from here the 250 ms autosave timer cannot fire.
  await page.clock.pauseAt(Date.now() + 1000);

  // One complete edit: select a point, Delete.
  await circles.nth(3).click();
  await page.evaluate(() => (document.activeElement as HTMLElement | null)?.blur());
  await page.keyboard.press("Delete");
  // (The drawing waits for the next animation frame, which the paused clock holds: the stored
  // scene is what is checked.)
  expect((await storedPoints(page))?.length).toBe(before - 1);
  await expect.poll(async () => (await idbPoints(page))?.length).toBe(before - 1);

  // A drag: its moves are inside the gesture (not written yet), its end is a complete edit.
  const stored = await storedPoints(page);
  const box = (await circles.nth(2).boundingBox())!;
  const x = box.x + box.width / 2;
  const y = box.y + box.height / 2;
  await page.mouse.move(x, y);
  await page.mouse.down();
  await page.mouse.move(x + 40, y + 30, { steps: 5 });
  expect(await storedPoints(page)).toEqual(stored);
  await page.mouse.up();
  await expect.poll(async () => JSON.stringify(await idbPoints(page))).not.toBe(JSON.stringify(stored));
  const moved = (await idbPoints(page))!;
  expect(moved.length).toBe(before - 1);
  expect(moved[2]).not.toEqual(stored![2]);
  expect(await storedPoints(page)).toEqual(moved);
  await page.clock.resume();
});
