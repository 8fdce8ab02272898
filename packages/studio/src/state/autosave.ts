import type { Scene, ViewTransform } from "@animlab/core";
import { t } from "../i18n/index.js";
import { type AutosaveRevision, parseRevision, revisionKey, textDigest } from "./autosaveRecord.js";
import { type GuardedOutcome, IndexedDbStorage } from "./indexedDbStorage.js";
import type { SceneModel } from "./sceneModel.js";
import type { SceneStore, Snapshot } from "./sceneStore.js";
import { type ClosedNotice, type SaveNotice, TAB_ID, type TabSync } from "./tabSync.js";
import type { NewVersion, VersionHistory } from "./versionHistory.js";

/**
 * Storage key of a lab's autosaved scene (core's scene format v1, as JSON). The Path lab
 * keeps the key the studio had before it had labs, so earlier autosaves still restore.
 */
export function sceneStorageKey(kind: Scene["kind"]): string {
  return kind === "path" ? "animlab.scene.v1" : `animlab.scene.v1.${kind}`;
}

/** The 2D view transform a lab's scene was being edited in, so a reload looks the same. */
export function viewStorageKey(kind: Scene["kind"]): string {
  return kind === "path" ? "animlab.studio.view.v1" : `animlab.studio.view.v1.${kind}`;
}

export type Restored<S extends Scene> =
  | { kind: "none" }
  | { kind: "restored"; scene: S; view: ViewTransform | undefined; text: string }
  | { kind: "invalid"; error: Error };

/** A lab's autosaved scene, if there is one and core accepts it. */
export function restoreAutosave<S extends Scene>(storage: Storage, model: SceneModel<S>): Restored<S> {
  let text: string | null;
  try {
    text = storage.getItem(sceneStorageKey(model.kind));
  } catch (error) {
    return { kind: "invalid", error: asError(error) };
  }
  if (text === null) return { kind: "none" };
  let json: unknown;
  try {
    json = JSON.parse(text);
  } catch (error) {
    return {
      kind: "invalid",
      error: new Error(t("studio:storage.autosaveNotJson", { message: asError(error).message })),
    };
  }
  try {
    const scene = model.parse(json, t("studio:storage.autosavedScene"));
    return { kind: "restored", scene, view: readView(storage.getItem(viewStorageKey(model.kind))), text };
  } catch (error) {
    return { kind: "invalid", error: asError(error) };
  }
}

function readView(text: string | null): ViewTransform | undefined {
  if (text === null) return undefined;
  try {
    const value: unknown = JSON.parse(text);
    if (typeof value !== "object" || value === null) return undefined;
    const { scale, offsetX, offsetY } = value as Record<string, unknown>;
    if (typeof scale !== "number" || !(scale > 0) || !Number.isFinite(scale)) return undefined;
    if (typeof offsetX !== "number" || !Number.isFinite(offsetX)) return undefined;
    if (typeof offsetY !== "number" || !Number.isFinite(offsetY)) return undefined;
    return { scale, offsetX, offsetY };
  } catch {
    return undefined; // an unreadable view is simply refitted
  }
}

/** What the user chose when another tab saved over this tab's unsaved changes. */
export type ConflictChoice = "theirs" | "mine" | "both";

/** Another tab's save that met this tab's unsaved changes (the user is asked what to keep). */
export interface AutosaveConflict {
  readonly labTitle: string;
  /** When the other tab saved (ms since the epoch). */
  readonly theirsSavedAt: number;
}

export interface AutosaveOptions {
  /** "Path lab": named in the conflict question. */
  readonly labTitle: string;
  /** Something the user should know that is not about storage (an unreadable other tab's scene). */
  readonly onError: (error: Error) => void;
  /** Storage stopped (false, with why) or started again (true) taking this lab's saves. */
  readonly onStorageHealth?: (ok: boolean, error?: Error) => void;
  /** This tab took another tab's save (it had not edited since). */
  readonly onFollowed?: () => void;
  readonly tabs?: TabSync | null;
  readonly versions?: VersionHistory | null;
  /** Asks the user; without it, both are kept (theirs shown, mine a pinned version). */
  readonly resolveConflict?: (conflict: AutosaveConflict) => Promise<ConflictChoice>;
  readonly delayMs?: number;
}

/** A save as stored: the scene text, its view text and revision. */
interface Head {
  readonly scene: string;
  readonly view: string | null;
  readonly revision: AutosaveRevision;
}

/**
 * Writes a lab's scene to the studio's storage after every complete edit at once (one click,
 * one typed value, the end of a drag, an undo; SceneStore.settled), inside a gesture at most
 * every 250 ms, and at once when the page is hidden or unloaded, as revisions shared by every tab of the browser:
 *
 * - every save carries the next revision of the lab and is written only if the stored revision
 *   is still the one this tab's scene came from (IndexedDbStorage.writeGuarded, one
 *   transaction with the scene); so no tab overwrites a save it has not seen;
 * - every save is announced to the other tabs (tabSync.ts); a tab that has not edited since
 *   its last save follows (takes the new scene as an undo step); a tab with unsaved changes,
 *   or whose write met a newer revision, asks the user: take theirs, keep mine (theirs is
 *   kept as a version) or keep both (mine becomes a pinned version, theirs is shown);
 * - every distinct saved state is kept in the lab's version history (versionHistory.ts).
 *
 * If storage refuses (quota, private mode), the scene stays in memory, `onStorageHealth(false)`
 * tells the studio, and the next change or page hide tries again.
 */
export class Autosave<S extends Scene> {
  private timer: number | undefined;
  private pending: Snapshot<S> | undefined;
  private readonly sceneKey: string;
  private readonly viewKey: string;
  private readonly revKey: string;
  /** The stored revision this tab's scene comes from. */
  private base: number;
  /** The scene text at `base` (null: nothing of this tab's is known to be stored). */
  private savedScene: string | null;
  private savedView: string | null = null;
  /** Another tab's save waiting for the user's choice (autosave pauses meanwhile). */
  private conflict: Head | null = null;
  /** This tab's scene text kept as a version when the conflict opened. */
  private keptAtConflict: string | null = null;
  private failing = false;
  /** Another tab's scene is being taken (follow): that change is stored already, not ours to write. */
  private following = false;
  private readonly delayMs: number;

  constructor(
    private readonly store: SceneStore<S>,
    private readonly storage: Storage,
    private readonly options: AutosaveOptions,
    restoredScene: string | null = null,
  ) {
    this.delayMs = options.delayMs ?? 250;
    this.sceneKey = sceneStorageKey(store.model.kind);
    this.viewKey = viewStorageKey(store.model.kind);
    this.revKey = revisionKey(this.sceneKey);
    this.base = parseRevision(readItem(storage, this.revKey))?.rev ?? 0;
    this.savedScene = restoredScene;
    this.savedView = readItem(storage, this.viewKey);
    store.changed.on((snapshot) => this.schedule(snapshot));
    // A complete edit is written at once, so a crash can lose at most the edit being saved;
    // only the changes inside a gesture (a drag's moves) wait for the timer.
    store.settled.on(() => {
      if (!this.following) this.flush();
    });
    if (storage instanceof IndexedDbStorage) {
      storage.failed.on((error) => this.health(false, error));
      // A copy that lost at start-up (another tab's unconfirmed save) is kept as a version.
      for (const copy of storage.displaced)
        if (copy.key === this.sceneKey)
          this.keep({
            scene: copy.scene,
            view: null,
            label: t("studio:versionLabels.olderCopy"),
            pinned: true,
          });
    }
    options.tabs?.received.on((notice) => this.received(notice));
    options.tabs?.closed.on((notice) => void this.otherTabClosed(notice));
    const flush = () => this.flush();
    window.addEventListener("pagehide", () => {
      flush();
      this.closingInConflict();
    });
    window.addEventListener("beforeunload", flush);
    document.addEventListener("visibilitychange", () => {
      if (document.visibilityState === "hidden") flush();
    });
  }

  /** The latest change has not been written yet. */
  get dirty(): boolean {
    return this.pending !== undefined;
  }

  /**
   * Closing the tab now could lose work: a conflict is waiting for the user, or storage refused
   * the last save (the scene lives in this tab only).
   */
  get atRisk(): boolean {
    return this.conflict !== null || this.failing;
  }

  /** Storage refuses this lab's saves. */
  get storageFailing(): boolean {
    return this.failing;
  }

  /** The stored revision this tab's scene comes from (0 before the first save). */
  get revision(): number {
    return this.base;
  }

  /** Keeps the current state as a version (e.g. before a file is opened over it). */
  keepCurrent(label: string): Promise<string | null> {
    const { scene, view } = this.store.snapshot;
    return this.keep({ scene: JSON.stringify(scene), view: JSON.stringify(view), label, pinned: true });
  }

  private schedule(snapshot: Snapshot<S>): void {
    this.pending = snapshot;
    if (this.timer !== undefined || this.conflict) return;
    this.timer = window.setTimeout(() => this.flush(), this.delayMs);
  }

  flush(): void {
    if (this.timer !== undefined) window.clearTimeout(this.timer);
    this.timer = undefined;
    const snapshot = this.pending;
    if (!snapshot || this.conflict) return; // a conflict keeps the change until the user chooses
    this.pending = undefined;
    const scene = JSON.stringify(snapshot.scene);
    const view = JSON.stringify(snapshot.view);
    if (scene === this.savedScene) {
      if (view !== this.savedView) this.writeView(view);
      return;
    }
    const revision: AutosaveRevision = {
      rev: this.base + 1,
      tab: TAB_ID,
      savedAt: Date.now(),
      digest: textDigest(scene),
    };
    const expectedRev = this.base;
    this.base = revision.rev;
    this.savedScene = scene;
    this.savedView = view;
    const values: [string, string][] = [
      [this.revKey, JSON.stringify(revision)],
      [this.sceneKey, scene],
      [this.viewKey, view],
    ];
    void this.write(values, expectedRev).then((outcome) =>
      this.settle(outcome, { scene, view, revision }, snapshot),
    );
  }

  private write(values: readonly [string, string][], expectedRev: number): Promise<GuardedOutcome> {
    const { storage } = this;
    if (storage instanceof IndexedDbStorage)
      return storage.writeGuarded(values, { key: this.revKey, expectedRev, sceneKey: this.sceneKey });
    // localStorage alone: its value is shared by the tabs, so read the revision, then write.
    try {
      const stored = parseRevision(storage.getItem(this.revKey));
      if ((stored?.rev ?? 0) !== expectedRev)
        return Promise.resolve({
          kind: "conflict",
          scene: storage.getItem(this.sceneKey) ?? "",
          revision: stored,
        });
      for (const [key, value] of values) storage.setItem(key, value);
      return Promise.resolve({ kind: "written" });
    } catch (error) {
      return Promise.resolve({
        kind: "failed",
        error: new Error(t("studio:storage.localStorageFailed", { message: describe(error) })),
      });
    }
  }

  private settle(outcome: GuardedOutcome, head: Head, snapshot: Snapshot<S>): void {
    if (outcome.kind === "written") {
      this.health(true);
      this.options.tabs?.announce({
        key: this.sceneKey,
        scene: head.scene,
        view: head.view,
        revision: JSON.stringify(head.revision),
      });
      this.keep({ scene: head.scene, view: head.view });
      return;
    }
    if (outcome.kind === "failed") {
      if (this.base === head.revision.rev) {
        this.base = head.revision.rev - 1;
        this.savedScene = null; // the next change (or page hide) writes again
      }
      if (!this.pending) this.pending = snapshot;
      this.health(false, outcome.error);
      return;
    }
    const theirs = outcome.revision;
    if (theirs && theirs.tab === TAB_ID && theirs.digest === head.revision.digest) return; // ours after all
    if (!theirs) {
      this.options.onError(new Error(t("studio:storage.revisionUnreadable", { lab: this.options.labTitle })));
      return;
    }
    const stored: Head = { scene: outcome.scene, view: null, revision: theirs };
    // The map and the mirror hold our refused save: put the stored one back.
    if (this.storage instanceof IndexedDbStorage)
      this.storage.adopt([
        [this.revKey, JSON.stringify(theirs)],
        [this.sceneKey, stored.scene],
      ]);
    this.open(stored);
  }

  /** Another tab saved a lab. */
  private received(notice: SaveNotice): void {
    if (notice.key !== this.sceneKey) return;
    const revision = parseRevision(notice.revision);
    if (!revision || revision.rev <= this.base) return; // an older save, or one we know
    const theirs: Head = { scene: notice.scene, view: notice.view, revision };
    if (this.storage instanceof IndexedDbStorage)
      this.storage.adopt([
        [this.revKey, notice.revision],
        [this.sceneKey, notice.scene],
        ...(notice.view !== null ? ([[this.viewKey, notice.view]] as [string, string][]) : []),
      ]);
    if (this.conflict) {
      this.conflict = theirs; // the user's choice applies to the newest of theirs
      return;
    }
    const edited = this.pending !== undefined && JSON.stringify(this.pending.scene) !== this.savedScene;
    if (edited) this.open(theirs);
    else this.follow(theirs);
  }

  /** Takes `theirs` as this tab's scene (an undo step), as saved: nothing is written back. */
  private follow(theirs: Head): boolean {
    this.base = theirs.revision.rev;
    this.savedScene = theirs.scene;
    this.pending = undefined;
    if (this.timer !== undefined) window.clearTimeout(this.timer);
    this.timer = undefined;
    let json: unknown;
    try {
      json = JSON.parse(theirs.scene);
    } catch (error) {
      this.options.onError(
        new Error(
          t("studio:storage.otherTabNotJson", { lab: this.options.labTitle, message: describe(error) }),
        ),
      );
      return false;
    }
    this.following = true;
    let result: ReturnType<SceneStore<S>["propose"]>;
    try {
      result = this.store.propose(json);
    } finally {
      this.following = false;
    }
    if (!result.ok) {
      this.options.onError(
        new Error(
          t("studio:storage.otherTabRefused", { lab: this.options.labTitle, message: result.error.message }),
        ),
      );
      return false;
    }
    this.pending = undefined; // the change the proposal scheduled is the stored scene
    this.options.onFollowed?.();
    return true;
  }

  private open(theirs: Head): void {
    if (this.timer !== undefined) window.clearTimeout(this.timer);
    this.timer = undefined;
    if (!this.pending) this.pending = this.store.snapshot;
    this.conflict = theirs;
    // Kept at once: closing the tab before answering loses nothing either.
    const mine = this.store.snapshot;
    this.keptAtConflict = JSON.stringify(mine.scene);
    void this.keep({
      scene: JSON.stringify(mine.scene),
      view: JSON.stringify(mine.view),
      label: t("studio:versionLabels.mineWhenTheySaved"),
      pinned: true,
    });
    const ask =
      this.options.resolveConflict?.({
        labTitle: this.options.labTitle,
        theirsSavedAt: theirs.revision.savedAt,
      }) ?? Promise.resolve<ConflictChoice>("both");
    void ask.then((choice) => this.choose(choice));
  }

  /**
   * The page goes away with the conflict unanswered: this tab's scene (changed since the
   * conflict opened, e.g. by a drag that went on under the question, or not) is kept as a
   * version again if it changed, and handed to the tabs still open, which keep it too and say so
   * (otherTabClosed): the version this tab starts writing now may not finish as the page closes.
   */
  private closingInConflict(): void {
    if (!this.conflict) return;
    const mine = this.store.snapshot;
    const scene = JSON.stringify(mine.scene);
    const view = JSON.stringify(mine.view);
    if (scene !== this.keptAtConflict) {
      this.keptAtConflict = scene;
      void this.keep({ scene, view, label: t("studio:versionLabels.mineWhenTheySaved"), pinned: true });
    }
    this.options.tabs?.announceClosed({ key: this.sceneKey, scene, view });
  }

  /**
   * Another tab closed before its question about a save was answered: its unsaved scene is kept
   * as a pinned version here (unless the history already holds that state, or it is this tab's
   * own scene), and the user is told where to find it.
   */
  private async otherTabClosed(notice: ClosedNotice): Promise<void> {
    if (notice.key !== this.sceneKey) return;
    if (notice.scene === JSON.stringify(this.store.snapshot.scene)) return; // nothing of theirs is lost
    const versions = this.options.versions;
    if (versions) {
      const digest = textDigest(notice.scene);
      const known = (await versions.list(this.store.model.kind)).some((entry) => entry.digest === digest);
      if (!known)
        await this.keep({
          scene: notice.scene,
          view: notice.view,
          label: t("studio:versionLabels.closedTab"),
          pinned: true,
        });
    }
    this.options.onError(new Error(t("studio:storage.closedTabKept", { lab: this.options.labTitle })));
  }

  private choose(choice: ConflictChoice): void {
    const theirs = this.conflict;
    if (!theirs) return;
    this.conflict = null;
    this.keptAtConflict = null;
    const mine = this.store.snapshot;
    const mineText = { scene: JSON.stringify(mine.scene), view: JSON.stringify(mine.view) };
    this.base = theirs.revision.rev;
    this.savedScene = theirs.scene;
    if (choice === "mine") {
      this.keep({
        scene: theirs.scene,
        view: theirs.view,
        label: t("studio:versionLabels.theirsKept"),
        pinned: true,
      });
      this.pending = mine;
      this.flush();
      return;
    }
    if (choice === "both")
      this.keep({ ...mineText, label: t("studio:versionLabels.yourCopy"), pinned: true });
    if (!this.follow(theirs)) {
      this.pending = mine; // theirs unreadable: keep mine
      this.flush();
    }
  }

  private writeView(view: string): void {
    try {
      this.storage.setItem(this.viewKey, view);
      this.savedView = view;
    } catch (error) {
      this.health(false, new Error(t("studio:storage.viewFailed", { message: describe(error) })));
    }
  }

  private keep(version: NewVersion): Promise<string | null> {
    return this.options.versions?.add(this.store.model.kind, version) ?? Promise.resolve(null);
  }

  private health(ok: boolean, error?: Error): void {
    if (ok === !this.failing) return;
    this.failing = !ok;
    this.options.onStorageHealth?.(ok, error);
  }
}

function readItem(storage: Storage, key: string): string | null {
  try {
    return storage.getItem(key);
  } catch {
    return null;
  }
}

function describe(error: unknown): string {
  if (typeof DOMException !== "undefined" && error instanceof DOMException)
    return `${error.name}: ${error.message}`;
  return error instanceof Error ? error.message : String(error);
}

function asError(error: unknown): Error {
  return error instanceof Error ? error : new Error(String(error));
}
