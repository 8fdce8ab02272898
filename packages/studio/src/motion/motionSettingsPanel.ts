import type { InversionMode, MotionScene, MotionSpec, SceneMotion } from "@animlab/core";
import type { PathActions } from "../app/pathActions.js";
import { t } from "../i18n/index.js";
import { el } from "../ui/dom.js";
import { CheckboxField, SelectField, SliderField } from "../ui/fields.js";
import { formatNumber } from "../ui/format.js";
import { panelSection } from "../ui/panelSection.js";
import { withMotion, withMotionDisplay, withObject, withOrientation } from "./motionEdits.js";
import { ObjectsPanel } from "./objectsPanel.js";

type Distance = MotionSpec["distance"];

/** A collapsible section of the Motion settings, remembered as "motion.<id>". */
function section(id: string, title: string, children: (Node | null)[], testId?: string): HTMLElement {
  return panelSection({ id: `motion.${id}`, title, ...(testId ? { testId } : {}) }, children);
}

const INVERSIONS: readonly { value: InversionMode; label: string }[] = [
  { value: "table", label: t("motion:settings.inversions.table") },
  { value: "newton", label: t("motion:settings.inversions.newton") },
  { value: "bisection", label: t("motion:settings.inversions.bisection") },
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
  private readonly objects: ObjectsPanel;
  private readonly size: SliderField;
  private readonly orientationSection: HTMLElement;
  private readonly orientationMode: SelectField<"rmf" | "up">;
  private readonly banking: SliderField;
  private readonly arcMarkers: CheckboxField;
  private readonly uniformMarkers: CheckboxField;
  private readonly markerCount: SliderField;

  constructor(actions: PathActions<MotionScene>) {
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
        onInput: (value) =>
          edit(t("motion:settings.sliderEdit", { label, value: formatNumber(value) }), testId, (scene) =>
            make(scene, value),
          ),
        onEnd: end,
      });
    const distance = (scene: MotionScene, changes: Partial<Distance>) =>
      withMotion(scene, { distance: { ...scene.motion.distance, ...changes } });

    this.duration = slider(
      "duration",
      t("motion:settings.duration"),
      { min: 0.5, max: 30, step: 0.1, numberMax: 3600 },
      (scene, v) => withMotion(scene, { duration: v }),
    );
    this.fps = slider(
      "fps",
      t("motion:settings.fps"),
      { min: 1, max: 60, step: 1, numberMax: 240 },
      (scene, v) => withMotion(scene, { fps: v }),
    );
    this.from = slider(
      "distance-from",
      t("motion:settings.from"),
      { min: 0, max: 1, step: 0.01 },
      (scene, v) => distance(scene, { from: v }),
    );
    this.to = slider("distance-to", t("motion:settings.to"), { min: 0, max: 1, step: 0.01 }, (scene, v) =>
      distance(scene, { to: v }),
    );
    this.distanceNote = el("p", { className: "hint", testId: "distance-note" });
    this.inversion = new SelectField<InversionMode>({
      testId: "inversion",
      label: t("motion:settings.inversion"),
      options: INVERSIONS,
      onChange: (inversion) =>
        actions.edit(t("motion:settings.inversionEdit"), (scene) => withMotion(scene, { inversion })),
    });
    this.objects = new ObjectsPanel(actions);
    this.size = slider(
      "object-size",
      t("motion:settings.size"),
      { min: 0, max: 200, step: 1, numberMax: 1e6 },
      (scene, v) => withObject(scene, { size: v }),
    );
    this.orientationMode = new SelectField<"rmf" | "up">({
      testId: "orientation-mode",
      label: t("motion:settings.frame"),
      options: [
        { value: "rmf", label: t("motion:settings.frameRmf") },
        { value: "up", label: t("motion:settings.frameUp") },
      ],
      onChange: (mode) =>
        actions.edit(t("motion:settings.frame"), (scene) => withOrientation(scene, { mode })),
    });
    this.banking = slider(
      "banking",
      t("motion:settings.banking"),
      { min: 0, max: 1, step: 0.01 },
      (scene, v) => withOrientation(scene, { banking: v }),
      t("motion:settings.bankingHint"),
    );
    this.orientationSection = section(
      "orientation",
      t("motion:settings.sections.orientation"),
      [this.orientationMode.element, this.banking.element],
      "orientation-section",
    );
    this.arcMarkers = new CheckboxField({
      testId: "show-arc-length-markers",
      label: t("motion:settings.arcMarkers"),
      onChange: (checked) =>
        actions.edit(t("motion:settings.arcMarkersEdit"), (scene) =>
          withMotionDisplay(scene, { showArcLengthMarkers: checked }),
        ),
    });
    this.uniformMarkers = new CheckboxField({
      testId: "show-uniform-markers",
      label: t("motion:settings.uniformMarkers"),
      onChange: (checked) =>
        actions.edit(t("motion:settings.uniformMarkersEdit"), (scene) =>
          withMotionDisplay(scene, { showUniformMarkers: checked }),
        ),
    });
    this.markerCount = slider(
      "marker-count",
      t("motion:settings.markerCount"),
      { min: 2, max: 100, step: 1, numberMax: 500 },
      (scene, v) => withMotionDisplay(scene, { markerCount: v }),
    );

    // No heading of its own: the lab shows it in its "Motion" group (labs/motionLab.ts).
    this.element = el("div", { className: "parameter-panel motion-settings", testId: "motion-settings" }, [
      section("timing", t("motion:settings.sections.timing"), [
        this.duration.element,
        this.fps.element,
        this.from.element,
        this.to.element,
        this.distanceNote,
      ]),
      section("markers", t("motion:settings.sections.markers"), [
        this.arcMarkers.element,
        this.uniformMarkers.element,
        this.markerCount.element,
      ]),
      section("arc-length", t("motion:settings.sections.arcLength"), [this.inversion.element]),
      section("object", t("motion:settings.sections.object"), [
        this.objects.element,
        this.size.element,
        this.objects.followersElement,
      ]),
      this.orientationSection,
    ]);
  }

  update(scene: MotionScene, built: SceneMotion): void {
    const { motion, display } = scene;
    this.duration.setValue(motion.duration);
    this.fps.setValue(motion.fps);
    const fraction = motion.distance.unit === "fraction";
    // Timing keys place the object themselves: the stretch travelled is not used.
    const keyed = motion.profile.type === "path-keys";
    this.from.element.hidden = !fraction || keyed;
    this.to.element.hidden = !fraction || keyed;
    if (fraction) {
      this.from.setValue(motion.distance.from);
      this.to.setValue(motion.distance.to ?? 1);
    }
    const { fromLength, toLength } = built.motion;
    this.distanceNote.textContent = keyed
      ? t("motionKeys:distanceNote", { total: formatNumber(built.arc.totalLength, 2) })
      : t(fraction ? "motion:settings.distanceNote" : "motion:settings.distanceNoteAbsolute", {
          from: formatNumber(fromLength, 2),
          to: formatNumber(toLength, 2),
          total: formatNumber(built.arc.totalLength, 2),
        });
    this.inversion.setValue(motion.inversion);
    this.objects.update(scene);
    this.size.setValue(motion.object.size);
    this.orientationSection.hidden = scene.path.dimension !== 3;
    this.orientationMode.setValue(motion.orientation.mode);
    this.banking.setValue(motion.orientation.banking);
    this.arcMarkers.setChecked(display.showArcLengthMarkers);
    this.uniformMarkers.setChecked(display.showUniformMarkers);
    this.markerCount.setValue(display.markerCount);
  }
}
