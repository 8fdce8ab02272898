/// <reference lib="dom" />
/// <reference types="node" />
import { readFileSync } from "node:fs";
import { dirname, join } from "node:path";
import { fileURLToPath } from "node:url";
import { type BasisKind, FreeFormDeformation, type Lattice, type OutsidePolicy } from "@animlab/core";
import type { Browser, Page } from "playwright-core";
import { BufferAttribute, BufferGeometry, MeshBasicMaterial } from "three";
import { afterAll, beforeAll, describe, expect, it } from "vitest";
import { FfdGpuDeformer, patchVertexShader } from "../src/ffdGpuDeformer.js";
import { FFD_GLSL_MAX_DEGREE, ffdGlsl } from "../src/gpu/ffdGlsl.js";
import { openPage } from "./browserPage.js";

const here = dirname(fileURLToPath(import.meta.url));

// Issue 17, goal 2: the free-form deformation on the GPU. The vertex shader's result is read
// back from a real WebGL2 (headless Chromium, SwiftShader) by transform feedback and compared
// with core's double-precision deformation, for both bases, the three outside policies, the
// course's l, m, n = 1, 2, 3, cubes 3³, 5³, 7³ and the largest degree 16; its normals are
// compared with cof(J) n from a Jacobian of core's deformation by central differences; and a
// three.js material patched by FfdGpuDeformer draws the same picture as the mesh deformed on
// the CPU.

/** A deterministic generator (LCG), so every run tests the same points. */
function random(seed: number): () => number {
  let state = seed;
  return () => {
    state = (state * 1103515245 + 12345) % 2147483648;
    return state / 2147483648;
  };
}

interface Case {
  name: string;
  l: number;
  m: number;
  n: number;
  basis: BasisKind;
  outside: OutsidePolicy;
}

const CASES: Case[] = [
  { name: "3×3×3 Bernstein, unchanged outside", l: 2, m: 2, n: 2, basis: "bernstein", outside: "unchanged" },
  { name: "the course's l, m, n = 1, 2, 3, clamp", l: 1, m: 2, n: 3, basis: "bernstein", outside: "clamp" },
  { name: "5×5×5 Bernstein, falloff", l: 4, m: 4, n: 4, basis: "bernstein", outside: "falloff" },
  { name: "7×7×7 B-spline, clamp", l: 6, m: 6, n: 6, basis: "bspline", outside: "clamp" },
  { name: "5×6×4 B-spline, unchanged", l: 4, m: 5, n: 3, basis: "bspline", outside: "unchanged" },
  {
    name: "degree 16 Bernstein × 1 × 5",
    l: FFD_GLSL_MAX_DEGREE,
    m: 1,
    n: 5,
    basis: "bernstein",
    outside: "clamp",
  },
];

/** A skewed parallelepiped (not axis-aligned), size about 2. */
function skewedLattice(c: Case): Lattice {
  return {
    origin: [-1, 0.5, -0.8],
    s: [2, 0.3, 0.1],
    t: [-0.2, 1.8, 0.4],
    u: [0.3, -0.1, 1.6],
    l: c.l,
    m: c.m,
    n: c.n,
  };
}

/** World point at local coordinates (s, t, u). */
function worldPoint(lattice: Lattice, s: number, t: number, u: number): [number, number, number] {
  const p: [number, number, number] = [0, 0, 0];
  for (let a = 0; a < 3; a++)
    p[a] = lattice.origin[a]! + s * lattice.s[a]! + t * lattice.t[a]! + u * lattice.u[a]!;
  return p;
}

interface Prepared {
  ffd: FreeFormDeformation;
  points: Float64Array;
  normals: Float64Array;
  local: number[];
  influence: number[];
  expected: Float64Array;
}

/** Points in local [-0.25, 1.25]³ (some outside), every control point moved at random. */
function prepare(c: Case, count: number, seed: number): Prepared {
  const next = random(seed);
  const lattice = skewedLattice(c);
  const ffd = new FreeFormDeformation(lattice, { basis: c.basis, outside: c.outside, falloff: 0.3 });
  const moved = Float64Array.from(ffd.restControlPoints, (v) => v + (next() - 0.5) * 0.6);
  ffd.setControlPoints(moved);
  const points = new Float64Array(3 * count);
  const normals = new Float64Array(3 * count);
  for (let v = 0; v < count; v++) {
    const p = worldPoint(lattice, -0.25 + 1.5 * next(), -0.25 + 1.5 * next(), -0.25 + 1.5 * next());
    points.set(p, 3 * v);
    const nx = next() - 0.5;
    const ny = next() - 0.5;
    const nz = next() - 0.5;
    const norm = Math.hypot(nx, ny, nz);
    normals.set([nx / norm, ny / norm, nz / norm], 3 * v);
  }
  const binding = ffd.bind(points);
  const expected = ffd.deform(binding, new Float64Array(3 * count));
  return {
    ffd,
    points,
    normals,
    local: [...binding.local],
    influence: [...binding.influence],
    expected,
  };
}

/** Runs ffdDeform over the points by transform feedback in the page: positions and normals. */
async function transformFeedback(
  page: Page,
  c: Case,
  prepared: Prepared,
): Promise<{ positions: number[]; normals: number[] }> {
  const { ffd } = prepared;
  const displacements: number[] = [];
  for (let i = 0; i < ffd.controlPoints.length; i += 3) {
    for (let a = 0; a < 3; a++) displacements.push(ffd.controlPoints[i + a]! - ffd.restControlPoints[i + a]!);
    displacements.push(0);
  }
  const { sRow, tRow, uRow } = ffd.frame;
  return page.evaluate(
    (input) => {
      const canvas = document.createElement("canvas");
      const gl = canvas.getContext("webgl2");
      if (!gl) throw new Error("no WebGL2 in this Chromium");
      const compile = (type: number, source: string) => {
        const shader = gl.createShader(type)!;
        gl.shaderSource(shader, source);
        gl.compileShader(shader);
        if (!gl.getShaderParameter(shader, gl.COMPILE_STATUS))
          throw new Error(`shader: ${gl.getShaderInfoLog(shader)}`);
        return shader;
      };
      const vertex = `#version 300 es
precision highp float;
precision highp int;
precision highp sampler2D;
in vec3 position;
in vec3 normal;
in vec3 ffdLocal;
in float ffdInfluence;
out vec3 outPosition;
out vec3 outNormal;
${input.glsl}
void main() {
  ffdDeform(position, ffdLocal, ffdInfluence, normal, outPosition, outNormal);
  gl_Position = vec4(0.0, 0.0, 0.0, 1.0);
}`;
      const fragment =
        "#version 300 es\nprecision highp float;\nout vec4 color;\nvoid main() { color = vec4(1.0); }";
      const program = gl.createProgram()!;
      gl.attachShader(program, compile(gl.VERTEX_SHADER, vertex));
      gl.attachShader(program, compile(gl.FRAGMENT_SHADER, fragment));
      gl.transformFeedbackVaryings(program, ["outPosition", "outNormal"], gl.SEPARATE_ATTRIBS);
      gl.linkProgram(program);
      if (!gl.getProgramParameter(program, gl.LINK_STATUS))
        throw new Error(`link: ${gl.getProgramInfoLog(program)}`);
      gl.useProgram(program);
      const count = input.influence.length;
      const attribute = (name: string, values: number[], size: number) => {
        const location = gl.getAttribLocation(program, name);
        const buffer = gl.createBuffer();
        gl.bindBuffer(gl.ARRAY_BUFFER, buffer);
        gl.bufferData(gl.ARRAY_BUFFER, new Float32Array(values), gl.STATIC_DRAW);
        gl.enableVertexAttribArray(location);
        gl.vertexAttribPointer(location, size, gl.FLOAT, false, 0, 0);
      };
      attribute("position", input.points, 3);
      attribute("normal", input.normals, 3);
      attribute("ffdLocal", input.local, 3);
      attribute("ffdInfluence", input.influence, 1);
      const texture = gl.createTexture();
      gl.activeTexture(gl.TEXTURE0);
      gl.bindTexture(gl.TEXTURE_2D, texture);
      gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
      gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
      gl.texImage2D(
        gl.TEXTURE_2D,
        0,
        gl.RGBA32F,
        input.width,
        input.height,
        0,
        gl.RGBA,
        gl.FLOAT,
        new Float32Array(input.displacements),
      );
      gl.uniform1i(gl.getUniformLocation(program, "ffdDisplacement"), 0);
      // Column-major: the matrix whose rows are sRow, tRow, uRow.
      gl.uniformMatrix3fv(
        gl.getUniformLocation(program, "ffdLocalFromWorld"),
        true,
        new Float32Array(input.rows),
      );
      const outputs = [gl.createBuffer(), gl.createBuffer()];
      outputs.forEach((buffer, i) => {
        gl.bindBuffer(gl.TRANSFORM_FEEDBACK_BUFFER, buffer);
        gl.bufferData(gl.TRANSFORM_FEEDBACK_BUFFER, 12 * count, gl.STREAM_READ);
        gl.bindBufferBase(gl.TRANSFORM_FEEDBACK_BUFFER, i, buffer);
      });
      gl.enable(gl.RASTERIZER_DISCARD);
      gl.beginTransformFeedback(gl.POINTS);
      gl.drawArrays(gl.POINTS, 0, count);
      gl.endTransformFeedback();
      gl.disable(gl.RASTERIZER_DISCARD);
      const read = (buffer: WebGLBuffer) => {
        const data = new Float32Array(3 * count);
        gl.bindBuffer(gl.TRANSFORM_FEEDBACK_BUFFER, buffer);
        gl.getBufferSubData(gl.TRANSFORM_FEEDBACK_BUFFER, 0, data);
        return [...data];
      };
      const error = gl.getError();
      if (error !== gl.NO_ERROR) throw new Error(`WebGL error ${error}`);
      return { positions: read(outputs[0]!), normals: read(outputs[1]!) };
    },
    {
      glsl: ffdGlsl({ l: c.l, m: c.m, n: c.n, basis: c.basis }),
      points: [...prepared.points],
      normals: [...prepared.normals],
      local: prepared.local,
      influence: prepared.influence,
      displacements,
      width: (c.m + 1) * (c.n + 1),
      height: c.l + 1,
      rows: [...sRow, ...tRow, ...uRow],
    },
  );
}

/**
 * cof(J) n for the deformation of core at point v, J by central differences of core's deform
 * (double precision, step h): the reference for the shader's analytic normal.
 */
function referenceNormal(
  ffd: FreeFormDeformation,
  point: ArrayLike<number>,
  normal: ArrayLike<number>,
): number[] {
  const h = 1e-6;
  const columns: number[][] = [];
  for (let a = 0; a < 3; a++) {
    const plus = Float64Array.from(point);
    const minus = Float64Array.from(point);
    plus[a] = plus[a]! + h;
    minus[a] = minus[a]! - h;
    const both = new Float64Array([...plus, ...minus]);
    const out = ffd.deform(ffd.bind(both), new Float64Array(6));
    columns.push([0, 1, 2].map((b) => (out[b]! - out[3 + b]!) / (2 * h)));
  }
  const cross = (p: number[], q: number[]) => [
    p[1]! * q[2]! - p[2]! * q[1]!,
    p[2]! * q[0]! - p[0]! * q[2]!,
    p[0]! * q[1]! - p[1]! * q[0]!,
  ];
  const c0 = cross(columns[1]!, columns[2]!);
  const c1 = cross(columns[2]!, columns[0]!);
  const c2 = cross(columns[0]!, columns[1]!);
  const result = [0, 1, 2].map((b) => c0[b]! * normal[0]! + c1[b]! * normal[1]! + c2[b]! * normal[2]!);
  const norm = Math.hypot(...result);
  return result.map((x) => x / norm);
}

let browser: Browser;
let page: Page;

beforeAll(async () => {
  ({ browser, page } = await openPage());
}, 60_000);

afterAll(async () => {
  await browser?.close();
});

describe("the FFD vertex shader (gpu/ffdGlsl.ts) against core, read back by transform feedback", () => {
  for (const [index, c] of CASES.entries()) {
    it(`${c.name}: positions within float32 tolerance, normals = cof(J) n`, async () => {
      const count = 400;
      const prepared = prepare(c, count, 1000 + index);
      const gpu = await transformFeedback(page, c, prepared);
      // Positions: the lattice is about 2.7 across; float32 keeps ~7 digits of each input.
      let worst = 0;
      let inside = 0;
      for (let i = 0; i < 3 * count; i++)
        worst = Math.max(worst, Math.abs(gpu.positions[i]! - prepared.expected[i]!));
      // Normals where the deformation is smooth: away (1e-3) from the lattice's faces, and for
      // falloff only inside (the shader leaves out the falloff weight's gradient).
      let worstAngle = 0;
      for (let v = 0; v < count; v++) {
        const local = prepared.local.slice(3 * v, 3 * v + 3);
        const nearFace = local.some((x) => Math.abs(x) < 1e-3 || Math.abs(x - 1) < 1e-3);
        const outside = local.some((x) => x < 0 || x > 1);
        if (nearFace || (outside && c.outside === "falloff")) continue;
        if (!outside) inside++;
        const want = referenceNormal(
          prepared.ffd,
          prepared.points.subarray(3 * v, 3 * v + 3),
          prepared.normals.subarray(3 * v, 3 * v + 3),
        );
        const got = gpu.normals.slice(3 * v, 3 * v + 3);
        const norm = Math.hypot(...got);
        const dot = (got[0]! * want[0]! + got[1]! * want[1]! + got[2]! * want[2]!) / norm;
        worstAngle = Math.max(worstAngle, Math.acos(Math.min(1, dot)));
      }
      console.log(
        `${c.name}: largest position difference ${worst.toExponential(2)} (lattice ~2.7 across), largest normal angle ${worstAngle.toExponential(2)} rad`,
      );
      expect(inside).toBeGreaterThan(count / 4);
      expect(worst).toBeLessThan(1e-5);
      expect(worstAngle).toBeLessThan(1e-3);
    }, 60_000);
  }
});

describe("FfdGpuDeformer: a three.js material deformed on the GPU", () => {
  it("binds the geometry once (attributes of float32 local coordinates and weights) and uploads dP per update", () => {
    const geometry = new BufferGeometry();
    const positions = new Float32Array([0, 0, 0, 1, 1, 1, 0.5, 0.25, 0.75, 3, 0, 0]);
    geometry.setAttribute("position", new BufferAttribute(positions, 3));
    const ffd = new FreeFormDeformation({
      origin: [0, 0, 0],
      s: [1, 0, 0],
      t: [0, 1, 0],
      u: [0, 0, 1],
      l: 2,
      m: 1,
      n: 1,
    });
    const gpu = new FfdGpuDeformer(geometry, ffd);
    expect([...geometry.getAttribute("ffdLocal").array]).toEqual([
      0, 0, 0, 1, 1, 1, 0.5, 0.25, 0.75, 3, 0, 0,
    ]);
    expect([...geometry.getAttribute("ffdInfluence").array]).toEqual([1, 1, 1, 0]);
    expect(gpu.displacementTexture.image.width).toBe(4);
    expect(gpu.displacementTexture.image.height).toBe(3);
    ffd.moveControlPoint(ffd.index(1, 0, 1), 0.5, -0.25, 2);
    gpu.update();
    const data = gpu.displacementTexture.image.data as Float32Array;
    // P_101 is texel (j (n + 1) + k, i) = (1, 1): index 4 + 1.
    expect([...data.subarray(4 * 5, 4 * 5 + 4)]).toEqual([0.5, -0.25, 2, 0]);
    expect(data.reduce((sum, x) => sum + Math.abs(x), 0)).toBe(2.75);
    // The bounding sphere holds the rest box grown by the displacements' box (and 0).
    const sphere = geometry.boundingSphere!;
    for (const corner of [
      [0, -0.25, 0],
      [3.5, 1, 3],
    ])
      expect(
        sphere.center.distanceTo({ x: corner[0]!, y: corner[1]!, z: corner[2]! } as never),
      ).toBeLessThanOrEqual(sphere.radius + 1e-12);
  });

  it("takes the caller's binding of the same positions instead of binding again, and refuses one of another size", () => {
    const positions = new Float32Array([0.1, 0.2, 0.3, 0.9, 0.4, 0.6, 1.5, -0.5, 0.5]);
    const ffd = new FreeFormDeformation(
      { origin: [0, 0, 0], s: [1, 0, 0], t: [0, 1, 0], u: [0, 0, 1], l: 2, m: 2, n: 1 },
      { outside: "falloff" },
    );
    const binding = ffd.bind(positions);
    const geometry = new BufferGeometry();
    geometry.setAttribute("position", new BufferAttribute(positions, 3));
    const gpu = new FfdGpuDeformer(geometry, ffd, { binding });
    expect(gpu.binding).toBe(binding);
    expect([...geometry.getAttribute("ffdLocal").array]).toEqual([...Float32Array.from(binding.local)]);
    expect([...geometry.getAttribute("ffdInfluence").array]).toEqual([
      ...Float32Array.from(binding.influence),
    ]);
    // The same attributes as a deformer that binds by itself.
    const own = new BufferGeometry();
    own.setAttribute("position", new BufferAttribute(positions, 3));
    new FfdGpuDeformer(own, ffd);
    expect([...own.getAttribute("ffdLocal").array]).toEqual([...geometry.getAttribute("ffdLocal").array]);
    expect([...own.getAttribute("ffdInfluence").array]).toEqual([
      ...geometry.getAttribute("ffdInfluence").array,
    ]);
    const other = new BufferGeometry();
    other.setAttribute("position", new BufferAttribute(positions.subarray(0, 6), 3));
    expect(() => new FfdGpuDeformer(other, ffd, { binding })).toThrow(/3 vertices, the geometry 2/);
  });

  it("patches a built-in material's vertex shader after begin_vertex and beginnormal_vertex, and refuses other shaders", () => {
    const source = "void main() {\n#include <beginnormal_vertex>\n#include <begin_vertex>\n}";
    const patched = patchVertexShader(source, "/*glsl*/");
    expect(patched.indexOf("attribute vec3 ffdLocal;")).toBeLessThan(patched.indexOf("void main() {"));
    expect(patched).toContain("#include <begin_vertex>\n  transformed = ffdDeformedPosition;");
    expect(patched).toContain("#include <beginnormal_vertex>\n  if (dot(ffdDeformedNormal");
    expect(() => patchVertexShader("void main() { gl_Position = vec4(0.0); }", "")).toThrow(/begin_vertex/);
    const geometry = new BufferGeometry();
    geometry.setAttribute("position", new BufferAttribute(new Float32Array([0, 0, 0]), 3));
    const ffd = new FreeFormDeformation({
      origin: [0, 0, 0],
      s: [1, 0, 0],
      t: [0, 1, 0],
      u: [0, 0, 1],
      l: 1,
      m: 1,
      n: 1,
    });
    const material = new FfdGpuDeformer(geometry, ffd).patch(new MeshBasicMaterial());
    expect(material.customProgramCacheKey()).toContain("animlab-ffd-bernstein-1-1-1");
  });

  it("refuses degrees the shader does not hold", () => {
    expect(() => ffdGlsl({ l: 17, m: 1, n: 1, basis: "bernstein" })).toThrow(
      /l must be an integer in \[1, 16\], got 17/,
    );
    expect(() => ffdGlsl({ l: 1, m: 0, n: 1, basis: "bspline" })).toThrow(/m must be/);
  });

  it("draws the same picture as the mesh deformed on the CPU (three.js in Chromium)", async () => {
    // The page's module (a plain browser module, so vitest does not rewrite its imports).
    const failed = new Promise<never>((_, reject) =>
      page.on("pageerror", (error) => reject(new Error(`the picture page failed: ${error.message}`))),
    );
    await page.addScriptTag({
      type: "module",
      content: readFileSync(join(here, "ffdGpuPicture.js"), "utf8"),
    });
    const done = page
      .waitForFunction(() => (globalThis as { ffdGpuPicture?: unknown }).ffdGpuPicture, undefined, {
        timeout: 50_000,
      })
      .then((handle) => handle.jsonValue());
    const result = (await Promise.race([done, failed])) as {
      covered: number;
      differ: number;
      differFromRest: number;
      meanShadeDifference: number;
    };
    console.log(
      `GPU vs CPU picture: ${result.covered} covered pixels, ${result.differ} differ in coverage (the undeformed mesh: ${result.differFromRest}), mean normal-shade difference ${result.meanShadeDifference.toFixed(2)} / 255`,
    );
    expect(result.covered).toBeGreaterThan(3000);
    // The twist moves the silhouette (so the comparison means something) …
    expect(result.differFromRest).toBeGreaterThan(300);
    // … and the GPU draws it where the CPU does, to a few edge pixels.
    expect(result.differ).toBeLessThan(result.covered * 0.005);
    // Analytic normals (GPU) against core's area-weighted vertex normals of the deformed mesh (CPU).
    expect(result.meanShadeDifference).toBeLessThan(4);
  }, 60_000);
});
