import { describe, expect, it } from "vitest";
import { History } from "../src/state/history.js";

describe("History", () => {
  it("undoes and redoes commits in order", () => {
    const history = new History("a");
    history.commit("b");
    history.commit("c");
    expect(history.undo()).toBe(true);
    expect(history.present).toBe("b");
    expect(history.undo()).toBe(true);
    expect(history.present).toBe("a");
    expect(history.undo()).toBe(false);
    expect(history.redo()).toBe(true);
    expect(history.present).toBe("b");
  });

  it("merges commits with the same key into one step until the group is closed", () => {
    const history = new History(0);
    for (let i = 1; i <= 5; i++) history.commit(i, { mergeKey: "drag:1" });
    history.closeGroup();
    history.commit(6, { mergeKey: "drag:1" });
    expect(history.present).toBe(6);
    history.undo();
    expect(history.present).toBe(5);
    history.undo();
    expect(history.present).toBe(0);
    expect(history.canUndo).toBe(false);
  });

  it("a different key, or none, starts a new step; a new commit clears redo", () => {
    const history = new History("x");
    history.commit("tau 1", { mergeKey: "tau" });
    history.commit("grain", { mergeKey: "grain" });
    history.commit("plain");
    history.undo();
    expect(history.canRedo).toBe(true);
    history.commit("other");
    expect(history.canRedo).toBe(false);
    history.undo();
    history.undo();
    expect(history.present).toBe("tau 1");
  });

  it("after undo, a commit with the old key does not merge into the restored snapshot", () => {
    const history = new History(0);
    history.commit(1, { mergeKey: "k" });
    history.undo();
    history.commit(2, { mergeKey: "k" });
    history.undo();
    expect(history.present).toBe(0);
  });

  it("keeps at most `limit` undo steps", () => {
    const history = new History(0, 3);
    for (let i = 1; i <= 10; i++) history.commit(i);
    let steps = 0;
    while (history.undo()) steps++;
    expect(steps).toBe(3);
    expect(history.present).toBe(7);
  });
});
