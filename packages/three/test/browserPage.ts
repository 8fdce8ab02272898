/// <reference types="node" />
import { accessSync, constants, readFileSync } from "node:fs";
import { dirname, join } from "node:path";
import { fileURLToPath } from "node:url";
import { type Browser, chromium, type Page } from "playwright-core";

// A page in headless Chromium (Debian's /usr/bin/chromium or CHROMIUM_PATH) for the tests that
// need a real WebGL2: SwiftShader through ANGLE (the flags the CLI's FFD renderer uses). The page
// is served offline from an invented origin by page.route: three.js's ES module build, core's and
// @animlab/three's built dist folders and zod (core's one dependency) (npm test builds them before the unit tests run).

const repository = join(dirname(fileURLToPath(import.meta.url)), "..", "..", "..");
const ORIGIN = "http://animlab-three.invalid";
const FOLDERS: Record<string, string> = {
  "/three/": join(repository, "node_modules", "three", "build"),
  "/core/": join(repository, "packages", "core", "dist"),
  "/animlab-three/": join(repository, "packages", "three", "dist"),
  "/zod/": join(repository, "node_modules", "zod"),
};
const PAGE = `<!doctype html><html><head><meta charset="utf-8">
<script type="importmap">{"imports":{"three":"/three/three.module.js","@animlab/core":"/core/index.js","zod":"/zod/index.js"}}</script>
</head><body style="margin:0"></body></html>`;

export const CHROMIUM_FLAGS = [
  "--no-sandbox",
  "--disable-gpu",
  "--no-first-run",
  "--disable-background-networking",
  "--disable-component-update",
  "--enable-unsafe-swiftshader",
  "--use-angle=swiftshader",
];

/** The Chromium executable, or an error that says how to get one (the test fails, never skips). */
export function chromiumPath(): string {
  const path = process.env.CHROMIUM_PATH || "/usr/bin/chromium";
  try {
    accessSync(path, constants.X_OK);
    return path;
  } catch {
    throw new Error(
      `these tests need Chromium for WebGL2 and there is none at ${path}: apt-get install chromium, or set CHROMIUM_PATH`,
    );
  }
}

/** Opens a blank page at the invented origin with the module folders served. Close the browser. */
export async function openPage(width = 256, height = 256): Promise<{ browser: Browser; page: Page }> {
  const browser = await chromium.launch({
    executablePath: chromiumPath(),
    headless: true,
    args: CHROMIUM_FLAGS,
  });
  const context = await browser.newContext({ viewport: { width, height } });
  const page = await context.newPage();
  await page.route(`${ORIGIN}/**`, async (route) => {
    const path = new URL(route.request().url()).pathname;
    if (path === "/") return route.fulfill({ body: PAGE, contentType: "text/html" });
    for (const [prefix, folder] of Object.entries(FOLDERS)) {
      if (path.startsWith(prefix)) {
        try {
          const body = readFileSync(join(folder, path.slice(prefix.length)));
          return route.fulfill({ body, contentType: "text/javascript" });
        } catch {
          return route.fulfill({ status: 404, body: `not built: ${path}` });
        }
      }
    }
    return route.fulfill({ status: 404, body: path });
  });
  await page.goto(`${ORIGIN}/`);
  return { browser, page };
}
