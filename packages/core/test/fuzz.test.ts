import fc from "fast-check";
import { describe, expect, it } from "vitest";
import {
  examplesOfKind,
  fuzzCase,
  type Kind,
  mutate,
  mutationArbitrary,
  RANDOM_SCENES,
  type Verdict,
} from "./fuzzScenes.js";

// 1,000 random and 1,000 mutated scenes of each kind through validate, sample and render (SVG;
// FFD: sample in summary). A hang fails by the generous per-test timeout, never a timing check.
const RUNS = 1000;
const TIMEOUT_MS = 240_000;
const KINDS: Kind[] = ["path", "motion", "morph", "ffd"];

function tally(verdicts: Verdict[]): Record<Verdict, number> {
  const out: Record<Verdict, number> = { rejected: 0, accepted: 0, "refused-later": 0 };
  for (const v of verdicts) out[v]++;
  return out;
}

describe.each(KINDS)("fuzz: %s scenes", (kind) => {
  it(
    `${RUNS} random ${kind} scenes end in a clear error or a finite sample and picture`,
    () => {
      const verdicts: Verdict[] = [];
      fc.assert(
        fc.property(RANDOM_SCENES[kind], (scene) => {
          verdicts.push(fuzzCase(scene));
        }),
        { numRuns: RUNS, seed: 7001 },
      );
      const counts = tally(verdicts);
      // Both outcomes must be exercised, or the generator tests nothing.
      expect(counts.accepted).toBeGreaterThan(RUNS / 10);
      expect(counts.rejected).toBeGreaterThan(RUNS / 20);
    },
    TIMEOUT_MS,
  );

  it(
    `${RUNS} mutated ${kind} examples end in a clear error or a finite sample and picture`,
    () => {
      const examples = examplesOfKind(kind);
      expect(examples.length).toBeGreaterThan(0);
      const verdicts: Verdict[] = [];
      fc.assert(
        fc.property(
          fc.nat({ max: examples.length - 1 }),
          fc.array(mutationArbitrary, { minLength: 1, maxLength: 3 }),
          (index, mutations) => {
            verdicts.push(fuzzCase(mutate(examples[index], mutations)));
          },
        ),
        { numRuns: RUNS, seed: 7002 },
      );
      const counts = tally(verdicts);
      expect(counts.accepted).toBeGreaterThan(RUNS / 20);
      expect(counts.rejected).toBeGreaterThan(RUNS / 4);
    },
    TIMEOUT_MS,
  );
});
