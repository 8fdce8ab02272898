import type { Scene } from "@animlab/core";
import { t } from "../i18n/index.js";
import { canWriteBack, pickSceneFile, sceneFileText, writeBack } from "../io/fileLink.js";
import type { LabKind } from "../state/editableScene.js";
import type { StudioPersistence } from "../state/persistence.js";
import { errorMessage } from "../ui/statusBar.js";
import { StudioCommands } from "./studioCommands.js";

/**
 * The studio's commands with what keeps work safe (issue 18): opening a scene over a lab's
 * work first keeps that work as a version; a file opened with the browser's picker (File
 * System Access API) is linked to its lab, and Save then writes back to it after the user
 * confirms (Cancel downloads instead, as Save does where the API is missing).
 */
export class PersistentCommands extends StudioCommands {
  private readonly links = new Map<LabKind, FileSystemFileHandle>();
  private opening: FileSystemFileHandle | undefined;

  constructor(persistence: StudioPersistence, ...base: ConstructorParameters<typeof StudioCommands>) {
    super(...base);
    this.persistence = persistence;
  }

  private readonly persistence: StudioPersistence;

  override load(scene: Scene, from: string): boolean {
    const lab = this.labs.find((candidate) => candidate.kind === scene.kind);
    if (lab) void this.persistence.autosaveOf(lab.kind)?.keepCurrent(t("status.beforeOpening", { from }));
    const loaded = super.load(scene, from);
    if (loaded && lab) {
      if (this.opening) this.links.set(lab.kind, this.opening);
      else this.links.delete(lab.kind);
    }
    return loaded;
  }

  override chooseFile(fallback: () => void): void {
    if (!canWriteBack()) {
      fallback();
      return;
    }
    pickSceneFile().then(
      async (picked) => {
        if (!picked) return;
        this.opening = picked.handle;
        try {
          await this.openFile(picked.file);
        } finally {
          this.opening = undefined;
        }
      },
      (error: unknown) => this.status.error(t("status.openFailed", { message: errorMessage(error) })),
    );
  }

  /** The file Save writes back to in the open lab, if any. */
  get linkedFile(): string | undefined {
    return this.links.get(this.lab.kind)?.name;
  }

  override save(): void {
    const handle = this.links.get(this.lab.kind);
    if (!handle) {
      super.save();
      return;
    }
    const ok = window.confirm(
      t("status.saveOver", { lab: t(`labs.${this.lab.kind}.title`), name: handle.name }),
    );
    if (!ok) {
      super.save();
      return;
    }
    writeBack(handle, sceneFileText(this.lab.scene)).then(
      () => this.status.info(t("status.savedTo", { name: handle.name })),
      (error: unknown) => {
        this.status.error(t("status.writeFailed", { name: handle.name, message: errorMessage(error) }));
        super.save();
      },
    );
  }
}
