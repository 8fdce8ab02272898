import {
  BufferAttribute,
  BufferGeometry,
  type ColorRepresentation,
  Group,
  Mesh,
  type MeshStandardMaterial,
} from "three";
import { FfdLatticeObject } from "./latticeObject.js";
import { createFfdLights } from "./lights.js";
import { createFfdMeshMaterial, fillVertexColors } from "./materials.js";

/**
 * The three.js picture of an FFD scene, one for the studio's FFD view and for `animlab render`'s
 * page, so both draw the same: under `root`, the lights (createFfdLights), the deformed mesh
 * (`mesh`: its positions, normals and vertex colours are written by the host, which deforms) in
 * the FFD material, and the lattice (FfdLatticeObject) over it. The host adds `root` to its
 * scene, sets the scene's background to the scene's display colour and places its camera with
 * ffdCameraPlacement and applyCameraPlacement; what only one host shows (the studio's grid,
 * gizmo, hover and explained-vertex marker) stays outside `root`.
 */
export class FfdPicture {
  /** Everything the picture shows: add it to a THREE.Scene. */
  readonly root = new Group();
  /** The mesh's geometry: position, normal and color attributes (3 floats per vertex) and the triangles. */
  readonly geometry = new BufferGeometry();
  /** The mesh's material (createFfdMeshMaterial). */
  readonly material: MeshStandardMaterial = createFfdMeshMaterial();
  /** The deformed mesh, named "ffd-mesh". */
  readonly mesh: Mesh<BufferGeometry, MeshStandardMaterial> = new Mesh(this.geometry, this.material);
  /** The lattice shown, or null before setLattice. */
  lattice: FfdLatticeObject | null = null;

  constructor() {
    this.root.name = "ffd-picture";
    this.mesh.name = "ffd-mesh";
    this.root.add(createFfdLights(), this.mesh);
  }

  /** The shown (deformed) positions: the geometry's position attribute, written in place. */
  get positions(): Float32Array {
    return this.attribute("position");
  }

  /** The mesh's normals (the geometry's normal attribute), written in place. */
  get normals(): Float32Array {
    return this.attribute("normal");
  }

  /** The mesh's vertex colours, linear RGB (the geometry's color attribute), written in place. */
  get colors(): Float32Array {
    return this.attribute("color");
  }

  /**
   * A new mesh of `vertexCount` vertices and the triangles `indices` (three per triangle): room
   * for its positions and normals (zero until written) and its colours, all `meshColor` (or
   * zero, for a host that writes every colour itself).
   */
  setMesh(indices: Uint32Array, vertexCount: number, meshColor?: ColorRepresentation): void {
    const size = 3 * vertexCount;
    this.geometry.setAttribute("position", new BufferAttribute(new Float32Array(size), 3));
    this.geometry.setAttribute("normal", new BufferAttribute(new Float32Array(size), 3));
    const colors = new Float32Array(size);
    if (meshColor !== undefined) fillVertexColors(colors, meshColor);
    this.geometry.setAttribute("color", new BufferAttribute(colors, 3));
    this.geometry.setIndex(new BufferAttribute(indices, 1));
  }

  /**
   * A new lattice (the old one removed and freed): `controlPointCount` points, the edges
   * `edges` (core's latticeEdges), plain points `radius` large (controlPointRadius), in `color`.
   */
  setLattice(
    controlPointCount: number,
    edges: ArrayLike<number>,
    radius: number,
    color: ColorRepresentation,
  ): FfdLatticeObject {
    this.removeLattice();
    this.lattice = new FfdLatticeObject(controlPointCount, edges, radius, color);
    this.root.add(this.lattice);
    return this.lattice;
  }

  /** Removes the lattice and frees it (a new one is coming, or none is shown). */
  removeLattice(): void {
    if (!this.lattice) return;
    this.root.remove(this.lattice);
    this.lattice.dispose();
    this.lattice = null;
  }

  /**
   * The lattice at `points` (flat xyz per control point; the spheres in `skip` are left where a
   * gizmo put them), shown or hidden, in `color`.
   */
  placeLattice(
    points: ArrayLike<number>,
    show: boolean,
    color: ColorRepresentation,
    skip: readonly number[] = [],
  ): void {
    const lattice = this.lattice;
    if (!lattice) return;
    lattice.setPoints(points, skip);
    lattice.setColor(color);
    lattice.setShown(show);
  }

  private attribute(name: "position" | "normal" | "color"): Float32Array {
    const attribute = this.geometry.getAttribute(name) as BufferAttribute | undefined;
    return (attribute?.array as Float32Array | undefined) ?? new Float32Array(0);
  }
}
