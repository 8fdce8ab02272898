import { fileURLToPath } from "node:url";
import { defineConfig } from "vite";

// The studio consumes @animlab/core from source, so no core build is needed first. The build is
// a static site with relative asset paths (base "./"): it can be opened from any folder.
export default defineConfig({
  base: "./",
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
    ],
  },
  build: {
    target: "es2022",
    // ANIMLAB_STUDIO_OUTDIR lets parallel checkouts (or helpers) build and preview private copies.
    outDir: process.env.ANIMLAB_STUDIO_OUTDIR ?? "dist",
    emptyOutDir: true,
    chunkSizeWarningLimit: 1000,
  },
});
