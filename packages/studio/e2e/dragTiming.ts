import { appendFileSync } from "node:fs";
import { loadavg } from "node:os";
import type { Locator, Page, TestInfo } from "@playwright/test";
import { circleCentre, type Point } from "./fixtures.js";

// The timing of a drag in an editing view, shared by path-drag-speed.spec.ts and
// morph-drag-speed.spec.ts (issue 12's goal: a median within a frame, 16 ms, per pointer move in
// headless Chromium). The figures are printed, attached and, with ANIMLAB_DRAG_TIMING_LOG set,
// appended to that file as one JSON line per test; they are never asserted (the machine's cores
// are shared; docs/performance.md, "Studio: editing cost").

/** The times of each move of a drag (ms, from the page's clock). */
export interface MoveTimes {
  /**
   * The pointermove's handlers (the edit) plus the frame it caused, from that frame's first
   * requestAnimationFrame callback (registered before the move, so it runs before the studio's
   * own) until a task posted from it runs, which is once the frame's callbacks, style, layout
   * and paint are done. The wait for the frame (up to a vsync interval) is left out.
   */
  work: number[];
  /** From the dispatch until that task: `work` plus the wait for the frame. */
  toPaint: number[];
}

/** The main thread's own time per move during the timed moves (CDP Performance.getMetrics). */
export interface MainThreadPerMove {
  /** JavaScript (the studio's handlers and render, the timing code's few callbacks). */
  scriptMs: number;
  /** Style recalculation. */
  styleMs: number;
  /** Layout. */
  layoutMs: number;
  /** Every task of the main thread (script, style, layout, paint, garbage collection, ...). */
  taskMs: number;
}

/**
 * Presses the mouse on a point's circle of an editing view once the view holds still under the
 * pointer: the pointer is moved onto the circle's centre again until that centre stays put for
 * two frames (the hover tooltip shown by the first move may move the view: Path lab at
 * 1280x800, see docs/performance.md; a press computed before it would land on another point).
 * Returns the circle's centre in drawing coordinates.
 */
export async function pressOnPoint(page: Page, view: Locator, circle: Locator): Promise<Point> {
  const start = await circleCentre(circle);
  const settledClient = () =>
    view.evaluate(async (svg, [x, y]) => {
      for (let i = 0; i < 2; i++) await new Promise((resolve) => requestAnimationFrame(resolve));
      const p = new DOMPoint(x, y).matrixTransform((svg as SVGSVGElement).getScreenCTM()!);
      return [p.x, p.y] as Point;
    }, start);
  let at = await settledClient();
  for (let attempt = 0; attempt < 10; attempt++) {
    await page.mouse.move(at[0], at[1]);
    const now = await settledClient();
    const still = Math.hypot(now[0] - at[0], now[1] - at[1]) < 0.25;
    at = now;
    if (still) break;
  }
  await page.mouse.down();
  return start;
}

/** Drawing (SVG user) coordinates of `view` to client coordinates. */
export async function toClient(view: Locator, point: Point): Promise<Point> {
  return view.evaluate((svg, [x, y]) => {
    const matrix = (svg as SVGSVGElement).getScreenCTM();
    if (!matrix) throw new Error("no screen CTM");
    const p = new DOMPoint(x, y).matrixTransform(matrix);
    return [p.x, p.y] as Point;
  }, point);
}

/**
 * Dispatches pointermoves of the pressed mouse pointer (pointerId 1) to `view`, the i-th at the
 * drawing position `positions[i]` (mapped to the client at that moment), one per frame, and
 * times each (MoveTimes), with the main thread's own time per move over them.
 */
export async function timedMoves(
  page: Page,
  view: Locator,
  positions: Point[],
): Promise<MoveTimes & { mainThread: MainThreadPerMove }> {
  const cdp = await page.context().newCDPSession(page);
  await cdp.send("Performance.enable");
  const metrics = async () => {
    const { metrics: list } = await cdp.send("Performance.getMetrics");
    return new Map(list.map((m) => [m.name, m.value]));
  };
  const before = await metrics();
  const times = await view.evaluate(async (svg, list) => {
    const nextFrame = () => new Promise<number>((resolve) => requestAnimationFrame(resolve));
    const work: number[] = [];
    const toPaint: number[] = [];
    await nextFrame();
    for (const [x, y] of list) {
      // Mapped now: the view may have been resized since the last move.
      const matrix = (svg as SVGSVGElement).getScreenCTM()!;
      const { x: clientX, y: clientY } = new DOMPoint(x, y).matrixTransform(matrix);
      let frameStart = 0;
      const painted = new Promise<number>((resolve) => {
        const channel = new MessageChannel();
        channel.port1.onmessage = () => resolve(performance.now());
        requestAnimationFrame(() => {
          frameStart = performance.now();
          channel.port2.postMessage(null);
        });
      });
      const start = performance.now();
      svg.dispatchEvent(
        new PointerEvent("pointermove", {
          pointerId: 1,
          pointerType: "mouse",
          isPrimary: true,
          buttons: 1,
          clientX,
          clientY,
          bubbles: true,
          cancelable: true,
        }),
      );
      const handled = performance.now();
      const end = await painted;
      work.push(handled - start + (end - frameStart));
      toPaint.push(end - start);
    }
    return { work, toPaint };
  }, positions);
  const after = await metrics();
  await cdp.detach();
  // Performance.getMetrics durations are cumulative seconds of the page's main thread.
  const perMove = (name: string) =>
    round((1000 * ((after.get(name) ?? 0) - (before.get(name) ?? 0))) / positions.length);
  return {
    ...times,
    mainThread: {
      scriptMs: perMove("ScriptDuration"),
      styleMs: perMove("RecalcStyleDuration"),
      layoutMs: perMove("LayoutDuration"),
      taskMs: perMove("TaskDuration"),
    },
  };
}

const round = (value: number) => Number(value.toFixed(1));

/** The value below which `q` of the values lie (the nearest rank, q in [0, 1]). */
export function quantile(values: number[], q: number): number {
  const sorted = [...values].sort((a, b) => a - b);
  return sorted[Math.min(sorted.length - 1, Math.floor(sorted.length * q))]!;
}

/** Median, p90, p95, min and max of times (ms, one decimal). */
export function timeSummary(values: number[]) {
  return {
    medianMs: round(quantile(values, 0.5)),
    p90Ms: round(quantile(values, 0.9)),
    p95Ms: round(quantile(values, 0.95)),
    minMs: round(Math.min(...values)),
    maxMs: round(Math.max(...values)),
  };
}

/** The figures of one timed drag, as reportDragTiming prints and logs them. */
export type DragFigures = Awaited<ReturnType<typeof reportDragTiming>>;

/**
 * Prints one line of a drag's figures (work and to-paint medians and p95, main-thread time per
 * move), attaches them as `<name>.json`, appends them to $ANIMLAB_DRAG_TIMING_LOG if set and
 * returns them.
 */
export async function reportDragTiming(
  info: TestInfo,
  name: string,
  label: string,
  times: MoveTimes & { mainThread: MainThreadPerMove },
  extra: Record<string, unknown> = {},
) {
  const figures = {
    name,
    ...extra,
    moves: times.work.length,
    work: timeSummary(times.work),
    toPaint: timeSummary(times.toPaint),
    mainThreadPerMove: times.mainThread,
    every: times.work.map(round),
  };
  const { work, toPaint, mainThreadPerMove: main } = figures;
  console.log(
    `${label}, ${figures.moves} moves: work median ${work.medianMs} ms, p95 ${work.p95Ms} ms (min ${work.minMs}, max ${work.maxMs}); to paint median ${toPaint.medianMs} ms, p95 ${toPaint.p95Ms} ms; main thread per move: script ${main.scriptMs} ms, style ${main.styleMs} ms, layout ${main.layoutMs} ms, all tasks ${main.taskMs} ms`,
  );
  await info.attach(`${name}.json`, {
    body: JSON.stringify(figures, null, 2),
    contentType: "application/json",
  });
  const log = process.env.ANIMLAB_DRAG_TIMING_LOG;
  if (log) appendFileSync(log, `${JSON.stringify({ at: new Date().toISOString(), ...figures })}\n`);
  return figures;
}

/**
 * One table of the drags of a run, one row per size (printed after the last test of a spec):
 * points, work median and p95, to-paint median and p95, script and all main-thread tasks per
 * move, with the machine's load average at the end of the run.
 */
export function printDragTable(title: string, rows: { label: string; figures: DragFigures }[]): void {
  if (rows.length === 0) return;
  const lines = rows.map(({ label, figures: { work, toPaint, mainThreadPerMove: main } }) =>
    [label, work.medianMs, work.p95Ms, toPaint.medianMs, toPaint.p95Ms, main.scriptMs, main.taskMs].join(
      " | ",
    ),
  );
  console.log(
    [
      `${title} (load average ${loadavg()
        .map((l) => l.toFixed(1))
        .join(", ")})`,
      "case | work median | work p95 | to paint median | to paint p95 | script/move | all tasks/move (ms)",
      ...lines,
    ].join("\n"),
  );
}
