import { type FfdScene, type LatticeAnimation, latticeEdges, type TriangleMesh } from "@animlab/core";
import {
  controlPointRadius,
  controlPointState,
  FfdPicture,
  ffdCameraPlacement,
  LATTICE_RENDER_ORDER,
} from "@animlab/three";
import {
  Box3,
  type BufferGeometry,
  Color,
  Mesh,
  MeshBasicMaterial,
  type MeshStandardMaterial,
  Scene,
  Sphere,
  SphereGeometry,
  WebGLRenderer,
} from "three";
import { viewBackground } from "../view3d/theme.js";
import type { ThreeStage } from "../view3d/threeStage.js";
import { controlPointColors } from "./controlPointStyle.js";

/** The explained vertex's marker is drawn over the lattice edges, under the control points. */
const MARKER_ORDER = (LATTICE_RENDER_ORDER.edges + LATTICE_RENDER_ORDER.point) / 2;
/** The marker's radius as a fraction of the plain control points'. */
const MARKER_SCALE = 0.6;

/**
 * The FFD view's three.js scene graph: @animlab/three's FfdPicture (the lights, the lit mesh
 * whose positions, normals and vertex colours the deformation step writes, the lattice's
 * control points and edges drawn on top; the same picture `animlab render` draws) in the
 * stage's scene, and what only the studio shows: the explained vertex's marker, the selection
 * and hover looks in the studio's design tokens, the floor grid, the background in the theme,
 * the camera the user then orbits. It draws what it is given; the step, the picking and the
 * drags are elsewhere.
 */
export class FfdSceneGraph {
  /** The picture shared with `animlab render` (packages/three/src/picture). */
  readonly picture = new FfdPicture();
  /** The mesh's geometry (position, normal and color attributes, the triangles). */
  readonly geometry: BufferGeometry = this.picture.geometry;
  /** The mesh's material (MeshStandardMaterial with vertex colours). */
  readonly material: MeshStandardMaterial = this.picture.material;
  /** The deformed mesh ("ffd-mesh"). */
  readonly mesh: Mesh<BufferGeometry, MeshStandardMaterial> = this.picture.mesh;
  /** The explained vertex's marker: a small dark sphere. */
  readonly marker = new Mesh(
    new SphereGeometry(1, 12, 8),
    new MeshBasicMaterial({ color: "#1f2937", depthTest: false, transparent: true }),
  );
  private readonly pointColors = controlPointColors();

  constructor(private readonly stage: ThreeStage) {
    stage.scene.add(this.picture.root);
    this.marker.renderOrder = MARKER_ORDER;
    this.marker.visible = false;
    stage.scene.add(this.marker);
    // For tests and tools: the picture alone, as `animlab render` draws it (see pictureFrame).
    Object.defineProperty(stage.canvas, "ffdPictureFrame", {
      value: (width: number, height: number) => this.pictureFrame(width, height),
    });
  }

  /**
   * The shared picture alone at `width` × `height` pixels, as a PNG data URL: the picture's root
   * in a scene of its own with the view's background, seen by the view's camera at that aspect
   * ratio, drawn by a WebGLRenderer made as `animlab render`'s page makes it (antialias, pixel
   * ratio 1), without what only the studio shows (grid, gizmo, marker; hover and selection are
   * whatever the view shows). e2e/ffd-same-picture.spec.ts compares it with the CLI's PNG.
   */
  pictureFrame(width: number, height: number): string {
    const canvas = document.createElement("canvas");
    const renderer = new WebGLRenderer({ canvas, antialias: true, preserveDrawingBuffer: true });
    const scene = new Scene();
    const parent = this.picture.root.parent;
    try {
      renderer.setPixelRatio(1);
      renderer.setSize(width, height, false);
      scene.background = this.stage.scene.background;
      scene.add(this.picture.root);
      const camera = this.stage.camera.clone();
      camera.aspect = width / height;
      camera.updateProjectionMatrix();
      renderer.render(scene, camera);
      return canvas.toDataURL("image/png");
    } finally {
      parent?.add(this.picture.root);
      renderer.dispose();
      renderer.forceContextLoss();
    }
  }

  /** One sphere per control point (flat index in userData.index); none before buildLattice. */
  get spheres(): readonly Mesh<SphereGeometry, MeshBasicMaterial>[] {
    return this.picture.lattice?.spheres ?? [];
  }

  /** The shown (deformed) positions: the geometry's position attribute, written in place. */
  get positions(): Float32Array {
    return this.picture.positions;
  }

  /** The mesh's normals (the geometry's attribute). */
  get normals(): Float32Array {
    return this.picture.normals;
  }

  /** The mesh's vertex colours (the geometry's attribute; the fold-over step writes them). */
  get colors(): Float32Array {
    return this.picture.colors;
  }

  /** A new mesh: its triangles, and room for its positions, normals and colours (written by the step). */
  setMesh(mesh: TriangleMesh): void {
    this.picture.setMesh(mesh.indices, mesh.positions.length / 3);
  }

  /** Takes the control points' spheres out of the scene (a new lattice is coming). */
  removeLattice(): void {
    this.picture.removeLattice();
  }

  /** A sphere per control point of `animation`'s lattice and the edges between neighbours (core's latticeEdges). */
  buildLattice({ ffd, lattice }: LatticeAnimation): void {
    const { l, m, n } = lattice;
    this.picture.setLattice(
      ffd.controlPointCount,
      latticeEdges(l, m, n),
      controlPointRadius(lattice),
      "#000000",
    );
  }

  /**
   * The spheres (but those in `dragged`, which the gizmo moves) and the edges at `points`; the
   * lattice shown or hidden, in its colour; the view's background.
   */
  placeLattice(points: ArrayLike<number>, display: FfdScene["display"], dragged: readonly number[]): void {
    this.picture.placeLattice(points, display.showLattice, display.latticeColor, dragged);
    this.stage.scene.background = new Color(viewBackground(display.background));
  }

  /**
   * Each sphere's colour and size: selected points in the selection orange and larger, the
   * hovered point in the hover colour (the studio's tokens, controlPointStyle.ts), the others
   * in the lattice colour (@animlab/three's FfdLatticeObject.style).
   */
  styleControlPoints(latticeColor: string, selection: readonly number[], hovered: number | null): void {
    const lattice = this.picture.lattice;
    if (!lattice) return;
    lattice.setColor(latticeColor);
    lattice.style(
      (index) => controlPointState(selection.includes(index), index === hovered),
      this.pointColors,
    );
  }

  /** The marker on vertex `vertex` of the shown positions (hidden for null or a vertex past `count`). */
  placeMarker(vertex: number | null, count: number | null): void {
    this.marker.visible = vertex !== null && count !== null && vertex < count;
    if (!this.marker.visible || vertex === null) return;
    const p = this.positions;
    this.marker.position.set(p[3 * vertex]!, p[3 * vertex + 1]!, p[3 * vertex + 2]!);
    this.marker.scale.setScalar((this.picture.lattice?.radius ?? 0.05) * MARKER_SCALE);
  }

  /**
   * The positions changed (their GPU upload at the next render); `box` (min xyz, max xyz) gives
   * three.js the mesh's bounding box and the sphere around it (looser than
   * computeBoundingSphere's, and no second and third pass over the vertices).
   */
  positionsChanged(box: ArrayLike<number>): void {
    this.geometry.getAttribute("position").needsUpdate = true;
    this.geometry.boundingBox ??= new Box3();
    this.geometry.boundingSphere ??= new Sphere();
    this.geometry.boundingBox.min.set(box[0]!, box[1]!, box[2]!);
    this.geometry.boundingBox.max.set(box[3]!, box[4]!, box[5]!);
    this.geometry.boundingBox.getBoundingSphere(this.geometry.boundingSphere);
  }

  /**
   * The camera on the lattice's centre from the scene's azimuth, elevation and distance
   * (@animlab/three's ffdCameraPlacement, as `animlab render` places it); the grid under it.
   */
  frameCamera(lattice: LatticeAnimation["lattice"], camera: FfdScene["display"]["camera"]): void {
    const placement = ffdCameraPlacement(lattice, camera);
    this.stage.place(placement);
    const { s, t, u } = lattice;
    const size = Math.hypot(s[0] + t[0] + u[0], s[1] + t[1] + u[1], s[2] + t[2] + u[2]);
    const [x, , z] = placement.target;
    const low = Math.min(lattice.origin[1], this.geometry.boundingBox?.min.y ?? lattice.origin[1]);
    this.stage.setGrid(size * 2, x, low - size * 0.02, z);
  }
}
