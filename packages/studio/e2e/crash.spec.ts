import { expect, test } from "./fixtures.js";
import { openStudio, problems, readIdb, storedTau, tauOf } from "./persistenceHelpers.js";

// The renderer process killed through the DevTools protocol (Page.crash) in the middle of a
// burst of edits, at many random moments: a page opened afterwards holds a valid scene equal
// to one of the states the user made, never a mix or an error (issue 18).

const ROUNDS = 16;

test.setTimeout(600_000);

/** A deterministic random sequence (mulberry32), so a failing round can be replayed. */
function random(seed: number): () => number {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

test(`a tab killed during a burst of edits, ${ROUNDS} times at random moments: reopened, it holds one of the states made`, async ({
  browser,
}) => {
  problems.length = 0;
  const seed = Number(process.env.ANIMLAB_CRASH_SEED ?? 18);
  const next = random(seed);
  const context = await browser.newContext();
  const made = new Set<number>([0.5]); // the default example's τ
  const moments: number[] = [];
  const pointsMade = new Set<number>([8]); // τ is the state edited; the points stay the example's
  /** Per round: the τ values typed, in order, and when (ms since the round's first edit). */
  let previous: { value: number; at: number }[] = [];
  const lost: number[] = [];
  for (let round = 0; round < ROUNDS; round++) {
    const page = await openStudio(context);
    // The state found is one the user made, and the studio says nothing went wrong.
    const tau = await tauOf(page);
    expect(made.has(tau), `round ${round} (seed ${seed}): τ = ${tau} is one of the states made`).toBe(true);
    if (previous.length > 0) {
      const found = previous.findIndex((edit) => edit.value === tau);
      lost.push(found === -1 ? previous.length : previous.length - 1 - found);
    }
    const points = await page.locator("circle.control-point").count();
    expect(pointsMade.has(points), `round ${round}: ${points} points`).toBe(true);
    await expect(page.getByTestId("status")).not.toContainText("could not be restored");
    const stored = (await readIdb(page, "animlab.scene.v1")) as string | undefined;
    if (stored !== undefined) expect(made.has(JSON.parse(stored).path.curve.tension)).toBe(true);
    expect(made.has((await storedTau(page)) ?? 0.5)).toBe(true);

    // A burst of edits (τ values never used before), then the crash at a random moment: between
    // edits, inside the 250 ms autosave delay, or while the save's transaction runs.
    const cdp = await context.newCDPSession(page); // opened before the burst: the crash is one message away
    // The burst runs in the page (typed values every 0-60 ms, as fast as a user scrubs a number
    // box), so the crash sent from here lands in its middle, not after it.
    const edits = 5 + Math.floor(next() * 20);
    previous = [];
    const gaps: number[] = [];
    for (let k = 0; k < edits; k++) {
      const value = Number((0.001 + (round * 30 + k) / 1000).toFixed(4));
      made.add(value);
      previous.push({ value, at: 0 });
      gaps.push(Math.floor(next() * 60));
    }
    const burstMs = gaps.reduce((sum, gap) => sum + gap, 0);
    await page.evaluate(
      ({ values, pauses }) => {
        const box = document.querySelector<HTMLInputElement>('[data-testid="tau-number"]');
        if (!box) throw new Error("no τ box");
        let i = 0;
        const step = () => {
          if (i >= values.length) return;
          box.value = String(values[i]);
          box.dispatchEvent(new Event("input", { bubbles: true }));
          setTimeout(step, pauses[i++]);
        };
        step();
      },
      { values: previous.map((edit) => edit.value), pauses: gaps },
    );
    // The crash: during the burst, or up to 400 ms after its last edit (the save's delay and transaction).
    const moment = Math.floor(next() * (burstMs + 400));
    moments.push(moment - burstMs);
    if (moment > 0) await page.waitForTimeout(moment);
    const crashed = page.waitForEvent("crash", { timeout: 30_000 });
    void cdp.send("Page.crash").catch(() => undefined);
    await crashed;
    await page.close().catch(() => undefined);
  }
  const last = await openStudio(context);
  const tau = await tauOf(last);
  expect(made.has(tau)).toBe(true);
  const found = previous.findIndex((edit) => edit.value === tau);
  lost.push(found === -1 ? previous.length : previous.length - 1 - found);
  console.log(
    `crash moments from the burst's last edit (ms, negative: during it; seed ${seed}): ${moments.join(", ")}`,
  );
  console.log(
    `edits of the burst after the state found (made but unsaved, or not made yet): ${lost.join(", ")}`,
  );
  await context.close();
  // A crashed page logs nothing of its own; the pages opened after each crash log no errors.
  expect(problems, "no console errors or page errors").toEqual([]);
});
