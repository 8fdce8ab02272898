import type { FfdScene } from "@animlab/core";
import { el, uniqueId } from "../ui/dom.js";
import type { DeformStats, VertexInfo } from "./ffdView.js";
import { MESH_FILE_ACCEPT } from "./meshFileNames.js";

/** What the FFD panels ask of the lab. */
export interface FfdPanelActions {
  setDivision(axis: 0 | 1 | 2, value: number): void;
  setLattice(field: "basis" | "outside", value: string): void;
  setMesh(name: string): void;
  /** Open mesh…: an OBJ, STL, PLY, glTF or GLB file as the lab's mesh. */
  openMesh(file: File): void;
  setDisplay(field: "showLattice" | "showFoldOver", value: boolean): void;
  /** Drag points of the mesh (direct manipulation) instead of control points. */
  setDirectMode(on: boolean): void;
  resetLattice(): void;
  exportObj(): void;
  exportGlb(): void;
  measure(): void;
  togglePlay(): void;
  seek(time: number): void;
}

function field(label: string, control: HTMLElement): HTMLElement {
  const id = uniqueId("ffd");
  control.id = id;
  return el("div", { className: "field" }, [el("label", { text: label, attrs: { for: id } }), control]);
}

function select(
  testId: string,
  options: [string, string][],
  onChange: (value: string) => void,
): HTMLSelectElement {
  const node = el(
    "select",
    { testId, className: "menu" },
    options.map(([value, text]) => el("option", { text, attrs: { value } })),
  );
  node.addEventListener("change", () => onChange(node.value));
  return node;
}

function checkbox(testId: string, onChange: (value: boolean) => void): HTMLInputElement {
  const node = el("input", { testId, attrs: { type: "checkbox" } });
  node.addEventListener("change", () => onChange(node.checked));
  return node;
}

function button(testId: string, text: string, onClick: () => void): HTMLButtonElement {
  const node = el("button", { className: "button", text, testId, attrs: { type: "button" } });
  node.addEventListener("click", onClick);
  return node;
}

const fmt = (v: number, digits = 3) => (Math.abs(v) < 5e-13 ? 0 : v).toFixed(digits);

/** The FFD lab's left column: lattice, mesh, display, export, measurement. */
export class FfdSettingsPanel {
  readonly element: HTMLElement;
  private readonly divisions: HTMLInputElement[];
  private readonly basis: HTMLSelectElement;
  private readonly outside: HTMLSelectElement;
  private readonly mesh: HTMLSelectElement;
  /** The mesh menu's entry for an imported file (shown only when the scene's mesh is a file). */
  private readonly fileOption = el("option", { attrs: { value: "file", disabled: "" } });
  private readonly meshInput: HTMLInputElement;
  private readonly dragMode: HTMLSelectElement;
  private readonly showLattice: HTMLInputElement;
  private readonly showFoldOver: HTMLInputElement;
  private readonly summary = el("p", { testId: "ffd-lattice-summary" });
  private readonly stats = el("p", { testId: "ffd-mesh-stats" });
  private readonly deformTime = el("p", { testId: "ffd-deform-time" });
  private readonly stepTime = el("p", { testId: "ffd-step-time", className: "hint" });
  private readonly bounds = el("p", { testId: "ffd-bounds" });
  private readonly selection = el("p", { testId: "ffd-selection" });
  private readonly measured = el("pre", { testId: "ffd-measure-result", className: "ffd-measure" });

  constructor(actions: FfdPanelActions) {
    this.divisions = (["l", "m", "n"] as const).map((name, axis) => {
      const input = el("input", {
        testId: `ffd-div-${name}`,
        attrs: { type: "number", min: "1", max: "6", step: "1" },
      });
      input.addEventListener("change", () => actions.setDivision(axis as 0 | 1 | 2, Number(input.value)));
      return input;
    });
    this.basis = select(
      "ffd-basis",
      [
        ["bernstein", "Bernstein"],
        ["bspline", "B-spline"],
      ],
      (v) => actions.setLattice("basis", v),
    );
    this.outside = select(
      "ffd-outside",
      [
        ["unchanged", "unchanged"],
        ["clamp", "clamp"],
        ["falloff", "falloff"],
      ],
      (v) => actions.setLattice("outside", v),
    );
    this.mesh = select(
      "ffd-mesh",
      [
        ["cylinder", "cylinder"],
        ["plane", "plane"],
        ["teapot", "teapot"],
        ["bunny", "bunny"],
      ],
      (v) => actions.setMesh(v),
    );
    this.dragMode = select(
      "ffd-drag-mode",
      [
        ["points", "control points (gizmo)"],
        ["mesh", "points of the mesh (direct manipulation)"],
      ],
      (v) => actions.setDirectMode(v === "mesh"),
    );
    this.mesh.append(this.fileOption);
    this.meshInput = el("input", {
      testId: "ffd-open-mesh-input",
      attrs: { type: "file", accept: MESH_FILE_ACCEPT, hidden: "" },
    });
    this.meshInput.addEventListener("change", () => {
      const file = this.meshInput.files?.[0];
      this.meshInput.value = ""; // the same file may be opened again
      if (file) actions.openMesh(file);
    });
    this.showLattice = checkbox("ffd-show-lattice", (v) => actions.setDisplay("showLattice", v));
    this.showFoldOver = checkbox("ffd-show-foldover", (v) => actions.setDisplay("showFoldOver", v));
    this.element = el("section", { className: "panel ffd-settings", testId: "ffd-settings" }, [
      el("h2", { text: "Lattice" }),
      field("l (divisions along S)", this.divisions[0]!),
      field("m (divisions along T)", this.divisions[1]!),
      field("n (divisions along U)", this.divisions[2]!),
      field("Basis", this.basis),
      field("Outside the lattice", this.outside),
      this.summary,
      button("ffd-reset", "Reset lattice", () => actions.resetLattice()),
      field("Drag", this.dragMode),
      el("p", {
        className: "hint",
        text: "Dragging a point of the mesh (or Alt+drag in either mode) solves the smallest lattice change that moves it with the cursor: ΔP = B⁺ΔX (Hsu, Hughes, Kaufman 1992).",
      }),
      el("p", {
        className: "hint",
        text: "A drag is stored as a keyframe move at the current time (without keyframes, or with one: in that single, static keyframe); where deformers act, as the move before them that gives the dragged lattice.",
      }),
      this.selection,
      el("h2", { text: "Mesh" }),
      field("Mesh", this.mesh),
      el("div", { className: "button-row" }, [
        button("ffd-open-mesh", "Open mesh…", () => this.meshInput.click()),
        this.meshInput,
      ]),
      el("p", {
        className: "hint",
        text: "OBJ, STL, PLY, glTF or GLB (or drop one on the view); kept in this browser for the scene.",
      }),
      this.stats,
      this.bounds,
      this.deformTime,
      this.stepTime,
      el("h2", { text: "Display" }),
      field("Show lattice", this.showLattice),
      field("Show fold-over (det J ≤ 0 in red)", this.showFoldOver),
      el("h2", { text: "Export" }),
      el("div", { className: "button-row" }, [
        button("ffd-export-obj", "Export OBJ", () => actions.exportObj()),
        button("ffd-export-glb", "Export GLB", () => actions.exportGlb()),
      ]),
      el("h2", { text: "Speed" }),
      button("ffd-measure", "Measure deform (teapot, bunny, 200k plane)", () => actions.measure()),
      this.measured,
    ]);
  }

  update(scene: FfdScene, directMode: boolean): void {
    this.dragMode.value = directMode ? "mesh" : "points";
    const { lattice, mesh, display } = scene;
    this.divisions.forEach((input, axis) => {
      if (document.activeElement !== input) input.value = String(lattice.divisions[axis]);
    });
    this.basis.value = lattice.basis;
    this.outside.value = lattice.outside;
    this.fileOption.hidden = mesh.type !== "file";
    this.fileOption.textContent = mesh.type === "file" ? `file: ${mesh.path}` : "";
    this.mesh.value = mesh.type === "builtin" ? mesh.name : "file";
    this.showLattice.checked = display.showLattice;
    this.showFoldOver.checked = display.showFoldOver;
    const [l, m, n] = lattice.divisions;
    this.summary.textContent = `${l + 1} x ${m + 1} x ${n + 1} = ${(l + 1) * (m + 1) * (n + 1)} control points`;
  }

  showStats(stats: DeformStats | null, selection: string): void {
    this.selection.textContent = selection;
    if (!stats) return;
    this.stats.textContent = `${stats.vertices} vertices, ${stats.triangles} triangles, ${stats.folded} folded${stats.foldOverDeferred ? " (checked when the mesh is still)" : ""}`;
    const [lo, hi] = stats.bounds;
    this.bounds.textContent = `bounds: [${lo.map((v) => fmt(v)).join(", ")}] – [${hi.map((v) => fmt(v)).join(", ")}]`;
    this.deformTime.textContent =
      `deform: ${stats.deformMs.toFixed(1)} ms (${stats.kernel === "wasm-simd" ? "WebAssembly SIMD" : "JavaScript"})` +
      (stats.dragMs === null ? "" : ` · last drag update: ${stats.dragMs.toFixed(1)} ms`);
    const { step } = stats;
    this.stepTime.textContent =
      `last step: ${step.total.toFixed(1)} ms = evaluate ${step.evaluate.toFixed(1)} + normals ${step.normals.toFixed(1)} + fold-over ${step.foldOver.toFixed(1)} + colours ${step.colors.toFixed(1)} + bounds ${step.bounds.toFixed(1)}` +
      (step.normalsWorker === null ? "" : ` · normals in a worker: ${step.normalsWorker.toFixed(1)} ms`) +
      (step.split === null
        ? ""
        : ` · split: ${step.split.mainVertices} vertices here + ${step.split.workerVertices} in a worker (${step.split.workerEvaluate.toFixed(1)} ms there), complete after ${step.split.latency.toFixed(1)} ms (worker started after ${step.split.toWorker.toFixed(1)} ms, its reply waited ${step.split.back.toFixed(1)} ms)`);
  }

  showMeasured(text: string): void {
    this.measured.textContent = text;
  }
}

/** Play / pause and a time slider over the scene's animation. */
export class FfdTimeline {
  readonly element: HTMLElement;
  private readonly play: HTMLButtonElement;
  private readonly slider: HTMLInputElement;
  private readonly readout = el("span", { testId: "ffd-time-readout" });

  constructor(actions: FfdPanelActions) {
    this.play = button("ffd-play", "Play", () => actions.togglePlay());
    this.slider = el("input", {
      testId: "ffd-time",
      attrs: { type: "range", min: "0", max: "1", step: "any", "aria-label": "Time" },
    });
    this.slider.addEventListener("input", () => actions.seek(Number(this.slider.value)));
    this.element = el("div", { className: "timeline ffd-timeline", testId: "ffd-timeline" }, [
      this.play,
      this.slider,
      this.readout,
    ]);
  }

  update(time: number, duration: number, playing: boolean): void {
    this.play.textContent = playing ? "Pause" : "Play";
    this.slider.max = String(duration);
    if (document.activeElement !== this.slider || playing) this.slider.value = String(time);
    this.readout.textContent = `t = ${time.toFixed(2)} s / ${duration.toFixed(2)} s`;
  }
}

/** The Explain panel: the vertex under the cursor, its (s, t, u) and its weights. */
export class FfdExplainPanel {
  readonly element: HTMLElement;
  private readonly body = el("div", { testId: "ffd-explain-body" });
  private readonly lattice = el("p", { testId: "ffd-explain-lattice" });

  constructor() {
    this.element = el("section", { className: "panel explain ffd-explain", testId: "ffd-explain" }, [
      el("h2", { text: "Explain: the vertex under the cursor" }),
      this.lattice,
      this.body,
    ]);
  }

  update(info: VertexInfo | null, stats: DeformStats | null): void {
    if (stats) {
      const [a, b, c] = stats.lattice;
      this.lattice.textContent = `Lattice ${a} x ${b} x ${c} = ${a * b * c} control points; X′ = X + w Σ bᵢ(s) bⱼ(t) bₖ(u) ΔPᵢⱼₖ`;
    }
    if (!info) {
      this.body.replaceChildren(
        el("p", { className: "hint", text: "Point at the mesh to explain a vertex." }),
      );
      return;
    }
    const rows = info.weights
      .slice(0, 8)
      .map((w) =>
        el("tr", {}, [el("td", { text: `P${w.point.join("")}` }), el("td", { text: w.weight.toFixed(4) })]),
      );
    this.body.replaceChildren(
      el("p", { testId: "ffd-vertex", text: `vertex ${info.vertex}` }),
      el("p", {
        testId: "ffd-vertex-position",
        text: `X′ = (${info.position.map((v) => fmt(v, 4)).join(", ")})`,
      }),
      el("p", {
        testId: "ffd-vertex-local",
        text: `(s, t, u) = (${info.local.map((v) => fmt(v, 4)).join(", ")})`,
      }),
      el("p", {
        text: `${info.weights.length} control points with weight > 0; Σ w = ${info.weightSum.toFixed(4)}; largest:`,
      }),
      el("table", { testId: "ffd-weights", className: "ffd-weights" }, [
        el("tr", {}, [el("th", { text: "Pᵢⱼₖ" }), el("th", { text: "weight" })]),
        ...rows,
      ]),
    );
  }
}
