/** The Motion lab's timing keys: keys tied to the path, eases, the moving objects. */
export const motionKeys = {
  title: "Timing keys",
};
