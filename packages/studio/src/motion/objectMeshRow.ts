import type { MotionScene } from "@animlab/core";
import type { PathActions } from "../app/pathActions.js";
// The picker's filter from the studio's small mesh-names module, not @animlab/three (which
// would bring its whole mesh reader along; the reader comes with the first file: objectMesh.ts).
import { MESH_FILE_ACCEPT } from "../ffd/meshFileNames.js";
import { t } from "../i18n/index.js";
import { el } from "../ui/dom.js";
import { hiddenFileInput } from "../ui/fileInput.js";
import { errorMessage } from "../ui/statusBar.js";
import { objectMeshStore } from "./objectMesh.js";

/**
 * The Objects panel's 3D model row (3D scenes): open a mesh file (OBJ, STL, PLY, glTF, GLB) as
 * the 3D view's first object, see its name, or go back to the scene's model. The mesh is this
 * browser's (objectMesh.ts), not an edit of the scene: nothing to undo, nothing saved.
 */
export class ObjectMeshRow {
  readonly element: HTMLElement;
  private readonly name: HTMLElement;
  private readonly clear: HTMLButtonElement;

  constructor(private readonly actions: PathActions<MotionScene>) {
    const input = hiddenFileInput(
      "object-mesh-input",
      MESH_FILE_ACCEPT,
      t("motionKeys:objects.meshInput"),
      (file) => {
        void this.open(file);
      },
    );
    const open = el("button", {
      className: "button small",
      testId: "object-mesh",
      text: t("motionKeys:objects.openMesh"),
      attrs: { type: "button", title: t("motionKeys:objects.openMeshTitle") },
    });
    open.addEventListener("click", () => input.click());
    this.name = el("span", { className: "object-mesh-name", testId: "object-mesh-name" });
    this.clear = el("button", {
      className: "button small",
      testId: "object-mesh-clear",
      text: t("motionKeys:objects.clearMesh"),
      attrs: { type: "button", title: t("motionKeys:objects.clearMeshTitle") },
    });
    this.clear.addEventListener("click", () => {
      void objectMeshStore.clear();
      actions.status.info(t("motionKeys:objects.meshCleared"));
    });
    this.element = el("div", { className: "object-mesh-row", testId: "object-mesh-row" }, [
      el("span", { className: "object-mesh-label", text: t("motionKeys:objects.meshLabel") }),
      open,
      this.name,
      this.clear,
      input,
    ]);
    objectMeshStore.changed.on(() => this.show());
    this.show();
    void objectMeshStore.restore();
  }

  /** Reads a mesh file as the 3D view's first object; a refusal names the file and the reason. */
  private async open(file: File): Promise<void> {
    try {
      const chosen = await objectMeshStore.open(file.name, new Uint8Array(await file.arrayBuffer()));
      this.actions.status.info(
        t("motionKeys:objects.meshOpened", { name: chosen.name, triangles: chosen.mesh.indices.length / 3 }),
      );
    } catch (error) {
      this.actions.status.error(
        t("motionKeys:objects.meshError", { name: file.name, message: errorMessage(error) }),
      );
    }
  }

  private show(): void {
    const current = objectMeshStore.mesh;
    this.name.textContent = current ? current.name : t("motionKeys:objects.noMesh");
    this.name.title = current
      ? t("motionKeys:objects.meshTitle", { name: current.name, triangles: current.mesh.indices.length / 3 })
      : "";
    this.clear.hidden = current === null;
    this.element.dataset.mesh = current?.name ?? "";
  }
}
