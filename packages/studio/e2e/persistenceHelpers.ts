import type { Browser, BrowserContext, Page } from "@playwright/test";
import { expect } from "./fixtures.js";

/**
 * Helpers for the persistence specs (tabs, crashes, refused storage, versions; issue 18):
 * pages of one browser context share IndexedDB, localStorage and BroadcastChannel as the tabs
 * of one browser do.
 */

/** Console errors and page errors of every page opened with openStudio. */
export const problems: string[] = [];

/** A new tab of `context` on the studio, loaded (its lab's controls shown). */
export async function openStudio(context: BrowserContext): Promise<Page> {
  const page = await context.newPage();
  page.on("console", (message) => {
    if (message.type() === "error") problems.push(`console.error: ${message.text()}`);
  });
  page.on("pageerror", (error) => problems.push(`page error: ${error.message}`));
  await page.goto("./");
  await expect(page.getByTestId("tau-number")).toBeVisible();
  return page;
}

export async function newContext(browser: Browser): Promise<BrowserContext> {
  return browser.newContext();
}

/** Sets the Path lab's τ as a user types it (then leaves the box). */
export async function setTau(page: Page, value: number): Promise<void> {
  const box = page.getByTestId("tau-number");
  await box.fill(String(value));
  await box.blur();
}

/** The Path lab's τ as the page shows it. */
export function tauOf(page: Page): Promise<number> {
  return page.getByTestId("tau-number").inputValue().then(Number);
}

/** The Path lab's autosaved τ (the localStorage mirror, kept equal to IndexedDB's). */
export function storedTau(page: Page): Promise<number | null> {
  return page.evaluate(() => {
    const text = localStorage.getItem("animlab.scene.v1");
    return text === null
      ? null
      : (JSON.parse(text) as { path: { curve: { tension: number } } }).path.curve.tension;
  });
}

/** The studio's IndexedDB record under `key` (undefined when absent). */
export function readIdb(page: Page, key: string): Promise<unknown> {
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
