import {
  cruiseSpeed,
  EASE_NAMES,
  type EaseName,
  type MotionScene,
  type SceneMotion,
  type SpeedProfileSpec,
  speedSeries,
  VelocityCurve,
} from "@animlab/core";
import type { PathActions } from "../app/pathActions.js";
import { t } from "../i18n/index.js";
import { el } from "../ui/dom.js";
import { NumberField, SelectField, SliderField } from "../ui/fields.js";
import { formatNumber } from "../ui/format.js";
import {
  isEndKey,
  velocityCurveOf,
  withKeyDeleted,
  withKeyInserted,
  withKeyMoved,
  withProfile,
} from "./motionEdits.js";
import { type EaseHandle, easeTimes, SpeedCurveEditor } from "./speedCurveEditor.js";
import { SpeedPlots, type SpeedPlotsOptions } from "./speedPlots.js";
import { type ProfileType, presetOf, presetProfile, SPEED_PRESETS } from "./speedPresets.js";
import { SERIES_SAMPLES } from "./speedSeries.js";
import { roundTime, seedTimingKeys, timingKeysOf, withTimingKeyChanged } from "./timingKeyEdits.js";
import type { VelocityKeyHandle, VelocityKeyHandles } from "./velocityKeyHandles.js";

type Interpolation = "cardinal" | "monotone";

type EasedType = "sine-cruise" | "accelerate-cruise-decelerate";

/** The two ease-time fields of each eased profile: scene field (test id) and label. */
const EASE_FIELDS: Record<EasedType, [[string, string], [string, string]]> = {
  "sine-cruise": [
    ["ease-in", t("motion:speed.easeIn")],
    ["ease-out", t("motion:speed.easeOut")],
  ],
  "accelerate-cruise-decelerate": [
    ["accelerate-until", t("motion:speed.accelerateUntil")],
    ["decelerate-from", t("motion:speed.decelerateFrom")],
  ],
};

/** The profile with ease time `handle` set to `t` (eased profiles only). */
function withEase(profile: SpeedProfileSpec, handle: EaseHandle, t: number): SpeedProfileSpec {
  if (profile.type === "sine-cruise")
    return handle === 0 ? { ...profile, easeIn: t } : { ...profile, easeOut: t };
  if (profile.type === "accelerate-cruise-decelerate")
    return handle === 0 ? { ...profile, accelerateUntil: t } : { ...profile, decelerateFrom: t };
  return profile;
}

/**
 * The speed-curve panel: the profile preset, the (t, s) curve editor with its handles or keys,
 * the values of the ease times or of the selected key, the cruise speed, a warning where a
 * velocity curve runs backwards, and the live s(t), v(t), a(t) plots in real units.
 */
export class SpeedPanel {
  readonly element: HTMLElement;
  /** The s(t), v(t), a(t) plots' elements (the lab puts them in its plots area). */
  readonly plotElements: HTMLElement[];
  private readonly preset: SelectField<ProfileType>;
  private readonly editor: SpeedCurveEditor;
  /** The velocity curve's keys on the v(t) plot, dragged up and down to set the speed there. */
  private velocityKeys: VelocityKeyHandles | null = null;
  /** The handles' module (and the edit they make) is fetched with the first velocity curve. */
  private velocityKeysLoading: Promise<void> | null = null;
  private velocityKeyValues: VelocityKeyHandle[] = [];
  private readonly plots: SpeedPlots;
  private readonly ease: Record<EasedType, { fields: SliderField[]; group: HTMLElement }>;
  private readonly velocityGroup: HTMLElement;
  private readonly tension: SliderField;
  private readonly interpolation: SelectField<Interpolation>;
  private readonly easeName: SelectField<EaseName>;
  private readonly easeGroup: HTMLElement;
  private readonly keyT: NumberField;
  private readonly keyS: NumberField;
  private readonly keySummary: HTMLElement;
  private readonly deleteKey: HTMLButtonElement;
  private readonly cruise: HTMLElement;
  private readonly warning: HTMLElement;
  private readonly error: HTMLElement;
  private selectedKey: number | null = null;
  private scene: MotionScene | null = null;
  private built: SceneMotion | null = null;
  private refusedIn: MotionScene | null = null;

  /** `plots`: how the s, v, a plots seek the clock and where they write hovered values. */
  constructor(
    private readonly actions: PathActions<MotionScene>,
    plots: SpeedPlotsOptions,
  ) {
    this.plots = new SpeedPlots(plots);
    const end = () => actions.store.closeGroup();
    const profileEdit = (
      what: string,
      make: (profile: SpeedProfileSpec) => SpeedProfileSpec,
      mergeKey?: string,
    ) => this.tryEdit(what, (scene) => withProfile(scene, make(scene.motion.profile)), mergeKey);

    this.preset = new SelectField<ProfileType>({
      testId: "speed-preset",
      label: t("motion:speed.preset"),
      options: SPEED_PRESETS.map(({ type, label }) => ({ value: type, label })),
      onChange: (type) => {
        this.selectedKey = null;
        const built = this.built;
        profileEdit(t("motion:speed.presetEdit", { label: presetOf(type).label }), (profile) =>
          presetProfile(
            type,
            profile,
            built
              ? {
                  fn: built.motion.normalisedProfile,
                  seedKeys: () => seedTimingKeys(actions.store.scene, built),
                }
              : {},
          ),
        );
      },
    });

    this.editor = new SpeedCurveEditor({
      moveKey: (index, key, mergeKey) =>
        this.tryEdit(
          t("motion:speed.moveKey", { index }),
          (scene) => withKeyMoved(scene, index, key),
          mergeKey,
        ),
      addKey: (key) => {
        const inserted = this.tryEdit(t("motion:speed.addKey", { t: formatNumber(key.t, 3) }), (scene) =>
          withKeyInserted(scene, key),
        );
        if (inserted) {
          const keys = velocityCurveOf(actions.store.scene)?.keys ?? [];
          this.select(keys.findIndex((k) => k.t === key.t && k.s === key.s));
        }
      },
      moveTimingKey: (index, x, mergeKey) => {
        const T = actions.store.scene.motion.duration;
        const time = roundTime(x * T);
        return this.tryEdit(
          t("motionKeys:timeEdit", { index, value: formatNumber(time, 3) }),
          (scene) => withTimingKeyChanged(scene, index, { time }),
          mergeKey,
        );
      },
      deleteKey: (index) => this.deleteKeyAt(index),
      selectKey: (index) => this.select(index),
      moveHandle: (handle, time, mergeKey) =>
        profileEdit(
          t("motion:speed.easeEdit", { handle: handle + 1, value: formatNumber(time) }),
          (profile) => withEase(profile, handle, time),
          mergeKey,
        ),
      endGesture: end,
    });

    const easeGroup = (type: EasedType) => {
      const fields = EASE_FIELDS[type].map(
        ([testId, label], handle) =>
          new SliderField({
            testId,
            label,
            min: 0,
            max: 1,
            step: 0.01,
            onInput: (value) =>
              profileEdit(
                t("motion:settings.sliderEdit", { label, value: formatNumber(value) }),
                (profile) => withEase(profile, handle as EaseHandle, value),
                testId,
              ),
            onEnd: end,
          }),
      );
      return {
        fields,
        group: el(
          "div",
          { className: "speed-params" },
          fields.map((f) => f.element),
        ),
      };
    };
    this.ease = {
      "sine-cruise": easeGroup("sine-cruise"),
      "accelerate-cruise-decelerate": easeGroup("accelerate-cruise-decelerate"),
    };

    this.tension = new SliderField({
      testId: "velocity-tension",
      label: t("motion:speed.tension"),
      min: 0,
      max: 1,
      step: 0.01,
      onInput: (value) =>
        profileEdit(
          t("motion:speed.tensionEdit", { value: formatNumber(value) }),
          (profile) => (profile.type === "velocity-curve" ? { ...profile, tension: value } : profile),
          "velocity-tension",
        ),
      onEnd: end,
    });
    this.interpolation = new SelectField<Interpolation>({
      testId: "velocity-interpolation",
      label: t("motionKeys:interpolation"),
      options: (["cardinal", "monotone"] as const).map((value) => ({
        value,
        label: t(`motionKeys:interpolations.${value}`),
      })),
      onChange: (value) =>
        profileEdit(
          t("motionKeys:interpolationEdit", { label: t(`motionKeys:interpolations.${value}`) }),
          (profile) => {
            if (profile.type !== "velocity-curve") return profile;
            const { interpolation: _old, ...rest } = profile;
            return value === "monotone" ? { ...rest, interpolation: "monotone" } : rest;
          },
        ),
    });
    this.easeName = new SelectField<EaseName>({
      testId: "profile-ease",
      label: t("motionKeys:presetEase"),
      options: EASE_NAMES.map((value) => ({ value, label: t(`motionKeys:eases.${value}`) })),
      onChange: (ease) =>
        profileEdit(t("motionKeys:presetEaseEdit", { ease: t(`motionKeys:eases.${ease}`) }), (profile) =>
          profile.type === "ease" ? { ...profile, ease } : profile,
        ),
    });
    this.easeGroup = el("div", { className: "speed-params", testId: "ease-params" }, [this.easeName.element]);
    const keyField = (axis: "t" | "s") =>
      new NumberField({
        testId: `key-${axis}`,
        label: axis,
        step: 0.01,
        onInput: (value) => {
          const index = this.selectedKey;
          const key = index === null ? undefined : velocityCurveOf(actions.store.scene)?.keys[index];
          if (index === null || !key) return true;
          return this.tryEdit(
            t("motion:speed.keyEdit", { index, axis, value: formatNumber(value, 3) }),
            (scene) => withKeyMoved(scene, index, { ...key, [axis]: value }),
            `key-${index}-${axis}`,
          );
        },
        onEnd: end,
      });
    this.keyT = keyField("t");
    this.keyS = keyField("s");
    this.keySummary = el("p", { className: "hint", testId: "speed-key-summary" });
    this.deleteKey = el("button", {
      className: "button danger small",
      text: t("motion:speed.deleteKey"),
      testId: "delete-speed-key",
      attrs: { type: "button", title: t("motion:speed.deleteKeyTitle") },
    });
    this.deleteKey.addEventListener("click", () => {
      if (this.selectedKey !== null) this.deleteKeyAt(this.selectedKey);
    });
    this.velocityGroup = el("div", { className: "speed-params", testId: "velocity-params" }, [
      this.interpolation.element,
      this.tension.element,
      this.keySummary,
      el("p", { className: "hint", testId: "velocity-keys-hint", text: t("motionKeys:speedKeys.hint") }),
      el("div", { className: "coordinates" }, [this.keyT.element, this.keyS.element, this.deleteKey]),
    ]);

    this.cruise = el("p", { className: "readout-line", testId: "cruise-speed" });
    this.warning = el("p", {
      className: "note warning-note",
      testId: "speed-warning",
      attrs: { role: "status" },
    });
    this.error = el("p", { className: "note error-note", testId: "speed-error", attrs: { role: "alert" } });
    this.warning.hidden = true;
    this.error.hidden = true;

    this.plotElements = this.plots.elements;
    this.element = el(
      "section",
      {
        className: "speed-panel",
        testId: "speed-panel",
        attrs: { "aria-label": t("motion:speed.ariaLabel") },
      },
      [
        el("div", { className: "speed-controls" }, [
          this.preset.element,
          this.cruise,
          this.ease["sine-cruise"].group,
          this.ease["accelerate-cruise-decelerate"].group,
          this.velocityGroup,
          this.easeGroup,
          this.warning,
          this.error,
        ]),
        el("div", { className: "speed-graph" }, [this.editor.element]),
      ],
    );
  }

  /**
   * The velocity curve's keys on the v(t) plot (velocityKeyHandles.ts): its module, with core's
   * keysWithKeySpeed, is fetched the first time a velocity curve is shown, not with the lab.
   */
  private showVelocityKeys(handles: VelocityKeyHandle[]): void {
    this.velocityKeyValues = handles;
    if (this.velocityKeys) {
      this.velocityKeys.setKeys(handles);
      return;
    }
    if (handles.length === 0 || this.velocityKeysLoading) return;
    const actions = this.actions;
    const end = () => actions.store.closeGroup();
    this.velocityKeysLoading = import("./velocityKeyHandles.js").then(
      ({ VelocityKeyHandles, withKeySpeed }) => {
        this.velocityKeys = new VelocityKeyHandles(this.plots.plots.get("v")!, {
          setSpeed: (index, speed, mergeKey) => {
            const motion = this.built?.motion;
            if (!motion) return false;
            // Real speed to the normalised curve's ds/dt: v = (ds/dt) D / T.
            const D = motion.toLength - motion.fromLength;
            return this.tryEdit(
              t("motionKeys:speedKeys.edit", {
                index,
                value: formatNumber(speed, 2),
                unit: t("motion:units"),
              }),
              (scene) => withKeySpeed(scene, index, (speed * motion.duration) / D),
              mergeKey,
            );
          },
          addKey: (time) => {
            const motion = this.built?.motion;
            if (!motion) return;
            const x = Math.round((time / motion.duration) * 1000) / 1000;
            const key = { t: x, s: motion.normalisedProfile.distance(x) };
            if (
              this.tryEdit(t("motion:speed.addKey", { t: formatNumber(x, 3) }), (scene) =>
                withKeyInserted(scene, key),
              )
            ) {
              const keys = velocityCurveOf(actions.store.scene)?.keys ?? [];
              this.select(keys.findIndex((k) => k.t === key.t));
            }
          },
          endGesture: end,
        });
        this.velocityKeys.setKeys(this.velocityKeyValues);
      },
    );
  }

  /** An edit from this panel; a refusal is also shown beside the graph. */
  private tryEdit(what: string, make: (scene: MotionScene) => MotionScene, mergeKey?: string): boolean {
    const ok = this.actions.edit(what, make, mergeKey ? { mergeKey } : {});
    if (ok) {
      this.refusedIn = null;
      this.error.hidden = true;
    } else {
      this.refusedIn = this.actions.store.scene;
      this.error.textContent = this.actions.status.text;
      this.error.hidden = false;
    }
    return ok;
  }

  private select(index: number | null): void {
    const scene = this.actions.store.scene;
    const keys = velocityCurveOf(scene)?.keys ?? timingKeysOf(scene) ?? [];
    const next = index !== null && index >= 0 && index < keys.length ? index : null;
    if (next === this.selectedKey) return;
    this.selectedKey = next;
    if (this.scene && this.built) this.update(this.scene, this.built, true);
  }

  private deleteKeyAt(index: number): void {
    const keys = velocityCurveOf(this.actions.store.scene)?.keys ?? [];
    if (isEndKey(keys, index)) {
      this.actions.status.warning(t("motion:speed.endKeys"));
      return;
    }
    if (this.tryEdit(t("motion:speed.deleteKeyEdit", { index }), (scene) => withKeyDeleted(scene, index)))
      this.selectedKey = null;
  }

  /** Shows the scene's profile (after every change of the scene). */
  update(scene: MotionScene, built: SceneMotion, force = false): void {
    if (!force && scene === this.scene && built === this.built) return;
    this.scene = scene;
    this.built = built;
    if (this.refusedIn !== null && this.refusedIn !== scene) {
      this.refusedIn = null;
      this.error.hidden = true;
    }
    const { profile } = scene.motion;
    const fn = built.motion.normalisedProfile;
    const keys = profile.type === "velocity-curve" ? profile.keys : [];
    const keyCount = profile.type === "path-keys" ? profile.keys.length : keys.length;
    if (this.selectedKey !== null && this.selectedKey >= keyCount) this.selectedKey = null;

    this.preset.setValue(profile.type);
    this.preset.select.title = presetOf(profile.type).formula;
    const timingKeys = timingKeysOf(scene);
    this.editor.render({
      profile,
      fn,
      selectedKey: this.selectedKey,
      ...(timingKeys
        ? {
            timingKeys: timingKeys.map((key) => ({
              t: key.time / built.motion.duration,
              s: fn.distance(key.time / built.motion.duration),
            })),
          }
        : {}),
    });
    const series = speedSeries(built.motion, SERIES_SAMPLES);
    this.plots.render(series, built.motion, t("motion:units"));
    // The keys on v(t): at each key's time, core's speed there (v = (ds/dt) D / T).
    const span = built.motion.toLength - built.motion.fromLength;
    this.showVelocityKeys(
      span > 0
        ? keys.map((key) => ({
            time: key.t * built.motion.duration,
            speed: (fn.velocity(key.t) * span) / built.motion.duration,
          }))
        : [],
    );

    const D = built.motion.toLength - built.motion.fromLength;
    const T = built.motion.duration;
    const ease = easeTimes(profile);
    for (const [type, { fields, group }] of Object.entries(this.ease)) {
      group.hidden = type !== profile.type;
      if (ease && type === profile.type)
        fields.forEach((field, handle) => {
          field.setValue(ease[handle]!);
        });
    }
    this.cruise.hidden = ease === null;
    if (profile.type === "accelerate-cruise-decelerate") {
      const v0 = cruiseSpeed(profile.accelerateUntil, profile.decelerateFrom);
      this.cruise.textContent = t("motion:speed.cruiseV0", {
        value: formatNumber((v0 * D) / T, 2),
        unit: t("motion:units"),
      });
      this.cruise.title = t("motion:speed.cruiseV0Title", {
        v0: formatNumber(v0, 4),
        D: formatNumber(D, 2),
        T: formatNumber(T),
      });
      this.cruise.dataset.value = String((v0 * D) / T);
    } else if (profile.type === "sine-cruise") {
      const v = fn.velocity((profile.easeIn + profile.easeOut) / 2);
      this.cruise.textContent = t("motion:speed.cruiseV", {
        value: formatNumber((v * D) / T, 2),
        unit: t("motion:units"),
      });
      this.cruise.title = t("motion:speed.cruiseVTitle", { v: formatNumber(v, 4) });
      this.cruise.dataset.value = String((v * D) / T);
    } else {
      delete this.cruise.dataset.value;
    }

    this.easeGroup.hidden = profile.type !== "ease";
    if (profile.type === "ease") this.easeName.setValue(profile.ease);
    this.velocityGroup.hidden = profile.type !== "velocity-curve";
    if (profile.type === "velocity-curve") {
      const monotone = profile.interpolation === "monotone";
      this.interpolation.setValue(monotone ? "monotone" : "cardinal");
      this.tension.setValue(profile.tension);
      this.tension.setDisabled(monotone);
      const index = this.selectedKey;
      const key = index === null ? undefined : keys[index];
      this.keyT.setValue(key?.t ?? Number.NaN);
      this.keyS.setValue(key?.s ?? Number.NaN);
      this.keyT.setDisabled(key === undefined || isEndKey(keys, index!));
      this.keyS.setDisabled(key === undefined);
      this.deleteKey.disabled = key === undefined || isEndKey(keys, index!);
      this.keySummary.textContent =
        key === undefined
          ? t("motion:speed.keysSummary", { count: keys.length })
          : t(isEndKey(keys, index!) ? "motion:speed.endKeySelected" : "motion:speed.keySelected", {
              index: index ?? 0,
              count: keys.length,
            });
    }

    const backwards = fn instanceof VelocityCurve ? fn.backwardSegments() : [];
    this.warning.hidden = backwards.length === 0;
    this.warning.textContent =
      backwards.length === 0
        ? ""
        : t("motion:speed.backwards", {
            pairs: backwards.map((i) => t("motion:speed.backwardsPair", { from: i, to: i + 1 })).join(", "),
          });
  }

  /** Moves the cursors to time `time` (seconds). */
  setTime(time: number, duration: number): void {
    this.editor.setTime(time / duration);
    this.plots.setTime(time);
  }
}
