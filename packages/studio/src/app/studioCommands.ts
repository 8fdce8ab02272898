import type { Scene } from "@animlab/core";
import { openAnimationExport } from "../export/openAnimationExport.js";
import { t } from "../i18n/index.js";
import { readSceneFile } from "../io/readSceneFile.js";
import type { Lab } from "../labs/lab.js";
import type { LabKind } from "../state/editableScene.js";
import { Emitter } from "../state/emitter.js";
import type { InteractionState } from "../state/interaction.js";
import { writeOpenLab } from "../state/openLabMemory.js";
import { errorMessage, type StatusBar } from "../ui/statusBar.js";

/**
 * The studio's commands, for the toolbar, the keyboard shortcuts and the file drop: they act
 * on the open lab, and opening a scene (an example, a file) goes to the lab of the scene's kind
 * and switches to it. A scene no lab accepts leaves every lab as it was.
 */
export class StudioCommands {
  /** Fires after the open lab changed. */
  readonly switched = new Emitter<Lab>();
  private current: Lab;

  constructor(
    readonly labs: readonly Lab[],
    initial: LabKind,
    readonly status: StatusBar,
    private readonly storage: Storage | null,
  ) {
    const first = labs.find((lab) => lab.kind === initial) ?? labs[0];
    if (!first) throw new Error("animlab studio: no labs");
    this.current = first;
  }

  /** The open lab. */
  get lab(): Lab {
    return this.current;
  }

  get interaction(): InteractionState {
    return this.current.commands.interaction;
  }

  /**
   * Shows the lab of `kind` (remembered for the next visit). The status message belongs to the
   * lab it was shown in, so a switch clears it, except when opening a scene switched (its
   * "opened …" or warning message is about the lab now shown).
   */
  switchTo(kind: LabKind, keepMessage = false): void {
    const lab = this.labs.find((candidate) => candidate.kind === kind);
    if (!lab || lab === this.current) return;
    if (!keepMessage) this.status.clear();
    this.current.setActive(false);
    this.current = lab;
    if (this.storage) writeOpenLab(this.storage, kind);
    lab.setActive(true);
    this.switched.emit(lab);
  }

  /** Opens a scene in the lab of its kind and shows that lab; false when refused. */
  load(scene: Scene, from: string): boolean {
    const lab = this.labs.find((candidate) => candidate.kind === scene.kind);
    if (!lab) {
      this.status.error(t("status.noLabForKind", { from, kind: scene.kind }));
      return false;
    }
    if (!lab.open(scene, from)) return false;
    this.switchTo(lab.kind, true);
    return true;
  }

  async openFile(file: File): Promise<void> {
    let scene: Scene;
    try {
      scene = await readSceneFile(file);
    } catch (error) {
      this.status.error(t("status.openFileFailed", { name: file.name, message: errorMessage(error) }));
      return;
    }
    this.load(scene, file.name);
  }

  /** Open…: asks for a file; here with `fallback` (the file input), see PersistentCommands. */
  chooseFile(fallback: () => void): void {
    fallback();
  }

  undo(): void {
    this.current.commands.undo();
  }

  redo(): void {
    this.current.commands.redo();
  }

  save(): void {
    this.current.commands.save();
  }

  exportSvg(): void {
    this.current.commands.exportSvg();
  }

  exportPng(): Promise<void> {
    return this.current.commands.exportPng();
  }

  /** Opens "Export animation…" for the open lab's scene (its animations: core's registry). */
  exportAnimation(): void {
    openAnimationExport(this.current.scene, (message) => this.status.info(message)).catch((error: unknown) =>
      this.status.error(t("status.exportUnavailable", { message: errorMessage(error) })),
    );
  }

  fitView(): void {
    this.current.commands.fitView();
  }

  deleteSelected(): void {
    this.current.commands.deleteSelected();
  }
}
