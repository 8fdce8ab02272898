import type { Scene } from "@animlab/core";
import { t } from "../i18n/index.js";
import { Autosave, type Restored, restoreAutosave } from "../state/autosave.js";
import type { LabKind } from "../state/editableScene.js";
import { studioPersistence } from "../state/persistence.js";
import type { SceneModel } from "../state/sceneModel.js";
import { SceneStore } from "../state/sceneStore.js";
import type { LabContext, LabStartup } from "./labContext.js";

/**
 * A lab's store on its starting scene: the autosaved one when core accepts it, else the lab's
 * default example, else `minimal` (should the bundled examples be unusable). Autosave is on
 * when the browser allows IndexedDB or localStorage (state/storage.ts): revisioned, shared
 * with the other tabs, with a version history (state/autosave.ts, state/persistence.ts).
 */
export function createLabStore<S extends Scene & { kind: LabKind }>(
  model: SceneModel<S>,
  context: LabContext,
  minimal: () => S,
): { store: SceneStore<S>; restored: Pick<LabStartup, "restored" | "restoreError"> } {
  const { storage, status, defaultScenes } = context;
  const restored: Restored<S> = storage ? restoreAutosave(storage, model) : { kind: "none" };
  let initial: { scene: S; view: ReturnType<SceneModel<S>["fittedView"]> };
  if (restored.kind === "restored") {
    initial = { scene: restored.scene, view: restored.view ?? model.fittedView(restored.scene) };
  } else {
    const scene = fallbackScene(model, defaultScenes.get(model.kind), minimal, status);
    initial = { scene, view: model.fittedView(scene) };
  }
  const store = new SceneStore(initial, model);
  if (storage) {
    const persistence = studioPersistence();
    const kind: LabKind = model.kind;
    const autosave = new Autosave(
      store,
      storage,
      {
        labTitle: t(`labs.${kind}.title`),
        onError: (error) => status.error(error.message),
        onStorageHealth: (ok, error) =>
          persistence.health.emit({ ok, lab: kind, ...(error ? { error } : {}) }),
        onFollowed: () => persistence.followed.emit(kind),
        tabs: persistence.tabs,
        versions: persistence.versions,
        resolveConflict: (conflict) => persistence.resolveConflict(conflict),
      },
      restored.kind === "restored" ? restored.text : null,
    );
    persistence.register(kind, autosave as unknown as Autosave<Scene>);
  }
  return {
    store,
    restored:
      restored.kind === "invalid"
        ? { restored: "invalid", restoreError: restored.error }
        : { restored: restored.kind },
  };
}

function fallbackScene<S extends Scene>(
  model: SceneModel<S>,
  example: Scene | undefined,
  minimal: () => S,
  status: LabContext["status"],
): S {
  if (example) {
    try {
      return model.parse(example);
    } catch (error) {
      status.error(t("status.defaultExampleFailed", { message: (error as Error).message }));
    }
  }
  return minimal();
}
