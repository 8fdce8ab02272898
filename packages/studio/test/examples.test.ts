/**
 * The studio's Examples (src/examples.ts): listed from the file names without reading the files,
 * fetched when opened. Every examples/*.json a lab opens is listed under the lab its name says,
 * and opening it gives core's parse of the file, of that kind; the four default examples are
 * parsed at start, in the first chunk.
 */
import { readdirSync, readFileSync } from "node:fs";
import { fileURLToPath } from "node:url";
import { parseScene } from "@animlab/core";
import { describe, expect, it } from "vitest";
import { DEFAULT_EXAMPLE_IDS, exampleKind, loadExamples } from "../src/examples.js";
import { LAB_KINDS } from "../src/state/editableScene.js";

const EXAMPLES = fileURLToPath(new URL("../../../examples/", import.meta.url));
const ids = readdirSync(EXAMPLES)
  .filter((name) => name.endsWith(".json"))
  .map((name) => name.slice(0, -".json".length));

describe("the studio's examples", () => {
  const { examples, defaults, errors } = loadExamples();

  it("lists every example file under the lab its name says, each lab's default first", () => {
    expect(ids.length).toBeGreaterThanOrEqual(20);
    expect(examples.map((example) => example.id).sort()).toEqual([...ids].sort());
    for (const example of examples) expect(example.kind).toBe(example.id.split("-")[0]);
    for (const kind of LAB_KINDS) {
      expect(examples.find((example) => example.kind === kind)?.id).toBe(DEFAULT_EXAMPLE_IDS[kind]);
    }
    expect(exampleKind("not-a-lab")).toBeNull();
    expect(exampleKind("motion-car-road")).toBe("motion");
  });

  it("opens each example as core parses its file, of the kind its name says", async () => {
    for (const example of examples) {
      const scene = await example.load();
      const json: unknown = JSON.parse(readFileSync(`${EXAMPLES}${example.id}.json`, "utf8"));
      expect(scene, example.id).toEqual(parseScene(json, `${example.id}.json`));
      expect(scene.kind).toBe(example.kind);
    }
  });

  it("parses the four default examples at start", () => {
    expect(errors).toEqual([]);
    expect([...defaults.keys()].sort()).toEqual([...LAB_KINDS].sort());
    for (const kind of LAB_KINDS) {
      const json: unknown = JSON.parse(readFileSync(`${EXAMPLES}${DEFAULT_EXAMPLE_IDS[kind]}.json`, "utf8"));
      expect(defaults.get(kind)).toEqual(parseScene(json, `${DEFAULT_EXAMPLE_IDS[kind]}.json`));
    }
  });
});
