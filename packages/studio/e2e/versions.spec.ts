import { readFileSync } from "node:fs";
import { exampleScene, expect, openSceneFile, test } from "./fixtures.js";
import { setTau, storedTau, tauOf } from "./persistenceHelpers.js";

// The Versions… panel (issue 18): every distinct autosaved state, with a picture and its time;
// restoring one is one undoable step; opening a file over work keeps the work as a version;
// Save writes back to a file opened with the File System Access API after a confirmation.

test.setTimeout(120_000);

test("Versions… lists the saved states with pictures and times; a restore is one undo step", async ({
  studio: page,
}) => {
  for (const tau of [0.2, 0.4, 0.6]) {
    await setTau(page, tau);
    await expect.poll(() => storedTau(page)).toBe(tau);
  }
  await page.getByTestId("versions-button").click();
  const panel = page.getByTestId("versions");
  await expect(panel).toBeVisible();
  await expect(panel).toContainText("Versions of the Path lab");
  const rows = panel.getByTestId("version-row");
  await expect(rows).toHaveCount(3);
  await expect(page.getByTestId("versions-summary")).toContainText(/3 versions · \d+ KB of 4 MB/);
  await expect(rows.first().getByTestId("version-time")).toHaveText(/\d\d:\d\d:\d\d/);
  await expect(panel.locator("img")).toHaveCount(3); // a picture of each (core's drawing)
  // Newest first: 0.6, 0.4, 0.2.
  await rows.nth(1).getByTestId("version-restore").click();
  await expect(panel).toBeHidden();
  await expect.poll(() => tauOf(page)).toBe(0.4);
  await expect(page.getByTestId("status")).toContainText("the version of");
  await page.getByTestId("undo").click();
  await expect.poll(() => tauOf(page)).toBe(0.6);
  await page.getByTestId("redo").click();
  await expect.poll(() => tauOf(page)).toBe(0.4);
  await page.reload();
  expect(await tauOf(page)).toBe(0.4);
});

test("opening a file over unsaved work keeps the work as a version", async ({ studio: page }) => {
  await setTau(page, 0.37);
  await openSceneFile(page, "other.json", exampleScene("path-tension-sweep"));
  await expect(page).toHaveTitle(/^Tension sweep/);
  await page.getByTestId("versions-button").click();
  const before = page.getByTestId("version-row").filter({ hasText: "Before opening other.json" });
  await expect(before).toHaveCount(1);
  await before.getByTestId("version-restore").click();
  await expect.poll(() => tauOf(page)).toBe(0.37);
});

test("with autosave working, closing the tab does not ask", async ({ studio: page }) => {
  await setTau(page, 0.45);
  let asked = false;
  page.on("dialog", (dialog) => {
    asked = true;
    void dialog.dismiss();
  });
  await page.close({ runBeforeUnload: true });
  await expect.poll(() => page.isClosed()).toBe(true);
  expect(asked).toBe(false);
});

test("Save writes back to a file opened with the File System Access API after a confirmation; Cancel downloads", async ({
  studio: page,
}) => {
  // The picker is the browser's own dialog, which a test cannot click: here it answers with a
  // real FileSystemFileHandle of the origin's private file system, holding a scene.
  const scene = { ...exampleScene("path-reference"), title: "Linked file" };
  await page.evaluate(async (text) => {
    const root = await navigator.storage.getDirectory();
    const handle = await root.getFileHandle("linked.json", { create: true });
    const writable = await handle.createWritable();
    await writable.write(text);
    await writable.close();
    (window as unknown as { showOpenFilePicker: () => Promise<FileSystemFileHandle[]> }).showOpenFilePicker =
      async () => [await root.getFileHandle("linked.json")];
  }, JSON.stringify(scene));
  const linked = () =>
    page.evaluate(async () => {
      const root = await navigator.storage.getDirectory();
      return (await (await root.getFileHandle("linked.json")).getFile()).text();
    });
  await page.getByTestId("open").click();
  await expect(page).toHaveTitle(/^Linked file · Path lab/);
  await setTau(page, 0.8);

  const confirmations: string[] = [];
  page.once("dialog", (dialog) => {
    confirmations.push(dialog.message());
    void dialog.accept();
  });
  await page.getByTestId("save").click();
  await expect(page.getByTestId("status")).toContainText("Saved to linked.json");
  expect(confirmations[0]).toContain("linked.json");
  const written = JSON.parse(await linked());
  expect(written.path.curve.tension).toBe(0.8);
  expect(written.title).toBe("Linked file");

  // Cancel: a download, the file untouched.
  await setTau(page, 0.9);
  page.once("dialog", (dialog) => void dialog.dismiss());
  const [download] = await Promise.all([page.waitForEvent("download"), page.getByTestId("save").click()]);
  expect(JSON.parse(readFileSync(await download.path(), "utf8")).path.curve.tension).toBe(0.9);
  expect(JSON.parse(await linked()).path.curve.tension).toBe(0.8);
});
