import type { FfdScene } from "@animlab/core";
import { t } from "../i18n/index.js";
import { el } from "../ui/dom.js";
import { CheckboxField, NumberField, SelectField } from "../ui/fields.js";
import { formatFixed } from "../ui/format.js";
import { panelSection } from "../ui/panelSection.js";
import { controlPointCount, triangleCount, vertexCount } from "./ffdCounts.js";
import { FfdPerformanceSection } from "./ffdPerformanceSection.js";
import { LATTICE_PRESETS, type LatticePreset, latticePresetOf } from "./ffdSceneEdits.js";
import type { DeformStats } from "./ffdViewTypes.js";
import { LatticeFrameSection } from "./latticeFrameSection.js";
import { MESH_FILE_ACCEPT } from "./meshFileNames.js";
import type { FfdSelectionTools } from "./selectionTools.js";

/** What the FFD panels ask of the lab. */
export interface FfdPanelActions {
  /**
   * A lattice division typed or stepped (live, as the Path lab's number boxes): one undo step
   * per entry (`endDivision` closes it). False when core refuses the value.
   */
  setDivision(axis: 0 | 1 | 2, value: number): boolean;
  endDivision(): void;
  /** A lattice preset: its divisions l, m, n in one undo step. */
  setPreset(preset: LatticePreset): void;
  /** Fit the lattice to the mesh (its box plus the margin; an explicit frame is dropped). */
  fitLattice(): void;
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
  private readonly preset: SelectField<LatticePreset | "">;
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
  /** The lattice box X0, S, T, U and the selection tools' menus (with the lab's tools). */
  private readonly frame: LatticeFrameSection | null;

  /**
   * `animate`: the Keyframes and Deformers sections, shown after Lattice; `tools`: the view's
   * selection and placement tools (the Lattice box fields and the G/R/S target and gizmo mode).
   */
  constructor(actions: FfdPanelActions, animate: readonly HTMLElement[] = [], tools?: FfdSelectionTools) {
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
      field.input.title = t("ffd:settings.divisionTitle", { axis: "STU"[axis] });
    }
    this.preset = new SelectField<LatticePreset | "">({
      testId: "ffd-preset",
      label: t("ffd:settings.preset"),
      options: [
        { value: "", label: t("ffd:settings.presets.none") },
        ...(Object.keys(LATTICE_PRESETS) as LatticePreset[]).map((value) => ({
          value,
          label: t(`ffd:settings.presets.${value}`),
        })),
      ],
      onChange: (v) => {
        if (v) actions.setPreset(v);
      },
    });
    this.basis = new SelectField<Basis>({
      testId: "ffd-basis",
      label: t("ffd:settings.basis"),
      options: [
        { value: "bernstein", label: t("ffd:settings.bases.bernstein") },
        { value: "bspline", label: t("ffd:settings.bases.bspline") },
      ],
      onChange: (v) => actions.setLattice("basis", v),
    });
    this.outside = new SelectField<Outside>({
      testId: "ffd-outside",
      label: t("ffd:settings.outside"),
      options: (["unchanged", "clamp", "falloff"] as const).map((value) => ({
        value,
        label: t(`ffd:settings.outsides.${value}`),
      })),
      onChange: (v) => actions.setLattice("outside", v),
    });
    this.dragMode = new SelectField<DragMode>({
      testId: "ffd-drag-mode",
      label: t("ffd:settings.drag"),
      options: [
        { value: "points", label: t("ffd:settings.dragModes.points") },
        { value: "mesh", label: t("ffd:settings.dragModes.mesh") },
      ],
      onChange: (v) => actions.setDirectMode(v === "mesh"),
    });
    this.mesh = new SelectField<BuiltinMesh>({
      testId: "ffd-mesh",
      label: t("ffd:settings.mesh"),
      options: (["cylinder", "plane", "teapot", "bunny"] as const).map((value) => ({
        value,
        label: t(`ffd:settings.meshes.${value}`),
      })),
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
      label: t("ffd:settings.showLattice"),
      onChange: (v) => actions.setDisplay("showLattice", v),
    });
    this.showFoldOver = new CheckboxField({
      testId: "ffd-show-foldover",
      label: t("ffd:settings.showFoldOver"),
      onChange: (v) => actions.setDisplay("showFoldOver", v),
    });
    this.performance = new FfdPerformanceSection(() => actions.measure());
    this.frame = tools ? new LatticeFrameSection(tools) : null;

    this.element = el("div", { className: "parameter-panel ffd-settings", testId: "ffd-settings" }, [
      el("h2", { text: t("ffd:settings.heading") }),
      panelSection({ id: "ffd.lattice", title: t("ffd:settings.sections.lattice") }, [
        el("p", { className: "hint", text: t("ffd:settings.divisionsHint") }),
        el(
          "div",
          { className: "ffd-divisions" },
          this.divisions.map((field) => field.element),
        ),
        this.summary,
        this.preset.element,
        this.basis.element,
        this.outside.element,
        el("div", { className: "button-row" }, [
          button("ffd-fit", t("ffd:settings.fit"), () => actions.fitLattice()),
          button("ffd-reset", t("ffd:settings.reset"), () => actions.resetLattice()),
        ]),
        ...(this.frame ? [this.frame.element] : []),
      ]),
      ...animate,
      panelSection({ id: "ffd.drag", title: t("ffd:settings.sections.drag") }, [
        this.dragMode.element,
        this.selection,
        el("p", {
          className: "hint",
          text: t("ffd:settings.directHint"),
        }),
        el("p", {
          className: "hint",
          text: t("ffd:settings.dragStoredHint"),
        }),
      ]),
      panelSection({ id: "ffd.mesh", title: t("ffd:settings.sections.mesh") }, [
        this.mesh.element,
        el("div", { className: "button-row" }, [
          button("ffd-open-mesh", t("ffd:settings.openMesh"), () => this.meshInput.click()),
          this.meshInput,
        ]),
        el("p", {
          className: "hint",
          text: t("ffd:settings.meshFilesHint"),
        }),
        this.stats,
        this.bounds,
      ]),
      panelSection({ id: "ffd.display", title: t("ffd:settings.sections.display") }, [
        this.showLattice.element,
        this.showFoldOver.element,
      ]),
      panelSection({ id: "ffd.export", title: t("ffd:settings.sections.export") }, [
        el("div", { className: "button-row" }, [
          button("ffd-export-obj", t("ffd:settings.exportObj"), () => actions.exportObj()),
          button("ffd-export-glb", t("ffd:settings.exportGlb"), () => actions.exportGlb()),
        ]),
      ]),
      this.performance.element,
    ]);
  }

  update(scene: FfdScene, directMode: boolean): void {
    this.dragMode.setValue(directMode ? "mesh" : "points");
    this.frame?.update(scene);
    const { lattice, mesh, display } = scene;
    for (const [axis, field] of this.divisions.entries()) field.setValue(lattice.divisions[axis]!);
    this.preset.setValue(latticePresetOf(scene) ?? "");
    this.basis.setValue(lattice.basis);
    this.outside.setValue(lattice.outside);
    this.fileOption.hidden = mesh.type !== "file";
    this.fileOption.textContent =
      mesh.type === "file" ? t("ffd:settings.fileOption", { path: mesh.path }) : "";
    this.mesh.select.value = mesh.type === "builtin" ? mesh.name : "file";
    this.showLattice.setChecked(display.showLattice);
    this.showFoldOver.setChecked(display.showFoldOver);
    const [l, m, n] = lattice.divisions;
    this.summary.textContent = t("ffd:settings.summary", {
      a: l + 1,
      b: m + 1,
      c: n + 1,
      points: controlPointCount((l + 1) * (m + 1) * (n + 1)),
    });
  }

  showStats(stats: DeformStats | null, selection: string): void {
    this.selection.textContent = selection;
    if (!stats) return;
    this.stats.textContent = t(stats.foldOverDeferred ? "ffd:settings.statsDeferred" : "ffd:settings.stats", {
      vertices: vertexCount(stats.vertices),
      triangles: triangleCount(stats.triangles),
      folded: stats.folded,
    });
    const [lo, hi] = stats.bounds;
    const corner = (p: readonly number[]) => p.map((v) => formatFixed(v, 3)).join(", ");
    this.bounds.textContent = t("ffd:settings.bounds", { lo: corner(lo), hi: corner(hi) });
    this.performance.showStats(stats);
  }

  showMeasured(text: string): void {
    this.performance.showMeasured(text);
  }
}
