/**
 * The studio's views and its storage: the 2D and 3D path views' labels and hints, and the
 * messages of autosave, tab sync and the version history (state/).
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
    transactionAborted: "the transaction was aborted",
  },
  versionLabels: {
    olderCopy: "Not restored at start-up (an older copy)",
    mineWhenTheySaved: "This tab's changes when another tab saved",
    theirsKept: "The other tab's version (you kept yours)",
    yourCopy: "Your copy (you kept both)",
  },
  /** The English texts core's drawings write (motionSceneDrawing's legend), shown translated (render/coreTexts.ts). */
  coreTexts: studioCoreTexts,
};
