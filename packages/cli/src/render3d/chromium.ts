import { accessSync, constants, statSync } from "node:fs";
import { type Browser, chromium } from "playwright-core";
import { CliError, EXIT_RUNTIME } from "../exitCodes.js";
import { t } from "../i18n/index.js";

/** Where Chromium is looked for when CHROMIUM_PATH is not set. */
export const DEFAULT_CHROMIUM = "/usr/bin/chromium";

/**
 * Flags that give a working WebGL context in headless Chromium on a machine without a GPU
 * (SwiftShader through ANGLE) and keep it offline and quiet: no sandbox (containers), no
 * first-run, sync, component updates or background networking.
 */
export const CHROMIUM_FLAGS = [
  "--no-sandbox",
  "--disable-gpu",
  "--disable-quic",
  "--no-first-run",
  "--disable-background-networking",
  "--disable-component-update",
  "--disable-sync",
  "--enable-unsafe-swiftshader",
  "--use-angle=swiftshader",
];

/** The Chromium executable: $CHROMIUM_PATH, else /usr/bin/chromium; exit 1 saying how to get one. */
export function findChromium(): string {
  const configured = process.env.CHROMIUM_PATH;
  const path = configured !== undefined && configured !== "" ? configured : DEFAULT_CHROMIUM;
  try {
    accessSync(path, constants.X_OK);
    if (statSync(path).isFile()) return path;
  } catch {
    // reported below
  }
  const source = configured ? `CHROMIUM_PATH=${configured}` : DEFAULT_CHROMIUM;
  throw new CliError(t("messages:render.noChromium", { source }), EXIT_RUNTIME);
}

/** Launches headless Chromium (a fresh temporary profile, deleted on close). Close it in a finally. */
export async function launchChromium(): Promise<Browser> {
  const executablePath = findChromium();
  try {
    // Signals are the CLI's: on Ctrl-C the frame loop stops after the current frame, discards
    // the output and closes the browser itself (renderFrames, renderFfdCommand).
    return await chromium.launch({
      executablePath,
      headless: true,
      args: CHROMIUM_FLAGS,
      handleSIGINT: false,
      handleSIGTERM: false,
      handleSIGHUP: false,
    });
  } catch (error) {
    const reason = ((error as Error).message ?? String(error)).split("\n")[0];
    throw new CliError(
      t("messages:render.cannotStartChromium", { path: executablePath, reason: reason ?? "" }),
      EXIT_RUNTIME,
    );
  }
}
