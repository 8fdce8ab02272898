import {
  ARC_LENGTH_MARKER_COLOR,
  type MotionSample,
  type MotionScene,
  OBJECT_COLOR,
  type SceneMotion,
  UNIFORM_MARKER_COLOR,
  uniformParameterPositions,
} from "@animlab/core";
import {
  BoxGeometry,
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
 * three.js objects of a motion scene for the 3D view: the moving object, posed by core's frame
 * (tangent, normal, binormal) at the current time, and the markers, small spheres at the
 * object's positions at equal time steps (arc length) and, for comparison, at equal steps of
 * u (core's uniformParameterPositions).
 */
export class MotionObjects {
  readonly group = new Group();
  private object: Group | null = null;
  private model: string | null = null;
  private markers = new Group();
  private readonly basis = new Matrix4();
  private readonly axes = [new Vector3(), new Vector3(), new Vector3()] as const;

  constructor() {
    this.group.name = "motion";
    this.group.add(this.markers);
  }

  /** Rebuilds the markers and sizes the object (after every change of the scene). */
  setScene(scene: MotionScene, built: SceneMotion, radius: number): void {
    const { model, size } = scene.motion.object;
    if (model !== this.model) {
      if (this.object) {
        this.group.remove(this.object);
        disposeTree(this.object);
      }
      this.object = buildModel(model);
      this.object.name = "moving-object";
      this.group.add(this.object);
      this.model = model;
    }
    this.object?.scale.setScalar(size > 0 ? size : DEFAULT_LENGTH * radius);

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

  /** Poses the object at a sample of core's motion. */
  place(sample: MotionSample): void {
    const object = this.object;
    if (!object || !sample.normal || !sample.binormal) return;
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
