import { defineConfig } from "@playwright/test";

// Browser tests drive Debian's Chromium (never a downloaded browser) against the built studio
// served by `vite preview`.
const port = Number(process.env.ANIMLAB_E2E_PORT ?? 4173);
// A private build folder (ANIMLAB_STUDIO_OUTDIR, also read by vite.config.ts) lets two test runs
// share one checkout; each then previews its own copy (hence --bypass-lock).
const privateOutDir = process.env.ANIMLAB_STUDIO_OUTDIR;
export default defineConfig({
  testDir: "packages/studio/e2e",
  timeout: 60_000,
  fullyParallel: false,
  workers: 1,
  retries: 0,
  use: {
    baseURL: `http://127.0.0.1:${port}/`,
    viewport: { width: 1280, height: 800 },
    acceptDownloads: true,
    // The built studio registers an offline service worker; tests see the network as a first
    // visit does (and page.route sees every request). hosting.spec.ts allows it to test it.
    serviceWorkers: "block",
    launchOptions: {
      executablePath: process.env.CHROMIUM_PATH ?? "/usr/bin/chromium",
      args: [
        "--no-sandbox",
        "--disable-gpu",
        "--disable-quic",
        "--no-first-run",
        "--disable-background-networking",
        "--disable-component-update",
        "--disable-sync",
        "--enable-unsafe-swiftshader",
        "--use-angle=swiftshader",
      ],
    },
  },
  webServer: {
    command: `npx vite preview --port ${port} --strictPort --host 127.0.0.1${privateOutDir ? " --bypass-lock" : ""}`,
    cwd: "packages/studio",
    url: `http://127.0.0.1:${port}/`,
    reuseExistingServer: false,
    timeout: 60_000,
  },
});
