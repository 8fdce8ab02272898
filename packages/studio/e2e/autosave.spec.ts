import type { Page } from "@playwright/test";
import { exampleScene, expect, test } from "./fixtures.js";

// Autosave to IndexedDB (idb-keyval, database "animlab", store "studio") with a localStorage
// mirror: see packages/studio/src/state/indexedDbStorage.ts.

/** One edit per lab, through the lab's own controls, and the control that shows it. */
const EDITS = [
  {
    lab: "path",
    control: "tau-number",
    edit: (page: Page) => page.getByTestId("tau-number").fill("0.85"),
    value: "0.85",
  },
  {
    lab: "motion",
    control: "inversion",
    edit: (page: Page) => page.getByTestId("inversion").selectOption("newton"),
    value: "newton",
  },
  {
    lab: "morph",
    control: "morph-method",
    edit: (page: Page) => page.getByTestId("morph-method").selectOption("intrinsic"),
    value: "intrinsic",
  },
  {
    lab: "ffd",
    control: "ffd-basis",
    edit: (page: Page) => page.getByTestId("ffd-basis").selectOption("bspline"),
    value: "bspline",
  },
] as const;

/** The studio's IndexedDB record under `key` (undefined when absent). */
function readIdb(page: Page, key: string): Promise<unknown> {
  return page.evaluate(
    (k) =>
      new Promise((resolve, reject) => {
        const open = indexedDB.open("animlab");
        open.onerror = () => reject(open.error);
        open.onsuccess = () => {
          const request = open.result.transaction("studio").objectStore("studio").get(k);
          request.onsuccess = () => {
            resolve(request.result);
            open.result.close();
          };
          request.onerror = () => reject(request.error);
        };
      }),
    key,
  );
}

/** Writes a raw record into the studio's IndexedDB store (what a corrupted save looks like). */
function writeIdb(page: Page, key: string, value: unknown): Promise<void> {
  return page.evaluate(
    ([k, v]) =>
      new Promise<void>((resolve, reject) => {
        const open = indexedDB.open("animlab");
        open.onerror = () => reject(open.error);
        open.onsuccess = () => {
          const tx = open.result.transaction("studio", "readwrite");
          tx.objectStore("studio").put(v, k);
          tx.oncomplete = () => {
            open.result.close();
            resolve();
          };
          tx.onerror = () => reject(tx.error);
        };
      }),
    [key, value] as const,
  );
}

test("an edit in every lab is back after a reload made right after it", async ({ studio: page }) => {
  for (const { lab, control, edit, value } of EDITS) {
    await page.getByTestId(`lab-${lab}`).click();
    await expect(page.getByTestId(control)).not.toHaveValue(value);
    await edit(page);
    await expect(page.getByTestId(control)).toHaveValue(value);
    await page.reload(); // well within a second of the edit: the 250 ms autosave has not run
    await page.getByTestId(`lab-${lab}`).click();
    await expect(page.getByTestId(control)).toHaveValue(value);
  }
  // Every lab kept its own edit.
  for (const { lab, control, value } of EDITS) {
    await page.getByTestId(`lab-${lab}`).click();
    await expect(page.getByTestId(control)).toHaveValue(value);
  }
});

test("a second after an edit it is in IndexedDB: a close without unload handlers, then lost localStorage, loses nothing", async ({
  studio: page,
  context,
}) => {
  await page.getByTestId("lab-motion").click();
  await page.getByTestId("inversion").selectOption("bisection");
  await page.getByTestId("lab-path").click();
  await page.getByTestId("tau-number").fill("0.15");
  await page.waitForTimeout(1000);
  const saved = (await readIdb(page, "animlab.scene.v1")) as string;
  expect(JSON.parse(saved).path.curve.tension).toBe(0.15);

  // As in a crash, nothing runs at the end: the page's pagehide, beforeunload and
  // visibilitychange handlers are cut off (capturing listeners that run first and stop the event).
  await page.evaluate(() => {
    const stop = (event: Event) => event.stopImmediatePropagation();
    for (const type of ["pagehide", "beforeunload"]) window.addEventListener(type, stop, true);
    document.addEventListener("visibilitychange", stop, true);
  });
  await page.close();
  const next = await context.newPage();
  await next.goto("./");
  await next.evaluate(() => localStorage.clear()); // only IndexedDB is left
  await next.reload();
  await expect(next.getByTestId("tau-number")).toHaveValue("0.15");
  await next.getByTestId("lab-motion").click();
  await expect(next.getByTestId("inversion")).toHaveValue("bisection");
  expect(JSON.parse((await readIdb(next, "animlab.scene.v1.motion")) as string).motion.inversion).toBe(
    "bisection",
  );
});

test("an autosave an earlier studio kept in localStorage is migrated to IndexedDB", async ({ browser }) => {
  const context = await browser.newContext();
  const legacy = { ...exampleScene("path-reference"), title: "Kept in localStorage by an older studio" };
  await context.addInitScript((text) => {
    if (sessionStorage.getItem("seeded") === null) {
      localStorage.setItem("animlab.scene.v1", text);
      sessionStorage.setItem("seeded", "1");
    }
  }, JSON.stringify(legacy));
  const page = await context.newPage();
  await page.goto("./");
  await expect(page).toHaveTitle(/^Kept in localStorage by an older studio · Path lab/);
  expect(JSON.parse((await readIdb(page, "animlab.scene.v1")) as string).title).toBe(legacy.title);
  expect(await readIdb(page, "animlab.migrated-from-localStorage.v1")).toEqual(expect.any(String));
  await page.evaluate(() => localStorage.clear());
  await page.reload();
  await expect(page).toHaveTitle(/^Kept in localStorage by an older studio · Path lab/);
  await context.close();
});

test("a corrupted stored scene gives a clear message and the default scene, never a blank studio", async ({
  studio: page,
}) => {
  // A path scene that is not JSON, and a morph scene that is JSON but not a valid scene.
  await writeIdb(page, "animlab.scene.v1", '{"version": 1, "kind": "path", "path": {"poi');
  await writeIdb(
    page,
    "animlab.scene.v1.morph",
    JSON.stringify({ version: 1, kind: "morph", keyframes: [] }),
  );
  await page.evaluate(() => {
    localStorage.removeItem("animlab.scene.v1");
    localStorage.removeItem("animlab.scene.v1.morph");
  });
  await page.reload();
  const status = page.getByTestId("status");
  await expect(status).toHaveAttribute("data-kind", "warning");
  await expect(status).toContainText("could not be restored");
  await expect(status).toContainText(/keyframes/);
  // The Path lab shows its default example (8 control points), drawn.
  await expect(page.locator("circle.control-point")).toHaveCount(8);
  await expect(page.locator("polyline.curve")).toHaveCount(1);
  await page.getByTestId("lab-morph").click();
  await expect(page.getByTestId("morph-method")).toBeVisible();
  await expect(page).toHaveTitle(/Morph lab/);
  // A value that is not even text is refused the same way.
  await writeIdb(page, "animlab.scene.v1", JSON.stringify(exampleScene("path-reference")));
  await writeIdb(page, "animlab.scene.v1.morph", JSON.stringify(exampleScene("morph-rectangles")));
  await writeIdb(page, "animlab.scene.v1.motion", { not: "a string" });
  await page.evaluate(() => localStorage.removeItem("animlab.scene.v1.motion"));
  await page.reload();
  await expect(page.getByTestId("status")).toContainText(/Motion lab.*could not be restored.*not valid JSON/);
});
