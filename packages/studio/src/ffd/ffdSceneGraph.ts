import type { FfdScene, FreeFormDeformation, LatticeAnimation, TriangleMesh } from "@animlab/core";
import {
  AmbientLight,
  Box3,
  BufferAttribute,
  BufferGeometry,
  Color,
  DirectionalLight,
  DoubleSide,
  LineBasicMaterial,
  LineSegments,
  Mesh,
  MeshBasicMaterial,
  MeshStandardMaterial,
  Sphere,
  SphereGeometry,
  Vector3,
} from "three";
import { viewBackground } from "../view3d/theme.js";
import type { ThreeStage } from "../view3d/threeStage.js";
import { ControlPointStyle, controlPointState } from "./controlPointStyle.js";

/**
 * Draw order (three.js renderOrder) over the mesh: lattice edges, the explained vertex's marker,
 * control points, highlighted (selected, hovered) points on top.
 */
const EDGE_ORDER = 1;
const MARKER_ORDER = 1.5;
const PLAIN_POINT_ORDER = 2;
const HIGHLIGHTED_POINT_ORDER = 2.5;

/**
 * The FFD view's three.js scene graph: the lights, the lit mesh (positions, normals and vertex
 * colours the deformation step writes), the lattice's control points as spheres drawn on top
 * and its edges between neighbours, the explained vertex's marker, the background, and where
 * the camera looks. It draws what it is given; the step, the picking and the drags are elsewhere.
 */
export class FfdSceneGraph {
  readonly geometry = new BufferGeometry();
  private readonly material = new MeshStandardMaterial({
    vertexColors: true,
    roughness: 0.55,
    metalness: 0.05,
    side: DoubleSide,
  });
  readonly mesh = new Mesh(this.geometry, this.material);
  private readonly edges: LineSegments<BufferGeometry, LineBasicMaterial>;
  private readonly sphereGeometry = new SphereGeometry(1, 16, 12);
  /** One sphere per control point (flat index in userData.index). */
  spheres: Mesh<SphereGeometry, MeshBasicMaterial>[] = [];
  private readonly pointStyle = new ControlPointStyle();
  /** The explained vertex's marker: a small dark sphere. */
  readonly marker = new Mesh(
    new SphereGeometry(1, 12, 8),
    new MeshBasicMaterial({ color: "#1f2937", depthTest: false, transparent: true }),
  );
  /** The control points' radius: 0.013 of the lattice's diagonal. */
  private pointSize = 0.05;
  /** The mesh's normals and vertex colours (the geometry's attributes). */
  normals = new Float32Array(0);
  colors = new Float32Array(0);

  constructor(private readonly stage: ThreeStage) {
    stage.scene.add(new AmbientLight(0xffffff, 1.2));
    const sun = new DirectionalLight(0xffffff, 2.4);
    sun.position.set(3, 5, 4);
    stage.scene.add(sun);
    const fill = new DirectionalLight(0xffffff, 0.8);
    fill.position.set(-4, -2, -3);
    stage.scene.add(fill);
    this.mesh.name = "ffd-mesh";
    stage.scene.add(this.mesh);
    this.edges = new LineSegments(
      new BufferGeometry(),
      new LineBasicMaterial({ depthTest: false, transparent: true, opacity: 0.8 }),
    );
    this.edges.renderOrder = EDGE_ORDER;
    stage.scene.add(this.edges);
    this.marker.renderOrder = MARKER_ORDER;
    this.marker.visible = false;
    stage.scene.add(this.marker);
  }

  /** The shown (deformed) positions: the geometry's position attribute, written in place. */
  get positions(): Float32Array {
    return this.geometry.getAttribute("position").array as Float32Array;
  }

  /** A new mesh: its triangles, and room for its positions, normals and colours. */
  setMesh(mesh: TriangleMesh): void {
    const count = mesh.positions.length;
    this.geometry.setAttribute("position", new BufferAttribute(new Float32Array(count), 3));
    this.normals = new Float32Array(count);
    this.colors = new Float32Array(count);
    this.geometry.setAttribute("normal", new BufferAttribute(this.normals, 3));
    this.geometry.setAttribute("color", new BufferAttribute(this.colors, 3));
    this.geometry.setIndex(new BufferAttribute(mesh.indices, 1));
  }

  /** Takes the control points' spheres out of the scene (a new lattice is coming). */
  removeLattice(): void {
    for (const sphere of this.spheres) {
      this.stage.scene.remove(sphere);
      sphere.material.dispose();
    }
  }

  /** A sphere per control point of `animation`'s lattice and the edges between neighbours. */
  buildLattice({ ffd, lattice }: LatticeAnimation): void {
    const size = Math.hypot(...[0, 1, 2].map((a) => lattice.s[a]! + lattice.t[a]! + lattice.u[a]!));
    this.pointSize = size * 0.013;
    this.spheres = Array.from({ length: ffd.controlPointCount }, (_, index) => {
      // Drawn on top of the mesh (no depth test) in the transparent pass, which three.js sorts
      // back to front: nearer points cover farther ones, and the points cover the edges (order 1).
      const sphere = new Mesh(
        this.sphereGeometry,
        new MeshBasicMaterial({ depthTest: false, transparent: true }),
      );
      sphere.renderOrder = PLAIN_POINT_ORDER;
      sphere.userData.index = index;
      this.stage.scene.add(sphere);
      return sphere;
    });
    const geometry = new BufferGeometry();
    geometry.setAttribute("position", new BufferAttribute(new Float32Array(ffd.controlPoints.length), 3));
    geometry.setIndex(latticeEdges(ffd, lattice));
    this.edges.geometry.dispose();
    this.edges.geometry = geometry;
  }

  /**
   * The spheres (but those in `dragged`, which the gizmo moves) and the edges at `points`; the
   * lattice shown or hidden, in its colour; the view's background.
   */
  placeLattice(points: ArrayLike<number>, display: FfdScene["display"], dragged: readonly number[]): void {
    const show = display.showLattice;
    this.spheres.forEach((sphere, index) => {
      if (!dragged.includes(index))
        sphere.position.set(points[3 * index]!, points[3 * index + 1]!, points[3 * index + 2]!);
      sphere.visible = show;
    });
    const edgePositions = this.edges.geometry.getAttribute("position");
    (edgePositions.array as Float32Array).set(points);
    edgePositions.needsUpdate = true;
    this.edges.geometry.computeBoundingSphere();
    this.edges.material.color.copy(new Color(display.latticeColor));
    this.edges.visible = show;
    this.stage.scene.background = new Color(viewBackground(display.background));
  }

  /**
   * Each sphere's colour and size: selected points in the selection orange and larger, the
   * hovered point in the hover colour (controlPointStyle.ts), the others in the lattice colour.
   */
  styleControlPoints(latticeColor: string, selection: readonly number[], hovered: number | null): void {
    const color = new Color(latticeColor);
    this.spheres.forEach((sphere, index) => {
      const state = controlPointState(selection.includes(index), index === hovered);
      sphere.scale.setScalar(this.pointStyle.scale(state, this.pointSize));
      sphere.material.color.copy(this.pointStyle.color(state, color));
      // A selected or hovered point (larger) is drawn over its neighbours.
      sphere.renderOrder = state === "plain" ? PLAIN_POINT_ORDER : HIGHLIGHTED_POINT_ORDER;
    });
  }

  /** The marker on vertex `vertex` of the shown positions (hidden for null or a vertex past `count`). */
  placeMarker(vertex: number | null, count: number | null): void {
    this.marker.visible = vertex !== null && count !== null && vertex < count;
    if (!this.marker.visible || vertex === null) return;
    const p = this.positions;
    this.marker.position.set(p[3 * vertex]!, p[3 * vertex + 1]!, p[3 * vertex + 2]!);
    this.marker.scale.setScalar(this.pointSize * 0.6);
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

  /** The camera on the lattice's centre from the scene's azimuth, elevation and distance; the grid under it. */
  frameCamera(lattice: LatticeAnimation["lattice"], camera: FfdScene["display"]["camera"]): void {
    const centre = new Vector3(...lattice.origin).addScaledVector(
      new Vector3(...lattice.s).add(new Vector3(...lattice.t)).add(new Vector3(...lattice.u)),
      0.5,
    );
    const size = new Vector3(...lattice.s)
      .add(new Vector3(...lattice.t))
      .add(new Vector3(...lattice.u))
      .length();
    const { azimuth, elevation, distance } = camera;
    this.stage.aim(centre, azimuth, elevation, distance * size);
    const low = Math.min(lattice.origin[1], this.geometry.boundingBox?.min.y ?? lattice.origin[1]);
    this.stage.setGrid(size * 2, centre.x, low - size * 0.02, centre.z);
  }
}

/** The lattice's edges: index pairs between neighbouring control points along S, T and U. */
function latticeEdges(ffd: FreeFormDeformation, { l, m, n }: LatticeAnimation["lattice"]): number[] {
  const segments: number[] = [];
  for (let i = 0; i <= l; i++)
    for (let j = 0; j <= m; j++)
      for (let k = 0; k <= n; k++) {
        const c = ffd.index(i, j, k);
        if (i < l) segments.push(c, ffd.index(i + 1, j, k));
        if (j < m) segments.push(c, ffd.index(i, j + 1, k));
        if (k < n) segments.push(c, ffd.index(i, j, k + 1));
      }
  return segments;
}
