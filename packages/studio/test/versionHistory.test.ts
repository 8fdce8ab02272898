import fc from "fast-check";
import { describe, expect, it } from "vitest";
import { PATH_SCENE_MODEL } from "../src/labs/pathSceneModel.js";
import { textDigest } from "../src/state/autosaveRecord.js";
import { SceneStore } from "../src/state/sceneStore.js";
import { MemoryVersionBackend, VersionHistory } from "../src/state/versionHistory.js";
import {
  HOUR_MS,
  KEEP_HOURLY_MS,
  RECENT_VERSIONS,
  retainedVersions,
  VERSION_BUDGET_BYTES,
  type VersionEntry,
  versionBytes,
} from "../src/state/versionRetention.js";

const T0 = Date.UTC(2026, 11, 1, 9, 0, 0);

/** A scene text of about `size` characters, distinct for each `i`. */
function sceneText(i: number, size: number): string {
  return JSON.stringify({ version: 1, kind: "path", edit: i, pad: "x".repeat(Math.max(0, size - 40)) });
}

describe("version history", () => {
  it("stays within its budget over 10,000 edits, keeps the last 50 and one per hour for a week", async () => {
    let now = T0;
    const backend = new MemoryVersionBackend();
    const history = new VersionHistory(backend, () => now);
    const made: { savedAt: number; digest: string }[] = [];
    for (let i = 0; i < 10_000; i++) {
      now = T0 + i * 60_000; // one edit a minute: 10,000 edits span 6.9 days
      const scene = sceneText(i, 300 + (i % 7) * 50);
      await history.add("path", { scene, view: '{"scale":1,"offsetX":0,"offsetY":0}' });
      made.push({ savedAt: now, digest: textDigest(scene) });
      if (i % 250 === 0 || i === 9_999) {
        const index = await backend.list("path");
        expect(backend.storedBytes("path")).toBeLessThanOrEqual(VERSION_BUDGET_BYTES);
        expect(backend.recordCount("path")).toBe(index.length);
      }
    }
    const index = await backend.list("path");
    // Small scenes: the budget does not bind, so the policy alone decides.
    const kept = new Set(index.map((entry) => entry.digest));
    for (const recent of made.slice(-RECENT_VERSIONS)) expect(kept.has(recent.digest)).toBe(true);
    const hours = new Map<number, string>();
    for (const edit of made)
      if (now - edit.savedAt <= KEEP_HOURLY_MS) hours.set(Math.floor(edit.savedAt / HOUR_MS), edit.digest);
    for (const digest of hours.values()) expect(kept.has(digest)).toBe(true);
    expect(index.length).toBe(
      new Set([...made.slice(-RECENT_VERSIONS).map((m) => m.digest), ...hours.values()]).size,
    );
    expect(index.length).toBeLessThanOrEqual(RECENT_VERSIONS + 7 * 24 + 1);
  });

  it("with large scenes the budget binds: never over it, the newest always kept", async () => {
    let now = T0;
    const backend = new MemoryVersionBackend();
    const history = new VersionHistory(backend, () => now);
    for (let i = 0; i < 400; i++) {
      now = T0 + i * 10_000;
      const scene = sceneText(i, 150_000 + (i % 5) * 20_000); // 0.3-0.46 MB each
      const id = await history.add("ffd", { scene, view: null });
      expect(id).not.toBeNull();
      expect(backend.storedBytes("ffd")).toBeLessThanOrEqual(VERSION_BUDGET_BYTES);
      const index = await backend.list("ffd");
      expect(index[index.length - 1]?.id).toBe(id);
    }
    // A state larger than the whole budget is not kept (and nothing else is dropped for it).
    const before = backend.recordCount("ffd");
    expect(await history.add("ffd", { scene: "y".repeat(VERSION_BUDGET_BYTES), view: null })).toBeNull();
    expect(backend.recordCount("ffd")).toBe(before);
  });

  it("a state equal to the newest version is not kept twice; a pinned copy is", async () => {
    const history = new VersionHistory(new MemoryVersionBackend(), () => T0);
    expect(await history.add("path", { scene: "a", view: null })).not.toBeNull();
    expect(await history.add("path", { scene: "a", view: null })).toBeNull();
    expect(
      await history.add("path", { scene: "a", view: null, label: "Your copy", pinned: true }),
    ).not.toBeNull();
    const list = await history.list("path");
    expect(list.map((entry) => entry.label ?? null)).toEqual(["Your copy", null]);
    expect(await history.read("path", list[1]!.id)).toEqual({ scene: "a", view: null });
  });

  it("retainedVersions: a subset in order, within budget; the newest 50 when the budget allows", () => {
    const entries = fc
      .array(
        fc.record({
          gap: fc.integer({ min: 1, max: 3 * HOUR_MS }),
          bytes: fc.integer({ min: 300, max: 200_000 }),
          pinned: fc.boolean(),
        }),
        { maxLength: 400 },
      )
      .map((rows) => {
        let t = T0;
        return rows.map((row, i): VersionEntry => {
          t += row.gap;
          return {
            id: String(i),
            savedAt: t,
            bytes: row.bytes,
            digest: String(i),
            ...(row.pinned ? { pinned: true } : {}),
          };
        });
      });
    fc.assert(
      fc.property(
        entries,
        fc.integer({ min: 0, max: 2 * KEEP_HOURLY_MS }),
        fc.integer({ min: 100_000, max: 8_000_000 }),
        (list, after, budget) => {
          const now = (list[list.length - 1]?.savedAt ?? T0) + after;
          const kept = retainedVersions(list, now, budget);
          const positions = kept.map((entry) => list.indexOf(entry));
          expect(positions.every((p, i) => p >= 0 && (i === 0 || p > positions[i - 1]!))).toBe(true);
          expect(kept.reduce((sum, entry) => sum + entry.bytes, 0)).toBeLessThanOrEqual(budget);
          // Without the budget binding, the policy alone: the newest 50 are all kept.
          if (fitsAll(list, now, budget)) {
            expect(kept).toEqual(retainedVersions(list, now, Number.POSITIVE_INFINITY));
            for (const entry of list.slice(-RECENT_VERSIONS)) expect(kept).toContain(entry);
          } else if (list.length > 0)
            expect(kept.length === 0 || kept[kept.length - 1] === list[list.length - 1]).toBe(true);
        },
      ),
      { numRuns: 300 },
    );
  });

  it("versionBytes counts 2 bytes per code unit plus the entry", () => {
    expect(versionBytes("abcd", null)).toBe(8 + 256);
    expect(versionBytes("ab", "cd")).toBe(8 + 256);
  });

  it("restoring a version is one undoable step: undo returns to the state before", async () => {
    const history = new VersionHistory(new MemoryVersionBackend(), () => T0);
    const first = PATH_SCENE_MODEL.parse({
      version: 1,
      kind: "path",
      title: "Before",
      path: {
        points: [
          [0, 0],
          [100, 0],
          [100, 100],
          [0, 100],
        ],
      },
    });
    const store = new SceneStore(
      { scene: first, view: PATH_SCENE_MODEL.fittedView(first) },
      PATH_SCENE_MODEL,
    );
    const id = await history.add("path", { scene: JSON.stringify(store.scene), view: null });
    const edited = {
      ...first,
      title: "Edited",
      path: { ...first.path, points: [...first.path.points, [50, 150]] },
    };
    expect(store.propose(edited).ok).toBe(true);
    const current = store.scene;
    const record = await history.read("path", id!);
    expect(store.propose(JSON.parse(record!.scene), { refit: true }).ok).toBe(true);
    expect(store.scene).toEqual(first);
    expect(store.undo()).toBe(true);
    expect(store.scene).toBe(current);
    expect(store.redo()).toBe(true);
    expect(store.scene).toEqual(first);
  });
});

/** Every entry the policy would keep fits the budget (so none was dropped for bytes). */
function fitsAll(list: readonly VersionEntry[], now: number, budget: number): boolean {
  return retainedVersions(list, now, Number.POSITIVE_INFINITY).reduce((s, e) => s + e.bytes, 0) <= budget;
}
