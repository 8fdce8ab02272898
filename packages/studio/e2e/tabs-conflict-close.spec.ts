import type { BrowserContext, Page } from "@playwright/test";
import { expect, test } from "./fixtures.js";
import { problems, setTau, storedTau, tauOf } from "./persistenceHelpers.js";

// A tab closed while its question about another tab's save (take theirs / keep mine / keep
// both) is still open (issue 18): nothing is lost. The closing tab keeps its unsaved work as a
// version and hands it to the tab still open, which keeps it too (once) and says so; restoring
// it there brings the closed tab's work back, and it is still there after both tabs close.

test.setTimeout(180_000);
test.beforeEach(() => {
  problems.length = 0;
});
test.afterEach(() => {
  expect(problems, "no console errors or page errors").toEqual([]);
});

/**
 * A new tab of `context` on the studio, its console errors counted (as persistenceHelpers'
 * openStudio), loaded: a first load of the built studio on a loaded machine can take longer than
 * the default 5 s, so its τ field is given 30 s.
 */
async function openStudio(context: BrowserContext): Promise<Page> {
  const page = await context.newPage();
  page.on("console", (message) => {
    if (message.type() === "error") problems.push(`console.error: ${message.text()}`);
  });
  page.on("pageerror", (error) => problems.push(`page error: ${error.message}`));
  await page.goto("./");
  await expect(page.getByTestId("tau-number")).toBeVisible({ timeout: 30_000 });
  return page;
}

/**
 * Two tabs of one context, both with an unsaved τ (0.7 in A, 0.5 in B), B's saved first: the tab
 * that asks ("mine") and the other ("theirs"), with their values (as tabs.spec.ts makes it).
 */
async function conflict(context: BrowserContext) {
  const a = await openStudio(context);
  const b = await openStudio(context);
  await setTau(a, 0.3);
  await expect.poll(() => tauOf(b)).toBe(0.3);
  await context.clock.pauseAt((await a.evaluate(() => Date.now())) + 1000);
  await b.getByTestId("tau-number").fill("0.5");
  await a.getByTestId("tau-number").fill("0.7");
  await b.getByTestId("tau-number").blur();
  await context.clock.resume();
  const dialogs = async () =>
    (await a.getByTestId("conflict-dialog").count()) + 2 * (await b.getByTestId("conflict-dialog").count());
  await expect.poll(dialogs, { timeout: 20_000 }).not.toBe(0);
  const shown = await dialogs();
  expect(shown === 1 || shown === 2, "exactly one tab asks").toBe(true);
  const [mine, theirs, m, t] = shown === 1 ? [a, b, 0.7, 0.5] : [b, a, 0.5, 0.7];
  return { mine, theirs, m, t };
}

async function openVersions(page: Page) {
  await page.getByTestId("versions-button").click();
  const panel = page.getByTestId("versions");
  await expect(panel).toBeVisible();
  return panel;
}

test("a tab closed with its conflict question open: the tab still open keeps its work, says so, and restores it", async ({
  browser,
}) => {
  const context = await browser.newContext();
  const { mine, theirs, m, t } = await conflict(context);
  await expect(mine.getByTestId("conflict-dialog")).toBeVisible();
  await mine.close(); // no answer given
  await expect(theirs.getByTestId("status")).toContainText(
    "Another tab closed before its Path lab question was answered: its unsaved changes are kept in Versions…",
  );
  expect(await tauOf(theirs)).toBe(t);
  expect(await storedTau(theirs)).toBe(t);

  // The closed tab's work is a version here, once (whichever tab's write kept it).
  const panel = await openVersions(theirs);
  const kept = panel
    .getByTestId("version-row")
    .filter({ hasText: /A closed tab's unsaved changes|This tab's changes when another tab saved/ });
  await expect(kept).toHaveCount(1);
  await expect(kept.locator("img")).toHaveCount(1);
  await kept.getByTestId("version-restore").click();
  await expect.poll(() => tauOf(theirs)).toBe(m);
  await expect.poll(() => storedTau(theirs)).toBe(m);
  await theirs.getByTestId("undo").click();
  await expect.poll(() => tauOf(theirs)).toBe(t);

  // Both closed and the studio opened again: the stored scene is the last saved, the work a version.
  await expect.poll(() => storedTau(theirs)).toBe(t);
  await theirs.close();
  const fresh = await openStudio(context);
  expect(await tauOf(fresh)).toBe(t);
  const again = await openVersions(fresh);
  const still = again
    .getByTestId("version-row")
    .filter({ hasText: /A closed tab's unsaved changes|This tab's changes when another tab saved/ });
  await expect(still).toHaveCount(1);
  await still.getByTestId("version-restore").click();
  await expect.poll(() => tauOf(fresh)).toBe(m);
  await context.close();
});
