import type { Scene } from "@animlab/core";
import type { Example } from "../examples.js";
import type { Restored } from "../state/autosave.js";
import type { LabKind } from "../state/editableScene.js";
import type { StatusBar } from "../ui/statusBar.js";
import type { Lab } from "./lab.js";

/** What the studio gives every lab it creates. */
export interface LabContext {
  readonly status: StatusBar;
  /** The studio's storage (IndexedDB with a localStorage mirror, or localStorage alone), or null when the browser blocks both (no autosave then). */
  readonly storage: Storage | null;
  readonly examples: readonly Example[];
  /** Each lab's default example, parsed (a lab starts on it when nothing was autosaved). */
  readonly defaultScenes: ReadonlyMap<LabKind, Scene>;
}

/** A new lab, and what became of its autosaved scene (the studio reports it). */
export interface LabStartup {
  readonly lab: Lab;
  readonly restored: Restored<Scene>["kind"];
  readonly restoreError?: Error;
}

/** Creates one lab; each lab module exports one (labs/registry.ts lists them). */
export type LabFactory = (context: LabContext) => LabStartup;
