import { readFile } from "node:fs/promises";
import { createServer, type Server } from "node:http";
import type { AddressInfo } from "node:net";
import { extname, join, normalize } from "node:path";
import { fileURLToPath } from "node:url";
import { expect, type Page, test } from "@playwright/test";
import { countPixels, readCanvas } from "./canvasPixels.js";
import { meshBlue } from "./ffdHelpers.js";

/**
 * The studio as a site anyone can host: the built dist/ served by a plain static server from a
 * sub-folder (/course/animlab/, as a course page or GitHub Pages project site would), every lab
 * opening there with every request staying inside the folder; and once loaded, the studio opens
 * again with the network off (its service worker, build/offlineServiceWorker.ts).
 */

const studio = fileURLToPath(new URL("..", import.meta.url));
const dist = process.env.ANIMLAB_STUDIO_OUTDIR ?? join(studio, "dist");
const PREFIX = "/course/animlab/";
const TYPES: Record<string, string> = {
  ".html": "text/html; charset=utf-8",
  ".js": "text/javascript",
  ".css": "text/css",
  ".svg": "image/svg+xml",
  ".json": "application/json",
  ".wasm": "application/wasm",
};

test.use({ serviceWorkers: "allow" });

let server: Server;
let origin = "";
const requested: string[] = [];

test.beforeAll(async () => {
  server = createServer((request, response) => {
    const path = decodeURIComponent(new URL(request.url ?? "/", "http://x").pathname);
    requested.push(path);
    if (!path.startsWith(PREFIX)) {
      response.writeHead(404).end("outside the studio's folder");
      return;
    }
    const relative = normalize(path.slice(PREFIX.length) || "index.html").replace(/^(\.\.[/\\])+/, "");
    const file = join(dist, relative.endsWith("/") ? `${relative}index.html` : relative);
    readFile(file).then(
      (body) =>
        response
          .writeHead(200, { "content-type": TYPES[extname(file)] ?? "application/octet-stream" })
          .end(body),
      () => response.writeHead(404).end("not found"),
    );
  });
  await new Promise<void>((resolve) => server.listen(0, "127.0.0.1", resolve));
  origin = `http://127.0.0.1:${(server.address() as AddressInfo).port}`;
});

test.afterAll(async () => {
  await new Promise((resolve) => server.close(resolve));
});

/** Opens each lab and checks it drew its picture. */
async function everyLabDraws(page: Page): Promise<void> {
  await expect(page.locator("circle.control-point")).toHaveCount(8);
  await page.getByTestId("lab-motion").click();
  await expect(page.locator("circle.arc-length-marker").first()).toBeVisible();
  await page.getByTestId("lab-morph").click();
  await expect(page.locator(".morph-view").first()).toBeVisible();
  await page.getByTestId("lab-ffd").click();
  const canvas = page.getByTestId("ffd-view-host").locator("canvas");
  await expect(canvas).toBeVisible();
  await expect
    .poll(async () => countPixels((await readCanvas(canvas)).rgba, meshBlue), { timeout: 30_000 })
    .toBeGreaterThan(500);
  await page.getByTestId("lab-path").click();
  await expect(page.locator("circle.control-point")).toHaveCount(8);
}

test("served from a sub-folder, every lab opens and nothing is asked outside the folder", async ({
  page,
}) => {
  const errors: string[] = [];
  page.on("pageerror", (error) => errors.push(error.message));
  requested.length = 0;
  await page.goto(`${origin}${PREFIX}`);
  await everyLabDraws(page);
  expect(requested.length).toBeGreaterThan(3);
  expect(requested.filter((path) => !path.startsWith(PREFIX))).toEqual([]);
  expect(errors).toEqual([]);
});

test("once loaded, the studio opens and every lab works with the network off", async ({ page, context }) => {
  await page.goto(`${origin}${PREFIX}`);
  await expect(page.locator("circle.control-point")).toHaveCount(8);
  // The service worker has cached the whole build and controls the page.
  await page.evaluate(async () => {
    await navigator.serviceWorker.ready;
    if (!navigator.serviceWorker.controller) {
      await new Promise((resolve) => navigator.serviceWorker.addEventListener("controllerchange", resolve));
    }
  });
  await context.setOffline(true);
  requested.length = 0;
  await page.reload();
  await everyLabDraws(page);
  expect(requested, "no request reached the server while offline").toEqual([]);
  await context.setOffline(false);
});
