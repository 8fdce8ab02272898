import { fileURLToPath } from "node:url";
import { defineConfig } from "vite";

// The studio consumes @animlab/core from source, so no core build is needed first. The build is
// a static site with relative asset paths (base "./"): it can be opened from any folder.
export default defineConfig({
  base: "./",
  resolve: {
    alias: {
      "@animlab/core": fileURLToPath(new URL("../core/src/index.ts", import.meta.url)),
    },
  },
  build: {
    target: "es2022",
    outDir: "dist",
    emptyOutDir: true,
    chunkSizeWarningLimit: 1000,
  },
});
