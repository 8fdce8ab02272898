import { Emitter } from "./emitter.js";

/** A lab's save as another tab announces it: the scene text, its view and its revision. */
export interface SaveNotice {
  readonly type: "saved";
  /** The scene's storage key (one per lab, autosave.ts). */
  readonly key: string;
  readonly scene: string;
  readonly view: string | null;
  /** The revision record's text (autosaveRecord.ts). */
  readonly revision: string;
  readonly tab: string;
}

/**
 * A tab closed while its question about another tab's save was unanswered: its unsaved scene,
 * so that a tab still open keeps it as a version and says so (autosave.ts).
 */
export interface ClosedNotice {
  readonly type: "closed";
  /** The scene's storage key (one per lab). */
  readonly key: string;
  readonly scene: string;
  readonly view: string | null;
  readonly tab: string;
}

/** Name of the BroadcastChannel every tab of the studio (same origin) shares. */
export const TAB_CHANNEL = "animlab.autosave.v1";

/** This page's id: new for every page load, so two tabs (or a reload) never share one. */
export const TAB_ID: string =
  typeof crypto !== "undefined" && "randomUUID" in crypto
    ? crypto.randomUUID()
    : `${Date.now().toString(36)}-${Math.random().toString(36).slice(2)}`;

/**
 * Tells the studio's other tabs about this tab's saves and hears theirs: a BroadcastChannel
 * where the browser has one (every current browser), else the `storage` event, which fires
 * in the other tabs when a tab writes the localStorage mirror (only the scene's key is
 * announced then; the receiver reads the rest from localStorage).
 */
export class TabSync {
  /** Another tab saved a lab (never fired for this tab's own saves). */
  readonly received = new Emitter<SaveNotice>();
  /** Another tab closed with a conflict unanswered (BroadcastChannel only). */
  readonly closed = new Emitter<ClosedNotice>();
  private readonly channel: BroadcastChannel | null;

  constructor(private readonly local: Storage | null) {
    this.channel = typeof BroadcastChannel === "undefined" ? null : new BroadcastChannel(TAB_CHANNEL);
    if (this.channel) {
      this.channel.onmessage = (event: MessageEvent<unknown>) => {
        const notice = asNotice(event.data);
        if (notice && notice.tab !== TAB_ID) this.received.emit(notice);
        const closed = asClosedNotice(event.data);
        if (closed && closed.tab !== TAB_ID) this.closed.emit(closed);
      };
    } else if (typeof window !== "undefined") {
      window.addEventListener("storage", (event) => this.fromStorageEvent(event));
    }
  }

  announce(notice: Omit<SaveNotice, "type" | "tab">): void {
    this.channel?.postMessage({ type: "saved", tab: TAB_ID, ...notice } satisfies SaveNotice);
  }

  /** Tells the other tabs that this tab closes with `notice.scene` unsaved (its conflict unanswered). */
  announceClosed(notice: Omit<ClosedNotice, "type" | "tab">): void {
    this.channel?.postMessage({ type: "closed", tab: TAB_ID, ...notice } satisfies ClosedNotice);
  }

  private fromStorageEvent(event: StorageEvent): void {
    if (!event.key?.endsWith(".rev") || event.newValue === null || !this.local) return;
    const key = event.key.slice(0, -".rev".length);
    const scene = this.local.getItem(key);
    if (scene === null) return;
    const tab = (() => {
      try {
        return String((JSON.parse(event.newValue) as { tab?: unknown }).tab ?? "");
      } catch {
        return "";
      }
    })();
    if (tab === TAB_ID) return;
    this.received.emit({ type: "saved", key, scene, view: null, revision: event.newValue, tab });
  }
}

function asNotice(data: unknown): SaveNotice | undefined {
  if (typeof data !== "object" || data === null) return undefined;
  const { type, key, scene, view, revision, tab } = data as Record<string, unknown>;
  if (type !== "saved" || typeof key !== "string" || typeof scene !== "string") return undefined;
  if (typeof revision !== "string" || typeof tab !== "string") return undefined;
  return { type, key, scene, view: typeof view === "string" ? view : null, revision, tab };
}

function asClosedNotice(data: unknown): ClosedNotice | undefined {
  if (typeof data !== "object" || data === null) return undefined;
  const { type, key, scene, view, tab } = data as Record<string, unknown>;
  if (type !== "closed" || typeof key !== "string" || typeof scene !== "string" || typeof tab !== "string")
    return undefined;
  return { type, key, scene, view: typeof view === "string" ? view : null, tab };
}
