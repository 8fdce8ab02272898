import type { InversionMode, MotionScene, MotionSpec, SceneMotion } from "@animlab/core";
import type { StudioActions } from "../app/actions.js";
import { el } from "../ui/dom.js";
import { CheckboxField, SelectField, SliderField } from "../ui/fields.js";
import { formatNumber } from "../ui/format.js";
import { panelSection } from "../ui/panelSection.js";
import { withMotion, withMotionDisplay, withObject, withOrientation } from "./motionEdits.js";

type Distance = MotionSpec["distance"];

/** A collapsible section of the Motion settings, remembered as "motion.<id>". */
function section(id: string, title: string, children: (Node | null)[], testId?: string): HTMLElement {
  return panelSection({ id: `motion.${id}`, title, ...(testId ? { testId } : {}) }, children);
}

const INVERSIONS: readonly { value: InversionMode; label: string }[] = [
  { value: "table", label: "table (real-time, one Newton step)" },
  { value: "newton", label: "Newton-bisection" },
  { value: "bisection", label: "bisection (the course)" },
];

/**
 * The Motion lab's own parameters: timing (duration, fps, the stretch of path travelled),
 * how u = A⁻¹(s) is solved, the moving object, the 3D orientation, and the markers that show
 * arc-length against uniform-u sampling. The path itself is edited with the Path lab's panel.
 */
export class MotionSettingsPanel {
  readonly element: HTMLElement;
  private readonly duration: SliderField;
  private readonly fps: SliderField;
  private readonly from: SliderField;
  private readonly to: SliderField;
  private readonly distanceNote: HTMLElement;
  private readonly inversion: SelectField<InversionMode>;
  private readonly model: SelectField<"car" | "arrow">;
  private readonly size: SliderField;
  private readonly orientationSection: HTMLElement;
  private readonly orientationMode: SelectField<"rmf" | "up">;
  private readonly banking: SliderField;
  private readonly arcMarkers: CheckboxField;
  private readonly uniformMarkers: CheckboxField;
  private readonly markerCount: SliderField;

  constructor(actions: StudioActions<MotionScene>) {
    const end = () => actions.store.closeGroup();
    const edit = (what: string, key: string, make: (scene: MotionScene) => MotionScene) =>
      actions.edit(what, make, { mergeKey: key });
    const slider = (
      testId: string,
      label: string,
      range: { min: number; max: number; step: number; numberMax?: number },
      make: (scene: MotionScene, value: number) => MotionScene,
      hint?: string,
    ) =>
      new SliderField({
        testId,
        label,
        ...range,
        ...(hint ? { hint } : {}),
        onInput: (value) => edit(`${label} = ${formatNumber(value)}`, testId, (scene) => make(scene, value)),
        onEnd: end,
      });
    const distance = (scene: MotionScene, changes: Partial<Distance>) =>
      withMotion(scene, { distance: { ...scene.motion.distance, ...changes } });

    this.duration = slider(
      "duration",
      "Duration (s)",
      { min: 0.5, max: 30, step: 0.1, numberMax: 3600 },
      (scene, v) => withMotion(scene, { duration: v }),
    );
    this.fps = slider("fps", "Frames per second", { min: 1, max: 60, step: 1, numberMax: 240 }, (scene, v) =>
      withMotion(scene, { fps: v }),
    );
    this.from = slider(
      "distance-from",
      "Start at (fraction of the path)",
      { min: 0, max: 1, step: 0.01 },
      (scene, v) => distance(scene, { from: v }),
    );
    this.to = slider(
      "distance-to",
      "Stop at (fraction of the path)",
      { min: 0, max: 1, step: 0.01 },
      (scene, v) => distance(scene, { to: v }),
    );
    this.distanceNote = el("p", { className: "hint", testId: "distance-note" });
    this.inversion = new SelectField<InversionMode>({
      testId: "inversion",
      label: "Solve u = A⁻¹(s) by",
      options: INVERSIONS,
      onChange: (inversion) => actions.edit("Inversion", (scene) => withMotion(scene, { inversion })),
    });
    this.model = new SelectField<"car" | "arrow">({
      testId: "object-model",
      label: "Model",
      options: [
        { value: "car", label: "car" },
        { value: "arrow", label: "arrow" },
      ],
      onChange: (model) => actions.edit("Object", (scene) => withObject(scene, { model })),
    });
    this.size = slider(
      "object-size",
      "Object length (0 = 6% of the path's extent)",
      { min: 0, max: 200, step: 1, numberMax: 1e6 },
      (scene, v) => withObject(scene, { size: v }),
    );
    this.orientationMode = new SelectField<"rmf" | "up">({
      testId: "orientation-mode",
      label: "Frame",
      options: [
        { value: "rmf", label: "rotation-minimizing (no twist)" },
        { value: "up", label: "stay upright (up vector)" },
      ],
      onChange: (mode) => actions.edit("Frame", (scene) => withOrientation(scene, { mode })),
    });
    this.banking = slider(
      "banking",
      "Banking",
      { min: 0, max: 1, step: 0.01 },
      (scene, v) => withOrientation(scene, { banking: v }),
      "Roll into turns by atan(banking · v² κ / g)",
    );
    this.orientationSection = section(
      "orientation",
      "Orientation (3D)",
      [this.orientationMode.element, this.banking.element],
      "orientation-section",
    );
    this.arcMarkers = new CheckboxField({
      testId: "show-arc-length-markers",
      label: "The object at equal time steps (arc length)",
      onChange: (checked) =>
        actions.edit("Arc-length markers", (scene) =>
          withMotionDisplay(scene, { showArcLengthMarkers: checked }),
        ),
    });
    this.uniformMarkers = new CheckboxField({
      testId: "show-uniform-markers",
      label: "Equal steps of u (naive sampling)",
      onChange: (checked) =>
        actions.edit("Uniform-u markers", (scene) =>
          withMotionDisplay(scene, { showUniformMarkers: checked }),
        ),
    });
    this.markerCount = slider(
      "marker-count",
      "Markers of each kind",
      { min: 2, max: 100, step: 1, numberMax: 500 },
      (scene, v) => withMotionDisplay(scene, { markerCount: v }),
    );

    // No heading of its own: the lab shows it in its "Motion" group (labs/motionLab.ts).
    this.element = el("div", { className: "parameter-panel motion-settings", testId: "motion-settings" }, [
      section("timing", "Timing", [
        this.duration.element,
        this.fps.element,
        this.from.element,
        this.to.element,
        this.distanceNote,
      ]),
      section("markers", "Markers", [
        this.arcMarkers.element,
        this.uniformMarkers.element,
        this.markerCount.element,
      ]),
      section("arc-length", "Arc length", [this.inversion.element]),
      section("object", "Object", [this.model.element, this.size.element]),
      this.orientationSection,
    ]);
  }

  update(scene: MotionScene, built: SceneMotion): void {
    const { motion, display } = scene;
    this.duration.setValue(motion.duration);
    this.fps.setValue(motion.fps);
    const fraction = motion.distance.unit === "fraction";
    this.from.element.hidden = !fraction;
    this.to.element.hidden = !fraction;
    if (fraction) {
      this.from.setValue(motion.distance.from);
      this.to.setValue(motion.distance.to ?? 1);
    }
    const { fromLength, toLength } = built.motion;
    this.distanceNote.textContent = `Travels from s = ${formatNumber(fromLength, 2)} to s = ${formatNumber(toLength, 2)} of L = ${formatNumber(built.arc.totalLength, 2)}${fraction ? "" : " (absolute lengths: edit them in the scene file)"}.`;
    this.inversion.setValue(motion.inversion);
    this.model.setValue(motion.object.model);
    this.size.setValue(motion.object.size);
    this.orientationSection.hidden = scene.path.dimension !== 3;
    this.orientationMode.setValue(motion.orientation.mode);
    this.banking.setValue(motion.orientation.banking);
    this.arcMarkers.setChecked(display.showArcLengthMarkers);
    this.uniformMarkers.setChecked(display.showUniformMarkers);
    this.markerCount.setValue(display.markerCount);
  }
}
