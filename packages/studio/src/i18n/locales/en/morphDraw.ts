/** The Morph lab's drawing: new shapes, the pen and freehand tools, the keyframe timeline, feature points. */
export const morphDraw = {
  title: "Draw",
};
