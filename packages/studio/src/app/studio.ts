import {
  type PathScene,
  parseSceneOfKind,
  pathSceneDrawing,
  sampleCount,
  segmentCountFor,
  type ViewTransform,
} from "@animlab/core";
import { DEFAULT_EXAMPLE_ID, loadExamples } from "../examples.js";
import { Autosave, type Restored, restoreAutosave } from "../state/autosave.js";
import { InteractionState } from "../state/interaction.js";
import { fittedView, SceneStore } from "../state/sceneStore.js";
import { browserStorage } from "../state/storage.js";
import { el } from "../ui/dom.js";
import { ExplainPanel } from "../ui/explainPanel.js";
import { installFileDrop } from "../ui/fileDrop.js";
import { ParameterPanel } from "../ui/parameterPanel.js";
import { installShortcuts } from "../ui/shortcuts.js";
import { errorMessage, StatusBar } from "../ui/statusBar.js";
import { Toolbar } from "../ui/toolbar.js";
import { PathView2d } from "../view2d/pathView2d.js";
import type { PathView3d } from "../view3d/pathView3d.js";
import { StudioActions } from "./actions.js";

/** Above this many grain points the live SVG gets slow; the studio says so. */
const MANY_SAMPLES = 5000;

/** A two-point scene with core's defaults, should the bundled examples be unusable. */
function minimalScene(): PathScene {
  return parseSceneOfKind(
    {
      version: 1,
      kind: "path",
      path: {
        points: [
          [0, 0],
          [100, 100],
        ],
      },
    },
    "path",
  );
}

/** Builds the studio into `root` and starts it on the autosaved scene or the default example. */
export function startStudio(root: HTMLElement): void {
  const status = new StatusBar();
  window.addEventListener("error", (event) => status.error(`Unexpected error: ${event.message}`));
  window.addEventListener("unhandledrejection", (event) =>
    status.error(`Unexpected error: ${errorMessage(event.reason)}`),
  );

  const { examples, errors } = loadExamples();
  const fallback =
    examples.find((e) => e.id === DEFAULT_EXAMPLE_ID)?.scene ?? examples[0]?.scene ?? minimalScene();
  const storage = browserStorage();
  const restored: Restored = storage ? restoreAutosave(storage) : { kind: "none" };
  let initial: { scene: PathScene; view: ViewTransform };
  if (restored.kind === "restored") {
    initial = { scene: restored.scene, view: restored.view ?? fittedView(restored.scene) };
  } else {
    initial = { scene: fallback, view: fittedView(fallback) };
  }

  const store = new SceneStore(initial);
  const interaction = new InteractionState();
  const actions = new StudioActions(store, interaction, status);
  if (storage) new Autosave(store, storage, (error) => status.error(error.message));

  const toolbar = new Toolbar(actions, examples);
  const parameters = new ParameterPanel(actions);
  const explain = new ExplainPanel();
  const view2d = new PathView2d(actions);
  const viewHost = el("div", { className: "view-host", testId: "view-host" }, [view2d.element]);
  let view3d: PathView3d | null = null;
  let loading3d = false;

  const layout = el("div", { className: "studio" }, [
    toolbar.element,
    el("div", { className: "workspace" }, [
      el("aside", { className: "side-panel left", attrs: { "aria-label": "Parameters" } }, [
        parameters.element,
      ]),
      el("main", { className: "stage" }, [viewHost, status.element]),
      el("aside", { className: "side-panel right", attrs: { "aria-label": "Explain" } }, [explain.element]),
    ]),
  ]);
  root.replaceChildren(layout);
  installShortcuts(actions);
  installFileDrop(document.body, actions);

  // The three.js view is loaded on first use, so 2D sessions never create a WebGL context.
  const ensure3d = (): PathView3d | null => {
    if (view3d || loading3d) return view3d;
    loading3d = true;
    import("../view3d/pathView3d.js")
      .then(({ PathView3d }) => {
        view3d = new PathView3d(actions);
        viewHost.append(view3d.element);
        lastView = null; // frame the camera on first show
        scheduleRender();
      })
      .catch((error: unknown) => status.error(`The 3D view is unavailable: ${errorMessage(error)}`));
    return null;
  };

  let lastView: ViewTransform | null = null;
  let frame = 0;
  const render = () => {
    frame = 0;
    const { scene, view } = store;
    const segments = segmentCountFor(scene.path.points.length, scene.path.closed);
    interaction.clampTo(scene.path.points.length, segments);
    const { selected, hover } = interaction;
    const is3d = scene.path.dimension === 3;
    view2d.element.style.display = is3d ? "none" : "";
    if (view3d) view3d.element.style.display = is3d ? "" : "none";
    layout.dataset.dimension = String(scene.path.dimension);
    if (is3d) {
      const target = ensure3d();
      if (target) {
        target.update(scene, selected, hover?.segment ?? null, view !== lastView);
        lastView = view;
      }
    } else {
      const drawing = pathSceneDrawing(scene, {
        view,
        ...(hover ? { highlightSegment: hover.segment } : {}),
        ...(selected !== null ? { selectedPoint: selected } : {}),
      });
      view2d.render(drawing);
      lastView = view;
    }
    parameters.update(scene, selected);
    explain.update(scene, hover);
    toolbar.update(store.canUndo, store.canRedo);
    document.title = `${scene.title} · animlab studio`;
    const shown = sampleCount(segments, scene.path.grain, scene.path.closed);
    if (scene.display.showSamples && shown > MANY_SAMPLES && status.kind === null) {
      status.warning(`${shown} grain points are drawn; hide “Grain points” if the view gets slow.`);
    }
  };
  const safeRender = () => {
    try {
      render();
    } catch (error) {
      status.error(`Could not draw the scene: ${errorMessage(error)}`);
    }
  };
  const scheduleRender = () => {
    if (frame === 0) frame = requestAnimationFrame(safeRender);
  };
  store.changed.on(scheduleRender);
  interaction.changed.on(scheduleRender);

  safeRender();
  if (restored.kind === "restored") status.info("Restored your last session (autosaved in this browser).");
  if (restored.kind === "invalid") {
    status.warning(
      `The autosaved scene could not be restored (${restored.error.message}); showing the default example.`,
    );
  }
  if (!storage)
    status.warning(
      "Autosave is off: this browser does not allow localStorage here. Use Save to keep your work.",
    );
  for (const error of errors) status.error(`An example failed to load: ${error}`);
}
