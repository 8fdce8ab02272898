/** The FFD lab: its panels, lattice, keyframes, deformers, mesh files and messages. */
export const ffd = {
  title: "FFD lab",
};
