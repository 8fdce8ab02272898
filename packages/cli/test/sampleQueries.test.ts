import { readFileSync } from "node:fs";
import { join } from "node:path";
import { describe, expect, it } from "vitest";
import { parseSceneText, samplePathQueries } from "../../core/src/index.js";
import { animlab, root } from "./runAnimlab.js";

/** `animlab sample --at-t / --at-s / --digits`: a path's points where a program asks for them. */

const referenceFile = "examples/path-reference.json";
const reference = parseSceneText(readFileSync(join(root, referenceFile), "utf8"));
if (reference.kind !== "path") throw new Error("the reference example is a path scene");

describe("animlab sample at chosen t and s", () => {
  it("prints the points at the asked t and s and the lengths, bit for bit core's", () => {
    const run = animlab(["sample", referenceFile, "--at-t", "0, 2.25,7", "--at-s", "0,100.5,900"]);
    expect(run.stderr).toBe("");
    expect(run.code).toBe(0);
    const printed = JSON.parse(run.stdout);
    const expected = samplePathQueries(reference.path, [0, 2.25, 7], [0, 100.5, 900]);
    // The default format is the shortest decimal that reads back as the same double: equal bits.
    expect(printed).toEqual({ kind: "path", title: reference.title, ...expected });
    expect(printed.atParameter[1]).toMatchObject({ t: 2.25, segment: 2, u: 0.25 });
    expect(printed.atLength[1].s).toBe(100.5);
    expect(printed.segmentLengths).toHaveLength(7);
  });

  it("a plain sample of a path lists every segment's arc length and L, bit for bit core's", () => {
    const run = animlab(["sample", referenceFile]);
    expect(run.code).toBe(0);
    const printed = JSON.parse(run.stdout);
    const exact = samplePathQueries(reference.path);
    expect(printed.segmentLengths).toEqual(exact.segmentLengths);
    expect(printed.totalLength).toBe(exact.totalLength);
    expect(printed.lengthError).toBe(exact.lengthError);
    expect(printed.segmentLengths).toHaveLength(printed.segments.length);
  });

  it("samples a motion scene's path too", () => {
    const run = animlab(["sample", "examples/motion-car-road.json", "--at-s", "10"]);
    expect(run.code).toBe(0);
    const printed = JSON.parse(run.stdout);
    expect(printed.kind).toBe("motion");
    expect(printed.atLength[0].s).toBe(10);
    expect(printed.atParameter).toEqual([]);
  });

  it("--digits rounds every number to that many significant digits", () => {
    const run = animlab(["sample", referenceFile, "--at-t", "2.25", "--digits", "4"]);
    expect(run.code).toBe(0);
    const printed = JSON.parse(run.stdout);
    const exact = samplePathQueries(reference.path, [2.25]);
    expect(printed.totalLength).toBe(Number(exact.totalLength.toPrecision(4)));
    expect(printed.atParameter[0].position).toEqual(
      exact.atParameter[0]!.position.map((x) => Number(x.toPrecision(4))),
    );
  });

  it("names the option and the value that are wrong (exit 2)", () => {
    const notNumber = animlab(["sample", referenceFile, "--at-t", "0,x"]);
    expect(notNumber.code).toBe(2);
    expect(notNumber.stderr).toContain('--at-t expects comma-separated numbers, got "x"');
    const tooFar = animlab(["sample", referenceFile, "--at-s", "5000"]);
    expect(tooFar.code).toBe(2);
    expect(tooFar.stderr).toMatch(/--at-s: s\[0\] must be a length in \[0, 928\.9\d*\]; got 5000/);
    const pastEnd = animlab(["sample", referenceFile, "--at-t", "1,8"]);
    expect(pastEnd.code).toBe(2);
    expect(pastEnd.stderr).toContain("--at-t: t[1] must be a number in [0, 7]; got 8");
    const morph = animlab(["sample", "examples/morph-arm.json", "--at-s", "1"]);
    expect(morph.code).toBe(2);
    expect(morph.stderr).toContain('sample a path; this is a "morph" scene');
    const digits = animlab(["sample", referenceFile, "--digits", "0"]);
    expect(digits.code).toBe(2);
    expect(digits.stderr).toContain('--digits expects an integer from 1 to 17, got "0"');
  }, 120_000);
});
