import type { FfdScene } from "@animlab/core";
import { el } from "../ui/dom.js";
import { CheckboxField, NumberField, SelectField } from "../ui/fields.js";
import { panelSection } from "../ui/panelSection.js";
import { FfdPerformanceSection } from "./ffdPerformanceSection.js";
import type { DeformStats } from "./ffdView.js";
import { MESH_FILE_ACCEPT } from "./meshFileNames.js";

/** What the FFD panels ask of the lab. */
export interface FfdPanelActions {
  /**
   * A lattice division typed or stepped (live, as the Path lab's number boxes): one undo step
   * per entry (`endDivision` closes it). False when core refuses the value.
   */
  setDivision(axis: 0 | 1 | 2, value: number): boolean;
  endDivision(): void;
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

type Basis = FfdScene["lattice"]["basis"];
type Outside = FfdScene["lattice"]["outside"];
type BuiltinMesh = "cylinder" | "plane" | "teapot" | "bunny";
type DragMode = "points" | "mesh";

const fmt = (v: number, digits = 3) => (Math.abs(v) < 5e-13 ? 0 : v).toFixed(digits);

function button(testId: string, text: string, onClick: () => void): HTMLButtonElement {
  const node = el("button", { className: "button", text, testId, attrs: { type: "button" } });
  node.addEventListener("click", onClick);
  return node;
}

/**
 * The FFD lab's left column, built from the studio's shared components (panelSection and
 * ui/fields.ts, as the Path lab's): Lattice (divisions l, m, n in one row, basis, outside
 * policy, reset), Drag (mode and selection), Mesh (built-in or a file, its figures), Display,
 * Export, and a Performance section that starts collapsed (timings are for developers, not in
 * a student's way).
 */
export class FfdSettingsPanel {
  readonly element: HTMLElement;
  private readonly divisions: NumberField[];
  private readonly basis: SelectField<Basis>;
  private readonly outside: SelectField<Outside>;
  private readonly mesh: SelectField<BuiltinMesh>;
  /** The mesh menu's entry for an imported file (shown only when the scene's mesh is a file). */
  private readonly fileOption = el("option", { attrs: { value: "file", disabled: "" } });
  private readonly meshInput: HTMLInputElement;
  private readonly dragMode: SelectField<DragMode>;
  private readonly showLattice: CheckboxField;
  private readonly showFoldOver: CheckboxField;
  private readonly summary = el("p", { testId: "ffd-lattice-summary", className: "hint" });
  private readonly stats = el("p", { testId: "ffd-mesh-stats", className: "hint" });
  private readonly bounds = el("p", { testId: "ffd-bounds", className: "hint ffd-bounds" });
  private readonly selection = el("p", { testId: "ffd-selection", className: "hint" });
  private readonly performance: FfdPerformanceSection;

  /** `animate`: the Keyframes and Deformers sections, shown after Lattice. */
  constructor(actions: FfdPanelActions, animate: readonly HTMLElement[] = []) {
    this.divisions = (["l", "m", "n"] as const).map(
      (name, axis) =>
        new NumberField({
          testId: `ffd-div-${name}`,
          label: name,
          step: 1,
          onInput: (value) => actions.setDivision(axis as 0 | 1 | 2, value),
          onEnd: () => actions.endDivision(),
        }),
    );
    for (const [axis, field] of this.divisions.entries()) {
      field.input.min = "1";
      field.input.max = "6";
      field.input.title = `Divisions along ${"STU"[axis]} (1 to 6)`;
    }
    this.basis = new SelectField<Basis>({
      testId: "ffd-basis",
      label: "Basis",
      options: [
        { value: "bernstein", label: "Bernstein" },
        { value: "bspline", label: "B-spline" },
      ],
      onChange: (v) => actions.setLattice("basis", v),
    });
    this.outside = new SelectField<Outside>({
      testId: "ffd-outside",
      label: "Outside the lattice",
      options: [
        { value: "unchanged", label: "unchanged" },
        { value: "clamp", label: "clamp" },
        { value: "falloff", label: "falloff" },
      ],
      onChange: (v) => actions.setLattice("outside", v),
    });
    this.dragMode = new SelectField<DragMode>({
      testId: "ffd-drag-mode",
      label: "Drag",
      options: [
        { value: "points", label: "Control points (gizmo)" },
        { value: "mesh", label: "Points of the mesh (direct)" },
      ],
      onChange: (v) => actions.setDirectMode(v === "mesh"),
    });
    this.mesh = new SelectField<BuiltinMesh>({
      testId: "ffd-mesh",
      label: "Mesh",
      options: [
        { value: "cylinder", label: "cylinder" },
        { value: "plane", label: "plane" },
        { value: "teapot", label: "teapot" },
        { value: "bunny", label: "bunny" },
      ],
      onChange: (v) => actions.setMesh(v),
    });
    this.mesh.select.append(this.fileOption);
    this.meshInput = el("input", {
      testId: "ffd-open-mesh-input",
      attrs: { type: "file", accept: MESH_FILE_ACCEPT, hidden: "" },
    });
    this.meshInput.addEventListener("change", () => {
      const file = this.meshInput.files?.[0];
      this.meshInput.value = ""; // the same file may be opened again
      if (file) actions.openMesh(file);
    });
    this.showLattice = new CheckboxField({
      testId: "ffd-show-lattice",
      label: "Show lattice",
      onChange: (v) => actions.setDisplay("showLattice", v),
    });
    this.showFoldOver = new CheckboxField({
      testId: "ffd-show-foldover",
      label: "Show fold-over (det J ≤ 0 in red)",
      onChange: (v) => actions.setDisplay("showFoldOver", v),
    });
    this.performance = new FfdPerformanceSection(() => actions.measure());

    this.element = el("div", { className: "parameter-panel ffd-settings", testId: "ffd-settings" }, [
      el("h2", { text: "Parameters" }),
      panelSection({ id: "ffd.lattice", title: "Lattice" }, [
        el("p", { className: "hint", text: "Divisions l, m, n along S, T, U (1 to 6 each)" }),
        el(
          "div",
          { className: "ffd-divisions" },
          this.divisions.map((field) => field.element),
        ),
        this.summary,
        this.basis.element,
        this.outside.element,
        button("ffd-reset", "Reset lattice", () => actions.resetLattice()),
      ]),
      ...animate,
      panelSection({ id: "ffd.drag", title: "Drag" }, [
        this.dragMode.element,
        this.selection,
        el("p", {
          className: "hint",
          text: "Dragging a point of the mesh (or Alt+drag in either mode) solves the smallest lattice change that moves it with the cursor: ΔP = B⁺ΔX (Hsu, Hughes, Kaufman 1992).",
        }),
        el("p", {
          className: "hint",
          text: "A drag is stored as a keyframe move at the current time (without keyframes, or with one: in that single, static keyframe); where deformers act, as the move before them that gives the dragged lattice.",
        }),
      ]),
      panelSection({ id: "ffd.mesh", title: "Mesh" }, [
        this.mesh.element,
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
      ]),
      panelSection({ id: "ffd.display", title: "Display" }, [
        this.showLattice.element,
        this.showFoldOver.element,
      ]),
      panelSection({ id: "ffd.export", title: "Export" }, [
        el("div", { className: "button-row" }, [
          button("ffd-export-obj", "Export OBJ", () => actions.exportObj()),
          button("ffd-export-glb", "Export GLB", () => actions.exportGlb()),
        ]),
      ]),
      this.performance.element,
    ]);
  }

  update(scene: FfdScene, directMode: boolean): void {
    this.dragMode.setValue(directMode ? "mesh" : "points");
    const { lattice, mesh, display } = scene;
    for (const [axis, field] of this.divisions.entries()) field.setValue(lattice.divisions[axis]!);
    this.basis.setValue(lattice.basis);
    this.outside.setValue(lattice.outside);
    this.fileOption.hidden = mesh.type !== "file";
    this.fileOption.textContent = mesh.type === "file" ? `file: ${mesh.path}` : "";
    this.mesh.select.value = mesh.type === "builtin" ? mesh.name : "file";
    this.showLattice.setChecked(display.showLattice);
    this.showFoldOver.setChecked(display.showFoldOver);
    const [l, m, n] = lattice.divisions;
    this.summary.textContent = `${l + 1} x ${m + 1} x ${n + 1} = ${(l + 1) * (m + 1) * (n + 1)} control points`;
  }

  showStats(stats: DeformStats | null, selection: string): void {
    this.selection.textContent = selection;
    if (!stats) return;
    this.stats.textContent = `${stats.vertices} vertices, ${stats.triangles} triangles, ${stats.folded} folded${stats.foldOverDeferred ? " (checked when the mesh is still)" : ""}`;
    const [lo, hi] = stats.bounds;
    this.bounds.textContent = `bounds: [${lo.map((v) => fmt(v)).join(", ")}] – [${hi.map((v) => fmt(v)).join(", ")}]`;
    this.performance.showStats(stats);
  }

  showMeasured(text: string): void {
    this.performance.showMeasured(text);
  }
}
