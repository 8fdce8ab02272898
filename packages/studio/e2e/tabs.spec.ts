import type { BrowserContext, Page } from "@playwright/test";
import { expect, test, toPage } from "./fixtures.js";
import { openStudio, problems, readIdb, setTau, storedTau, tauOf } from "./persistenceHelpers.js";

// Two tabs of one browser (two pages of one context): every save carries a revision, tabs hear
// each other's saves (BroadcastChannel) and a tab that has not edited follows; when both have
// unsaved changes the user chooses. See packages/studio/src/state/autosave.ts.

test.setTimeout(180_000);
test.beforeEach(() => {
  problems.length = 0;
});
test.afterEach(() => {
  expect(problems, "no console errors or page errors").toEqual([]);
});

async function addPoint(page: Page, at: [number, number], count: number): Promise<void> {
  const [x, y] = await toPage(page, at);
  await page.mouse.click(x, y);
  await expect(page.locator("circle.control-point")).toHaveCount(count);
}

test("the issue's case: 2 points added in tab A, 1 in tab B, both closed: reopened, all 11 are there", async ({
  browser,
}) => {
  const context = await browser.newContext();
  const a = await openStudio(context);
  const b = await openStudio(context);
  await expect(a.locator("circle.control-point")).toHaveCount(8);
  await addPoint(a, [720, 520], 9);
  await addPoint(a, [600, 580], 10);
  // B has not edited: it follows A's saves.
  await expect(b.locator("circle.control-point")).toHaveCount(10);
  await addPoint(b, [660, 460], 11);
  await expect(a.locator("circle.control-point")).toHaveCount(11);
  await a.close();
  await b.close();
  const c = await openStudio(context);
  await expect(c.locator("circle.control-point")).toHaveCount(11);
  await expect(c.getByTestId("conflict-dialog")).toHaveCount(0);
  await context.close();
});

type Action = "reload" | "close";
const COMBINATIONS: [editor: "A" | "B", first: Action, second: Action][] = [];
for (const editor of ["A", "B"] as const)
  for (const first of ["reload", "close"] as const)
    for (const second of ["reload", "close"] as const) COMBINATIONS.push([editor, first, second]);

async function act(page: Page, action: Action): Promise<Page | null> {
  if (action === "close") {
    await page.close();
    return null;
  }
  await page.reload();
  await expect(page.getByTestId("tau-number")).toBeVisible();
  return page;
}

for (const [editor, first, second] of COMBINATIONS) {
  test(`edits in both tabs, the last one in ${editor} straight before it ${first}s, the other ${second}s: nothing is lost`, async ({
    browser,
  }) => {
    const context: BrowserContext = await browser.newContext();
    const a = await openStudio(context);
    const b = await openStudio(context);
    await setTau(a, 0.31);
    await expect.poll(() => tauOf(b)).toBe(0.31); // B follows
    await setTau(b, 0.62);
    await expect.poll(() => tauOf(a)).toBe(0.62); // A follows
    const [x, y] = editor === "A" ? [a, b] : [b, a];
    // The last edit, then at once (well inside the 250 ms autosave delay) the editor's action.
    await setTau(x, 0.77);
    const keptX = await act(x, first);
    const keptY = await act(y, second);
    for (const page of [keptX, keptY]) if (page) await expect.poll(() => tauOf(page)).toBe(0.77);
    const fresh = await openStudio(context);
    expect(await tauOf(fresh)).toBe(0.77);
    expect(await storedTau(fresh)).toBe(0.77);
    const stored = JSON.parse((await readIdb(fresh, "animlab.scene.v1")) as string);
    expect(stored.path.curve.tension).toBe(0.77);
    for (const page of [keptX, keptY, fresh])
      if (page) await expect(page.getByTestId("conflict-dialog")).toHaveCount(0);
    await context.close();
  });
}

/**
 * Both tabs edit while the context's clock is paused (no autosave timer can run), one of them
 * completes its edit (saved at once) while the other's is still unsaved, and that one (or, if
 * the save and the write cross, the one whose write met the newer revision) asks. Returns the
 * asking tab and what each had.
 */
async function conflict(
  context: BrowserContext,
): Promise<{ mine: Page; theirs: Page; m: number; t: number }> {
  await context.clock.install();
  const a = await openStudio(context);
  const b = await openStudio(context);
  await setTau(a, 0.3);
  await expect.poll(() => tauOf(b)).toBe(0.3);
  await context.clock.pauseAt((await a.evaluate(() => Date.now())) + 1000);
  // Both type a value and stay in the box: an edit in progress each, which autosave writes only
  // on its timer (paused) or when the edit is complete. Then B leaves the box: its edit is
  // complete and saved at once, and reaches A while A's change is unsaved.
  await b.getByTestId("tau-number").fill("0.5");
  await a.getByTestId("tau-number").fill("0.7");
  await b.getByTestId("tau-number").blur();
  await context.clock.resume();
  const dialogs = async () =>
    (await a.getByTestId("conflict-dialog").count()) + 2 * (await b.getByTestId("conflict-dialog").count());
  await expect.poll(dialogs, { timeout: 20_000 }).not.toBe(0);
  await a.waitForTimeout(1000); // a second question would have come by now
  const shown = await dialogs();
  expect(shown === 1 || shown === 2, "exactly one tab asks").toBe(true);
  const [mine, theirs, m, t] = shown === 1 ? [a, b, 0.7, 0.5] : [b, a, 0.5, 0.7];
  await expect(mine.getByTestId("conflict-dialog")).toContainText("Path lab");
  return { mine, theirs, m, t };
}

test("both tabs with unsaved changes: Take theirs shows theirs, Undo brings mine back (and saves it)", async ({
  browser,
}) => {
  const context = await browser.newContext();
  const { mine, theirs, m, t } = await conflict(context);
  await mine.getByTestId("conflict-theirs").click();
  await expect(mine.getByTestId("conflict-dialog")).toHaveCount(0);
  await expect.poll(() => tauOf(mine)).toBe(t);
  await expect.poll(() => storedTau(theirs)).toBe(t);
  expect(await tauOf(theirs)).toBe(t);
  await mine.getByTestId("undo").click();
  await expect.poll(() => tauOf(mine)).toBe(m);
  await expect.poll(() => tauOf(theirs)).toBe(m); // the undo is a save; the other tab follows
  await context.close();
});

test("both tabs with unsaved changes: Keep mine saves mine; the other tab follows; theirs is a version", async ({
  browser,
}) => {
  const context = await browser.newContext();
  const { mine, theirs, m, t } = await conflict(context);
  await mine.getByTestId("conflict-mine").click();
  await expect.poll(() => tauOf(theirs)).toBe(m);
  expect(await tauOf(mine)).toBe(m);
  await expect.poll(() => storedTau(theirs)).toBe(m);
  await mine.getByTestId("versions-button").click();
  const kept = mine.getByTestId("version-row").filter({ hasText: "The other tab's version" });
  await expect(kept).toHaveCount(1);
  await kept.getByTestId("version-restore").click();
  await expect.poll(() => tauOf(mine)).toBe(t);
  await expect.poll(() => tauOf(theirs)).toBe(t);
  await mine.close();
  await theirs.close();
  const fresh = await openStudio(context);
  expect(await tauOf(fresh)).toBe(t);
  await context.close();
});

test("both tabs with unsaved changes: Keep both shows theirs and keeps mine as a copy to restore", async ({
  browser,
}) => {
  const context = await browser.newContext();
  const { mine, theirs, m, t } = await conflict(context);
  await mine.getByTestId("conflict-both").click();
  await expect.poll(() => tauOf(mine)).toBe(t);
  expect(await tauOf(theirs)).toBe(t);
  await mine.getByTestId("versions-button").click();
  const copy = mine.getByTestId("version-row").filter({ hasText: "Your copy" });
  await expect(copy).toHaveCount(1);
  await expect(copy.locator("img")).toHaveCount(1); // its picture
  await copy.getByTestId("version-restore").click();
  await expect.poll(() => tauOf(mine)).toBe(m);
  await expect.poll(() => tauOf(theirs)).toBe(m);
  await mine.getByTestId("undo").click();
  await expect.poll(() => tauOf(mine)).toBe(t);
  await context.close();
});

test("a conflict still unanswered when the tabs close: both states are kept (mine as a version)", async ({
  browser,
}) => {
  const context = await browser.newContext();
  const { mine, theirs, m, t } = await conflict(context);
  await mine.close();
  await theirs.close();
  const fresh = await openStudio(context);
  expect(await tauOf(fresh)).toBe(t);
  await fresh.getByTestId("versions-button").click();
  const kept = fresh
    .getByTestId("version-row")
    .filter({ hasText: "This tab's changes when another tab saved" });
  await expect(kept).toHaveCount(1);
  await kept.getByTestId("version-restore").click();
  await expect.poll(() => tauOf(fresh)).toBe(m);
  await context.close();
});
