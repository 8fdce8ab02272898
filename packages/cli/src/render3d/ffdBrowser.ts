import { readFileSync } from "node:fs";
import { createRequire } from "node:module";
import { dirname, join } from "node:path";
import { fileURLToPath } from "node:url";
import type { Browser, Page } from "playwright-core";
import type { FrameImage } from "../animation/frameWriter.js";
import { CliError, EXIT_RUNTIME } from "../exitCodes.js";
import type { DeformedFrame } from "../ffd/deformedFrames.js";
import { t } from "../i18n/index.js";
import { launchChromium } from "./chromium.js";
import type { FfdPageFrame, FfdPagePicture, FfdPageSetup } from "./ffdPage.js";

const require = createRequire(import.meta.url);
/** The origin the page is served from; every request to it is answered by page.route, offline. */
const ORIGIN = "http://animlab.invalid";
const THREE_BUILD = dirname(require.resolve("three"));
/** @animlab/three's built picture set (dist/picture): the FFD picture the studio draws too. */
const PICTURE_BUILD = join(dirname(fileURLToPath(import.meta.resolve("@animlab/three"))), "picture");
const PAGE_MODULE = join(dirname(fileURLToPath(import.meta.url)), "ffdPage.js");

const PAGE_HTML = `<!doctype html>
<html><head><meta charset="utf-8"><title>animlab FFD renderer</title>
<style>html,body{margin:0;background:#000}canvas{display:block}</style>
<script type="importmap">{"imports":{"three":"/three.module.js","@animlab/three":"/animlab-three/picture/index.js"}}</script>
<script type="module" src="/ffdPage.js"></script>
</head><body></body></html>`;

/**
 * Files of the page: the HTML, three.js's ES module build from node_modules, the page module,
 * and @animlab/three's picture modules (plain names under /animlab-three/picture/, no folders).
 */
function pageFile(path: string): { body: Buffer | string; contentType: string } | null {
  if (path === "/" || path === "/index.html") return { body: PAGE_HTML, contentType: "text/html" };
  if (path === "/ffdPage.js") return { body: readFileSync(PAGE_MODULE), contentType: "text/javascript" };
  const picture = /^\/animlab-three\/picture\/([A-Za-z]+\.js)$/.exec(path);
  if (picture) {
    try {
      return { body: readFileSync(join(PICTURE_BUILD, picture[1]!)), contentType: "text/javascript" };
    } catch {
      return null;
    }
  }
  if (path === "/three.module.js" || path === "/three.core.js")
    return { body: readFileSync(join(THREE_BUILD, path.slice(1))), contentType: "text/javascript" };
  return null;
}

const toBase64 = (array: Float32Array | Uint32Array) =>
  Buffer.from(array.buffer, array.byteOffset, array.byteLength).toString("base64");

/**
 * The FFD scene drawn by three.js's WebGLRenderer in headless Chromium (driven by
 * playwright-core), one frame at a time: core computes each frame's vertices, normals and
 * control points in Node; the page (ffdPage.ts) draws them and sends back the pixels.
 */
export class FfdBrowserRenderer {
  private constructor(
    private readonly browser: Browser,
    private readonly page: Page,
    readonly width: number,
    readonly height: number,
  ) {}

  static async open(
    setup: Omit<FfdPageSetup, "indices" | "edges"> & { indices: Uint32Array; edges: Uint32Array },
  ): Promise<FfdBrowserRenderer> {
    const browser = await launchChromium();
    try {
      const context = await browser.newContext({ viewport: { width: setup.width, height: setup.height } });
      const page = await context.newPage();
      const problems: string[] = [];
      page.on("pageerror", (error) => problems.push(error.message));
      await page.route(`${ORIGIN}/**`, async (route) => {
        const file = pageFile(new URL(route.request().url()).pathname);
        if (file) await route.fulfill({ status: 200, body: file.body, contentType: file.contentType });
        else await route.fulfill({ status: 404, body: "not found" });
      });
      // Nothing else is fetched: the page is offline.
      await page.route(/^(?!http:\/\/animlab\.invalid\/)/, (route) => route.abort());
      await page.goto(`${ORIGIN}/`);
      try {
        await page.waitForFunction(() => "animlabFfd" in window, null, { timeout: 30_000 });
      } catch {
        throw new CliError(
          problems.length
            ? t("messages:render.pageDidNotStartBecause", { reason: problems[0]! })
            : t("messages:render.pageDidNotStart"),
          EXIT_RUNTIME,
        );
      }
      const config: FfdPageSetup = {
        ...setup,
        indices: toBase64(setup.indices),
        edges: toBase64(setup.edges),
      };
      await page.evaluate((c) => (window as unknown as PageApi).animlabFfd.setup(c), config);
      const version = await page.evaluate(() => (window as unknown as PageApi).animlabFfd.webgl());
      if (!version) throw new CliError(t("messages:render.noWebgl"), EXIT_RUNTIME);
      return new FfdBrowserRenderer(browser, page, setup.width, setup.height);
    } catch (error) {
      await browser.close().catch(() => {});
      if (error instanceof CliError) throw error;
      throw new CliError(
        t("messages:render.rendererFailed", { reason: (error as Error).message.split("\n")[0] ?? "" }),
        EXIT_RUNTIME,
      );
    }
  }

  /** Draws one frame; `png` also asks the browser for its PNG encoding of the canvas. */
  async draw(frame: DeformedFrame, png: boolean): Promise<FrameImage> {
    const message: FfdPageFrame = {
      positions: toBase64(Float32Array.from(frame.positions)),
      normals: toBase64(frame.normals),
      controlPoints: Array.from(frame.controlPoints),
      folded: Array.from(frame.folded),
    };
    const picture: FfdPagePicture = await this.page.evaluate(
      ([m, p]) => (window as unknown as PageApi).animlabFfd.draw(m, p),
      [message, png] as const,
    );
    const pixels = Buffer.from(picture.rgba, "base64");
    const pngBytes = picture.png
      ? Buffer.from(picture.png.slice(picture.png.indexOf(",") + 1), "base64")
      : null;
    const { width, height } = this;
    return {
      width,
      height,
      pixels,
      asPng() {
        if (!pngBytes) throw new Error("this frame was drawn without its PNG");
        return pngBytes;
      },
    };
  }

  async close(): Promise<void> {
    await this.browser.close();
  }
}

interface PageApi {
  animlabFfd: {
    setup(config: FfdPageSetup): void;
    draw(frame: FfdPageFrame, png: boolean): FfdPagePicture;
    webgl(): string | null;
  };
}
