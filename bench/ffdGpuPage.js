// The page half of bench/ffd-gpu.bench.mjs, a module in headless Chromium: one mesh deformed per
// frame by core on the CPU (FreeFormDeformation.deform, the page's JavaScript/WebAssembly) and by
// the vertex shader of @animlab/three (gpu/ffdGlsl.ts) through transform feedback (vertex work
// only, rasterizer discarded; a 12-byte read-back waits for it), the lattice moved every frame. The
// figures are left in globalThis.ffdGpuBench.

import { ffdGlsl } from "/animlab-three/gpu/ffdGlsl.js";
import * as core from "/core/index.js";

const params = globalThis.ffdGpuBenchParams;
const mesh = core.cylinderMesh(0.5, 2, params.segments, params.rings);
const count = mesh.positions.length / 3;
const results = [];

function compile(gl, type, source) {
  const shader = gl.createShader(type);
  gl.shaderSource(shader, source);
  gl.compileShader(shader);
  if (!gl.getShaderParameter(shader, gl.COMPILE_STATUS)) throw new Error(gl.getShaderInfoLog(shader));
  return shader;
}

for (const [l, m, n, basis] of params.lattices) {
  const lattice = core.fitLattice(mesh.positions, [l, m, n], 0.05);
  const ffd = new core.FreeFormDeformation(lattice, { basis });
  const binding = ffd.bind(mesh.positions);
  const out = new Float32Array(3 * count);
  const wiggle = (frame) => {
    for (let c = 0; c < ffd.controlPointCount; c++)
      ffd.moveControlPoint(c, 0.001 * Math.sin(frame + c), 0.001 * Math.cos(frame + c), 0);
  };
  // CPU: core's kernel (WebAssembly SIMD where it has one for this lattice).
  const cpuTimes = [];
  for (let frame = 0; frame < params.frames; frame++) {
    wiggle(frame);
    const start = performance.now();
    ffd.deform(binding, out);
    cpuTimes.push(performance.now() - start);
  }
  // GPU: the same formula in the vertex shader, read by nobody (what drawing would cost the GPU).
  const canvas = document.createElement("canvas");
  const gl = canvas.getContext("webgl2");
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
${ffdGlsl({ l, m, n, basis })}
void main() {
  ffdDeform(position, ffdLocal, ffdInfluence, normal, outPosition, outNormal);
  gl_Position = vec4(0.0, 0.0, 0.0, 1.0);
}`;
  const program = gl.createProgram();
  gl.attachShader(program, compile(gl, gl.VERTEX_SHADER, vertex));
  gl.attachShader(
    program,
    compile(
      gl,
      gl.FRAGMENT_SHADER,
      "#version 300 es\nprecision highp float;\nout vec4 c;\nvoid main() { c = vec4(1.0); }",
    ),
  );
  gl.transformFeedbackVaryings(program, ["outPosition", "outNormal"], gl.SEPARATE_ATTRIBS);
  gl.linkProgram(program);
  gl.useProgram(program);
  const attribute = (name, values, size) => {
    const location = gl.getAttribLocation(program, name);
    gl.bindBuffer(gl.ARRAY_BUFFER, gl.createBuffer());
    gl.bufferData(gl.ARRAY_BUFFER, values, gl.STATIC_DRAW);
    gl.enableVertexAttribArray(location);
    gl.vertexAttribPointer(location, size, gl.FLOAT, false, 0, 0);
  };
  attribute("position", Float32Array.from(mesh.positions), 3);
  attribute("normal", new Float32Array(3 * count).fill(0.577), 3);
  attribute("ffdLocal", Float32Array.from(binding.local), 3);
  attribute("ffdInfluence", Float32Array.from(binding.influence), 1);
  gl.bindTexture(gl.TEXTURE_2D, gl.createTexture());
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
  const rows = ffd.frame;
  gl.uniformMatrix3fv(
    gl.getUniformLocation(program, "ffdLocalFromWorld"),
    true,
    new Float32Array([...rows.sRow, ...rows.tRow, ...rows.uRow]),
  );
  const outputs = [];
  for (let i = 0; i < 2; i++) {
    const buffer = gl.createBuffer();
    outputs.push(buffer);
    gl.bindBuffer(gl.TRANSFORM_FEEDBACK_BUFFER, buffer);
    gl.bufferData(gl.TRANSFORM_FEEDBACK_BUFFER, 12 * count, gl.DYNAMIC_COPY);
    gl.bindBufferBase(gl.TRANSFORM_FEEDBACK_BUFFER, i, buffer);
  }
  const displacement = new Float32Array(4 * ffd.controlPointCount);
  const gpuTimes = [];
  const lastVertex = new Float32Array(3);
  gl.enable(gl.RASTERIZER_DISCARD);
  for (let frame = 0; frame < params.frames + 1; frame++) {
    wiggle(frame);
    const start = performance.now();
    for (let c = 0; c < ffd.controlPointCount; c++)
      for (let a = 0; a < 3; a++)
        displacement[4 * c + a] = ffd.controlPoints[3 * c + a] - ffd.restControlPoints[3 * c + a];
    gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA32F, (m + 1) * (n + 1), l + 1, 0, gl.RGBA, gl.FLOAT, displacement);
    gl.beginTransformFeedback(gl.POINTS);
    gl.drawArrays(gl.POINTS, 0, count);
    gl.endTransformFeedback();
    // gl.finish() does not wait in Chromium (the GPU runs in another process): reading back the
    // last vertex's position does, and costs 12 bytes.
    gl.bindBuffer(gl.TRANSFORM_FEEDBACK_BUFFER, outputs[0]);
    gl.getBufferSubData(gl.TRANSFORM_FEEDBACK_BUFFER, 12 * (count - 1), lastVertex);
    // The first frame compiles and warms up the shader: not counted.
    if (frame > 0) gpuTimes.push(performance.now() - start);
  }
  const median = (times) => [...times].sort((a, b) => a - b)[Math.floor(times.length / 2)];
  results.push({
    lattice: `${l + 1}×${m + 1}×${n + 1} ${basis}`,
    kernel: ffd.kernel,
    cpuMs: median(cpuTimes),
    gpuMs: median(gpuTimes),
  });
}
globalThis.ffdGpuBench = { count, renderer: params.renderer, results };
