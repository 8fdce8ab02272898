import { closestPointOnCurve, type PathScene } from "@animlab/core";
import {
  AmbientLight,
  AxesHelper,
  Box3,
  Color,
  DirectionalLight,
  Group,
  Mesh,
  MeshStandardMaterial,
  SphereGeometry,
  Vector2,
  Vector3,
} from "three";
import { CSS2DObject, CSS2DRenderer } from "three/addons/renderers/CSS2DRenderer.js";
import type { PathActions } from "../app/pathActions.js";
import { t } from "../i18n/index.js";
import type { EditableScene } from "../state/editableScene.js";
import { el } from "../ui/dom.js";
import { disposeTree } from "./dispose.js";
import { buildPathObjects, type PathObjects } from "./pathObjects.js";
import { THEME_3D, viewBackground } from "./theme.js";
import { FOV_DEGREES, ThreeStage } from "./threeStage.js";

interface ControlHandle {
  mesh: Mesh<SphereGeometry, MeshStandardMaterial>;
  label: CSS2DObject;
}

let dragCounter = 0;

/**
 * The 3D path view (three.js): the curve as a wide line from core's tessellation, grain points,
 * control points as spheres. Click a sphere to select it; TransformControls then drag it in 3D
 * (one undo step per drag). OrbitControls orbit, pan and zoom. Renders on demand.
 * A lab draws its own objects (the Motion lab's moving object and markers) into `overlay`.
 */
export class PathView3d<S extends EditableScene> {
  readonly element: HTMLElement;
  readonly canvas: HTMLCanvasElement;
  private readonly stage: ThreeStage;
  private readonly labels: CSS2DRenderer;
  private readonly resolution = new Vector2(1, 1);
  private readonly legend: HTMLElement;
  private axes: AxesHelper | null = null;
  private objects: PathObjects | null = null;
  private handles: ControlHandle[] = [];
  private sphereGeometry = new SphereGeometry(1, 24, 16);
  private current: PathScene | null = null;
  private framedScene: PathScene | null = null;
  private size = 1;
  /** Objects a lab adds to the picture; call requestRender() after changing them. */
  readonly overlay = new Group();
  private dragKey: string | null = null;
  private dragIndex: number | null = null;

  constructor(private readonly actions: PathActions<S>) {
    this.canvas = el("canvas", {
      testId: "path-canvas-3d",
      attrs: {
        "aria-label": t("studio:view3d.ariaLabel"),
      },
    });
    this.labels = new CSS2DRenderer();
    this.labels.domElement.className = "labels-3d";
    this.legend = el("ul", {
      className: "legend-3d",
      testId: "legend-3d",
      attrs: { "aria-label": t("studio:view3d.legend") },
    });
    this.element = el("div", { className: "path-view-3d", testId: "path-view-3d" }, [
      this.canvas,
      this.labels.domElement,
      this.legend,
      el("p", {
        className: "overlay-hint",
        text: t("studio:view3d.hint"),
      }),
    ]);
    this.stage = new ThreeStage(this.canvas, this.element, {
      render: () => this.renderNow(),
      dragging: (dragging) => this.onDragging(dragging),
      objectChange: () => this.onObjectChange(),
      click: () => this.onClick(),
      resized: (width, height) => {
        this.labels.setSize(width, height);
        this.resolution.set(width, height);
      },
    });

    const { scene } = this.stage;
    scene.add(new AmbientLight(0xffffff, 1.6));
    const sun = new DirectionalLight(0xffffff, 2.2);
    sun.position.set(3, 5, 4);
    scene.add(sun);
    this.overlay.name = "overlay";
    scene.add(this.overlay);

    this.canvas.addEventListener("pointermove", (event) => {
      if (event.buttons === 0) this.updateHover(event);
    });
    this.canvas.addEventListener("pointerleave", () => this.actions.interaction.setHover(null));
    this.canvas.addEventListener("webglcontextlost", (event) => {
      event.preventDefault();
      this.actions.status.error(t("studio:view3d.contextLost"));
    });
  }

  /** Shows the scene (call after every change); frames the camera when a new scene is loaded. */
  update(scene: PathScene, selected: number | null, hoverSegment: number | null, refit: boolean): void {
    this.current = scene;
    if (refit || this.framedScene === null) this.frame3d(scene);
    this.rebuild(scene, hoverSegment);
    this.syncHandles(scene, selected);
    this.requestRender();
  }

  /** Half the diagonal of the control points' bounding box: the length sizes are made from. */
  get radius(): number {
    return this.size;
  }

  /** Frames the whole path, looking from the scene's display.view angles. */
  fit(): void {
    if (this.current) this.frame3d(this.current);
    this.requestRender();
  }

  private frame3d(scene: PathScene): void {
    this.framedScene = scene;
    const box = new Box3();
    for (const p of scene.path.points) box.expandByPoint(new Vector3(p[0], p[1], p[2]));
    const centre = box.getCenter(new Vector3());
    const radius = Math.max(box.getSize(new Vector3()).length() / 2, 1e-6);
    this.size = radius;
    const { azimuth, elevation } = scene.display.view;
    // The camera at which a sphere of `radius` about the centre just fits the field of view, plus 10 %.
    this.stage.aim(centre, azimuth, elevation, (radius / Math.sin((FOV_DEGREES * Math.PI) / 360)) * 1.1);

    const floor = box.min.y - radius * 0.05;
    this.stage.setGrid(niceSpan(radius * 2.4), centre.x, floor, centre.z);
    if (this.axes) {
      this.stage.scene.remove(this.axes);
      this.axes.dispose();
    }
    this.axes = new AxesHelper(radius * 0.5);
    this.axes.position.set(centre.x, floor, centre.z);
    this.stage.scene.add(this.axes);
  }

  private rebuild(scene: PathScene, hoverSegment: number | null): void {
    if (this.objects) {
      this.stage.scene.remove(this.objects.group);
      disposeTree(this.objects.group);
    }
    this.objects = buildPathObjects(scene, this.resolution, hoverSegment, this.size);
    this.stage.scene.add(this.objects.group);
    this.stage.scene.background = new Color(viewBackground(scene.display.background));
    this.legend.replaceChildren(
      ...this.objects.legend.map((entry) => {
        const swatch = el("span", { className: "swatch" });
        swatch.style.background = entry.color;
        return el("li", {}, [swatch, entry.label]);
      }),
    );
    this.legend.hidden = this.objects.legend.length === 0;
  }

  /** Keeps one sphere per control point, updated in place (a dragged sphere keeps its gizmo). */
  private syncHandles(scene: PathScene, selected: number | null): void {
    const { points } = scene.path;
    const { display } = scene;
    while (this.handles.length > points.length) {
      const handle = this.handles.pop()!;
      if (this.stage.transform.object === handle.mesh) this.stage.transform.detach();
      handle.label.element.remove();
      this.stage.scene.remove(handle.mesh);
      handle.mesh.material.dispose();
    }
    while (this.handles.length < points.length) {
      const mesh = new Mesh(this.sphereGeometry, new MeshStandardMaterial({ roughness: 0.45 }));
      const label = new CSS2DObject(el("span", { className: "label-3d" }));
      label.center.set(-0.3, 1.2);
      mesh.add(label);
      mesh.userData.index = this.handles.length;
      this.stage.scene.add(mesh);
      this.handles.push({ mesh, label });
    }
    const radius = this.size * 0.035;
    this.handles.forEach(({ mesh, label }, index) => {
      const p = points[index]!;
      if (index !== this.dragIndex) mesh.position.set(p[0]!, p[1]!, p[2]!);
      mesh.scale.setScalar(index === selected ? radius * 1.35 : radius);
      const isSelected = index === selected;
      mesh.material.color.set(isSelected ? THEME_3D.selectedPoint : THEME_3D.controlPoint);
      mesh.material.emissive.set(isSelected ? THEME_3D.controlPoint : "#000000");
      mesh.material.emissiveIntensity = isSelected ? 0.35 : 0;
      mesh.visible = display.showControlPoints;
      label.element.textContent = `P${index}`;
      label.visible = display.showControlPoints && display.showLabels;
    });
    const target = selected === null ? undefined : this.handles[selected];
    if (target && display.showControlPoints) {
      if (this.stage.transform.object !== target.mesh) this.stage.transform.attach(target.mesh);
    } else if (this.stage.transform.object) {
      this.stage.transform.detach();
    }
  }

  private onDragging(dragging: boolean): void {
    this.stage.orbit.enabled = !dragging;
    if (dragging) {
      dragCounter += 1;
      this.dragKey = `drag3d:${dragCounter}`;
      const object = this.stage.transform.object;
      this.dragIndex = typeof object?.userData.index === "number" ? object.userData.index : null;
    } else {
      this.dragKey = null;
      this.dragIndex = null;
      this.actions.store.closeGroup();
    }
  }

  private onObjectChange(): void {
    const object = this.stage.transform.object;
    const index = object?.userData.index;
    if (!object || typeof index !== "number") return;
    const decimals = Math.max(0, 4 - Math.floor(Math.log10(this.size)));
    const factor = 10 ** decimals;
    const point = object.position.toArray().map((c) => Math.round(c * factor) / factor);
    this.actions.movePoint(index, point, this.dragKey ?? undefined);
  }

  /** A click selects the control point under it (or nothing). */
  private onClick(): void {
    const visible = this.handles.filter((h) => h.mesh.visible).map((h) => h.mesh);
    const hit = this.stage.raycaster.intersectObjects(visible, false)[0];
    const index = hit?.object.userData.index;
    this.actions.interaction.select(typeof index === "number" ? index : null);
  }

  private updateHover(event: PointerEvent): void {
    if (!this.objects || !this.current || this.dragKey) return;
    const { raycaster, camera } = this.stage;
    raycaster.setFromCamera(this.stage.pointer(event), camera);
    raycaster.camera = camera;
    const hit = raycaster.intersectObject(this.objects.mainLine, false)[0] as
      | { pointOnLine?: Vector3; point: Vector3 }
      | undefined;
    if (!hit) {
      this.actions.interaction.setHover(null);
      return;
    }
    const at = (hit.pointOnLine ?? hit.point).toArray();
    const closest = closestPointOnCurve(this.objects.mainCurve, at);
    this.actions.interaction.setHover({ segment: closest.segment, u: closest.u, point: closest.point });
  }

  requestRender(): void {
    this.stage.requestRender();
  }

  renderNow(): void {
    const { scene, camera } = this.stage;
    this.stage.renderer.render(scene, camera);
    this.labels.render(scene, camera);
  }
}

/** A round grid size at least `span`: a multiple of half its power of ten (e.g. 10.6 -> 15). */
function niceSpan(span: number): number {
  const half = 10 ** Math.floor(Math.log10(span)) / 2;
  return Math.ceil(span / half) * half;
}
