import type { FfdScene } from "@animlab/core";
import { saveSceneFile } from "../app/sceneActions.js";
import { t } from "../i18n/index.js";
import type { LabCommands } from "../labs/lab.js";
import type { InteractionState } from "../state/interaction.js";
import type { SceneStore } from "../state/sceneStore.js";
import { errorMessage, type StatusBar } from "../ui/statusBar.js";
import type { FfdView } from "./ffdView.js";

/**
 * The FFD lab's answers to the studio's toolbar and shortcuts (LabCommands): undo, redo and
 * save as every lab (the store, the shared status messages, app/sceneActions' saveSceneFile);
 * PNG from the 3D view, Fit view on the lattice; SVG is 2D only and the lattice's control
 * points cannot be deleted, which the status line says, with what to do instead.
 */
export class FfdCommands implements LabCommands {
  constructor(
    readonly store: SceneStore<FfdScene>,
    readonly interaction: InteractionState,
    private readonly status: StatusBar,
    /** The 3D view once it is loaded. */
    private readonly view: () => FfdView | null,
    /** Downloads a file named after the scene (`extension`: "png", "obj", "glb") and says so. */
    private readonly download: (blob: Blob, extension: string) => void,
  ) {}

  undo(): void {
    if (!this.store.undo()) this.status.info(t("status.nothingToUndo"));
  }

  redo(): void {
    if (!this.store.redo()) this.status.info(t("status.nothingToRedo"));
  }

  save(): void {
    saveSceneFile(this.store.scene, this.status);
  }

  exportSvg(): void {
    this.status.info(t("ffd:lab.exportSvg"));
  }

  async exportPng(): Promise<void> {
    const target = this.view();
    if (!target) return;
    try {
      this.download(await target.png(), "png");
    } catch (error) {
      this.status.error(t("ffd:lab.pngFailed", { message: errorMessage(error) }));
    }
  }

  fitView(): void {
    this.view()?.fit();
  }

  deleteSelected(): void {
    this.status.info(t("ffd:lab.cannotDelete"), t("ffd:lab.cannotDeleteFix"));
  }
}
