import { fileURLToPath } from "node:url";
import { defineConfig, type Plugin } from "vite";
import { offlineServiceWorker } from "./build/offlineServiceWorker.js";

/**
 * The built page's Content-Security-Policy: scripts, styles, workers and fetches from the page's
 * own origin only; pictures also from data: and blob: URLs (SVG export, PNG rasterising); no
 * plugins, no <base>, no form posts, no inline scripts or <style> elements. Style attributes
 * are allowed (style-src-attr): the studio itself sets styles through classes and the CSSOM,
 * but SVG files the Morph lab imports are parsed (DOMParser, never shown) and nearly every
 * drawing program writes style="fill:…" attributes, which would otherwise log a blocked-style
 * error per file. 'wasm-unsafe-eval' lets the page compile WebAssembly (core's SIMD kernel of
 * the FFD lattice, bytes shipped in the page's own script) and nothing else: eval and
 * new Function stay blocked. Injected at build only: the dev server's HMR needs inline scripts.
 */
export const CONTENT_SECURITY_POLICY = [
  "default-src 'self'",
  "script-src 'self' 'wasm-unsafe-eval'",
  "style-src 'self'",
  "style-src-attr 'unsafe-inline'",
  "img-src 'self' data: blob:",
  "font-src 'self' data:",
  "connect-src 'self' data: blob:",
  "worker-src 'self' blob:",
  "media-src 'self' data: blob:",
  "object-src 'none'",
  "base-uri 'none'",
  "form-action 'none'",
].join("; ");

function contentSecurityPolicy(): Plugin {
  return {
    name: "animlab-content-security-policy",
    apply: "build",
    transformIndexHtml: {
      order: "post",
      handler: () => [
        {
          tag: "meta",
          attrs: { "http-equiv": "Content-Security-Policy", content: CONTENT_SECURITY_POLICY },
          injectTo: "head-prepend",
        },
      ],
    },
  };
}

// The studio consumes @animlab/core from source, so no core build is needed first. The build is
// a static site with relative asset paths (base "./"): it can be opened from any folder.
export default defineConfig({
  base: "./",
  plugins: [contentSecurityPolicy(), offlineServiceWorker()],
  resolve: {
    // Exact matches: "@animlab/core" must not also rewrite "@animlab/core/animation".
    alias: [
      {
        find: /^@animlab\/core$/,
        replacement: fileURLToPath(new URL("../core/src/index.ts", import.meta.url)),
      },
      {
        find: /^@animlab\/core\/animation$/,
        replacement: fileURLToPath(new URL("../core/src/animation/index.ts", import.meta.url)),
      },
      {
        // The shared three.js layer (meshes) from source too, so `npm start` needs no build of it.
        find: /^@animlab\/three$/,
        replacement: fileURLToPath(new URL("../three/src/index.ts", import.meta.url)),
      },
    ],
  },
  build: {
    target: "es2022",
    // ANIMLAB_STUDIO_OUTDIR lets parallel checkouts (or helpers) build and preview private copies.
    outDir: process.env.ANIMLAB_STUDIO_OUTDIR ?? "dist",
    emptyOutDir: true,
    chunkSizeWarningLimit: 1000,
    // Every browser the studio targets preloads modules itself (<link rel="modulepreload">:
    // Chromium, Firefox 115+, Safari 17+); an older one just fetches a chunk's imports when it
    // runs. The polyfill would be 0.5 kB more in every first load (e2e/load-budget.spec.ts).
    modulePreload: { polyfill: false },
    // Every module the start needs (the shell, i18next, core's scene schema, the examples, the
    // stored state) in one chunk, not a dozen small ones: gzip compresses one file better, which
    // is 3.5 kB less for each lab's first load. index.html and main.ts stay in the entry chunk
    // (else it would be empty, and dropped after sw.js had listed it). Each lab and everything
    // loaded later (3D views, exporters, catalogs) keep rolldown's automatic chunks.
    rolldownOptions: {
      output: {
        codeSplitting: {
          groups: [
            {
              name: "studio",
              tags: ["$initial"],
              test: (id) => !/[\\/](index\.html|src[\\/]main\.ts)$/.test(id),
            },
          ],
        },
      },
    },
  },
});
