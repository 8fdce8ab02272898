import { cameraDirection } from "@animlab/core";
import { applyCameraPlacement, type CameraPlacement, FFD_FOV_DEGREES } from "@animlab/three";
import { GridHelper, PerspectiveCamera, Raycaster, Scene, Vector2, Vector3, WebGLRenderer } from "three";
import { OrbitControls } from "three/addons/controls/OrbitControls.js";
import { TransformControls } from "three/addons/controls/TransformControls.js";
import { THEME_3D } from "./theme.js";

/** Vertical field of view of the studio's 3D views: the FFD picture's (@animlab/three), in every lab. */
export const FOV_DEGREES = FFD_FOV_DEGREES;
/** A press and release closer than this (CSS px) is a click, not an orbit. */
const CLICK_SLOP_PX = 4;

/** What a 3D view does when the stage's gizmo, pointer or size changes. */
export interface StageEvents {
  /** Draws the picture now (the stage calls it at most once per animation frame). */
  render(): void;
  /** The gizmo (TransformControls) started (true) or ended (false) a drag. */
  dragging(dragging: boolean): void;
  /** The gizmo moved its object. */
  objectChange(): void;
  /** A left click (not on the gizmo, not an orbit); the stage's raycaster is set to its ray. */
  click(event: PointerEvent): void;
  /** The canvas has a new size (CSS px), after the renderer and the camera took it. */
  resized?(width: number, height: number): void;
}

/**
 * The three.js set-up the studio's 3D views share (the Path/Motion labs' PathView3d and the FFD
 * lab's FfdView): a WebGL renderer on the view's canvas, a perspective camera the user orbits,
 * pans and zooms (OrbitControls), a TransformControls gizmo, rendering on demand, clicks told
 * apart from orbit drags, the floor grid, and the size following the view's element.
 */
export class ThreeStage {
  readonly renderer: WebGLRenderer;
  readonly scene = new Scene();
  readonly camera = new PerspectiveCamera(FOV_DEGREES, 1, 0.01, 1000);
  readonly orbit: OrbitControls;
  readonly transform: TransformControls;
  readonly raycaster = new Raycaster();
  private grid: GridHelper | null = null;
  private frame = 0;
  private press: { x: number; y: number; onGizmo: boolean } | null = null;

  /** Listens on `canvas` and follows the size of `element` (the view around it). */
  constructor(
    readonly canvas: HTMLCanvasElement,
    element: HTMLElement,
    private readonly events: StageEvents,
  ) {
    this.renderer = new WebGLRenderer({ canvas, antialias: true, preserveDrawingBuffer: true });
    this.renderer.setPixelRatio(Math.min(window.devicePixelRatio, 2));

    this.orbit = new OrbitControls(this.camera, canvas);
    // OrbitControls writes an inline `cursor: auto` on the canvas; the views' stylesheets set
    // the cursor (a grab hand in direct manipulation, a pointer over a control point).
    canvas.style.removeProperty("cursor");
    this.orbit.addEventListener("change", () => this.requestRender());
    this.transform = new TransformControls(this.camera, canvas);
    this.transform.setSize(0.8);
    this.scene.add(this.transform.getHelper());
    this.transform.addEventListener("change", () => this.requestRender());
    this.transform.addEventListener("dragging-changed", (event) => events.dragging(event.value === true));
    this.transform.addEventListener("objectChange", () => events.objectChange());

    canvas.addEventListener("pointerdown", (event) => {
      this.press = { x: event.clientX, y: event.clientY, onGizmo: this.transform.axis !== null };
    });
    canvas.addEventListener("pointerup", (event) => this.onPointerUp(event));

    new ResizeObserver(() => this.resize(element)).observe(element);
  }

  /** Renders at the next animation frame (several requests in one frame draw once). */
  requestRender(): void {
    if (this.frame !== 0) return;
    this.frame = requestAnimationFrame(() => {
      this.frame = 0;
      this.events.render();
    });
  }

  /** `event`'s position in normalised device coordinates (x, y in [-1, 1], y up). */
  pointer(event: PointerEvent): Vector2 {
    const rect = this.canvas.getBoundingClientRect();
    return new Vector2(
      ((event.clientX - rect.left) / rect.width) * 2 - 1,
      -((event.clientY - rect.top) / rect.height) * 2 + 1,
    );
  }

  /**
   * Puts the camera `distance` from `centre`, looking at it from `azimuth` degrees about the
   * y (up) axis and `elevation` degrees above the x-z plane: along core's cameraDirection
   * (cos phi sin theta, sin phi, cos phi cos theta), the direction of its OrthographicView;
   * orbiting turns about `centre`.
   */
  aim(centre: Vector3, azimuth: number, elevation: number, distance: number): void {
    const direction = new Vector3(...cameraDirection(azimuth, elevation));
    const position = centre.clone().addScaledVector(direction, distance);
    this.place({
      target: [centre.x, centre.y, centre.z],
      position: [position.x, position.y, position.z],
      near: distance / 100,
      far: distance * 100,
    });
  }

  /**
   * Puts the camera where `placement` says (@animlab/three's applyCameraPlacement: the FFD
   * picture's camera, as `animlab render` places it); orbiting turns about its target.
   */
  place(placement: CameraPlacement): void {
    applyCameraPlacement(this.camera, placement);
    this.orbit.target.set(...placement.target);
    this.orbit.update();
  }

  /**
   * Where the gizmo was drawn at the last render (world coordinates), or null while it is
   * attached to nothing. TransformControls takes its attached object's world position in its
   * updateMatrixWorld (its `worldPosition`, three.js r16x+), so this is where its arrows were.
   */
  gizmoPosition(): Vector3 | null {
    if (!this.transform.object || !this.transform.getHelper().visible) return null;
    const { worldPosition } = this.transform as unknown as { worldPosition?: Vector3 };
    return worldPosition ? worldPosition.clone() : null;
  }

  /** Replaces the floor grid by one `span` wide (12 divisions) centred at (x, y, z). */
  setGrid(span: number, x: number, y: number, z: number): void {
    if (this.grid) {
      this.scene.remove(this.grid);
      this.grid.dispose();
    }
    this.grid = new GridHelper(span, 12, THEME_3D.gridCentre, THEME_3D.grid);
    this.grid.position.set(x, y, z);
    this.scene.add(this.grid);
  }

  private onPointerUp(event: PointerEvent): void {
    const press = this.press;
    this.press = null;
    if (!press || press.onGizmo || event.button !== 0) return;
    if (Math.hypot(event.clientX - press.x, event.clientY - press.y) > CLICK_SLOP_PX) return;
    this.raycaster.setFromCamera(this.pointer(event), this.camera);
    this.events.click(event);
  }

  private resize(element: HTMLElement): void {
    const width = Math.max(1, element.clientWidth);
    const height = Math.max(1, element.clientHeight);
    this.renderer.setSize(width, height, false);
    this.camera.aspect = width / height;
    this.camera.updateProjectionMatrix();
    this.events.resized?.(width, height);
    this.requestRender();
  }
}
