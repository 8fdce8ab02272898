import { closestPointOnCurve, type PathScene } from "@animlab/core";
import {
  AmbientLight,
  AxesHelper,
  Box3,
  Color,
  DirectionalLight,
  GridHelper,
  Group,
  Mesh,
  MeshStandardMaterial,
  PerspectiveCamera,
  Raycaster,
  Scene,
  SphereGeometry,
  Vector2,
  Vector3,
  WebGLRenderer,
} from "three";
import { OrbitControls } from "three/addons/controls/OrbitControls.js";
import { TransformControls } from "three/addons/controls/TransformControls.js";
import { CSS2DObject, CSS2DRenderer } from "three/addons/renderers/CSS2DRenderer.js";
import type { StudioActions } from "../app/actions.js";
import type { EditableScene } from "../state/editableScene.js";
import { el } from "../ui/dom.js";
import { disposeTree } from "./dispose.js";
import { buildPathObjects, type PathObjects } from "./pathObjects.js";
import { THEME_3D } from "./theme.js";

const CLICK_SLOP_PX = 4;
const FOV_DEGREES = 40;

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
  private readonly renderer: WebGLRenderer;
  private readonly labels: CSS2DRenderer;
  private readonly scene = new Scene();
  private readonly camera = new PerspectiveCamera(FOV_DEGREES, 1, 0.01, 1000);
  private readonly orbit: OrbitControls;
  private readonly transform: TransformControls;
  private readonly resolution = new Vector2(1, 1);
  private readonly raycaster = new Raycaster();
  private readonly legend: HTMLElement;
  private grid: GridHelper | null = null;
  private axes: AxesHelper | null = null;
  private objects: PathObjects | null = null;
  private handles: ControlHandle[] = [];
  private sphereGeometry = new SphereGeometry(1, 24, 16);
  private current: PathScene | null = null;
  private framedScene: PathScene | null = null;
  private size = 1;
  /** Objects a lab adds to the picture; call requestRender() after changing them. */
  readonly overlay = new Group();
  private frame = 0;
  private dragKey: string | null = null;
  private dragIndex: number | null = null;
  private press: { x: number; y: number; onGizmo: boolean } | null = null;

  constructor(private readonly actions: StudioActions<S>) {
    this.canvas = el("canvas", {
      testId: "path-canvas-3d",
      attrs: {
        "aria-label": "3D path view: drag to orbit, scroll to zoom, click a control point to move it",
      },
    });
    this.renderer = new WebGLRenderer({ canvas: this.canvas, antialias: true, preserveDrawingBuffer: true });
    this.renderer.setPixelRatio(Math.min(window.devicePixelRatio, 2));
    this.labels = new CSS2DRenderer();
    this.labels.domElement.className = "labels-3d";
    this.legend = el("ul", {
      className: "legend-3d",
      testId: "legend-3d",
      attrs: { "aria-label": "Legend" },
    });
    this.element = el("div", { className: "path-view-3d", testId: "path-view-3d" }, [
      this.canvas,
      this.labels.domElement,
      this.legend,
      el("p", {
        className: "overlay-hint",
        text: "Drag to orbit · right-drag to pan · scroll to zoom · click a point, then drag its arrows",
      }),
    ]);

    this.scene.add(new AmbientLight(0xffffff, 1.6));
    const sun = new DirectionalLight(0xffffff, 2.2);
    sun.position.set(3, 5, 4);
    this.scene.add(sun);
    this.overlay.name = "overlay";
    this.scene.add(this.overlay);

    this.orbit = new OrbitControls(this.camera, this.canvas);
    this.orbit.addEventListener("change", () => this.requestRender());
    this.transform = new TransformControls(this.camera, this.canvas);
    this.transform.setSize(0.8);
    this.scene.add(this.transform.getHelper());
    this.transform.addEventListener("change", () => this.requestRender());
    this.transform.addEventListener("dragging-changed", (event) => this.onDragging(event.value === true));
    this.transform.addEventListener("objectChange", () => this.onObjectChange());

    this.canvas.addEventListener("pointerdown", (event) => {
      this.press = { x: event.clientX, y: event.clientY, onGizmo: this.transform.axis !== null };
    });
    this.canvas.addEventListener("pointerup", (event) => this.onPointerUp(event));
    this.canvas.addEventListener("pointermove", (event) => {
      if (event.buttons === 0) this.updateHover(event);
    });
    this.canvas.addEventListener("pointerleave", () => this.actions.interaction.setHover(null));
    this.canvas.addEventListener("webglcontextlost", (event) => {
      event.preventDefault();
      this.actions.status.error("The 3D view lost its WebGL context; reload the page to get it back.");
    });

    new ResizeObserver(() => this.resize()).observe(this.element);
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
    const theta = (scene.display.view.azimuth * Math.PI) / 180;
    const phi = (scene.display.view.elevation * Math.PI) / 180;
    const direction = new Vector3(
      Math.cos(phi) * Math.sin(theta),
      Math.sin(phi),
      Math.cos(phi) * Math.cos(theta),
    );
    const distance = (radius / Math.sin((FOV_DEGREES * Math.PI) / 360)) * 1.1;
    this.camera.position.copy(centre).addScaledVector(direction, distance);
    this.camera.near = distance / 100;
    this.camera.far = distance * 100;
    this.camera.updateProjectionMatrix();
    this.orbit.target.copy(centre);
    this.orbit.update();

    for (const helper of [this.grid, this.axes]) {
      if (helper) {
        this.scene.remove(helper);
        helper.dispose();
      }
    }
    const span = niceSpan(radius * 2.4);
    this.grid = new GridHelper(span, 12, THEME_3D.gridCentre, THEME_3D.grid);
    this.grid.position.set(centre.x, box.min.y - radius * 0.05, centre.z);
    this.axes = new AxesHelper(radius * 0.5);
    this.axes.position.set(centre.x, box.min.y - radius * 0.05, centre.z);
    this.scene.add(this.grid, this.axes);
  }

  private rebuild(scene: PathScene, hoverSegment: number | null): void {
    if (this.objects) {
      this.scene.remove(this.objects.group);
      disposeTree(this.objects.group);
    }
    this.objects = buildPathObjects(scene, this.resolution, hoverSegment, this.size);
    this.scene.add(this.objects.group);
    this.scene.background = new Color(scene.display.background);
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
      if (this.transform.object === handle.mesh) this.transform.detach();
      handle.label.element.remove();
      this.scene.remove(handle.mesh);
      handle.mesh.material.dispose();
    }
    while (this.handles.length < points.length) {
      const mesh = new Mesh(this.sphereGeometry, new MeshStandardMaterial({ roughness: 0.45 }));
      const label = new CSS2DObject(el("span", { className: "label-3d" }));
      label.center.set(-0.3, 1.2);
      mesh.add(label);
      mesh.userData.index = this.handles.length;
      this.scene.add(mesh);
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
      if (this.transform.object !== target.mesh) this.transform.attach(target.mesh);
    } else if (this.transform.object) {
      this.transform.detach();
    }
  }

  private onDragging(dragging: boolean): void {
    this.orbit.enabled = !dragging;
    if (dragging) {
      dragCounter += 1;
      this.dragKey = `drag3d:${dragCounter}`;
      const object = this.transform.object;
      this.dragIndex = typeof object?.userData.index === "number" ? object.userData.index : null;
    } else {
      this.dragKey = null;
      this.dragIndex = null;
      this.actions.store.closeGroup();
    }
  }

  private onObjectChange(): void {
    const object = this.transform.object;
    const index = object?.userData.index;
    if (!object || typeof index !== "number") return;
    const decimals = Math.max(0, 4 - Math.floor(Math.log10(this.size)));
    const factor = 10 ** decimals;
    const point = object.position.toArray().map((c) => Math.round(c * factor) / factor);
    this.actions.movePoint(index, point, this.dragKey ?? undefined);
  }

  private pointer(event: PointerEvent): Vector2 {
    const rect = this.canvas.getBoundingClientRect();
    return new Vector2(
      ((event.clientX - rect.left) / rect.width) * 2 - 1,
      -((event.clientY - rect.top) / rect.height) * 2 + 1,
    );
  }

  private onPointerUp(event: PointerEvent): void {
    const press = this.press;
    this.press = null;
    if (!press || press.onGizmo || event.button !== 0) return;
    if (Math.hypot(event.clientX - press.x, event.clientY - press.y) > CLICK_SLOP_PX) return;
    this.raycaster.setFromCamera(this.pointer(event), this.camera);
    const visible = this.handles.filter((h) => h.mesh.visible).map((h) => h.mesh);
    const hit = this.raycaster.intersectObjects(visible, false)[0];
    const index = hit?.object.userData.index;
    this.actions.interaction.select(typeof index === "number" ? index : null);
  }

  private updateHover(event: PointerEvent): void {
    if (!this.objects || !this.current || this.dragKey) return;
    this.raycaster.setFromCamera(this.pointer(event), this.camera);
    this.raycaster.camera = this.camera;
    const hit = this.raycaster.intersectObject(this.objects.mainLine, false)[0] as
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

  private resize(): void {
    const width = Math.max(1, this.element.clientWidth);
    const height = Math.max(1, this.element.clientHeight);
    this.renderer.setSize(width, height, false);
    this.labels.setSize(width, height);
    this.camera.aspect = width / height;
    this.camera.updateProjectionMatrix();
    this.resolution.set(width, height);
    this.requestRender();
  }

  requestRender(): void {
    if (this.frame !== 0) return;
    this.frame = requestAnimationFrame(() => {
      this.frame = 0;
      this.renderNow();
    });
  }

  renderNow(): void {
    this.renderer.render(this.scene, this.camera);
    this.labels.render(this.scene, this.camera);
  }
}

/** A round grid size at least `span`: a multiple of half its power of ten (e.g. 10.6 -> 15). */
function niceSpan(span: number): number {
  const half = 10 ** Math.floor(Math.log10(span)) / 2;
  return Math.ceil(span / half) * half;
}
