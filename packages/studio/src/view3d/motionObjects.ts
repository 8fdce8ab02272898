import {
  ARC_LENGTH_MARKER_COLOR,
  type Motion,
  type MotionSample,
  type MotionScene,
  OBJECT_COLOR,
  type SceneMotion,
  type TriangleMesh,
  UNIFORM_MARKER_COLOR,
  uniformParameterPositions,
} from "@animlab/core";
import {
  BoxGeometry,
  BufferAttribute,
  BufferGeometry,
  ConeGeometry,
  DoubleSide,
  Float32BufferAttribute,
  Group,
  InstancedMesh,
  Matrix4,
  Mesh,
  MeshStandardMaterial,
  Object3D,
  SphereGeometry,
  Vector3,
} from "three";
import type { ObjectMesh } from "../motion/objectMesh.js";
import { disposeTree } from "./dispose.js";

const COCKPIT_COLOR = "#cfe3f2";
/**
 * The object's length when the scene gives none, in units of the control points' bounding
 * radius: 0.26 r is 13% of their extent (core's 2D default is 6%; in perspective, among the
 * control points and markers, the object needs more to be seen).
 */
const DEFAULT_LENGTH = 0.26;

/** A flat triangle (both sides drawn) from three points of the model's frame. */
function triangle(a: number[], b: number[], c: number[], material: MeshStandardMaterial): Mesh {
  const geometry = new BufferGeometry();
  geometry.setAttribute("position", new Float32BufferAttribute([...a, ...b, ...c], 3));
  geometry.computeVertexNormals();
  return new Mesh(geometry, material);
}

/**
 * The object's model in its own frame: nose along +x (the tangent), up along +y (the normal),
 * +z to its side (the binormal), length 1, centred on the origin, as core's 2D outlines are.
 */
function buildModel(model: "car" | "arrow"): Group {
  const group = new Group();
  const body = new MeshStandardMaterial({
    color: OBJECT_COLOR,
    roughness: 0.5,
    metalness: 0.1,
    side: DoubleSide,
  });
  const glass = new MeshStandardMaterial({ color: COCKPIT_COLOR, roughness: 0.2, side: DoubleSide });
  if (model === "car") {
    const chassis = new Mesh(new BoxGeometry(1, 0.22, 0.5), body);
    chassis.position.y = 0.11;
    const cabin = new Mesh(new BoxGeometry(0.45, 0.18, 0.42), glass);
    cabin.position.set(-0.02, 0.31, 0);
    group.add(chassis, cabin);
  } else {
    // A dart: a cone along +x, delta wings in the (x, z) plane and a fin along +y (the
    // normal), so the roll of the frame shows.
    const nose = new Mesh(new ConeGeometry(0.13, 1, 20), body);
    nose.rotation.z = -Math.PI / 2;
    const wings = triangle([0.2, 0, 0], [-0.5, 0, 0.5], [-0.5, 0, -0.5], body);
    const fin = triangle([-0.1, 0, 0], [-0.5, 0, 0], [-0.5, 0.34, 0], glass);
    group.add(nose, wings, fin);
  }
  return group;
}

/**
 * The user's mesh as a model in the object's frame (nose along +x, up along +y, as its file
 * draws it): centred on its bounding box and scaled so its largest side is 1, so `size` is its
 * length as it is the car's.
 */
function meshModel(mesh: TriangleMesh): Group {
  const geometry = new BufferGeometry();
  geometry.setAttribute("position", new Float32BufferAttribute(mesh.positions, 3));
  geometry.setIndex(new BufferAttribute(mesh.indices, 1));
  geometry.computeBoundingBox();
  const box = geometry.boundingBox!;
  const centre = box.getCenter(new Vector3());
  const side = box.getSize(new Vector3());
  const largest = Math.max(side.x, side.y, side.z) || 1;
  geometry.translate(-centre.x, -centre.y, -centre.z);
  geometry.scale(1 / largest, 1 / largest, 1 / largest);
  geometry.computeVertexNormals();
  const material = new MeshStandardMaterial({
    color: OBJECT_COLOR,
    roughness: 0.5,
    metalness: 0.1,
    side: DoubleSide,
  });
  const group = new Group();
  group.add(new Mesh(geometry, material));
  return group;
}

/** One moving object of the view: its three.js model and how far behind the first it runs. */
interface Mover {
  model: Group;
  /** What it was built from: "car", "arrow" or "mesh:<name>". */
  kind: string;
  offset: number;
  size: number;
}

/** Where each object was placed last (the view's element carries it for tests and tools). */
export interface PlacedObject {
  kind: string;
  offset: number;
  size: number;
  position: number[];
}

/**
 * three.js objects of a motion scene for the 3D view: the moving objects — the first one (the
 * car, the arrow, or the user's own mesh) and each of motion.followers with its own model and
 * size — posed by core's frame (tangent, normal, binormal), the first at the current time and
 * each follower at t − offset (held at the ends, as core's sampleMotionScene has it), and the
 * markers, small spheres at the first object's positions at equal time steps (arc length) and,
 * for comparison, at equal steps of u (core's uniformParameterPositions).
 */
export class MotionObjects {
  readonly group = new Group();
  private movers: Mover[] = [];
  private markers = new Group();
  private readonly basis = new Matrix4();
  private readonly axes = [new Vector3(), new Vector3(), new Vector3()] as const;

  constructor() {
    this.group.name = "motion";
    this.group.add(this.markers);
  }

  /**
   * Rebuilds the markers and the objects that changed, and sizes them (after every change of
   * the scene or of the user's mesh, `mesh`: the first object's model when given).
   */
  setScene(scene: MotionScene, built: SceneMotion, radius: number, mesh: ObjectMesh | null = null): void {
    const { object } = scene.motion;
    const wanted = [
      { kind: mesh ? `mesh:${mesh.name}` : object.model, offset: 0, size: object.size },
      ...(scene.motion.followers ?? []).map((f) => ({ kind: f.model, offset: f.offset, size: f.size })),
    ];
    const next: Mover[] = wanted.map((want, index) => {
      const old = this.movers[index];
      // The mesh's own object when the file changed (its name is its key here).
      const reuse = old && old.kind === want.kind && (index > 0 || !mesh || this.meshShown === mesh);
      const model = reuse
        ? old.model
        : index === 0 && mesh
          ? meshModel(mesh.mesh)
          : buildModel(want.kind as "car" | "arrow");
      if (!reuse) {
        if (old) {
          this.group.remove(old.model);
          disposeTree(old.model);
        }
        model.name = index === 0 ? "moving-object" : `follower-${index}`;
        this.group.add(model);
      }
      model.scale.setScalar(want.size > 0 ? want.size : DEFAULT_LENGTH * radius);
      return { model, ...want };
    });
    for (const old of this.movers.slice(next.length)) {
      this.group.remove(old.model);
      disposeTree(old.model);
    }
    this.movers = next;
    this.meshShown = mesh;

    this.group.remove(this.markers);
    disposeTree(this.markers);
    this.markers = new Group();
    this.markers.name = "markers";
    const { display } = scene;
    const count = display.markerCount;
    if (display.showArcLengthMarkers) {
      const positions: number[][] = [];
      for (let i = 0; i < count; i++)
        positions.push(built.motion.sampleAt((i / (count - 1)) * built.motion.duration).position);
      this.markers.add(spheres(positions, radius * 0.018, ARC_LENGTH_MARKER_COLOR, "arc-length-markers"));
    }
    if (display.showUniformMarkers) {
      const positions = uniformParameterPositions(built.curve, count);
      this.markers.add(spheres(positions, radius * 0.024, UNIFORM_MARKER_COLOR, "uniform-markers", 0.6));
    }
    this.group.add(this.markers);
  }

  private meshShown: ObjectMesh | null = null;

  /**
   * Poses every object at `time` seconds of core's motion: the first at `time`, each follower
   * at time − offset. Returns where each one is.
   */
  place(motion: Motion, time: number): PlacedObject[] {
    return this.movers.map((mover) => {
      const sample = motion.sampleAt(time - mover.offset);
      this.pose(mover.model, sample);
      return { kind: mover.kind, offset: mover.offset, size: mover.model.scale.x, position: sample.position };
    });
  }

  /** Poses one object at a sample of core's motion (its frame: tangent, normal, binormal). */
  private pose(object: Group, sample: MotionSample): void {
    if (!sample.normal || !sample.binormal) return;
    const [x, y, z] = this.axes;
    x.fromArray(sample.tangent);
    y.fromArray(sample.normal);
    z.fromArray(sample.binormal);
    this.basis.makeBasis(x, y, z);
    object.quaternion.setFromRotationMatrix(this.basis);
    object.position.fromArray(sample.position);
  }

  dispose(): void {
    disposeTree(this.group);
  }
}

function spheres(
  positions: number[][],
  radius: number,
  color: string,
  name: string,
  opacity = 1,
): InstancedMesh {
  const material = new MeshStandardMaterial({ color, roughness: 0.6, transparent: opacity < 1, opacity });
  const mesh = new InstancedMesh(new SphereGeometry(1, 12, 8), material, positions.length);
  const dummy = new Object3D();
  positions.forEach((p, i) => {
    dummy.position.set(p[0]!, p[1]!, p[2]!);
    dummy.scale.setScalar(radius);
    dummy.updateMatrix();
    mesh.setMatrixAt(i, dummy.matrix);
  });
  mesh.name = name;
  return mesh;
}
