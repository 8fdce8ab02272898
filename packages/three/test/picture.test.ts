import { readFileSync } from "node:fs";
import { dirname, join, resolve } from "node:path";
import { fileURLToPath } from "node:url";
import { cameraDirection, controlIndex, FreeFormDeformation, latticeEdges } from "@animlab/core";
import fc from "fast-check";
import { type BufferAttribute, Color, type DirectionalLight, PerspectiveCamera, Vector3 } from "three";
import ts from "typescript";
import { describe, expect, it } from "vitest";
import {
  applyCameraPlacement,
  CONTROL_POINT_COLORS,
  CONTROL_POINT_RADIUS,
  CONTROL_POINT_SCALE,
  controlPointRadius,
  controlPointState,
  createFfdLights,
  FFD_FOV_DEGREES,
  FfdLatticeHelper,
  FfdPicture,
  FOLD_OVER_COLOR,
  ffdCameraPlacement,
  fillVertexColors,
} from "../src/index.js";

const PICTURE = join(dirname(fileURLToPath(import.meta.url)), "..", "src", "picture");

/** A sheared lattice of 3 x 2 x 4 divisions. */
const lattice = {
  origin: [-1, -0.5, -0.75] as const,
  s: [2, 0.2, 0] as const,
  t: [0.1, 1, 0.3] as const,
  u: [0, -0.2, 1.5] as const,
  l: 3,
  m: 2,
  n: 4,
};
const count = (lattice.l + 1) * (lattice.m + 1) * (lattice.n + 1);

/** Control points at distinct places: P = X0 + i/l S + j/m T + k/n U, each nudged by its index. */
function points(): Float64Array {
  const out = new Float64Array(3 * count);
  for (let i = 0; i <= lattice.l; i++)
    for (let j = 0; j <= lattice.m; j++)
      for (let k = 0; k <= lattice.n; k++) {
        const c = controlIndex(lattice, i, j, k);
        for (let a = 0; a < 3; a++)
          out[3 * c + a] =
            lattice.origin[a]! +
            (i / lattice.l) * lattice.s[a]! +
            (j / lattice.m) * lattice.t[a]! +
            (k / lattice.n) * lattice.u[a]! +
            1e-3 * c;
      }
  return out;
}

/** The module specifiers a file imports at run time (type-only imports and exports left out). */
function runtimeImports(file: string): string[] {
  const source = ts.createSourceFile(file, readFileSync(file, "utf8"), ts.ScriptTarget.ES2022, true);
  const found: string[] = [];
  for (const statement of source.statements) {
    if (ts.isImportDeclaration(statement)) {
      const clause = statement.importClause;
      const onlyTypes =
        clause?.isTypeOnly ||
        (clause !== undefined &&
          clause.name === undefined &&
          clause.namedBindings !== undefined &&
          ts.isNamedImports(clause.namedBindings) &&
          clause.namedBindings.elements.every((element) => element.isTypeOnly));
      if (!onlyTypes) found.push((statement.moduleSpecifier as ts.StringLiteral).text);
    } else if (ts.isExportDeclaration(statement) && statement.moduleSpecifier && !statement.isTypeOnly) {
      found.push((statement.moduleSpecifier as ts.StringLiteral).text);
    }
  }
  return found;
}

describe("the picture set that animlab render's page loads", () => {
  it("imports nothing but three.js at run time (no core, no Node), from picture/index.ts on", () => {
    const seen = new Set<string>();
    const foreign: string[] = [];
    const visit = (file: string) => {
      if (seen.has(file)) return;
      seen.add(file);
      for (const specifier of runtimeImports(file)) {
        if (specifier.startsWith("./")) visit(resolve(dirname(file), specifier.replace(/\.js$/, ".ts")));
        else if (specifier !== "three") foreign.push(`${file}: ${specifier}`);
      }
    };
    visit(join(PICTURE, "index.ts"));
    expect(foreign).toEqual([]);
    const names = [...seen].map((file) => file.slice(PICTURE.length + 1)).sort();
    expect(names).toEqual([
      "cameraPlacement.ts",
      "controlPointLook.ts",
      "ffdPicture.ts",
      "index.ts",
      "latticeObject.ts",
      "lights.ts",
      "materials.ts",
    ]);
    // The placement, which needs core's cameraDirection, is not in the set.
    expect(runtimeImports(join(PICTURE, "ffdCameraPlacement.ts"))).toContain("@animlab/core");
  });
});

describe("ffdCameraPlacement", () => {
  const vector = fc.tuple(
    fc.double({ min: -3, max: 3, noNaN: true }),
    fc.double({ min: -3, max: 3, noNaN: true }),
    fc.double({ min: -3, max: 3, noNaN: true }),
  );

  it("looks at the lattice's centre from distance · |S + T + U| along core's cameraDirection; near and far at 1/100 and 100 times that", () => {
    fc.assert(
      fc.property(
        vector,
        vector,
        vector,
        vector,
        fc.double({ min: -360, max: 360, noNaN: true }),
        fc.double({ min: -89, max: 89, noNaN: true }),
        fc.double({ min: 0.5, max: 10, noNaN: true }),
        (origin, s, t, u, azimuth, elevation, distance) => {
          const diagonal = [0, 1, 2].map((a) => s[a]! + t[a]! + u[a]!);
          const size = Math.hypot(...diagonal);
          fc.pre(size > 1e-3);
          const placement = ffdCameraPlacement({ origin, s, t, u }, { azimuth, elevation, distance });
          const d = cameraDirection(azimuth, elevation);
          for (let a = 0; a < 3; a++) {
            expect(Math.abs(placement.target[a]! - (origin[a]! + diagonal[a]! / 2))).toBeLessThan(1e-12);
            const offset = placement.position[a]! - placement.target[a]!;
            expect(Math.abs(offset - distance * size * d[a]!)).toBeLessThan(1e-12 * (1 + distance * size));
          }
          expect(Math.abs(placement.near - (distance * size) / 100)).toBeLessThan(1e-12 * distance * size);
          expect(Math.abs(placement.far - distance * size * 100)).toBeLessThan(1e-10 * distance * size);
        },
      ),
    );
  });

  it("applyCameraPlacement: the camera at the position, looking at the target with y up, at the picture's 40 degrees", () => {
    const placement = ffdCameraPlacement(lattice, { azimuth: 35, elevation: 20, distance: 2.2 });
    const camera = new PerspectiveCamera(75, 1, 1, 2);
    applyCameraPlacement(camera, placement, 480 / 360);
    expect(camera.fov).toBe(FFD_FOV_DEGREES);
    expect(FFD_FOV_DEGREES).toBe(40);
    expect(camera.aspect).toBe(480 / 360);
    expect([camera.near, camera.far]).toEqual([placement.near, placement.far]);
    expect(camera.position.toArray()).toEqual(placement.position);
    // Looking along −d: the view direction is from the position to the target.
    const look = camera.getWorldDirection(new Vector3());
    const d = cameraDirection(35, 20);
    for (let a = 0; a < 3; a++) expect(Math.abs(look.getComponent(a) + d[a]!)).toBeLessThan(1e-12);
    // The target projects to the picture's centre.
    const centre = new Vector3(...placement.target).project(camera);
    expect(Math.abs(centre.x)).toBeLessThan(1e-12);
    expect(Math.abs(centre.y)).toBeLessThan(1e-12);
  });
});

describe("FfdPicture and its lattice", () => {
  it("the lights: ambient 1.2, a key light 2.4 from (3, 5, 4), a fill light 0.8 from (−4, −2, −3)", () => {
    const lights = createFfdLights().children;
    expect(lights.map((light) => light.type)).toEqual([
      "AmbientLight",
      "DirectionalLight",
      "DirectionalLight",
    ]);
    expect(lights.map((light) => (light as DirectionalLight).intensity)).toEqual([1.2, 2.4, 0.8]);
    expect(lights[1]!.position.toArray()).toEqual([3, 5, 4]);
    expect(lights[2]!.position.toArray()).toEqual([-4, -2, -3]);
  });

  it("a mesh: its attributes sized for the vertices, coloured in the mesh colour", () => {
    const picture = new FfdPicture();
    picture.setMesh(Uint32Array.from([0, 1, 2, 0, 2, 3]), 4, "#8fb3d9");
    expect(picture.positions).toHaveLength(12);
    expect(picture.normals).toHaveLength(12);
    expect(picture.material.vertexColors).toBe(true);
    const expected = new Float32Array(12);
    fillVertexColors(expected, "#8fb3d9");
    expect(Array.from(picture.colors)).toEqual(Array.from(expected));
    // #8fb3d9 in linear RGB (three's working colour space): sRGB 0x8f = 143 → ((143/255 + 0.055)/1.055)^2.4.
    const linear = (v: number) => ((v / 255 + 0.055) / 1.055) ** 2.4;
    expect(Math.abs(picture.colors[0]! - linear(0x8f))).toBeLessThan(1e-7);
    expect(Math.abs(picture.colors[2]! - linear(0xd9))).toBeLessThan(1e-7);
    expect(picture.mesh.name).toBe("ffd-mesh");
    expect(picture.root.children).toContain(picture.mesh);
    expect(FOLD_OVER_COLOR).toBe("#e00000");
  });

  it("the lattice: a sphere per point at 0.013 |S + T + U|, edges at core's latticeEdges pairs", () => {
    const picture = new FfdPicture();
    const edges = latticeEdges(lattice.l, lattice.m, lattice.n);
    const radius = controlPointRadius(lattice);
    expect(CONTROL_POINT_RADIUS).toBe(0.013);
    expect(Math.abs(radius - 0.013 * Math.hypot(2.1, 1, 1.8))).toBeLessThan(1e-15);
    const object = picture.setLattice(count, edges, radius, "#d62728");
    const p = points();
    picture.placeLattice(p, true, "#123456");
    expect(object.spheres).toHaveLength(count);
    object.spheres.forEach((sphere, index) => {
      expect(sphere.userData.index).toBe(index);
      expect(sphere.position.toArray()).toEqual([p[3 * index], p[3 * index + 1], p[3 * index + 2]]);
      expect(sphere.scale.x).toBe(radius);
      expect(`#${sphere.material.color.getHexString()}`).toBe("#123456");
    });
    const ends = (object.edges.geometry.getAttribute("position") as BufferAttribute).array;
    expect(ends).toHaveLength(3 * edges.length);
    for (let e = 0; e < edges.length; e++)
      for (let a = 0; a < 3; a++) expect(ends[3 * e + a]).toBe(Math.fround(p[3 * edges[e]! + a]!));
    expect(`#${object.edges.material.color.getHexString()}`).toBe("#123456");
    // A point the gizmo holds keeps its place; hidden, every sphere is hidden too (for picking).
    object.spheres[5]!.position.set(9, 9, 9);
    picture.placeLattice(p, false, "#123456", [5]);
    expect(object.spheres[5]!.position.toArray()).toEqual([9, 9, 9]);
    expect(object.visible).toBe(false);
    expect(object.spheres.every((sphere) => !sphere.visible)).toBe(true);
    // A new lattice replaces the old one under the root.
    const next = picture.setLattice(8, latticeEdges(1, 1, 1), radius, "#d62728");
    expect(picture.root.children.filter((child) => child.name === "ffd-lattice")).toEqual([next]);
    picture.removeLattice();
    expect(picture.lattice).toBeNull();
    expect(() => picture.setLattice(7, latticeEdges(1, 1, 1), radius, "#d62728")).toThrow(RangeError);
  });

  it("selected points in the selection orange and 1.6 times larger, hovered ones in the hover colour, drawn on top", () => {
    const picture = new FfdPicture();
    const object = picture.setLattice(count, latticeEdges(lattice.l, lattice.m, lattice.n), 0.05, "#d62728");
    const selection = [3, 7];
    const hovered = 7;
    const other = 11;
    object.style((index) => controlPointState(selection.includes(index), index === hovered));
    const hex = (index: number) => `#${object.spheres[index]!.material.color.getHexString()}`;
    expect(hex(3)).toBe(CONTROL_POINT_COLORS.selection);
    expect(hex(7)).toBe(CONTROL_POINT_COLORS.selection);
    expect(hex(0)).toBe("#d62728");
    expect(object.spheres[3]!.scale.x).toBeCloseTo(0.05 * CONTROL_POINT_SCALE.selected, 15);
    expect(object.spheres[7]!.scale.x).toBeCloseTo(0.05 * CONTROL_POINT_SCALE["selected-hovered"], 15);
    expect(object.spheres[3]!.renderOrder).toBeGreaterThan(object.spheres[0]!.renderOrder);
    object.style((index) => controlPointState(false, index === other), {
      selection: "#ff9f43",
      hover: "#00ff00",
    });
    expect(hex(other)).toBe("#00ff00");
    expect(object.spheres[other]!.scale.x).toBeCloseTo(0.05 * CONTROL_POINT_SCALE.hovered, 15);
    expect(hex(3)).toBe("#d62728");
    expect(object.spheres[3]!.scale.x).toBe(0.05);
  });

  it("FfdLatticeHelper selects in the picture's selection orange by default", () => {
    const helper = new FfdLatticeHelper(new FreeFormDeformation(lattice));
    helper.selected = 4;
    const colors = (helper.points.geometry.getAttribute("color") as BufferAttribute).array;
    const expected = new Color(CONTROL_POINT_COLORS.selection);
    expect([colors[12], colors[13], colors[14]]).toEqual(
      [expected.r, expected.g, expected.b].map(Math.fround),
    );
  });
});
