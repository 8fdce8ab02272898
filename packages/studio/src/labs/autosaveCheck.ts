import { parseSceneOfKind } from "@animlab/core";
import { restoreAutosave } from "../state/autosave.js";
import type { LabKind } from "../state/editableScene.js";

/** A lab whose autosaved scene cannot be restored, and why. */
export interface UnrestorableAutosave {
  readonly kind: LabKind;
  readonly error: Error;
}

/**
 * The labs among `kinds` whose autosaved scene core's schema refuses (not JSON, not a scene of
 * the lab's kind): the studio says so at start, as it did when every lab was built at start,
 * although those labs are built only when first opened (labs/labSet.ts). What only a lab's own
 * build refuses (a motion whose time would go back) is reported when that lab is built.
 */
export function unrestorableAutosaves(storage: Storage, kinds: readonly LabKind[]): UnrestorableAutosave[] {
  const found: UnrestorableAutosave[] = [];
  for (const kind of kinds) {
    const restored = restoreAutosave(storage, {
      kind,
      parse: (candidate, source) => parseSceneOfKind(candidate, kind, source),
      fittedView: () => ({ scale: 1, offsetX: 0, offsetY: 0 }),
    });
    if (restored.kind === "invalid") found.push({ kind, error: restored.error });
  }
  return found;
}
