/** The FFD lab's GPU deformation path: which path deforms the mesh and why. */
export const ffdGpu = {
  title: "GPU deformation",
};
