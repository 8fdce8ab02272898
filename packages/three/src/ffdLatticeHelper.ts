import { type FreeFormDeformation, latticeEdges } from "@animlab/core";
import {
  BufferAttribute,
  BufferGeometry,
  Color,
  type ColorRepresentation,
  LineBasicMaterial,
  LineSegments,
  Object3D,
  Points,
  PointsMaterial,
  type Raycaster,
} from "three";
import { CONTROL_POINT_COLORS } from "./picture/controlPointLook.js";

/** Options of an FfdLatticeHelper: colours, point size and the picking radius. */
export interface FfdLatticeHelperOptions {
  /** Colour of the control points; default "#d62728" (the studio's and the figures' lattice red). */
  pointColor?: ColorRepresentation;
  /** Colour of the selected control point; default the FFD picture's selection orange (CONTROL_POINT_COLORS.selection, "#ff8c1a"). */
  selectedColor?: ColorRepresentation;
  /** Colour of the lattice edges; default pointColor. */
  edgeColor?: ColorRepresentation;
  /** Size of a control point on screen, in pixels; default 8. */
  pointSize?: number;
  /**
   * How far from the ray a control point may be and still be picked, in world units; default
   * 3 % of the lattice's diagonal |S + T + U|.
   */
  pickRadius?: number;
}

const scratchColor = new Color();

/**
 * The lattice of a FreeFormDeformation as a three.js object: its control points (THREE.Points)
 * and the edges between neighbours along S, T and U (THREE.LineSegments over core's
 * latticeEdges), with one control point selectable (drawn in `selectedColor`) and picking by a
 * Raycaster (`pick` → control-point index, the same index as FreeFormDeformation.index(i, j, k)).
 * Call update() after the control points change.
 */
export class FfdLatticeHelper extends Object3D {
  override readonly type: string = "FfdLatticeHelper";
  readonly ffd: FreeFormDeformation;
  readonly points: Points<BufferGeometry, PointsMaterial>;
  readonly edges: LineSegments<BufferGeometry, LineBasicMaterial>;
  /** World distance from the ray within which `pick` finds a control point. */
  pickRadius: number;
  private readonly positions: BufferAttribute;
  private readonly colors: BufferAttribute;
  private readonly pointColor: Color;
  private readonly selectedColor: Color;
  private selection: number | null = null;

  constructor(ffd: FreeFormDeformation, options: FfdLatticeHelperOptions = {}) {
    super();
    this.ffd = ffd;
    const count = ffd.controlPointCount;
    this.pointColor = new Color(options.pointColor ?? "#d62728");
    this.selectedColor = new Color(options.selectedColor ?? CONTROL_POINT_COLORS.selection);
    this.positions = new BufferAttribute(new Float32Array(3 * count), 3);
    this.colors = new BufferAttribute(new Float32Array(3 * count), 3);
    const pointGeometry = new BufferGeometry();
    pointGeometry.setAttribute("position", this.positions);
    pointGeometry.setAttribute("color", this.colors);
    this.points = new Points(
      pointGeometry,
      new PointsMaterial({ size: options.pointSize ?? 8, sizeAttenuation: false, vertexColors: true }),
    );
    this.points.name = "control points";
    const { l, m, n } = ffd.lattice;
    const edgeGeometry = new BufferGeometry();
    // The same position attribute: an edge's ends are control points, moved by one update.
    edgeGeometry.setAttribute("position", this.positions);
    edgeGeometry.setIndex(new BufferAttribute(latticeEdges(l, m, n), 1));
    this.edges = new LineSegments(
      edgeGeometry,
      new LineBasicMaterial({ color: options.edgeColor ?? this.pointColor }),
    );
    this.edges.name = "lattice edges";
    this.add(this.edges, this.points);
    const { s, t, u } = ffd.lattice;
    this.pickRadius =
      options.pickRadius ?? 0.03 * Math.hypot(s[0] + t[0] + u[0], s[1] + t[1] + u[1], s[2] + t[2] + u[2]);
    this.update();
  }

  /** The selected control point's index, or null. */
  get selected(): number | null {
    return this.selection;
  }

  /**
   * Selects control point `index` (drawn in `selectedColor`), or none with null; a RangeError
   * for anything but null or a control point index.
   */
  set selected(index: number | null) {
    if (index !== null && !(Number.isInteger(index) && index >= 0 && index < this.ffd.controlPointCount))
      throw new RangeError(
        `FfdLatticeHelper.selected must be null or a control point index in [0, ${this.ffd.controlPointCount - 1}]; got ${index}`,
      );
    this.selection = index;
    this.paint();
  }

  /** Re-reads the control points from the FreeFormDeformation (positions of points and edges). */
  update(): this {
    (this.positions.array as Float32Array).set(this.ffd.controlPoints);
    this.positions.needsUpdate = true;
    this.points.geometry.computeBoundingSphere();
    this.edges.geometry.computeBoundingSphere();
    this.paint();
    return this;
  }

  /**
   * The control point under a ray: of the control points within `radius` (world units) of the
   * raycaster's ray, the one nearest to the ray (ties: nearest to the ray's origin), or null.
   * The helper's world matrix is applied (three's Points.raycast), so the helper may be moved.
   */
  pick(raycaster: Raycaster, radius = this.pickRadius): number | null {
    const saved = raycaster.params.Points.threshold;
    raycaster.params.Points.threshold = radius;
    try {
      const hits = raycaster.intersectObject(this.points, false);
      let best: number | null = null;
      let bestRay = Number.POSITIVE_INFINITY;
      let bestDistance = Number.POSITIVE_INFINITY;
      for (const hit of hits) {
        const toRay = hit.distanceToRay ?? 0;
        if (toRay < bestRay || (toRay === bestRay && hit.distance < bestDistance)) {
          best = hit.index ?? null;
          bestRay = toRay;
          bestDistance = hit.distance;
        }
      }
      return best;
    } finally {
      raycaster.params.Points.threshold = saved;
    }
  }

  /** Frees the geometries and materials. */
  override dispose(): void {
    this.points.geometry.dispose();
    this.points.material.dispose();
    this.edges.geometry.dispose();
    this.edges.material.dispose();
  }

  private paint(): void {
    const colors = this.colors.array as Float32Array;
    for (let c = 0; c < this.ffd.controlPointCount; c++) {
      scratchColor.copy(c === this.selection ? this.selectedColor : this.pointColor);
      colors[3 * c] = scratchColor.r;
      colors[3 * c + 1] = scratchColor.g;
      colors[3 * c + 2] = scratchColor.b;
    }
    this.colors.needsUpdate = true;
  }
}
