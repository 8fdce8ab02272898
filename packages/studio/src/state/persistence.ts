import type { Scene } from "@animlab/core";
import { t } from "../i18n/index.js";
import type { Autosave, AutosaveConflict, ConflictChoice } from "./autosave.js";
import type { LabKind } from "./editableScene.js";
import { Emitter } from "./emitter.js";
import { localStorageIfAllowed, storageBackend } from "./storage.js";
import { TabSync } from "./tabSync.js";
import { IndexedDbVersionBackend, MemoryVersionBackend, VersionHistory } from "./versionHistory.js";

/** The labs' names, as the conflict question and the warnings say them. */
export const LAB_TITLES: Record<LabKind, string> = {
  path: t("shell:labs.path.title"),
  motion: t("shell:labs.motion.title"),
  morph: t("shell:labs.morph.title"),
  ffd: t("shell:labs.ffd.title"),
};

/** A change of whether storage takes the studio's saves. */
export interface StorageHealth {
  readonly ok: boolean;
  readonly lab: LabKind;
  readonly error?: Error;
}

/**
 * What every lab's autosave shares in one page: the channel to the other tabs, the version
 * history, the question asked on a conflict (the studio's dialog, set by app/studio.ts), and
 * the registry of autosaves (for the unload prompt, "keep as a version" and the warnings).
 */
export class StudioPersistence {
  readonly health = new Emitter<StorageHealth>();
  /** A lab took another tab's save. */
  readonly followed = new Emitter<LabKind>();
  private readonly autosaves = new Map<LabKind, Autosave<Scene>>();
  /** Asks the user what to keep; until the studio sets it, both are kept. */
  resolveConflict: (conflict: AutosaveConflict) => Promise<ConflictChoice> = async () => "both";

  constructor(
    readonly tabs: TabSync | null,
    readonly versions: VersionHistory | null,
  ) {}

  register(kind: LabKind, autosave: Autosave<Scene>): void {
    this.autosaves.set(kind, autosave);
  }

  autosaveOf(kind: LabKind): Autosave<Scene> | undefined {
    return this.autosaves.get(kind);
  }

  /** Closing the page now could lose work of some lab (see Autosave.atRisk). */
  get atRisk(): boolean {
    for (const autosave of this.autosaves.values()) {
      autosave.flush();
      if (autosave.atRisk) return true;
    }
    return false;
  }

  /** Some lab's saves are refused by storage. */
  get storageFailing(): boolean {
    for (const autosave of this.autosaves.values()) if (autosave.storageFailing) return true;
    return false;
  }
}

let shared: StudioPersistence | undefined;

/** The page's StudioPersistence (versions in IndexedDB when the studio's storage is IndexedDB). */
export function studioPersistence(): StudioPersistence {
  if (shared) return shared;
  const inBrowser = typeof window !== "undefined";
  const tabs = inBrowser ? new TabSync(localStorageIfAllowed()) : null;
  const backend =
    inBrowser && storageBackend() === "indexeddb"
      ? new IndexedDbVersionBackend()
      : new MemoryVersionBackend();
  shared = new StudioPersistence(tabs, new VersionHistory(backend));
  return shared;
}
