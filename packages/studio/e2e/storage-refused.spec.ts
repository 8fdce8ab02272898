import { readFileSync } from "node:fs";
import type { BrowserContext, Page } from "@playwright/test";
import { expect, test, toPage } from "./fixtures.js";
import { openStudio, problems, setTau, storedTau, tauOf } from "./persistenceHelpers.js";

// Storage full or refused (issue 18), simulated by a wrapper over the browser's storage that
// refuses writes as a full disk does (QuotaExceededError from IndexedDB's put/add and from
// localStorage's setItem): a visible warning, editing goes on in memory, Save to file works,
// and closing the tab asks first.

test.setTimeout(180_000);
test.beforeEach(() => {
  problems.length = 0;
});
test.afterEach(() => {
  expect(problems, "no console errors or page errors").toEqual([]);
});

/** Installs the refusing wrapper in every page of `context`; on from the start, or from `window.__animlabRefuse = true`. */
async function refusingStorage(context: BrowserContext, fromStart: boolean): Promise<void> {
  await context.addInitScript((always) => {
    const flags = window as unknown as { __animlabRefuse?: boolean };
    flags.__animlabRefuse = always;
    const quota = () => new DOMException("The quota has been exceeded.", "QuotaExceededError");
    const proto = IDBObjectStore.prototype as unknown as Record<string, (...args: unknown[]) => unknown>;
    for (const name of ["put", "add"]) {
      const original = proto[name]!;
      proto[name] = function (this: unknown, ...args: unknown[]) {
        if (flags.__animlabRefuse) throw quota();
        return original.apply(this, args);
      };
    }
    const setItem = Storage.prototype.setItem;
    Storage.prototype.setItem = function (this: Storage, key: string, value: string) {
      if (flags.__animlabRefuse) throw quota();
      return setItem.call(this, key, value);
    };
  }, fromStart);
}

async function saveToFile(
  page: Page,
  testId: string,
): Promise<{ path: { points: number[][]; curve: { tension: number } } }> {
  const [download] = await Promise.all([page.waitForEvent("download"), page.getByTestId(testId).click()]);
  return JSON.parse(readFileSync(await download.path(), "utf8"));
}

/** Closing asks (beforeunload); the user stays. */
async function closeAsks(page: Page): Promise<void> {
  const dialog = page.waitForEvent("dialog");
  await page.close({ runBeforeUnload: true });
  const shown = await dialog;
  expect(shown.type()).toBe("beforeunload");
  await shown.dismiss();
  await expect(page.getByTestId("tau-number")).toBeVisible();
}

test("storage fills up mid-session: a warning, editing goes on, Save to file has the latest, closing asks; space again: it saves", async ({
  browser,
}) => {
  const context = await browser.newContext();
  await refusingStorage(context, false);
  const page = await openStudio(context);
  await setTau(page, 0.2);
  await expect.poll(() => storedTau(page)).toBe(0.2);
  await expect(page.getByTestId("storage-warning")).toBeHidden();

  await page.evaluate(() => {
    (window as unknown as { __animlabRefuse: boolean }).__animlabRefuse = true;
  });
  await setTau(page, 0.33);
  const warning = page.getByTestId("storage-warning");
  await expect(warning).toBeVisible({ timeout: 20_000 });
  await expect(warning).toContainText("not being saved");
  await expect(warning).toContainText("QuotaExceededError");
  // Editing goes on in memory.
  await setTau(page, 0.44);
  const [x, y] = await toPage(page, [720, 520]);
  await page.mouse.click(x, y);
  await expect(page.locator("circle.control-point")).toHaveCount(9);
  expect(await tauOf(page)).toBe(0.44);
  // Save to file (the warning's button, and the toolbar's) has the latest state.
  for (const button of ["storage-warning-save", "save"]) {
    const saved = await saveToFile(page, button);
    expect(saved.path.curve.tension).toBe(0.44);
    expect(saved.path.points).toHaveLength(9);
  }
  await closeAsks(page);

  // Space again: the next edit is saved and the warning goes.
  await page.evaluate(() => {
    (window as unknown as { __animlabRefuse: boolean }).__animlabRefuse = false;
  });
  await setTau(page, 0.55);
  await expect(warning).toBeHidden({ timeout: 20_000 });
  await expect.poll(() => storedTau(page)).toBe(0.55);
  await page.reload();
  expect(await tauOf(page)).toBe(0.55);
  await expect(page.locator("circle.control-point")).toHaveCount(9);
  await context.close();
});

test("storage refused from the start (as in some private modes): warning, editing, Save to file, closing asks", async ({
  browser,
}) => {
  const context = await browser.newContext();
  await refusingStorage(context, true);
  const page = await openStudio(context);
  await expect(page.getByTestId("storage-warning")).toBeVisible();
  await expect(page.getByTestId("status")).toContainText("Autosave is off");
  await setTau(page, 0.61);
  expect(await tauOf(page)).toBe(0.61);
  const saved = await saveToFile(page, "storage-warning-save");
  expect(saved.path.curve.tension).toBe(0.61);
  await closeAsks(page);
  await context.close();
});
