/**
 * The studio's views and its storage: the 2D and 3D path views' labels and hints, and the
 * messages of autosave, tab sync and the version history (state/), and the SVG import's
 * refusals (morph/svgShape.ts, svgShapeImport.ts: the Morph lab's shape import and the Motion
 * lab's object outline both read SVG files, so its texts load with the studio, not with a lab).
 */
import { courseTerms } from "@animlab/core";
import { studioCoreTexts } from "./studioCoreTexts.js";

const { controlPoint } = courseTerms;

export const studio = {
  view2d: {
    ariaLabel: `Path view. Click or tap to add a ${controlPoint.en}, Shift+click to insert one into the nearest segment, drag a point to move it, pinch with two fingers to zoom and pan, arrow keys nudge the selected point.`,
    deletePoint: "Delete P{{index}}",
    deletePointTitle: `Delete the selected ${controlPoint.en} P{{index}} (Delete / Backspace)`,
    tooltipSegment: "segment i",
  },
  view3d: {
    ariaLabel: `3D path view: drag to orbit, scroll to zoom, click a ${controlPoint.en} to move it`,
    legend: "Legend",
    hint: "Drag to orbit · right-drag to pan · scroll to zoom · click a point, then drag its arrows",
    contextLost: "The 3D view lost its WebGL context; reload the page to get it back.",
  },
  storage: {
    autosavedScene: "autosaved scene",
    autosaveNotJson: "the autosaved scene is not valid JSON: {{message}}",
    localStorageFailed: "localStorage write failed: {{message}}",
    revisionUnreadable: "The {{lab}}'s stored revision is unreadable; saving again.",
    otherTabNotJson: "Another tab's {{lab}} scene is not JSON: {{message}}",
    otherTabRefused: "Another tab's {{lab}} scene was refused: {{message}}",
    viewFailed: "Saving the view failed: {{message}}",
    indexedDbFailed: "IndexedDB write failed: {{message}}",
    indexedDbTimeout: "IndexedDB did not open within {{ms}} ms",
    versionFailed: "Keeping a version failed: {{message}}",
    closedTabKept:
      "Another tab closed before its {{lab}} question was answered: its unsaved changes are kept in Versions….",
    transactionAborted: "the transaction was aborted",
  },
  versionLabels: {
    olderCopy: "Not restored at start-up (an older copy)",
    mineWhenTheySaved: "This tab's changes when another tab saved",
    theirsKept: "The other tab's version (you kept yours)",
    yourCopy: "Your copy (you kept both)",
    closedTab: "A closed tab's unsaved changes",
  },
  /**
   * Why an SVG file's shape is not imported: one line after the file's name. Texts in <…> are
   * SVG's own element and attribute names; a core detail ({{message}}) stays core's English.
   */
  svgImport: {
    tooLarge: "the file is {{bytes}} bytes, more than the {{limit}} allowed",
    tooManyElements: "more than {{limit}} elements",
    tooDeep: "elements nested deeper than {{limit}} levels",
    script: "it contains a <script> element (active content is not imported)",
    handler: "<{{tag}}> has an event handler ({{handler}}); active content is not imported",
    missing: "missing {{name}}",
    notFinite: '{{name}}="{{value}}" is not a finite number',
    emptyPoints: "empty points",
    pointNotFinite: 'points: "{{value}}" is not a finite number',
    oddPoints: "points: an odd count of numbers ({{count}})",
    emptyPath: "empty path (no d)",
    rectSize: "a rect of width {{width}} and height {{height}}",
    radius: "a {{tag}} of radius {{rx}} × {{ry}}",
    notShape: "<{{tag}}> is not a shape",
    transform: 'transform="{{value}}" cannot be read ({{message}})',
    pathData: "path data: {{message}}",
    coordinate: "a coordinate of the {{command}} segment is not a finite number ({{value}})",
    noSegments: "empty path (no segments to draw)",
    tooManyPoints: "more than {{limit}} points after flattening the curves",
    tooFewPoints: "empty path (fewer than 2 distinct points)",
    noShapes: "no <path>, <polygon>, <polyline>, <rect>, <circle>, <ellipse> or <line> in it",
    inElement: "{{label}}: {{message}}",
    notXml: "not well-formed XML ({{line}})",
    notSvg: "the root element is <{{tag}}>, not <svg>",
    labelWithId: '<{{tag}} id="{{id}}">',
    labelNumbered: "<{{tag}}> #{{number}}",
  },
  /** The English texts core's drawings write (motionSceneDrawing's legend), shown translated (render/coreTexts.ts). */
  coreTexts: studioCoreTexts,
};
