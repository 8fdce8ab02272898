import type { Scene } from "@animlab/core";
import { loadNamespaces, type Namespace, t } from "../i18n/index.js";
import type { LabSet } from "../labs/labSet.js";
import { isLabKind, type LabKind } from "../state/editableScene.js";
import { Emitter } from "../state/emitter.js";
import type { StudioPersistence } from "../state/persistence.js";
import type { StatusBar } from "../ui/statusBar.js";
import { errorMessage } from "../ui/statusBar.js";
import { PersistentCommands } from "./persistentCommands.js";

/** The catalog namespaces of the Export animation dialog, fetched when it first opens. */
export const EXPORT_DIALOG_NAMESPACES = ["export"] as const satisfies readonly Namespace[];

/**
 * The studio's commands over labs built when first opened (labs/labSet.ts): switching to a lab
 * not built yet, or opening a scene of its kind (a file, an example, a version), first fetches
 * and creates that lab, then does what it would have done had the lab been there from the
 * start (so opening a scene over the lab's restored work still keeps that work as a version).
 * Of several switches asked while a lab is being fetched, the last one wins. The Export
 * animation dialog's messages are fetched when it first opens.
 */
export class LazyStudioCommands extends PersistentCommands {
  /** The lab a switch was last asked for (a slower fetch of an earlier one must not win). */
  private wanted: LabKind | null = null;
  /** The lab being fetched for a switch or an open (the studio shows it is busy), then null. */
  readonly loading = new Emitter<LabKind | null>();

  constructor(
    private readonly labSet: LabSet,
    persistence: StudioPersistence,
    initial: LabKind,
    status: StatusBar,
    storage: Storage | null,
  ) {
    super(persistence, labSet.built, initial, status, storage);
  }

  override switchTo(kind: LabKind, keepMessage = false): void {
    this.wanted = kind;
    if (this.labSet.get(kind)) {
      this.loading.emit(null); // a lab still being fetched is no longer waited for
      super.switchTo(kind, keepMessage);
      return;
    }
    this.whenBuilt(kind, () => {
      if (this.wanted === kind) super.switchTo(kind, keepMessage);
    });
  }

  /**
   * Opens `scene` in the lab of its kind and shows that lab. When that lab is built already,
   * returns whether it took the scene; otherwise returns true and opens the scene once the lab
   * is built (a refusal then shows in the status line, as it does for a built lab).
   */
  override load(scene: Scene, from: string): boolean {
    if (!isLabKind(scene.kind) || this.labSet.get(scene.kind)) return super.load(scene, from);
    this.wanted = scene.kind;
    this.whenBuilt(scene.kind, () => {
      super.load(scene, from);
    });
    return true;
  }

  override exportAnimation(): void {
    loadNamespaces(EXPORT_DIALOG_NAMESPACES).then(
      () => super.exportAnimation(),
      (error: unknown) => this.status.error(t("status.exportUnavailable", { message: errorMessage(error) })),
    );
  }

  private whenBuilt(kind: LabKind, then: () => void): void {
    this.loading.emit(kind);
    this.labSet.build(kind).then(
      () => {
        if (this.wanted === kind) this.loading.emit(null);
        then();
      },
      (error: unknown) => {
        if (this.wanted === kind) this.loading.emit(null);
        this.status.error(
          t("status.fromError", { from: t(`labs.${kind}.title`), message: errorMessage(error) }),
        );
      },
    );
  }
}
