/** The Motion lab's timing keys: keys tied to the path, eases, the moving objects. */
import { courseTerms } from "@animlab/core";

const { controlPoint } = courseTerms;

export const motionKeys = {
  title: "Timing keys",
  hintNone: `No timing keys: the speed profile sets the timing. Add a key to tie the object to the ${controlPoint.en} nearest to it at the current time.`,
  hintKeys_one: "{{count}} key: the object is at its place at its time, and waits there before and after it.",
  hintKeys_other:
    "{{count}} keys: the object is at each key's place at its time; each key's ease shapes the way to the next.",
  add: "Add key at {{time}} s",
  addTitle: `A key at the current time, at the ${controlPoint.en} nearest to the object (a key already at this time moves to that point)`,
  addEdit: "Timing key at {{time}} s at point {{point}}",
  key: "Key {{index}}",
  time: "t (s)",
  place: "At",
  point: "Point {{index}}",
  distance: "Distance",
  distanceValue: "s",
  distanceFraction: "s (of L)",
  ease: "Ease to next",
  lastEase: "The last key starts no interval: its ease is used once a key follows it.",
  delete: "Delete",
  deleteTitle: "Delete key {{index}}",
  deleteEdit: "Delete timing key {{index}}",
  timeEdit: "Timing key {{index}}: t = {{value}} s",
  pointEdit: "Timing key {{index}}: at point {{point}}",
  distanceEdit: "Timing key {{index}}: s = {{value}}",
  easeEdit: "Timing key {{index}}: ease {{ease}}",
  lastKey: "A path-keys timing needs at least one key; choose another speed profile to drop them.",
  current: "the object is here now",
  distanceNote:
    "The timing keys set where the object is (the distance from / to is not used); L = {{total}}.",
  eases: {
    linear: "linear",
    smooth: "smooth (sine)",
    ease: "ease",
    "ease-in": "ease-in",
    "ease-out": "ease-out",
    "ease-in-out": "ease-in-out",
  },
  presetEase: "Ease",
  presetEaseEdit: "Speed profile ease: {{ease}}",
  interpolation: "Interpolation",
  interpolationEdit: "Velocity-curve interpolation: {{label}}",
  interpolations: {
    cardinal: "Cardinal spline (τ)",
    monotone: "Monotone (Fritsch–Carlson): never backwards",
  },
  keyMarksLabel: "Timing keys on the timeline",
  keyMark: "Timing key {{index}} at {{time}} s",
  explainProfile_one:
    "{{count}} timing key: sₖ is the arc length of its control point (core's A) or its distance, eₖ its ease. L = {{L}}, T = {{T}} s.",
  explainProfile_other:
    "{{count}} timing keys: sₖ is the arc length of key k's control point (core's A) or its distance, eₖ its ease; before the first key and after the last the object waits. L = {{L}}, T = {{T}} s.",
  axisDistance: "s / L  (distance)",
  speedKeys: {
    key: "Key {{index}} at {{time}} s: v = {{speed}}",
    edit: "Speed at key {{index}}: v = {{value}} {{unit}}/s",
    hint: "Drag a key of the v(t) plot up or down to set the speed there (the times and both ends stay: the other intervals take up the change); double-click v(t) to add a key.",
  },
  objects: {
    custom: "Your own (SVG file)…",
    svgInput: "An SVG file whose largest shape is the object (nose to the right)",
    openSvg: "Open SVG…",
    openSvgTitle:
      "Replace the object's outline with the largest shape of an SVG file (drawn nose to the right)",
    svgEdit: "Object outline from {{name}}",
    svgError: "{{name}}: {{message}}",
    followersHint: "More objects on the same path, each a time offset behind the first.",
    add: "Add an object",
    addTitle: "Another object on the path, following the first one",
    addEdit: "Add an object {{offset}} s behind",
    follower: "Object {{index}}",
    offset: "Behind by (s)",
    offsetEdit: "Object {{index}}: {{value}} s behind",
    deleteTitle: "Remove object {{index}}",
    deleteEdit: "Remove object {{index}}",
  },
};
