import type { FfdScene, Mat3 } from "@animlab/core";
import { Matrix4, Object3D, Plane, Quaternion, Vector2, Vector3 } from "three";
import { t } from "../i18n/index.js";
import type { ThreeStage } from "../view3d/threeStage.js";
import { BoxSelect } from "./boxSelect.js";
import { latticePointIndex } from "./ffdVertexInfo.js";
import type { FfdViewState } from "./ffdViewState.js";
import { GrabRotateScale } from "./grabRotateScale.js";
import { type GestureKind, type GestureState, gestureTransform } from "./grabRotateScaleMath.js";
import type { FfdSelectionTools } from "./selectionTools.js";
import { TransformSession } from "./selectionTransform.js";

/** What the selection gestures ask of the FFD view. */
export interface SelectionGesturesHost {
  /** Shows `scene` instead of the lab's (a gesture's preview), or the lab's again (null). */
  preview(scene: FfdScene | null): void;
  /** The selection changed (a box). */
  selected(indices: readonly number[]): void;
  /** A grab of the selection ended without the tools: the lab's own move (one undo step). */
  moved(indices: readonly number[], delta: [number, number, number]): void;
  /** The control points' canvas positions (CSS px), null for hidden ones. */
  screenPoints(): (readonly [number, number] | null)[];
}

const GESTURE_OF_MODE = { translate: "grab", rotate: "rotate", scale: "scale" } as const;

/**
 * The FFD view's selection gestures: box select (boxSelect.ts), G/R/S (grabRotateScale.ts) and
 * the gizmo on a pivot at the centre of the selection or of the lattice box (TransformControls
 * in the tools' mode: move, rotate, scale). Each gesture is a TransformSession shown live as a
 * preview of the scene it makes and stored on release or confirm through the tools' host (one
 * undo step); a cancel shows the lab's scene again, exactly as it was.
 */
export class SelectionGestures {
  tools: FfdSelectionTools | null = null;
  /** The gizmo's object for rotate and scale and for the box: a point at the centre. */
  readonly pivot = new Object3D();
  private readonly keys: GrabRotateScale;
  private readonly box: BoxSelect;
  private pivotDrag: { session: TransformSession; start: Vector3 } | null = null;

  constructor(
    private readonly state: FfdViewState,
    private readonly stage: ThreeStage,
    canvas: HTMLCanvasElement,
    element: HTMLElement,
    private readonly host: SelectionGesturesHost,
  ) {
    this.pivot.userData.pivot = true;
    stage.scene.add(this.pivot);
    this.box = new BoxSelect(
      {
        canStart: () => !this.busy && state.built !== null && state.shownScene?.display.showLattice === true,
        selection: () => state.selection.indices,
        screenPoints: () => host.screenPoints(),
        selected: (indices) => host.selected(indices),
      },
      canvas,
      element,
    );
    this.keys = new GrabRotateScale(
      {
        startSession: (kind) => this.startSession(kind),
        preview: (session, gesture) => this.previewGesture(session, gesture),
        confirm: (session, gesture) => this.confirmGesture(session, gesture),
        cancel: () => host.preview(null),
        active: (active) => {
          state.gesturing = active;
        },
        toScreen: (point) => this.toScreen(point),
        planeMotion: (centre, from, to) => this.planeMotion(centre, from, to),
        viewDirection: () => {
          const v = stage.camera.getWorldDirection(new Vector3());
          return [v.x, v.y, v.z];
        },
      },
      canvas,
      element,
    );
  }

  /** True while a box, a G/R/S gesture or a pivot drag is on (the lab's scene is not shown as it is). */
  get busy(): boolean {
    return this.box.active || this.keys.active || this.pivotDrag !== null;
  }

  /** Whether the gizmo goes on the pivot: rotate or scale of the selection, or anything on the box. */
  pivotWanted(): boolean {
    const tools = this.tools;
    if (!tools) return false;
    if (tools.target === "frame") return true;
    return tools.gizmoMode !== "translate" && this.state.selection.size > 0;
  }

  /** The pivot at the centre of the selection or of the box (not during its own drag), in the tools' mode. */
  placePivot(): void {
    if (this.pivotDrag) return;
    const session = this.startSession(GESTURE_OF_MODE[this.tools?.gizmoMode ?? "translate"]);
    if (!session) return;
    this.pivot.position.set(...session.centre);
    this.pivot.quaternion.identity();
    this.pivot.scale.set(1, 1, 1);
    this.pivot.updateMatrixWorld();
  }

  /**
   * A session on the tools' target from the lab's scene as shown: the selected control points
   * (at least one) or the lattice box. Without the tools only a grab of the selection is possible
   * (stored by the lab's move). Null while a drag is on.
   */
  startSession(kind: GestureKind): TransformSession | null {
    const { built, shownScene } = this.state;
    if (!built || !shownScene || this.state.dragging || this.pivotDrag) return null;
    const target = this.tools?.target ?? "points";
    if (!this.tools && (target === "frame" || kind !== "grab")) return null;
    const indices = [...this.state.selection.indices];
    if (target === "points" && indices.length === 0) return null;
    const { lattice, ffd } = built.animation;
    return new TransformSession({
      target,
      scene: shownScene,
      time: this.state.shownTime,
      rest: built.mesh.positions,
      points: Float64Array.from(ffd.controlPoints),
      indices,
      pointIndex: (index) => latticePointIndex(lattice, index),
      frame: { origin: lattice.origin, s: lattice.s, t: lattice.t, u: lattice.u },
    });
  }

  private previewGesture(session: TransformSession, gesture: GestureState): void {
    const { linear, translation } = gestureTransform(gesture);
    this.previewMap(session, linear, translation);
  }

  private previewMap(
    session: TransformSession,
    linear: Mat3,
    translation: readonly [number, number, number],
  ): void {
    const scene = session.sceneFor(linear, translation);
    if (scene) this.host.preview(scene);
  }

  private confirmGesture(session: TransformSession, gesture: GestureState): void {
    const { linear, translation } = gestureTransform(gesture);
    this.store(session, gesture.kind, linear, translation);
  }

  /** The session's map stored (one undo step through the tools' host, or the lab's move for a plain grab). */
  private store(
    session: TransformSession,
    kind: GestureKind,
    linear: Mat3,
    translation: readonly [number, number, number],
  ): void {
    const tools = this.tools;
    const { start } = session;
    if (!tools) {
      this.host.preview(null);
      if (translation.some((d) => d !== 0)) this.host.moved(start.indices, [...translation]);
      return;
    }
    const label =
      start.target === "frame"
        ? t(`ffd:edits.${kind}Frame`)
        : t(kind === "grab" ? "ffd:edits.move" : `ffd:edits.${kind}Points`, {
            points: start.indices.map((i) => `P${start.pointIndex(i).join("")}`).join(t("ffd:listSeparator")),
          });
    const preview = session.sceneFor(linear, translation);
    if (preview && preview !== start.scene)
      tools.host.edit(label, (scene) => {
        const made = session.applied(scene, linear, translation);
        if (!made) throw new Error(t("ffd:gesture.flat"));
        return made;
      });
    this.host.preview(null);
  }

  /** The gizmo started (true) or ended (false) a drag of the pivot; false when the gizmo is on a point. */
  pivotDragging(dragging: boolean): boolean {
    if (this.stage.transform.object !== this.pivot) return false;
    this.stage.orbit.enabled = !dragging;
    const mode = this.tools?.gizmoMode ?? "translate";
    if (dragging) {
      const session = this.startSession(GESTURE_OF_MODE[mode]);
      this.pivotDrag = session ? { session, start: this.pivot.position.clone() } : null;
      return true;
    }
    const drag = this.pivotDrag;
    this.pivotDrag = null;
    if (!drag) return true;
    const { linear, translation } = this.pivotMap(drag.start);
    this.store(drag.session, GESTURE_OF_MODE[mode], linear, translation);
    return true;
  }

  /** The pivot moved: the preview follows. False when the gizmo is on a point. */
  pivotChanged(): boolean {
    if (this.stage.transform.object !== this.pivot) return false;
    const drag = this.pivotDrag;
    if (!drag) return true;
    const { linear, translation } = this.pivotMap(drag.start);
    this.previewMap(drag.session, linear, translation);
    return true;
  }

  /** The pivot's rotation and scale as L = R S (three's compose, column-major read into core's row-major Mat3) and its motion. */
  private pivotMap(start: Vector3): { linear: Mat3; translation: [number, number, number] } {
    const m = new Matrix4().compose(
      new Vector3(),
      new Quaternion().copy(this.pivot.quaternion),
      this.pivot.scale,
    );
    const e = m.elements;
    const linear: Mat3 = [e[0]!, e[4]!, e[8]!, e[1]!, e[5]!, e[9]!, e[2]!, e[6]!, e[10]!];
    const d = this.pivot.position.clone().sub(start);
    return { linear, translation: [d.x, d.y, d.z] };
  }

  private toScreen(point: readonly [number, number, number]): [number, number] {
    const rect = this.stage.canvas.getBoundingClientRect();
    const v = new Vector3(...point).project(this.stage.camera);
    return [((v.x + 1) / 2) * rect.width, ((1 - v.y) / 2) * rect.height];
  }

  /** Where the rays through two canvas points meet the plane through `centre` facing the camera: their difference. */
  private planeMotion(
    centre: readonly [number, number, number],
    from: readonly [number, number],
    to: readonly [number, number],
  ): [number, number, number] {
    const { camera, canvas } = this.stage;
    const rect = canvas.getBoundingClientRect();
    const normal = camera.getWorldDirection(new Vector3());
    const plane = new Plane().setFromNormalAndCoplanarPoint(normal, new Vector3(...centre));
    const hit = (p: readonly [number, number]) => {
      const ndc = new Vector2((p[0] / rect.width) * 2 - 1, -(p[1] / rect.height) * 2 + 1);
      this.stage.raycaster.setFromCamera(ndc, camera);
      return this.stage.raycaster.ray.intersectPlane(plane, new Vector3());
    };
    const a = hit(from);
    const b = hit(to);
    if (!a || !b) return [0, 0, 0];
    return [b.x - a.x, b.y - a.y, b.z - a.z];
  }
}
