import fc from "fast-check";
import { describe, expect, it } from "vitest";
import {
  type AutosaveRevision,
  chooseStartupCopy,
  copyStanding,
  parseRevision,
  revisionKey,
  textDigest,
} from "../src/state/autosaveRecord.js";

const revision = (rev: number, scene: string, tab = "a"): AutosaveRevision => ({
  rev,
  tab,
  savedAt: 1_700_000_000_000 + rev,
  digest: textDigest(scene),
});

describe("autosave revisions", () => {
  it("textDigest: FNV-1a 32-bit with the length (published test values)", () => {
    // FNV-1a 32-bit of "" is the offset basis, of "a" is 0xe40c292c (draft-eastlake-fnv).
    expect(textDigest("")).toBe("0:811c9dc5");
    expect(textDigest("a")).toBe("1:e40c292c");
    expect(textDigest("foobar")).toBe("6:bf9cf968");
  });

  it("the revision key sits next to the scene's", () => {
    expect(revisionKey("animlab.scene.v1.motion")).toBe("animlab.scene.v1.motion.rev");
  });

  it("parseRevision reads what it wrote and refuses anything else", () => {
    fc.assert(
      fc.property(fc.nat(), fc.string(), fc.string(), (rev, tab, scene) => {
        const r = { rev, tab, savedAt: 5, digest: textDigest(scene) };
        expect(parseRevision(JSON.stringify(r))).toEqual(r);
      }),
    );
    for (const bad of [
      null,
      "",
      "{",
      "[]",
      '{"rev":-1,"tab":"a","savedAt":1,"digest":"x"}',
      '{"rev":1.5,"tab":"a","savedAt":1,"digest":"x"}',
    ])
      expect(parseRevision(bad)).toBeUndefined();
  });

  it("standing: the revision for a complete save, one less when the scene is the previous save's", () => {
    expect(copyStanding({ scene: "B", revision: revision(4, "B") })).toBe(4);
    expect(copyStanding({ scene: "A", revision: revision(4, "B") })).toBe(3);
    expect(copyStanding({ scene: "A", revision: undefined })).toBe(-1);
  });

  it("start-up: the copy of higher standing wins, the other is displaced when it differs", () => {
    const idb = { scene: "A", revision: revision(3, "A") };
    const newerMirror = { scene: "B", revision: revision(4, "B") };
    expect(chooseStartupCopy(idb, newerMirror)).toEqual({ chosen: "mirror", displaced: idb });
    // A crash between the mirror's revision write and its scene write: the IndexedDB copy wins.
    const halfMirror = { scene: "A", revision: revision(4, "B") };
    expect(chooseStartupCopy(idb, halfMirror)).toEqual({ chosen: "indexeddb", displaced: undefined });
    // Equal revisions from two tabs: IndexedDB (which refused the other tab's write) wins.
    const otherTab = { scene: "C", revision: revision(3, "C", "b") };
    expect(chooseStartupCopy(idb, otherTab)).toEqual({ chosen: "indexeddb", displaced: otherTab });
    // Before revisions: the mirror wins, as the studio always did.
    expect(
      chooseStartupCopy({ scene: "A", revision: undefined }, { scene: "B", revision: undefined }).chosen,
    ).toBe("mirror");
    expect(chooseStartupCopy(undefined, idb)).toEqual({ chosen: "mirror", displaced: undefined });
    expect(chooseStartupCopy(idb, undefined)).toEqual({ chosen: "indexeddb", displaced: undefined });
  });

  it("start-up never drops a distinct scene unseen: the loser is displaced or equal", () => {
    const copy = fc.record({
      scene: fc.constantFrom("A", "B", "C"),
      rev: fc.option(fc.nat(5), { nil: undefined }),
      of: fc.constantFrom("A", "B", "C"),
    });
    fc.assert(
      fc.property(copy, copy, (x, y) => {
        const a = { scene: x.scene, revision: x.rev === undefined ? undefined : revision(x.rev, x.of) };
        const b = { scene: y.scene, revision: y.rev === undefined ? undefined : revision(y.rev, y.of) };
        const { chosen, displaced } = chooseStartupCopy(a, b);
        const winner = chosen === "indexeddb" ? a : b;
        const loser = chosen === "indexeddb" ? b : a;
        expect(copyStanding(winner)).toBeGreaterThanOrEqual(copyStanding(loser));
        if (loser.scene !== winner.scene) expect(displaced).toBe(loser);
        else expect(displaced).toBeUndefined();
      }),
    );
  });
});
