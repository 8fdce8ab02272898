import type { MotionScene, MotionSpec } from "@animlab/core";
import type { PathActions } from "../app/pathActions.js";
import { t } from "../i18n/index.js";
import { el } from "../ui/dom.js";
import { NumberField, SelectField } from "../ui/fields.js";
import { hiddenFileInput } from "../ui/fileInput.js";
import { formatNumber } from "../ui/format.js";
import { errorMessage } from "../ui/statusBar.js";
import { withMotion, withObject } from "./motionEdits.js";

/** The menu's choice: a model, or the user's own outline ("custom": the object has an outline). */
type Model = MotionSpec["object"]["model"] | "custom";
type Follower = NonNullable<MotionSpec["followers"]>[number];

/** Most points kept of an imported outline (core allows 2000). */
const MAX_IMPORTED_POINTS = 400;

/**
 * An SVG shape's outline as the object's own: SVG's y grows downwards, the object's frame has
 * y up (nose along +x), so y is negated; a long outline is thinned to every k-th point.
 */
export function objectOutlineFromSvgPoints(points: readonly (readonly number[])[]): [number, number][] {
  const step = Math.max(1, Math.ceil(points.length / MAX_IMPORTED_POINTS));
  const out: [number, number][] = [];
  for (let i = 0; i < points.length; i += step) out.push([points[i]![0]!, 0 - points[i]![1]! || 0]);
  return out;
}

/** The menu's value for an object: "custom" when it has its own outline, else its model. */
function modelOf(object: { model: MotionSpec["object"]["model"]; outline?: unknown }): Model {
  return object.outline !== undefined ? "custom" : object.model;
}

/** The first object as model `model` (its own outline, if any, dropped). */
function withModel(scene: MotionScene, model: MotionSpec["object"]["model"]): MotionScene {
  const { outline: _dropped, ...object } = scene.motion.object;
  return withMotion(scene, { object: { ...object, model } });
}

/** The scene with followers `followers` (none: the field is left out). */
export function withFollowers(scene: MotionScene, followers: Follower[]): MotionScene {
  if (followers.length > 0) return withMotion(scene, { followers });
  const { followers: _dropped, ...motion } = scene.motion;
  return { ...scene, motion };
}

/**
 * The moving objects of the Motion lab (issue 15): the first object's model (car, arrow or the
 * user's own SVG shape) and, under it, more objects on the same path, each a time offset behind
 * the first, with its own model. Every change is one undo step (a typed offset, one per field
 * until it is left).
 */
export class ObjectsPanel {
  /** The first object's model and its SVG file. */
  readonly element: HTMLElement;
  /** The followers' list and its Add button (the lab puts it under the object's size). */
  readonly followersElement: HTMLElement;
  private readonly model: SelectField<Model>;
  private readonly svgInput: HTMLInputElement;
  private readonly svgButton: HTMLButtonElement;
  /**
   * The 3D view's own mesh for the first object (objectMeshRow.ts), fetched with the first 3D
   * scene, not with the lab.
   */
  private readonly meshRow: HTMLElement;
  private meshRowLoading = false;
  private readonly list: HTMLOListElement;
  private readonly add: HTMLButtonElement;
  private rows: { element: HTMLElement; offset: NumberField; model: SelectField<Model> }[] = [];
  private scene: MotionScene | null = null;

  constructor(private readonly actions: PathActions<MotionScene>) {
    const models = (custom: boolean) => [
      { value: "car" as const, label: t("motion:settings.modelCar") },
      { value: "arrow" as const, label: t("motion:settings.modelArrow") },
      ...(custom ? [{ value: "custom" as const, label: t("motionKeys:objects.custom") }] : []),
    ];
    this.svgInput = hiddenFileInput(
      "object-svg-input",
      ".svg,image/svg+xml",
      t("motionKeys:objects.svgInput"),
      (file) => {
        void this.importSvg(file);
      },
    );
    this.model = new SelectField<Model>({
      testId: "object-model",
      label: t("motion:settings.model"),
      options: models(true),
      onChange: (model) => {
        if (model === "custom") {
          // Choose a file first (the menu shows the model until one is read).
          this.model.setValue(modelOf(actions.store.scene.motion.object));
          this.svgInput.click();
          return;
        }
        actions.edit(t("motion:settings.objectEdit"), (scene) => withModel(scene, model));
      },
    });
    this.modelsOf = models;
    this.svgButton = el("button", {
      className: "button small",
      testId: "object-svg",
      text: t("motionKeys:objects.openSvg"),
      attrs: { type: "button", title: t("motionKeys:objects.openSvgTitle") },
    });
    this.svgButton.addEventListener("click", () => this.svgInput.click());
    this.list = el("ol", { className: "follower-list", testId: "follower-list" });
    this.add = el("button", {
      className: "button small",
      testId: "follower-add",
      text: t("motionKeys:objects.add"),
      attrs: { type: "button", title: t("motionKeys:objects.addTitle") },
    });
    this.add.addEventListener("click", () => this.addFollower());
    this.meshRow = el("div", { className: "object-mesh-host" });
    this.element = el("div", { className: "objects-panel", testId: "objects-panel" }, [
      this.model.element,
      el("div", { className: "object-svg-row" }, [this.svgButton, this.svgInput]),
      this.meshRow,
    ]);
    this.followersElement = el("div", { className: "followers-panel", testId: "followers-panel" }, [
      el("p", { className: "hint", text: t("motionKeys:objects.followersHint") }),
      this.list,
      this.add,
    ]);
  }

  private readonly modelsOf: (custom: boolean) => { value: Model; label: string }[];

  /** Reads an SVG file's largest shape (the Morph lab's import) as the object's outline. */
  private async importSvg(file: File): Promise<void> {
    try {
      // The SVG reader (the Morph lab's) is fetched when a file is chosen: it is not part of
      // the Motion lab's first load (e2e/load-budget.spec.ts, 150 kB).
      const { svgShapeFromFile } = await import("../morph/svgShapeImport.js");
      const chosen = await svgShapeFromFile(file);
      const outline = objectOutlineFromSvgPoints(chosen.outline.points);
      this.actions.edit(t("motionKeys:objects.svgEdit", { name: file.name }), (scene) =>
        withObject(scene, { outline }),
      );
    } catch (error) {
      this.actions.status.error(
        t("motionKeys:objects.svgError", { name: file.name, message: errorMessage(error) }),
      );
    }
  }

  private followers(): Follower[] {
    return [...(this.actions.store.scene.motion.followers ?? [])];
  }

  private addFollower(): void {
    const scene = this.actions.store.scene;
    const followers = this.followers();
    const { object } = scene.motion;
    const offset = Math.round(((followers.length + 1) * scene.motion.duration * 100) / 10) / 100;
    const follower: Follower = {
      model: object.model,
      size: object.size,
      ...(object.outline ? { outline: object.outline } : {}),
      offset,
    };
    this.actions.edit(t("motionKeys:objects.addEdit", { offset: formatNumber(offset) }), (current) =>
      withFollowers(current, [...followers, follower]),
    );
  }

  private editFollower(index: number, what: string, changes: Partial<Follower>, mergeKey?: string): boolean {
    return this.actions.edit(
      what,
      (scene) =>
        withFollowers(
          scene,
          (scene.motion.followers ?? []).map((f, i) => (i === index ? { ...f, ...changes } : f)),
        ),
      mergeKey ? { mergeKey } : {},
    );
  }

  private row(index: number): { element: HTMLElement; offset: NumberField; model: SelectField<Model> } {
    const offset = new NumberField({
      testId: `follower-offset-${index}`,
      label: t("motionKeys:objects.offset"),
      step: 0.1,
      onInput: (value) =>
        this.editFollower(
          index,
          t("motionKeys:objects.offsetEdit", { index: index + 1, value: formatNumber(value) }),
          { offset: value },
          `follower-${index}-offset`,
        ),
      onEnd: () => this.actions.store.closeGroup(),
    });
    const model = new SelectField<Model>({
      testId: `follower-model-${index}`,
      label: t("motion:settings.model"),
      options: this.modelsOf(false),
      onChange: (value) => {
        const outline = this.actions.store.scene.motion.object.outline;
        this.actions.edit(t("motion:settings.objectEdit"), (scene) =>
          withFollowers(
            scene,
            (scene.motion.followers ?? []).map((f, i) => {
              if (i !== index) return f;
              const { outline: _dropped, ...rest } = f;
              return value === "custom" ? (outline ? { ...rest, outline } : f) : { ...rest, model: value };
            }),
          ),
        );
      },
    });
    const remove = el("button", {
      className: "button danger small",
      testId: `follower-delete-${index}`,
      text: t("motionKeys:delete"),
      attrs: { type: "button", title: t("motionKeys:objects.deleteTitle", { index: index + 1 }) },
    });
    remove.addEventListener("click", () =>
      this.actions.edit(t("motionKeys:objects.deleteEdit", { index: index + 1 }), (scene) =>
        withFollowers(
          scene,
          (scene.motion.followers ?? []).filter((_, i) => i !== index),
        ),
      ),
    );
    const element = el("li", { className: "follower", testId: `follower-${index}` }, [
      el("div", { className: "timing-key-head" }, [
        el("span", {
          className: "timing-key-title",
          text: t("motionKeys:objects.follower", { index: index + 1 }),
        }),
        remove,
      ]),
      el("div", { className: "timing-key-fields" }, [offset.element, model.element]),
    ]);
    return { element, offset, model };
  }

  /** Shows the scene's objects (after every change of the scene). */
  update(scene: MotionScene): void {
    if (scene === this.scene) return;
    this.scene = scene;
    const { object } = scene.motion;
    this.model.setValue(modelOf(object));
    this.svgButton.hidden = object.outline === undefined;
    // The mesh is drawn by the 3D view only.
    this.meshRow.hidden = scene.path.dimension !== 3;
    if (scene.path.dimension === 3 && !this.meshRowLoading) {
      this.meshRowLoading = true;
      import("./objectMeshRow.js")
        .then(({ ObjectMeshRow }) => this.meshRow.append(new ObjectMeshRow(this.actions).element))
        .catch((error) => {
          this.meshRowLoading = false;
          this.actions.status.error(errorMessage(error));
        });
    }
    const followers = scene.motion.followers ?? [];
    if (this.rows.length !== followers.length) {
      this.rows = followers.map((_, i) => this.row(i));
      this.list.replaceChildren(...this.rows.map((r) => r.element));
    }
    this.list.hidden = followers.length === 0;
    followers.forEach((follower, i) => {
      const row = this.rows[i]!;
      row.offset.setValue(follower.offset);
      row.model.setOptions(this.modelsOf(follower.outline !== undefined || object.outline !== undefined));
      row.model.setValue(modelOf(follower));
      row.element.dataset.offset = String(follower.offset);
    });
  }
}
