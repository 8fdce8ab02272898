/** The Morph lab's drawing: new shapes, the pen and freehand tools, the keyframe timeline, feature points. */
import { courseTerms } from "@animlab/core";
import { capitalized } from "../../messages.js";

const { keyframe, featurePoint } = courseTerms;
const Keyframe = capitalized(keyframe.en);
const Feature = capitalized(featurePoint.en);

export const morphDraw = {
  title: "Draw",
  viewLabel:
    "Morph view. Drag a point of the edited keyframe to move it; click near its outline to insert a point into that edge, Shift+click to insert one into the nearest edge. With the pen, click to place points and Enter to close; with freehand, draw with the pointer held down; with the feature tool, click a point to mark it.",
  newTitle: "Untitled morph",
  bar: {
    new: "New",
    newTitle: `New scene: a blank canvas; draw ${keyframe.en} 1, then ${keyframe.en} 2`,
    tools: "Drawing tool",
    budget: "Freehand points",
    keyframe: `The edited ${keyframe.en}`,
    keyLabel: `${Keyframe} {{key}} of {{count}}`,
    draftSceneLabel: `New scene: ${keyframe.en} {{key}} of 2`,
    draftKeyLabel: `New ${keyframe.en} at {{time}} s`,
    newKey: `+ ${Keyframe}`,
    newKeyTitle: `New ${keyframe.en} at the timeline's time, drawn on a blank outline with the pen or freehand`,
    duplicate: "Duplicate",
    duplicateTitle: `Duplicate the edited ${keyframe.en}'s outline as a new ${keyframe.en} at the timeline's time`,
    delete: "Delete",
    deleteTitle: `Delete the edited ${keyframe.en} (a morph keeps two at least)`,
    earlierTitle: `Move the edited ${keyframe.en}'s outline one place earlier (the times stay)`,
    laterTitle: `Move the edited ${keyframe.en}'s outline one place later (the times stay)`,
    time: "Time (s)",
  },
  tools: {
    edit: "Edit",
    pen: "Pen",
    freehand: "Freehand",
    features: `${Feature}s`,
  },
  toolTitles: {
    edit: "Edit: drag points, click near the outline to add one",
    pen: "Pen: click to place points, click the first point or press Enter to close, Escape to cancel",
    freehand: "Freehand: draw with the pointer held down; the stroke is simplified to the point budget",
    features: `${Feature}s: click a point to mark or unmark it`,
  },
  hints: {
    edit: `Drag a point of ${keyframe.en} {{key}} to move it; click near its outline to add one.`,
    pen: `Pen: click to place points (at least {{minimum}}), click the first point or press Enter to close; Backspace takes the last point back, Escape cancels. A finished outline replaces ${keyframe.en} {{key}}'s.`,
    freehand: `Freehand: hold the pointer down and draw; on release the stroke is simplified to at most {{budget}} points and replaces ${keyframe.en} {{key}}'s outline.`,
    features: `${Feature}s: click a point of ${keyframe.en} {{key}} to mark it (numbered in outline order) or unmark it. ${Feature} n of each ${keyframe.en} is interpolated with ${featurePoint.en} n of the next.`,
    penDraft:
      "Pen: click to place points (at least {{minimum}}), click the first point or press Enter to close; Backspace takes the last point back, Escape cancels.",
    freehandDraft:
      "Freehand: hold the pointer down and draw; on release the stroke is simplified to at most {{budget}} points.",
    drawingScene: `New scene, ${keyframe.en} {{key}} of 2 — {{how}}`,
    drawingKey: `New ${keyframe.en} at t = {{time}} s — {{how}}`,
  },
  titles: {
    newScene: `New scene: draw ${keyframe.en} {{key}}`,
    noFeatures: `{{method}}: ${keyframe.en}s only, mark ${featurePoint.en}s`,
  },
  marks: {
    label: `${Keyframe} {{key}} at {{time}} s: drag to retime, click to edit it`,
  },
  features: {
    none: `The ${featurePoint.en}s + spline method interpolates only ${featurePoint.en}s, and none are marked. Choose the ${Feature}s tool and click at least {{minimum}} points on every ${keyframe.en}, the same number on each, in matching order.`,
    few: `The ${featurePoint.en}s + spline method needs at least {{minimum}} ${featurePoint.en}s on every ${keyframe.en}: mark more on ${keyframe.en} {{keys}} with the ${Feature}s tool.`,
    mismatch: `The ${featurePoint.en}s + spline method pairs ${featurePoint.en} n of each ${keyframe.en} with ${featurePoint.en} n of the next, so every ${keyframe.en} needs the same number: {{counts}}. Mark or unmark points with the ${Feature}s tool until they agree.`,
    count: `${keyframe.en} {{key}} has {{count}}`,
    separator: ", ",
  },
  edits: {
    newScene: "New scene",
    addKeyframe: `Add ${keyframe.en} at t = {{time}} s`,
    redraw: `Redraw ${keyframe.en} {{key}}`,
    duplicate: `Duplicate ${keyframe.en} {{key}} at t = {{time}} s`,
    delete: `Delete ${keyframe.en} {{key}}`,
    move: `Move ${keyframe.en} {{key}}'s outline to place {{to}}`,
    retime: `Retime ${keyframe.en} {{key}}`,
    mark: `Mark point {{index}} of ${keyframe.en} {{key}} as a ${featurePoint.en}`,
    unmark: `Unmark ${featurePoint.en} {{index}} of ${keyframe.en} {{key}}`,
  },
  notes: {
    "correspondence-auto": `correspondence switched to automatic (the ${keyframe.en}s now have different point counts)`,
    "hints-dropped": "hints removed that named points an outline no longer has",
    importHintsDropped: "hints removed (they named points of the old outline)",
  },
  status: {
    newScene: `New scene: draw ${keyframe.en} 1.`,
    draftResumed_one: `The new scene you were drawing is back ({{count}} outline): draw ${keyframe.en} {{key}}.`,
    draftResumed_other: `The new scene you were drawing is back ({{count}} outlines): draw ${keyframe.en} {{key}}.`,
    drawKey: `Drawing the new scene: draw ${keyframe.en} {{key}}.`,
    newKeyframe: `New ${keyframe.en} at t = {{time}} s: draw its outline.`,
    draftCancelled: "Drawing cancelled; the scene is as it was.",
    penCancelled: "Outline cancelled.",
    tooFewPen: "An outline needs at least {{minimum}} points; {{count}} placed so far.",
    tooShortStroke:
      "That stroke is too short for an outline (at least {{minimum}} distinct points); draw it again.",
    placed: "{{count}} points",
    simplified: "{{count}} points kept of {{samples}} drawn (budget {{budget}})",
    firstDrawn: `${Keyframe} 1 drawn ({{drawn}}); now draw ${keyframe.en} 2.`,
    sceneMade: `New scene made: 2 ${keyframe.en}s at t = 0 and 1 s ({{drawn}} in the last).`,
    done: "{{what}}{{details}}",
    keepTwo: `A morph needs at least two ${keyframe.en}s: this one cannot be deleted.`,
    timeRange: `${Keyframe} {{key}} cannot be at {{time}} s: ${keyframe.en} times must increase (between its neighbours).`,
    marked: `{{what}}: ${keyframe.en} {{key}} has {{count}} ${featurePoint.en}s.`,
  },
};
