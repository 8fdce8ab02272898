import {
  BufferAttribute,
  BufferGeometry,
  type ColorRepresentation,
  Group,
  type LineBasicMaterial,
  LineSegments,
  Mesh,
  type MeshBasicMaterial,
  SphereGeometry,
} from "three";
import { CONTROL_POINT_COLORS, CONTROL_POINT_SCALE, type ControlPointState } from "./controlPointLook.js";
import { createControlPointMaterial, createLatticeEdgeMaterial } from "./materials.js";

/**
 * Draw order (three.js renderOrder) over the mesh (0): the lattice edges, then the plain
 * control points, then the highlighted (selected, hovered) ones on top. A host may draw its own
 * marks between (the studio's explained-vertex marker at 1.5).
 */
export const LATTICE_RENDER_ORDER: Readonly<{ edges: number; point: number; highlighted: number }> =
  Object.freeze({ edges: 1, point: 2, highlighted: 2.5 });

/** The colours a styled lattice uses besides its own: selection and hover (see CONTROL_POINT_COLORS). */
export interface ControlPointColors {
  selection: ColorRepresentation;
  hover: ColorRepresentation;
}

/** One sphere of unit radius shared by every control point (scaled to its radius). */
const SPHERE = new SphereGeometry(1, 16, 12);

/**
 * An FFD lattice as the studio and `animlab render` draw it: one unlit sphere per control point
 * (a Mesh each, `userData.index` its flat index (i (m + 1) + j)(n + 1) + k, so a raycaster
 * picks it and a gizmo can move it) and the edges between neighbours (LineSegments over the
 * pairs core's latticeEdges gives), both drawn over the mesh. Plain points are `radius` large
 * in the lattice colour; `style` colours and scales selected and hovered ones.
 */
export class FfdLatticeObject extends Group {
  /** One sphere per control point, in flat index order. */
  readonly spheres: Mesh<SphereGeometry, MeshBasicMaterial>[];
  /** The edges: LineSegments whose position attribute holds each edge's two ends. */
  readonly edges: LineSegments<BufferGeometry, LineBasicMaterial>;
  /** The plain points' radius (world units; see controlPointRadius). */
  readonly radius: number;
  private readonly pairs: Uint32Array;
  private readonly materials: Record<"plain" | "hovered" | "selected", MeshBasicMaterial>;

  /**
   * A lattice of `controlPointCount` points, edges between the index pairs `edges` (flat, two
   * per edge: core's latticeEdges(l, m, n)), plain points `radius` large, in `color`.
   */
  constructor(
    controlPointCount: number,
    edges: ArrayLike<number>,
    radius: number,
    color: ColorRepresentation,
  ) {
    super();
    this.name = "ffd-lattice";
    this.radius = radius;
    this.pairs = Uint32Array.from(edges);
    for (const index of this.pairs)
      if (index >= controlPointCount)
        throw new RangeError(
          `lattice edge end ${index} is not a control point (there are ${controlPointCount})`,
        );
    this.materials = {
      plain: createControlPointMaterial(color),
      hovered: createControlPointMaterial(CONTROL_POINT_COLORS.hover),
      selected: createControlPointMaterial(CONTROL_POINT_COLORS.selection),
    };
    const geometry = new BufferGeometry();
    geometry.setAttribute("position", new BufferAttribute(new Float32Array(3 * this.pairs.length), 3));
    this.edges = new LineSegments(geometry, createLatticeEdgeMaterial(color));
    this.edges.name = "ffd-lattice-edges";
    this.edges.renderOrder = LATTICE_RENDER_ORDER.edges;
    this.add(this.edges);
    this.spheres = Array.from({ length: controlPointCount }, (_, index) => {
      const sphere = new Mesh(SPHERE, this.materials.plain);
      sphere.scale.setScalar(radius);
      sphere.renderOrder = LATTICE_RENDER_ORDER.point;
      sphere.userData.index = index;
      this.add(sphere);
      return sphere;
    });
  }

  /**
   * The spheres (but those in `skip`, which a gizmo moves) and the edges at `points` (flat xyz
   * per control point, in index order).
   */
  setPoints(points: ArrayLike<number>, skip: readonly number[] = []): void {
    this.spheres.forEach((sphere, index) => {
      if (!skip.includes(index))
        sphere.position.set(points[3 * index]!, points[3 * index + 1]!, points[3 * index + 2]!);
    });
    const attribute = this.edges.geometry.getAttribute("position") as BufferAttribute;
    const ends = attribute.array as Float32Array;
    const pairs = this.pairs;
    for (let e = 0; e < pairs.length; e++) {
      const p = 3 * pairs[e]!;
      ends[3 * e] = points[p]!;
      ends[3 * e + 1] = points[p + 1]!;
      ends[3 * e + 2] = points[p + 2]!;
    }
    attribute.needsUpdate = true;
    this.edges.geometry.computeBoundingSphere();
  }

  /**
   * Shows or hides the lattice: the object and each sphere (a Raycaster ignores `visible`, so
   * a host that picks points filters the spheres by their own `visible`).
   */
  setShown(show: boolean): void {
    this.visible = show;
    for (const sphere of this.spheres) sphere.visible = show;
  }

  /** The lattice colour of the edges and the plain points. */
  setColor(color: ColorRepresentation): void {
    this.materials.plain.color.set(color);
    this.edges.material.color.set(color);
  }

  /**
   * Each point's look in its state (`state(index)`): a plain point in the lattice colour at the
   * plain radius; a hovered one in `colors.hover`, a selected one in `colors.selection`, larger
   * (CONTROL_POINT_SCALE) and drawn over its neighbours.
   */
  style(
    state: (index: number) => ControlPointState,
    colors: ControlPointColors = CONTROL_POINT_COLORS,
  ): void {
    this.materials.hovered.color.set(colors.hover);
    this.materials.selected.color.set(colors.selection);
    this.spheres.forEach((sphere, index) => {
      const look = state(index);
      sphere.material = this.materials[look === "selected-hovered" ? "selected" : look];
      sphere.scale.setScalar(this.radius * CONTROL_POINT_SCALE[look]);
      sphere.renderOrder = look === "plain" ? LATTICE_RENDER_ORDER.point : LATTICE_RENDER_ORDER.highlighted;
    });
  }

  /** Frees the edges' geometry and the materials (the sphere geometry is shared by every lattice). */
  override dispose(): void {
    this.edges.geometry.dispose();
    this.edges.material.dispose();
    for (const material of Object.values(this.materials)) material.dispose();
  }
}
