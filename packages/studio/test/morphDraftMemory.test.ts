import { describe, expect, it } from "vitest";
import { DRAFT_STORAGE_KEY, parseDraft, readSavedDraft, writeSavedDraft } from "../src/morph/draftMemory.js";

// The New scene's outlines kept beside the autosave (morph/draftMemory.ts): what is written is
// read back, and what this lab did not write (not JSON, a point that is no point, two outlines,
// an open one) is not taken for a draft.

/** A Storage over a Map (getItem/setItem/removeItem), refusing writes when `full`. */
function memoryStorage(full = false): Storage {
  const items = new Map<string, string>();
  return {
    get length() {
      return items.size;
    },
    clear: () => items.clear(),
    getItem: (key) => items.get(key) ?? null,
    key: (index) => [...items.keys()][index] ?? null,
    removeItem: (key) => void items.delete(key),
    setItem: (key, value) => {
      if (full) throw new DOMException("full", "QuotaExceededError");
      items.set(key, value);
    },
  };
}

const triangle: [number, number][] = [
  [0, 0],
  [100.5, -2.25],
  [50, 1e-7],
];

describe("the Morph lab's New scene draft across a reload", () => {
  it("reads back the outlines written, and nothing once removed", () => {
    const storage = memoryStorage();
    expect(readSavedDraft(storage)).toBeNull();
    expect(writeSavedDraft(storage, [triangle])).toBe(true);
    expect(readSavedDraft(storage)).toEqual([triangle]);
    expect(writeSavedDraft(storage, [])).toBe(true);
    expect(readSavedDraft(storage)).toEqual([]);
    expect(writeSavedDraft(storage, null)).toBe(true);
    expect(storage.getItem(DRAFT_STORAGE_KEY)).toBeNull();
    expect(readSavedDraft(storage)).toBeNull();
  });

  it("refuses what is not a draft of one closed outline of finite points", () => {
    expect(parseDraft("{")).toBeNull();
    expect(parseDraft("null")).toBeNull();
    expect(parseDraft(JSON.stringify({ shapes: "x" }))).toBeNull();
    expect(parseDraft(JSON.stringify({ shapes: [triangle, triangle] }))).toBeNull();
    expect(parseDraft(JSON.stringify({ shapes: [triangle.slice(0, 2)] }))).toBeNull();
    expect(parseDraft(JSON.stringify({ shapes: [[...triangle, [1, "2"]]] }))).toBeNull();
    expect(parseDraft(JSON.stringify({ shapes: [[...triangle, [1, 2, 3]]] }))).toBeNull();
    expect(parseDraft('{"shapes":[[[0,0],[1,0],[1e999,1]]]}')).toBeNull();
    expect(parseDraft(JSON.stringify({ shapes: [triangle] }))).toEqual([triangle]);
  });

  it("says when storage refuses the draft (it stays in memory)", () => {
    const full = memoryStorage(true);
    expect(writeSavedDraft(full, [triangle])).toBe(false);
    expect(readSavedDraft(full)).toBeNull();
  });
});
