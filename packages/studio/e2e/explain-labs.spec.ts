import { readFileSync } from "node:fs";
import type { Page } from "@playwright/test";
import {
  circleCentre,
  controlPoints,
  distance,
  distanceToLine,
  dragInDrawing,
  exampleScene,
  expect,
  type Point,
  parsePoints,
  setRange,
  test,
  toPage,
} from "./fixtures.js";
import { openMotionLab, scrubTo } from "./motionHelpers.js";

/**
 * The explain panels follow the live scene: each test reads the panel's numbers and figures,
 * edits the scene as a user does (real mouse drag, typed values, the timeline), and checks the
 * new numbers against values computed here from the scene's new coordinates.
 */

type Vec = number[];
const sub = (a: Vec, b: Vec): Vec => a.map((v, i) => v - b[i]!);
const norm = (a: Vec): number => Math.hypot(...a);

/** The scene the Path lab autosaved (written after every edit). */
async function savedPathPoints(page: Page): Promise<Vec[]> {
  return page.evaluate(() => JSON.parse(localStorage.getItem("animlab.scene.v1") ?? "null")?.path.points);
}

async function tangentLength(page: Page, i: number): Promise<number> {
  return Number(await page.getByTestId(`explain-tangent-length-${i}`).getAttribute("data-value"));
}

/** Cardinal tangent lengths τ |P(i+1) − P(i−1)| with duplicated phantom points. */
function cardinalLengths(points: Vec[], tau: number): number[] {
  const n = points.length;
  const at = (i: number) => points[Math.min(n - 1, Math.max(0, i))]!;
  return points.map((_, i) => tau * norm(sub(at(i + 1), at(i - 1))));
}

async function expectTangentLengths(page: Page, expected: number[]): Promise<void> {
  for (let i = 0; i < expected.length; i++) {
    await expect.poll(() => tangentLength(page, i)).toBeCloseTo(expected[i]!, 9);
    // The arrow in the figure carries the same length, and runs from P(i) in the vector's direction.
    const arrow = page.locator(`[data-testid="explain-tangent-figure"] g.fig-tangent[data-index="${i}"]`);
    expect(Number(await arrow.getAttribute("data-length"))).toBeCloseTo(expected[i]!, 9);
  }
}

async function figurePoint(page: Page, figure: string, index: number): Promise<Point> {
  return circleCentre(page.locator(`[data-testid="${figure}"] circle.fig-point[data-index="${index}"]`));
}

test.describe("Path lab", () => {
  const reference = (exampleScene("path-reference") as { path: { points: Vec[] } }).path.points;

  test("tangents are τ·|P(i+1) − P(i−1)|, follow τ and a dragged control point", async ({ studio: page }) => {
    await expect(page.getByTestId("explain-tangent-formula")).toHaveAttribute("data-tau", "0.5");
    await expectTangentLengths(page, cardinalLengths(reference, 0.5));
    await expect(page.locator('[data-testid="explain-tangent-figure"] g.fig-tangent')).toHaveCount(8);

    // τ = 0.8: every tangent is 0.8 / 0.5 as long.
    await page.getByTestId("tau-number").fill("0.8");
    await page.getByTestId("tau-number").press("Enter");
    await expect(page.getByTestId("explain-tangent-formula")).toHaveAttribute("data-tau", "0.8");
    await expect(page.getByTestId("explain-tangent-formula")).toContainText("τ = 0.8");
    await expectTangentLengths(page, cardinalLengths(reference, 0.8));

    // Drag P3 with the mouse: the tangents at P2 and P4 (its neighbours) change.
    const before = [await tangentLength(page, 2), await tangentLength(page, 4)];
    const p3 = await circleCentre(page.locator('circle.control-point[data-index="3"]'));
    await dragInDrawing(page, p3, [p3[0] + 60, p3[1] - 45]);
    // The autosave may catch the drag midway: wait until the saved scene is the one the panel shows.
    await expect
      .poll(async () => {
        const points = await savedPathPoints(page);
        const expected = points ? cardinalLengths(points, 0.8)[2]! : Number.NaN;
        return (
          points?.[3]?.[0] !== reference[3]![0] && Math.abs((await tangentLength(page, 2)) - expected) < 1e-9
        );
      })
      .toBe(true);
    const moved = await savedPathPoints(page);
    expect(moved[3]![0]).toBeGreaterThan(reference[3]![0]! + 20);
    await expectTangentLengths(page, cardinalLengths(moved, 0.8));
    expect(await tangentLength(page, 2)).not.toBeCloseTo(before[0]!, 3);
    expect(await tangentLength(page, 4)).not.toBeCloseTo(before[1]!, 3);

    // Drawn in the view too: the view's handles P ± P′/3 are in proportion to the panel's lengths.
    await page.getByTestId("explain-show-tangents").check();
    await expect(page.getByTestId("show-tangents")).toBeChecked();
    const handles = page.locator('[data-testid="path-view"] polyline.tangent');
    await expect(handles).toHaveCount(8);
    const handleLength = async (i: number) => {
      const [a, b] = parsePoints(await handles.nth(i).getAttribute("points"));
      return distance(a!, b!);
    };
    const lengths = cardinalLengths(moved, 0.8);
    for (const i of [0, 2, 4]) {
      expect((await handleLength(i)) / (await handleLength(6))).toBeCloseTo(lengths[i]! / lengths[6]!, 2);
    }
    await page.getByTestId("explain-show-tangents").uncheck();
    await expect(handles).toHaveCount(0);

    // In the figure the arrow at P2 points along P3 − P1 (the figure is a uniform scale, y flipped).
    const arrow = page.locator('[data-testid="explain-tangent-figure"] g.fig-tangent[data-index="2"] line');
    const [x1, y1, x2, y2] = await Promise.all(["x1", "y1", "x2", "y2"].map((a) => arrow.getAttribute(a)));
    const drawn = [Number(x2) - Number(x1), -(Number(y2) - Number(y1))];
    const chord = sub(moved[3]!, moved[1]!);
    const cos = (drawn[0]! * chord[0]! + drawn[1]! * chord[1]!) / (norm(drawn) * norm(chord));
    expect(cos).toBeGreaterThan(0.9999);
  });

  test("the phantom figure: the curve without phantoms runs P1 … P(n−2); P(−1), P(n) where core puts them", async ({
    studio: page,
  }) => {
    const n = reference.length;
    const figure = page.getByTestId("explain-phantom-figure");
    const phantom = (which: string) => figure.locator(`polygon.fig-phantom[data-which="${which}"]`);
    // Duplicated: P(−1) = P0 and P(n) = P(n−1), drawn on them.
    expect(JSON.parse((await phantom("first").getAttribute("data-coords"))!)).toEqual(reference[0]);
    expect(JSON.parse((await phantom("last").getAttribute("data-coords"))!)).toEqual(reference[n - 1]);
    const p0 = await figurePoint(page, "explain-phantom-figure", 0);
    const p1 = await figurePoint(page, "explain-phantom-figure", 1);
    expect(Number(await phantom("first").getAttribute("data-cx"))).toBeCloseTo(p0[0], 1);
    expect(Number(await phantom("first").getAttribute("data-cy"))).toBeCloseTo(p0[1], 1);

    // Without phantom points: from P1 to P(n−2). The end segments: P0→P1 and P(n−2)→P(n−1).
    const inner = parsePoints(await figure.locator("polyline.fig-inner-curve").getAttribute("points"));
    const pn2 = await figurePoint(page, "explain-phantom-figure", n - 2);
    const pn1 = await figurePoint(page, "explain-phantom-figure", n - 1);
    expect(inner[0]![0]).toBeCloseTo(p1[0], 1);
    expect(inner[0]![1]).toBeCloseTo(p1[1], 1);
    expect(inner.at(-1)![0]).toBeCloseTo(pn2[0], 1);
    const ends = figure.locator("polyline.fig-end-segment");
    await expect(ends).toHaveCount(2);
    const first = parsePoints(await ends.first().getAttribute("points"));
    const last = parsePoints(await ends.last().getAttribute("points"));
    expect(first[0]![0]).toBeCloseTo(p0[0], 1);
    expect(first.at(-1)![0]).toBeCloseTo(p1[0], 1);
    expect(last[0]![0]).toBeCloseTo(pn2[0], 1);
    expect(last.at(-1)![1]).toBeCloseTo(pn1[1], 1);

    // Reflected: P(−1) = 2 P0 − P1, drawn at 2 p0 − p1 in the figure (the map is affine).
    await page.getByTestId("endpoints").selectOption("reflect");
    const reflected = reference[0]!.map((v, a) => 2 * v - reference[1]![a]!);
    await expect
      .poll(async () => JSON.parse((await phantom("first").getAttribute("data-coords"))!))
      .toEqual(reflected);
    expect(JSON.parse((await page.getByTestId("explain-phantom-first").getAttribute("data-value"))!)).toEqual(
      reflected,
    );
    const q0 = await figurePoint(page, "explain-phantom-figure", 0);
    const q1 = await figurePoint(page, "explain-phantom-figure", 1);
    expect(Number(await phantom("first").getAttribute("data-cx"))).toBeCloseTo(2 * q0[0] - q1[0], 0);
    expect(Number(await phantom("first").getAttribute("data-cy"))).toBeCloseTo(2 * q0[1] - q1[1], 0);
    await expect(page.getByTestId("explain-phantom-note")).toContainText("2·P0 − P1");

    // Drag P0: the reflected phantom follows it (2 P0' − P1).
    const c0 = (await controlPoints(page))[0]!;
    await dragInDrawing(page, c0, [c0[0] - 30, c0[1] + 25]);
    await expect
      .poll(async () => {
        const points = await savedPathPoints(page);
        const drawn = JSON.parse((await phantom("first").getAttribute("data-coords"))!) as number[];
        return (
          points?.[0]?.[0] !== reference[0]![0] &&
          JSON.stringify(drawn) === JSON.stringify(points[0]!.map((v, a) => 2 * v - points[1]![a]!))
        );
      })
      .toBe(true);
  });
});

test("degenerate paths: a closed path has no phantom points; with 3 points nothing is left without them", async ({
  studio: page,
}) => {
  await page.getByTestId("closed").check();
  await expect(page.getByTestId("explain-phantom-figure")).toBeHidden();
  await expect(page.getByTestId("explain-phantom-note")).toContainText("closed path has no phantom points");
  await expect(page.getByTestId("explain-phantom-first")).toHaveText("—");
  // Closed: the tangent at P0 is τ (P1 − P(n−1)).
  const reference = (exampleScene("path-reference") as { path: { points: Vec[] } }).path.points;
  await expect
    .poll(() => tangentLength(page, 0))
    .toBeCloseTo(0.5 * norm(sub(reference[1]!, reference.at(-1)!)), 9);
  await page.getByTestId("closed").uncheck();
  await expect(page.getByTestId("explain-phantom-figure")).toBeVisible();

  // Delete points down to 3: both segments use a phantom point, so no inner curve is drawn.
  for (let remaining = 8; remaining > 3; remaining--) {
    const circle = page.locator('circle.control-point[data-index="0"]');
    const [cx, cy] = await toPage(page, await circleCentre(circle));
    await page.mouse.click(cx, cy);
    await page.getByTestId("delete-point").click();
    await expect(page.locator("circle.control-point")).toHaveCount(remaining - 1);
  }
  const figure = page.getByTestId("explain-phantom-figure");
  await expect(figure.locator("polyline.fig-inner-curve")).toHaveCount(0);
  await expect(figure.locator("polyline.fig-end-segment")).toHaveCount(2);
  await expect(page.getByTestId("explain-phantom-note")).toContainText("there would be no curve at all");
  await expect.poll(async () => (await savedPathPoints(page))?.length).toBe(3); // the autosave is debounced
  const points = await savedPathPoints(page);
  expect(JSON.parse((await page.getByTestId("explain-phantom-last").getAttribute("data-value"))!)).toEqual(
    points[2],
  );
  await expectTangentLengths(page, cardinalLengths(points, 0.5));
});

test.describe("Motion lab", () => {
  const value = async (page: Page, id: string) =>
    Number(await page.getByTestId(id).getAttribute("data-value"));
  const final = (page: Page) => page.getByTestId("motion-trace-final");
  const attr = async (page: Page, name: string) => Number(await final(page).getAttribute(`data-${name}`));

  /** The trace ends on the frame's own u, its last step is that u, and |A(u) − s| ≤ tolerance. */
  async function expectTraceOfFrame(page: Page): Promise<{ kinds: string[]; us: number[] }> {
    const u = await page.getByTestId("motion-u").getAttribute("data-value");
    await expect(final(page)).toHaveAttribute("data-u", u!);
    await expect(final(page)).toHaveAttribute(
      "data-segment",
      (await page.getByTestId("motion-segment").getAttribute("data-value"))!,
    );
    expect(Math.abs(await attr(page, "residual"))).toBeLessThanOrEqual(await attr(page, "tolerance"));
    const rows = page.locator('[data-testid="motion-trace"] tbody tr');
    const kinds = await rows.evaluateAll((trs) => trs.map((tr) => (tr as HTMLElement).dataset.kind!));
    const us = await rows.evaluateAll((trs) => trs.map((tr) => Number((tr as HTMLElement).dataset.u)));
    expect(kinds.length).toBeGreaterThan(0);
    expect(us.at(-1)).toBe(Number(u));
    const lastResidual = Number(await rows.last().getAttribute("data-residual"));
    expect(Math.abs(lastResidual)).toBeLessThanOrEqual(await attr(page, "tolerance"));
    // The A(u) plot marks the frame at (U = i + u, s).
    const marker = page.getByTestId("motion-au-current");
    expect(Number(await marker.getAttribute("data-u"))).toBe(
      (await value(page, "motion-segment")) + (await value(page, "motion-u")),
    );
    expect(Number(await marker.getAttribute("data-s"))).toBe(await value(page, "motion-s"));
    return { kinds, us };
  }

  test("the inversion's steps follow the frame and the chosen method; the last step hits s", async ({
    studio: page,
  }) => {
    await openMotionLab(page);
    await scrubTo(page, 2.5);
    const table = await expectTraceOfFrame(page);
    expect(table.kinds).toEqual(["table", "correction"]);

    await page.getByTestId("inversion").selectOption("bisection");
    await expect(page.getByTestId("motion-trace-method")).toContainText("bisection");
    const bisection = await expectTraceOfFrame(page);
    expect(bisection.kinds.every((k) => k === "bisection")).toBe(true);
    expect(bisection.us[0]).toBe(0.5);
    expect(bisection.kinds.length).toBeGreaterThan(20);

    await page.getByTestId("inversion").selectOption("newton");
    await expect(page.getByTestId("motion-trace-method")).toContainText("Newton");
    const newton = await expectTraceOfFrame(page);
    expect(newton.kinds[0]).toBe("start");
    expect(newton.kinds.length).toBeLessThan(10);

    // Another time: another s, another trace.
    const s = await value(page, "motion-s");
    await scrubTo(page, 4);
    await expect.poll(() => value(page, "motion-s")).not.toBe(s);
    await expectTraceOfFrame(page);
  });

  test("A(u) ends at (n, L), equal-s markers are L/(M−1) apart, equal-u ones are not; all follow a drag", async ({
    studio: page,
  }) => {
    await openMotionLab(page);
    await scrubTo(page, 3);
    const plot = page.getByTestId("motion-au-plot");
    const check = async () => {
      const L = await value(page, "motion-length");
      const n = await value(page, "motion-segments");
      const arc = await plot
        .locator("circle.fig-arc")
        .evaluateAll((cs) =>
          cs.map((c) => [Number(c.getAttribute("data-u")), Number(c.getAttribute("data-s"))]),
        );
      const uniform = await plot
        .locator("circle.fig-uniform")
        .evaluateAll((cs) =>
          cs.map((c) => [Number(c.getAttribute("data-u")), Number(c.getAttribute("data-s"))]),
        );
      const M = arc.length;
      expect(M).toBeGreaterThan(2);
      expect(uniform).toHaveLength(M);
      expect(arc.at(-1)).toEqual([n, L]);
      expect(uniform.at(-1)).toEqual([n, L]);
      for (let k = 1; k < M; k++) {
        expect(arc[k]![1]! - arc[k - 1]![1]!).toBeCloseTo(L / (M - 1), 6);
        expect(uniform[k]![0]! - uniform[k - 1]![0]!).toBeCloseTo(n / (M - 1), 12);
      }
      const steps = uniform.slice(1).map((p, k) => p[1]! - uniform[k]![1]!);
      const shortest = Math.min(...steps);
      const longest = Math.max(...steps);
      expect(longest / shortest).toBeGreaterThan(1.05);
      const spacing = page.getByTestId("motion-marker-spacing");
      expect(Number(await spacing.getAttribute("data-even"))).toBeCloseTo(L / (M - 1), 9);
      expect(Number(await spacing.getAttribute("data-shortest"))).toBeCloseTo(shortest, 9);
      return L;
    };
    const before = await check();

    // The panel's checkbox shows both kinds of markers in the view, as many as the plot has.
    const M = await plot.locator("circle.fig-uniform").count();
    const view = page.getByTestId("path-view");
    await page.getByTestId("explain-show-markers").check();
    await expect(view.locator("circle.uniform-marker")).toHaveCount(M);
    await expect(view.locator("circle.arc-length-marker")).toHaveCount(M);
    await expect(page.getByTestId("show-uniform-markers")).toBeChecked();
    await page.getByTestId("explain-show-markers").uncheck();
    await expect(view.locator("circle.uniform-marker")).toHaveCount(0);
    await expect(view.locator("circle.arc-length-marker")).toHaveCount(0);
    await page.getByTestId("explain-show-markers").check();

    // Drag a control point with the mouse: the path gets longer, the plot and markers follow.
    const p3 = await circleCentre(page.locator('circle.control-point[data-index="3"]'));
    await dragInDrawing(page, p3, [p3[0] + 80, p3[1] + 80]);
    await expect.poll(() => value(page, "motion-length")).not.toBe(before);
    // Read once the last render of the drag is on screen (every number from the same picture).
    let after = before;
    await expect(async () => {
      after = await check();
      await expectTraceOfFrame(page);
    }).toPass({ timeout: 5000 });
    expect(after).not.toBeCloseTo(before, 3);
  });
});

test.describe("Morph lab", () => {
  async function openMorphExample(page: Page, id: string): Promise<void> {
    await page.getByTestId("lab-morph").click();
    await expect(page.getByTestId("morph-stage")).toBeVisible();
    await page.getByTestId("examples").selectOption(id);
    await expect(page.locator('[data-testid="morph-vertex-paths"] polyline.fig-key-a')).toHaveCount(1);
  }

  async function scrubMorph(page: Page, time: number): Promise<void> {
    await setRange(page.getByTestId("scrubber"), [time]);
    await expect(page.getByTestId("morph-time")).toHaveAttribute("data-value", String(time));
  }

  async function paths(page: Page, kind: "linear" | "vector"): Promise<Point[][]> {
    return page.locator(`[data-testid="morph-vertex-paths"] polyline.fig-${kind}-path`).evaluateAll((lines) =>
      lines.map((line) => {
        const flat = JSON.parse((line as SVGElement).dataset.coords!) as number[];
        const out: [number, number][] = [];
        for (let i = 0; i < flat.length; i += 2) out.push([flat[i]!, flat[i + 1]!]);
        return out;
      }),
    );
  }

  /** Largest distance of a path's points from the line through its ends (from its start if they meet). */
  function bulge(path: Point[]): number {
    const a = path[0]!;
    const b = path.at(-1)!;
    return Math.max(...path.map((p) => (distance(a, b) === 0 ? distance(p, a) : distanceToLine(p, a, b))));
  }

  test("the arm: linear vertex paths are straight chords, vector ones arcs about the elbow; they follow a drag", async ({
    studio: page,
  }) => {
    const arm = exampleScene("morph-arm") as { keyframes: { shape: { points: Point[] } }[] };
    const [start, end] = arm.keyframes.map((k) => k.shape.points) as [Point[], Point[]];
    await openMorphExample(page, "morph-arm");
    await scrubMorph(page, 0.5);
    const linear = await paths(page, "linear");
    const vector = await paths(page, "vector");
    expect(linear).toHaveLength(4);
    expect(vector).toHaveLength(4);
    linear.forEach((path, i) => {
      expect(path[0]).toEqual(start[i]);
      expect(path.at(-1)).toEqual(end[i]);
      expect(bulge(path)).toBeLessThan(1e-9);
    });
    // The wrist turns about the elbow at the forearm's length: an arc, far from the chord.
    const elbow = start[1]!;
    const radius = distance(start[2]!, elbow);
    for (const p of vector[2]!) expect(Math.abs(distance(p, elbow) - radius)).toBeLessThan(1e-9 * radius);
    expect(bulge(vector[2]!)).toBeGreaterThan(0.2 * radius);
    await expect(page.getByTestId("morph-gap-explained")).toContainText("open outline has no closure gap");

    // Drag the fingertip of keyframe 0 with the mouse: its chord now starts where it was dropped.
    const handle = page.locator('[data-testid="morph-view"] circle.control-point[data-index="3"]');
    const box = (await handle.boundingBox())!;
    const [x, y] = [box.x + box.width / 2, box.y + box.height / 2];
    await page.mouse.move(x, y);
    await page.mouse.down();
    for (let i = 1; i <= 5; i++) await page.mouse.move(x - 6 * i, y - 8 * i);
    await page.mouse.up();
    const saved = async () =>
      page.evaluate(
        () =>
          JSON.parse(localStorage.getItem("animlab.scene.v1.morph") ?? "null")?.keyframes[0].shape.points[3],
      );
    // The autosave may catch the drag midway: wait until the saved scene is the one drawn.
    await expect
      .poll(async () => {
        const point = await saved();
        const drawn = (await paths(page, "linear"))[3]![0];
        return (
          JSON.stringify(point) !== JSON.stringify(start[3]) &&
          JSON.stringify(drawn) === JSON.stringify(point)
        );
      })
      .toBe(true);
    const moved = (await saved()) as Point;
    const chord = (await paths(page, "linear"))[3]!;
    expect(chord.at(-1)).toEqual(end[3]);
    expect(bulge(chord)).toBeLessThan(1e-9);
    expect((await paths(page, "vector"))[3]![0]).toEqual(moved);
  });

  test("the closure gap: the vector chain's end is drawn, |P_n − P0| is core's gap, and it follows the time", async ({
    studio: page,
  }) => {
    await openMorphExample(page, "morph-apple-jar");
    await page.getByTestId("morph-method").selectOption("vector");
    await scrubMorph(page, 0.5);
    const figure = page.getByTestId("morph-vertex-paths");
    const gapLine = figure.locator("polyline.fig-gap");
    await expect(gapLine).toHaveCount(1);
    const read = async () => {
      const gap = Number(await gapLine.getAttribute("data-gap"));
      const from = JSON.parse((await gapLine.getAttribute("data-from"))!) as Point;
      const to = JSON.parse((await gapLine.getAttribute("data-to"))!) as Point;
      return { gap, from, to };
    };
    const mid = await read();
    expect(Math.abs(distance(mid.from, mid.to) - mid.gap)).toBeLessThan(1e-9 * mid.gap);
    expect(mid.gap).toBeGreaterThan(10);
    await expect(page.getByTestId("morph-gap-explained")).toHaveAttribute("data-value", String(mid.gap));

    // As a fraction of the in-between's perimeter it is the quality row's closure gap (core's qualityAt).
    const scale = Number(await figure.getAttribute("data-scale"));
    const frame = parsePoints(await figure.locator("polyline.fig-frame").first().getAttribute("points"));
    let perimeter = 0;
    for (let i = 0; i < frame.length; i++) perimeter += distance(frame[i]!, frame[(i + 1) % frame.length]!);
    const fraction = Number(await page.getByTestId("morph-closure-gap").getAttribute("data-value"));
    expect(fraction).toBeGreaterThan(0.05);
    expect(Math.abs(mid.gap / (perimeter / scale) - fraction)).toBeLessThan(1e-3 * fraction);
    // The gap runs to P0 of the drawn in-between.
    const [x0, y0] = frame[0]!;
    const [gx, gy] = parsePoints(await gapLine.getAttribute("points")).at(-1)!;
    expect(Math.hypot(gx - x0, gy - y0)).toBeLessThan(0.02);

    await scrubMorph(page, 0.25);
    await expect.poll(async () => (await read()).gap).not.toBe(mid.gap);
    const quarter = await read();
    expect(Math.abs(distance(quarter.from, quarter.to) - quarter.gap)).toBeLessThan(1e-9 * quarter.gap);
  });
});

test.describe("FFD lab", () => {
  interface Explained {
    vertex: string;
    position: number[];
    local: number[];
    weights: Map<string, number>;
  }

  async function explained(page: Page): Promise<Explained> {
    const numbers = async (id: string) =>
      ((await page.getByTestId(id).textContent()) ?? "")
        .replace(/^[^(]*\(/, "")
        .replace(/\).*$/, "")
        .split(",")
        .map(Number);
    const rows = await page
      .getByTestId("ffd-weights")
      .locator("tr")
      .evaluateAll((trs) =>
        trs
          .slice(1)
          .map((tr) => [tr.children[0]!.textContent!, Number(tr.children[1]!.textContent)] as const),
      );
    return {
      vertex: (await page.getByTestId("ffd-vertex").textContent()) ?? "",
      position: await numbers("ffd-vertex-position"),
      local: await numbers("ffd-vertex-local"),
      weights: new Map(rows),
    };
  }

  test("the explained vertex follows a lattice edit: X′ moves by w·ΔP, (s, t, u) and the weights stay", async ({
    studio: page,
  }) => {
    await page.getByTestId("lab-ffd").click();
    await page.getByTestId("examples").selectOption("ffd-twisting-rod");
    const canvas = page.getByTestId("ffd-canvas");
    await expect(canvas).toBeVisible();
    await expect
      .poll(async () => JSON.parse((await canvas.getAttribute("data-control-points")) ?? "[]").length)
      .toBe(45);
    const box = (await canvas.boundingBox())!;
    const centre: Point = [box.x + box.width / 2, box.y + box.height / 2];
    await page.mouse.move(centre[0], centre[1]);
    await expect(page.getByTestId("ffd-explain-body")).toContainText("Σ w = 1.0000");
    const first = await explained(page);

    // Drag the control point with the largest weight on that vertex (P i j k, flat index i·15 + j·3 + k).
    const [name] = [...first.weights.entries()].sort((a, b) => b[1] - a[1])[0]!;
    const [i, j, k] = name.slice(1).split("").map(Number) as [number, number, number];
    const index = i * 15 + j * 3 + k;
    const points = JSON.parse((await canvas.getAttribute("data-control-points"))!) as Point[];
    const [px, py] = [box.x + points[index]![0], box.y + points[index]![1]];
    await page.mouse.click(px, py);
    await expect(page.getByTestId("ffd-selection")).toContainText(`P${i}${j}${k}`);
    await page.mouse.move(px, py);
    await page.mouse.down();
    await page.mouse.move(px + 40, py - 30, { steps: 6 });
    await page.mouse.up();
    await expect(page.getByTestId("undo")).toBeEnabled();

    // Explain the vertex now under the canvas centre, then undo the drag (the button is off the
    // canvas: the same vertex stays explained).
    await page.mouse.move(centre[0], centre[1]);
    await page.mouse.move(centre[0] + 1, centre[1]);
    const dragged = await explained(page);
    await page.getByTestId("undo").click();
    await expect.poll(async () => (await explained(page)).position).not.toEqual(dragged.position);
    const undone = await explained(page);
    expect(undone.vertex).toBe(dragged.vertex);
    expect(undone.local).toEqual(dragged.local);
    expect([...undone.weights]).toEqual([...dragged.weights]);

    // X′ = X + Σ w ΔP: only P(i j k) moved, by ΔP (read from the saved scene after a redo).
    await page.getByTestId("redo").click();
    await expect.poll(async () => (await explained(page)).position).toEqual(dragged.position);
    const [download] = await Promise.all([page.waitForEvent("download"), page.getByTestId("save").click()]);
    const scene = JSON.parse(readFileSync((await download.path())!, "utf8")) as {
      animation: { keyframes: { moves: { point: number[]; offset: number[] }[] }[] };
    };
    const move = scene.animation.keyframes[0]!.moves[0]!;
    expect(move.point).toEqual([i, j, k]);
    const w = dragged.weights.get(name);
    expect(w).toBeGreaterThan(0.01);
    for (let axis = 0; axis < 3; axis++) {
      const change = dragged.position[axis]! - undone.position[axis]!;
      // Four decimals are shown: the weight to ±5e-5, the positions to ±5e-5 each.
      expect(Math.abs(change - w! * move.offset[axis]!)).toBeLessThan(
        5e-5 * Math.abs(move.offset[axis]!) + 1.1e-4,
      );
    }
    // The vertex really moved, well beyond the display's rounding.
    const moved = Math.hypot(...dragged.position.map((v, axis) => v - undone.position[axis]!));
    expect(moved).toBeGreaterThan(20 * 1.1e-4);
    expect(moved).toBeCloseTo(w! * Math.hypot(...move.offset), 3);
  });
});
