import type { FfdScene } from "@animlab/core";
import { SceneActions } from "../app/sceneActions.js";
import { t } from "../i18n/index.js";
import type { InteractionState } from "../state/interaction.js";
import type { SceneStore } from "../state/sceneStore.js";
import { errorMessage, type StatusBar } from "../ui/statusBar.js";
import type { FfdView } from "./ffdView.js";

/**
 * The FFD lab's actions: edit, load, undo, redo and save as every lab's (app/sceneActions.ts'
 * SceneActions: one undo step per edit, validated by core); its own are PNG from the 3D view,
 * Fit view on the lattice, and the answers that SVG is 2D only and that the lattice's control
 * points cannot be deleted, which the status line says, with what to do instead.
 */
export class FfdActions extends SceneActions<FfdScene> {
  constructor(
    store: SceneStore<FfdScene>,
    interaction: InteractionState,
    status: StatusBar,
    /** The 3D view once it is loaded. */
    private readonly view: () => FfdView | null,
    /** Downloads a file named after the scene (`extension`: "png", "obj", "glb") and says so. */
    private readonly download: (blob: Blob, extension: string) => void,
    /** A scene was loaded: the lab's time, selection and hover go back to their start. */
    private readonly reset: () => void,
  ) {
    super(store, interaction, status);
  }

  protected override loaded(): void {
    this.reset();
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
