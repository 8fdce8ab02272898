import { type FfdScene, FreeFormDeformation, parseSceneOfKind } from "@animlab/core";
import { describe, expect, it } from "vitest";
import {
  LATTICE_PRESETS,
  latticePresetOf,
  withDivisions,
  withLatticeFitted,
} from "../src/ffd/ffdSceneEdits.js";

/** The FFD lab's lattice presets and Fit to mesh (ffdSceneEdits.ts), checked by core's schema. */

function scene(lattice: Record<string, unknown>): FfdScene {
  return parseSceneOfKind(
    { version: 2, kind: "ffd", mesh: { type: "builtin", name: "cylinder" }, lattice },
    "ffd",
  );
}

describe("lattice presets", () => {
  it("the course's example has (l + 1)(m + 1)(n + 1) = 24 control points; the cubes 2³ … 5³", () => {
    const counts = Object.values(LATTICE_PRESETS).map(([l, m, n]) => (l + 1) * (m + 1) * (n + 1));
    expect(counts).toEqual([24, 8, 27, 64, 125]);
    for (const [name, divisions] of Object.entries(LATTICE_PRESETS)) {
      const preset = withDivisions(scene({ divisions: [2, 2, 2] }), [...divisions]);
      expect(latticePresetOf(parseSceneOfKind(preset, "ffd"))).toBe(name);
      const ffd = new FreeFormDeformation({
        origin: [0, 0, 0],
        s: [1, 0, 0],
        t: [0, 1, 0],
        u: [0, 0, 1],
        l: divisions[0],
        m: divisions[1],
        n: divisions[2],
      });
      expect(ffd.controlPointCount).toBe((divisions[0] + 1) * (divisions[1] + 1) * (divisions[2] + 1));
    }
    expect(latticePresetOf(scene({ divisions: [2, 4, 2] }))).toBeNull();
  });

  it("Fit to mesh drops an explicit frame and keeps (or sets) the margin", () => {
    const framed = scene({ frame: { origin: [0, 0, 0], s: [2, 0, 0], t: [0, 3, 0], u: [0, 0, 1] } });
    const fitted = parseSceneOfKind(withLatticeFitted(framed), "ffd");
    expect(fitted.lattice.frame).toBeUndefined();
    expect(fitted.lattice.fit).toEqual({ margin: 0.05 });
    const margin = parseSceneOfKind(withLatticeFitted(scene({ fit: { margin: 0.2 } })), "ffd");
    expect(margin.lattice.fit).toEqual({ margin: 0.2 });
  });
});
