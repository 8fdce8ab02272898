/** The titles of the shipped example scenes (examples/*.json), keyed by file name. */
export const examples = {
  title: "Examples",
};
