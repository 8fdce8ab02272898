import { type Morph, type MorphMethodName, type MorphScene, perimeter } from "@animlab/core";
import { t } from "../i18n/index.js";
import { el } from "../ui/dom.js";
import { formatFixed, formatNumber } from "../ui/format.js";
import { panelSection } from "../ui/panelSection.js";
import { ExplainFigure } from "./figure.js";
import { morphWithMethod, spreadVertices, type VertexPaths, vertexPaths } from "./morphVertexPaths.js";

/** Times per vertex path. */
const STEPS = 24;
/**
 * Vertex paths drawn per method: a larger outline shows every k-th vertex's path (at the
 * figure's 280 × 200 px, 48 paths are already dense), and the figure stays cheap to redraw.
 */
const MAX_PATHS = 48;

interface Built {
  scene: MorphScene;
  linear: Morph;
  vector: Morph;
  pair: number;
  linearPaths: VertexPaths;
  vectorPaths: VertexPaths;
}

/**
 * What the closure-gap line says, for the method shown in the lab: the figure always draws the
 * vector method's chain (the method that has the gap), and the text says how the shown method
 * relates to it.
 */
function gapText(method: MorphMethodName, time: number, edges: number, gap: number, percent: number): string {
  const at = t("explain:morphPaths.at", { time: formatFixed(time, 3) });
  const chain = t("explain:morphPaths.chain", {
    edges,
    gap: formatNumber(gap, 3),
    percent: formatFixed(percent, 2),
  });
  switch (method) {
    case "vector":
      return t("explain:morphPaths.gapVector", { at, chain });
    case "intrinsic":
      return t("explain:morphPaths.gapIntrinsic", { at, chain });
    case "linear":
      return t("explain:morphPaths.gapLinear", { at, chain });
    case "feature-spline":
      return t("explain:morphPaths.gapFeature", { at, chain });
  }
}

function flat(paths: readonly Float64Array[], ...more: ArrayLike<number>[]): number[] {
  const out: number[] = [];
  for (const part of [...paths, ...more]) for (let i = 0; i < part.length; i++) out.push(part[i]!);
  return out;
}

/**
 * "Why does linear interpolation shrink a rotating shape?" and "what is the closure gap?": the
 * vertex paths of the current keyframe pair — straight chords of the linear method against the
 * vector method's paths, which follow the turning edges — and the vector in-between at the
 * timeline's time with its chain of edges run one edge further, so that the gap between the
 * chain's end (core's MorphFrame.chainEnd) and its start is drawn. All from core's Morph
 * (explain/morphVertexPaths.ts).
 */
export class MorphPathFigure {
  readonly element: HTMLElement;
  private readonly figure = new ExplainFigure("morph-vertex-paths", t("explain:morphPaths.figure"), 280, 200);
  private readonly gap: HTMLElement;
  private readonly note: HTMLElement;
  private built: Built | null = null;
  private drawn: Built | null = null;
  /** What follows the time: the in-between, the chain's last edge and the gap. */
  private dynamic: SVGElement[] = [];

  constructor() {
    this.gap = el("p", { className: "hint", testId: "morph-gap-explained" });
    this.note = el("p", { className: "hint", testId: "morph-paths-note" });
    this.element = panelSection(
      {
        id: "morph.explain.paths",
        title: t("explain:morphPaths.section"),
        testId: "morph-paths",
      },
      [
        el("p", { className: "hint" }, [
          el("span", { className: "legend-swatch chord" }),
          t("explain:morphPaths.legendLinear"),
          el("span", { className: "legend-swatch" }),
          t("explain:morphPaths.legendVector"),
        ]),
        this.figure.element,
        this.note,
        el("p", { className: "hint" }, [
          el("span", { className: "legend-swatch gap" }),
          t("explain:morphPaths.legendGap"),
        ]),
        this.gap,
      ],
    );
  }

  /**
   * Draws the figure for `scene` at `time`. With `stale`, the figure keeps what it shows (a
   * large outline is being dragged: it is redrawn once the drag ends) and says so.
   */
  update(scene: MorphScene, morph: Morph, time: number, options: { stale?: boolean } = {}): void {
    this.element.dataset.stale = String(Boolean(options.stale));
    if (options.stale) {
      this.note.hidden = false;
      this.note.textContent = t("explain:morphPaths.deferred");
      return;
    }
    let built: Built;
    try {
      built = this.build(scene, morph, time);
    } catch (error) {
      // A scene valid for its own method that the linear or vector method refuses.
      this.figure.element.style.display = "none";
      this.note.hidden = true;
      this.gap.textContent = t("explain:morphPaths.failed", {
        message: error instanceof Error ? error.message : String(error),
      });
      return;
    }
    const drawnPaths = built.linearPaths.vertices.length;
    const count = built.linear.pointCount;
    this.note.hidden = drawnPaths === count;
    this.note.textContent = t("explain:morphPaths.sampled", {
      drawn: drawnPaths,
      count,
      every: Math.ceil(count / drawnPaths),
    });
    this.figure.element.style.display = "";
    const f = this.figure;
    const closeRing = (xy: Float64Array) => (scene.closed ? flat([xy], [xy[0]!, xy[1]!]) : xy);
    if (this.drawn !== built) {
      // The keyframes and vertex paths change with the scene or the keyframe pair only.
      this.drawn = built;
      this.dynamic = [];
      f.begin(flat([...built.linearPaths.paths, ...built.vectorPaths.paths]));
      f.polyline(closeRing(built.linear.keys[built.pair]!.xy), "fig-key-a");
      f.polyline(closeRing(built.linear.keys[built.pair + 1]!.xy), "fig-key-b");
      built.linearPaths.paths.forEach((path, k) => {
        const vertex = built.linearPaths.vertices[k]!;
        f.polyline(path, "fig-linear-path", { vertex, coords: JSON.stringify(Array.from(path)) });
      });
      built.vectorPaths.paths.forEach((path, k) => {
        const vertex = built.vectorPaths.vertices[k]!;
        f.polyline(path, "fig-vector-path", { vertex, coords: JSON.stringify(Array.from(path)) });
      });
    }
    for (const node of this.dynamic) node.remove();
    this.dynamic = [];
    const frame = built.vector.frameAt(time);
    // Drawn open: for a closed outline the chain's last edge goes from P(n−1) to P_n, not to P0.
    this.dynamic.push(f.polyline(frame.points, "fig-frame", { time }));
    if (scene.closed) {
      // The chain's last edge P(n−1) → P_n, and the gap P_n → P0.
      const { points, chainEnd: end, chainGap: gap } = frame;
      const n = points.length / 2;
      const start = [points[0]!, points[1]!];
      const last = [points[2 * (n - 1)]!, points[2 * (n - 1) + 1]!];
      this.dynamic.push(
        f.polyline([...last, ...end], "fig-frame"),
        f.polyline([...end, ...start], "fig-gap", {
          gap,
          from: JSON.stringify(end),
          to: JSON.stringify(start),
        }),
        f.circle(end[0], end[1], 2.5, "fig-marker", { role: "chain-end" }),
      );
      const length = perimeter(points, true);
      this.gap.dataset.value = String(gap);
      this.gap.textContent = gapText(scene.morph.method, time, n, gap, length > 0 ? (100 * gap) / length : 0);
    } else {
      delete this.gap.dataset.value;
      this.gap.textContent = scene.closed ? "" : t("explain:morphPaths.openOutline");
    }
  }

  private build(scene: MorphScene, morph: Morph, time: number): Built {
    const pair = morph.keyIntervalAt(time).key;
    const previous = this.built;
    if (previous && previous.scene === scene && previous.pair === pair) return previous;
    const sameScene = previous?.scene === scene;
    const linear = sameScene
      ? previous!.linear
      : scene.morph.method === "linear"
        ? morph
        : morphWithMethod(scene, "linear");
    const vector = sameScene
      ? previous!.vector
      : scene.morph.method === "vector"
        ? morph
        : morphWithMethod(scene, "vector");
    const shown = spreadVertices(linear.pointCount, MAX_PATHS);
    this.built = {
      scene,
      linear,
      vector,
      pair,
      linearPaths: vertexPaths(linear, pair, STEPS, shown),
      vectorPaths: vertexPaths(vector, pair, STEPS, shown),
    };
    return this.built;
  }
}
