import { gzipSync } from "node:zlib";
import { type BrowserContext, expect, type Page, test } from "@playwright/test";
import { countPixels, readCanvas } from "./canvasPixels.js";
import { meshBlue } from "./ffdHelpers.js";

/**
 * What a first visit to each lab costs (issue 17 §4): the JavaScript the page asked for until the
 * lab's first interactive frame, gzip-compressed (level 9, as a server would send it), and the
 * time from navigation to that frame. The lab is opened as a returning visitor would reopen it
 * (the remembered lab, state/openLabMemory.ts), in a fresh browser context with no cache and no
 * service worker. Bytes are deterministic, so the budget is a test: the Path, Motion and Morph
 * labs fetch at most 150 kB of gzipped JavaScript, and no three.js and no exporter (those come
 * when a 3D view or an export opens). The FFD lab's bytes and first frame are measured and
 * printed, with no budget. Times are printed, never asserted (these machines are noisy);
 * docs/performance.md records them.
 */

const BUDGET_BYTES = 150 * 1024;
const OPEN_LAB_KEY = "animlab.studio.lab.v1";
const LABS = ["path", "motion", "morph", "ffd"] as const;
type LabKind = (typeof LABS)[number];

interface Visit {
  lab: LabKind;
  scripts: { url: string; gzipBytes: number }[];
  gzipBytes: number;
  firstFrameMs: number;
  /** The studio's language (`<html lang>`). */
  language: string;
}

/**
 * Waits in the page for the lab's first interactive frame: its picture drawn and answering the
 * pointer (the Path lab's 8 control points, the Motion lab's car marker, the Morph lab's view, the
 * FFD lab's lit mesh on its canvas); checked every animation frame (every 100 ms for the FFD
 * canvas, read back as a PNG). Gives the time since navigation and the scripts requested by then.
 */
function firstFrame(page: Page, lab: LabKind): Promise<{ ms: number; scripts: string[] }> {
  return page.evaluate(async (kind) => {
    const isMeshBlue = (r: number, g: number, b: number) => b > r + 25 && b > 120 && g > r;
    const meshDrawn = async (): Promise<boolean> => {
      const canvas = document.querySelector<HTMLCanvasElement>('[data-testid="ffd-view-host"] canvas');
      if (!canvas || canvas.width === 0) return false;
      const image = new Image();
      image.src = canvas.toDataURL("image/png");
      await image.decode();
      const copy = document.createElement("canvas");
      copy.width = image.width;
      copy.height = image.height;
      const context = copy.getContext("2d");
      if (!context) return false;
      context.drawImage(image, 0, 0);
      const { data } = context.getImageData(0, 0, copy.width, copy.height);
      let blue = 0;
      for (let i = 0; i < data.length; i += 4) if (isMeshBlue(data[i]!, data[i + 1]!, data[i + 2]!)) blue++;
      return blue > 500;
    };
    const ready = async (): Promise<boolean> => {
      if (document.querySelector(".studio")?.getAttribute("data-lab") !== kind) return false;
      if (kind === "path") return document.querySelectorAll("circle.control-point").length === 8;
      if (kind === "motion") return document.querySelector("circle.arc-length-marker") !== null;
      if (kind === "morph") return document.querySelector(".morph-view") !== null;
      return meshDrawn();
    };
    const giveUp = performance.now() + 90_000;
    while (!(await ready())) {
      if (performance.now() > giveUp) throw new Error(`the ${kind} lab drew no first frame in 90 s`);
      await new Promise((next) => (kind === "ffd" ? setTimeout(next, 100) : requestAnimationFrame(next)));
    }
    const ms = performance.now();
    const scripts = performance
      .getEntriesByType("resource")
      .filter((entry) => entry.startTime <= ms && /\.m?js(\?|$)/.test(entry.name))
      .map((entry) => entry.name);
    return { ms, scripts };
  }, lab);
}

async function visit(context: BrowserContext, lab: LabKind): Promise<Visit> {
  const bodies = new Map<string, Promise<Buffer | null>>();
  context.on("response", (response) => {
    if (/\.m?js(\?|$)/.test(response.url()))
      bodies.set(
        response.url(),
        response.body().catch(() => null),
      );
  });
  await context.addInitScript(
    ([key, kind]) => {
      if (!sessionStorage.getItem("animlab.test.visited")) {
        sessionStorage.setItem("animlab.test.visited", "1");
        localStorage.setItem(key!, kind!);
      }
    },
    [OPEN_LAB_KEY, lab],
  );
  const page = await context.newPage();
  await page.goto("./");
  const frame = await firstFrame(page, lab);
  const scripts: Visit["scripts"] = [];
  for (const url of frame.scripts) {
    const body = await bodies.get(url);
    expect(body, `the body of ${url}`).toBeTruthy();
    scripts.push({ url: url.replace(/^.*\/assets\//, ""), gzipBytes: gzipSync(body!, { level: 9 }).length });
  }
  // What the frame shows, checked once more the way the other specs check it.
  if (lab === "path") await expect(page.locator("circle.control-point")).toHaveCount(8);
  if (lab === "ffd") {
    const canvas = page.getByTestId("ffd-view-host").locator("canvas");
    expect(countPixels((await readCanvas(canvas)).rgba, meshBlue)).toBeGreaterThan(500);
  }
  const gzipBytes = scripts.reduce((sum, script) => sum + script.gzipBytes, 0);
  const language = await page.evaluate(() => document.documentElement.lang);
  return { lab, scripts, gzipBytes, firstFrameMs: frame.ms, language };
}

const kB = (bytes: number) => `${(bytes / 1024).toFixed(1)} kB`;

// Each 2D lab in both languages (a zh-CN browser fetches the Chinese catalogs instead); FFD in English.
const VISITS = LABS.flatMap((lab) =>
  (lab === "ffd" ? ["en"] : ["en", "zh-CN"]).map((locale) => ({ lab, locale })),
);

for (const { lab, locale } of VISITS) {
  test(`the ${lab} lab's first visit (${locale}): gzipped JavaScript fetched and time to its first frame`, async ({
    browser,
  }) => {
    test.setTimeout(120_000);
    const context = await browser.newContext({
      baseURL: test.info().project.use.baseURL,
      serviceWorkers: "block",
      locale,
    });
    try {
      const result = await visit(context, lab);
      console.log(
        `load ${lab} (${locale}): ${kB(result.gzipBytes)} gzipped JavaScript in ${result.scripts.length} files, first interactive frame ${result.firstFrameMs.toFixed(0)} ms after navigation\n` +
          result.scripts.map((script) => `  ${script.url} ${kB(script.gzipBytes)}`).join("\n"),
      );
      test.info().annotations.push({
        type: "first load",
        description: `${lab} (${locale}): ${kB(result.gzipBytes)}, ${result.scripts.length} files, first frame ${result.firstFrameMs.toFixed(0)} ms`,
      });
      const urls = result.scripts.map((script) => script.url);
      expect(result.language).toBe(locale);
      expect(urls.some((url) => url.startsWith(`${lab}Lab-`))).toBe(true);
      // The other labs' code is not fetched (each lab is built when first opened).
      for (const other of LABS.filter((kind) => kind !== lab))
        expect(urls.filter((url) => url.startsWith(`${other}Lab-`))).toEqual([]);
      if (lab !== "ffd") {
        expect(
          result.gzipBytes,
          `${lab} lab's gzipped JavaScript (budget ${kB(BUDGET_BYTES)})`,
        ).toBeLessThanOrEqual(BUDGET_BYTES);
        // three.js and the exporters come only with a 3D view or an export.
        expect(urls.filter((url) => /three|animationDialog|gifenc|mediabunny|fflate/i.test(url))).toEqual([]);
      }
    } finally {
      await context.close();
    }
  });
}
