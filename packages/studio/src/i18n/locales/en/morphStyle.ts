/** The Morph lab's pens and brushes: stroke colour and width, fill colour per keyframe. */
import { courseTerms } from "@animlab/core";
import { capitalized } from "../../messages.js";

const { keyframe, inbetween, pen, brush } = courseTerms;

export const morphStyle = {
  title: `${capitalized(pen.en)} and ${brush.en}`,
  forKeyframe: `For ${keyframe.en} {{number}} (t = {{time}})`,
  stroke: `${capitalized(pen.en)} colour`,
  strokeTitle: `The colour of this ${keyframe.en}'s outline`,
  strokeDefault: "Role colour",
  strokeDefaultTitle: `Use the ${keyframe.en}'s role colour again (start pink, middle violet, end blue)`,
  width: `${capitalized(pen.en)} width (px)`,
  fill: `Fill with the ${brush.en}`,
  fillColour: `${capitalized(brush.en)} colour`,
  fillColourTitle: `The colour inside this ${keyframe.en}'s closed outline`,
  openNoFill: "Open outlines are not filled.",
  hint: `${capitalized(inbetween.en)}s blend the colours in OKLab (a perceptual colour space) and the width linearly, in the morph's timing. A ${keyframe.en} without fill fades the other's colour in.`,
  edits: {
    stroke: `${capitalized(pen.en)} colour of ${keyframe.en} {{number}}`,
    strokeDefault: `${capitalized(pen.en)} colour of ${keyframe.en} {{number}}: role colour`,
    width: `${capitalized(pen.en)} width of ${keyframe.en} {{number}}`,
    fillOn: `Fill ${keyframe.en} {{number}}`,
    fillOff: `No fill for ${keyframe.en} {{number}}`,
    fillColour: `${capitalized(brush.en)} colour of ${keyframe.en} {{number}}`,
  },
};
