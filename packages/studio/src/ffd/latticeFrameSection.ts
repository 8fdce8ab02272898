import type { FfdScene, LatticeFrame } from "@animlab/core";
import { t } from "../i18n/index.js";
import { el } from "../ui/dom.js";
import { NumberField, SelectField } from "../ui/fields.js";
import type { FfdSelectionTools, GizmoMode, TransformTarget } from "./selectionTools.js";

const VECTORS = ["origin", "s", "t", "u"] as const;
type FrameVector = (typeof VECTORS)[number];
const VECTOR_NAMES: Record<FrameVector, string> = { origin: "X0", s: "S", t: "T", u: "U" };
const AXES = ["x", "y", "z"] as const;

/**
 * The Lattice section's box and the selection tools (issue 15, lattice placement): the box's
 * X0, S, T, U as twelve number fields (typed or stepped live, one undo step per entry; any
 * non-flat box, so a shear is typed as it is), what G, R, S and the gizmo act on (the selected
 * control points or the box) and the gizmo's mode (move, rotate, scale). A fitted lattice shows
 * its fitted box; an edit makes it explicit. Edits go through the tools' host (the lab's edit)
 * and the view's placement (withLatticeFrame: the deformed lattice follows the box).
 */
export class LatticeFrameSection {
  readonly element: HTMLElement;
  private readonly fields: Record<FrameVector, NumberField[]>;
  private readonly target: SelectField<TransformTarget>;
  private readonly gizmo: SelectField<GizmoMode>;
  private readonly note = el("p", { className: "hint", testId: "ffd-frame-note" });
  private scene: FfdScene | null = null;

  constructor(private readonly tools: FfdSelectionTools) {
    this.fields = Object.fromEntries(
      VECTORS.map((vector) => [
        vector,
        AXES.map(
          (axis, a) =>
            new NumberField({
              testId: `ffd-frame-${vector}-${axis}`,
              label: t("ffd:frame.field", { vector: VECTOR_NAMES[vector], axis }),
              step: 0.05,
              onInput: (value) => this.set(vector, a, value),
              onEnd: () => tools.host.closeGroup(),
            }),
        ),
      ]),
    ) as Record<FrameVector, NumberField[]>;
    this.target = new SelectField<TransformTarget>({
      testId: "ffd-transform-target",
      label: t("ffd:frame.target"),
      options: (["points", "frame"] as const).map((value) => ({
        value,
        label: t(`ffd:frame.targets.${value}`),
      })),
      onChange: (v) => tools.setTarget(v),
    });
    this.gizmo = new SelectField<GizmoMode>({
      testId: "ffd-gizmo-mode",
      label: t("ffd:frame.gizmo"),
      options: (["translate", "rotate", "scale"] as const).map((value) => ({
        value,
        label: t(`ffd:frame.gizmoModes.${value}`),
      })),
      onChange: (v) => tools.setGizmoMode(v),
    });
    tools.changed.on(() => this.showTools());
    tools.rebuilt.on(() => {
      if (this.scene) this.update(this.scene);
    });
    this.element = el("div", { className: "ffd-frame", testId: "ffd-frame" }, [
      el("h3", { className: "ffd-frame-heading", text: t("ffd:frame.heading") }),
      ...VECTORS.map((vector) =>
        el(
          "div",
          { className: "ffd-frame-row" },
          this.fields[vector].map((field) => field.element),
        ),
      ),
      this.note,
      el("p", { className: "hint", text: t("ffd:frame.hint") }),
      el("div", { className: "ffd-frame-tools" }, [this.target.element, this.gizmo.element]),
      el("p", { className: "hint", text: t("ffd:frame.keysHint") }),
    ]);
    this.showTools();
  }

  /** The box of `scene` in the fields (the fitted box once the view can say it). */
  update(scene: FfdScene): void {
    this.scene = scene;
    const frame = this.frameOf(scene);
    for (const vector of VECTORS)
      this.fields[vector].forEach((field, a) => {
        field.setDisabled(frame === null);
        field.setValue(frame ? frame[vector][a]! : Number.NaN);
      });
    this.note.textContent =
      frame === null ? t("ffd:frame.loading") : scene.lattice.frame ? "" : t("ffd:frame.fitted");
    this.showTools();
  }

  private showTools(): void {
    this.target.setValue(this.tools.target);
    this.gizmo.setValue(this.tools.gizmoMode);
  }

  private frameOf(scene: FfdScene): LatticeFrame | null {
    const view = this.tools.view;
    if (scene.lattice.frame) return scene.lattice.frame;
    return view ? view.frameOf(scene) : null;
  }

  /** One number of the box typed: the box placed there (one undo step per entry). */
  private set(vector: FrameVector, axis: number, value: number): boolean {
    const view = this.tools.view;
    const scene = this.scene;
    if (!view || !scene || !Number.isFinite(value)) return false;
    const field = `${VECTOR_NAMES[vector]}.${AXES[axis]}`;
    return this.tools.host.edit(
      t("ffd:edits.frameField", { field }),
      (current) => {
        const frame = view.frameOf(current);
        if (!frame) throw new Error(t("ffd:frame.loading"));
        const changed = [...frame[vector]] as [number, number, number];
        changed[axis] = value;
        return view.placeFrame(current, { ...frame, [vector]: changed });
      },
      { mergeKey: `ffd-frame-${vector}-${axis}` },
    );
  }
}
