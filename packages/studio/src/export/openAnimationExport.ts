import type { Scene } from "@animlab/core";
import type { AnimationDialog } from "./animationDialog.js";

let dialog: Promise<AnimationDialog> | null = null;

/**
 * Opens "Export animation…" for `scene`. The dialog and its encoders (gifenc, mediabunny,
 * fflate) are loaded on first use, so they never weigh on the studio's start.
 */
export async function openAnimationExport(
  scene: Scene,
  onExported: (message: string) => void,
): Promise<void> {
  dialog ??= import("./animationDialog.js").then(({ AnimationDialog }) => new AnimationDialog(onExported));
  try {
    (await dialog).open(scene);
  } catch (error) {
    dialog = null; // a failed load (e.g. offline) may succeed next time
    throw error;
  }
}
