/** The FFD lab's GPU deformation path: which path deforms the mesh and why. */
export const ffdGpu = {
  title: "GPU deformation",
  /** The Performance section's line: the path and its reason. */
  path: "deformed on the {{path}}: {{reason}}",
  paths: { cpu: "CPU", gpu: "GPU" },
  bases: { bernstein: "Bernstein", bspline: "B-spline" },
  reasons: {
    belowThreshold: "{{vertices}} vertices, under the GPU threshold of {{threshold}}",
    aboveThreshold: "{{vertices}} vertices, at or over the GPU threshold of {{threshold}}",
    latticeTooLarge:
      "a {{basis}} lattice of {{points}} control points: measured slower in the vertex shader than on the CPU (the GPU takes Bernstein lattices of up to {{max}})",
    noWebgl2: "this browser gives the view no WebGL2, so the vertex shader cannot deform the mesh",
    shaderFailed: "the deforming vertex shader did not compile on this GPU",
    forcedCpu: "forced by a test ({{vertices}} vertices)",
    forcedGpu: "forced by a test ({{vertices}} vertices)",
  },
  /** The GPU path's step figures. */
  gpuStep: "last step: {{upload}} ms to send the lattice to the GPU (the vertex shader deforms the mesh)",
  catchUp: "CPU positions for picking and export: {{ms}} ms once the picture is still",
  catchUpPending: "CPU positions for picking and export: when the picture is still",
};
