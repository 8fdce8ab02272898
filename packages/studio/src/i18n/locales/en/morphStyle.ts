/** The Morph lab's pens and brushes: stroke colour and width, fill colour per keyframe. */
export const morphStyle = {
  title: "Pen and brush",
};
