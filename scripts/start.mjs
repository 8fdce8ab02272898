// `npm start`: installs what is needed, then serves the studio on its default scene.
import { spawn } from "node:child_process";
import { dirname, join } from "node:path";
import { fileURLToPath } from "node:url";
import { ensureInstalled, run } from "./ensure-install.mjs";

const root = join(dirname(fileURLToPath(import.meta.url)), "..");
ensureInstalled(root);
// The studio reads core and @animlab/three from source; the `animlab` command needs core,
// @animlab/three (its mesh reading) and the CLI built.
run(root, "npm", ["run", "build", "-w", "@animlab/core", "-w", "@animlab/three", "-w", "@animlab/cli"]);
const port = process.env.PORT ?? "5173";
console.log(`animlab studio: open http://localhost:${port}/ in your browser (Ctrl+C to stop)`);
const child = spawn("npx", ["vite", "--port", port, "--strictPort", "--host", "127.0.0.1"], {
  cwd: join(root, "packages/studio"),
  stdio: "inherit",
});
child.on("exit", (code) => process.exit(code ?? 0));
for (const signal of ["SIGINT", "SIGTERM"]) process.on(signal, () => child.kill(signal));
