import {
  PathDrawingBuilder,
  type PathScene,
  parseSceneOfKind,
  pathSceneDrawing,
  sampleCount,
  segmentCountFor,
} from "@animlab/core";
import { PathActions } from "../app/pathActions.js";
import { t } from "../i18n/index.js";
import { curveOfPath } from "../state/curveOfScene.js";
import { Emitter } from "../state/emitter.js";
import { InteractionState } from "../state/interaction.js";
import { onlyPathPointsMoved } from "../state/movedPathPoints.js";
import { withDisplay } from "../state/sceneEdits.js";
import type { SceneModel } from "../state/sceneModel.js";
import { el } from "../ui/dom.js";
import { ExplainPanel } from "../ui/explainPanel.js";
import { formatCount } from "../ui/format.js";
import { ParameterPanel } from "../ui/parameterPanel.js";
import { errorMessage } from "../ui/statusBar.js";
import { DeferredWhileDragging } from "../view2d/dragActivity.js";
import { GridPreference } from "../view2d/gridPreference.js";
import { PathView2d } from "../view2d/pathView2d.js";
import { SelectedPointButton } from "../view2d/selectedPointButton.js";
import type { PathView3d } from "../view3d/pathView3d.js";
import { sceneLab } from "./lab.js";
import type { LabContext, LabStartup } from "./labContext.js";
import { createLabStore } from "./labStore.js";
import { LazyView } from "./lazyView.js";
import { PATH_SCENE_MODEL } from "./pathSceneModel.js";

/** Above this many grain points the live SVG gets slow; the studio says so. */
const MANY_SAMPLES = 5000;

/** A two-point scene with core's defaults, should the bundled examples be unusable. */
function minimalPathScene(): PathScene {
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

/**
 * The Path lab: Cardinal, Catmull-Rom and Kochanek-Bartels paths in 2D (live SVG of core's
 * drawing) and 3D (three.js), the parameter panel, and the Explain panel with M(τ).
 */
export function createPathLab(context: LabContext): LabStartup {
  const { status } = context;
  // A candidate that only moves control points of the last accepted scene (a drag) skips core's
  // schema: it cannot fail it (state/movedPathPoints.ts); anything else is parsed by core.
  let accepted: PathScene | null = null;
  const model: SceneModel<PathScene> = {
    ...PATH_SCENE_MODEL,
    parse(candidate, source) {
      const scene =
        accepted && onlyPathPointsMoved(accepted, candidate)
          ? candidate
          : PATH_SCENE_MODEL.parse(candidate, source);
      accepted = scene;
      return scene;
    },
  };
  const { store, restored } = createLabStore(model, context, minimalPathScene);
  const interaction = new InteractionState();
  // Compared tensions are drawn with the scene's own curve bold on top, on screen and exported.
  const actions = new PathActions(store, interaction, status, (scene, view) =>
    pathSceneDrawing(scene, { currentOnTop: true, ...(view ? { view } : {}) }),
  );
  const changed = new Emitter<void>();
  store.changed.on(() => changed.emit());
  interaction.changed.on(() => changed.emit());

  // The 2D view's grid, axes and snapping: a view preference (localStorage), not in the scene.
  const grid = new GridPreference();
  grid.changed.on(() => changed.emit());
  const parameters = new ParameterPanel(actions, "path", grid);
  const explain = new ExplainPanel(t("path:explain.heading"), (show) =>
    actions.edit(show ? t("path:showTangents") : t("path:hideTangents"), (scene) =>
      withDisplay(scene, { showTangents: show }),
    ),
  );
  const view2d = new PathView2d(actions, { grid });
  const deletePoint = new SelectedPointButton(() => actions.deleteSelected());
  const viewHost = el("div", { className: "view-host", testId: "view-host" }, [
    view2d.element,
    deletePoint.element,
  ]);
  deletePoint.attachTo(view2d.element);
  let refit3d = true;
  const view3d = new LazyView<PathView3d<PathScene>>(
    async () => new (await import("../view3d/pathView3d.js")).PathView3d(actions),
    (view) => {
      viewHost.append(view.element);
      refit3d = true; // frame the camera on first show
      changed.emit();
    },
    (error) => status.error(t("path:view3dUnavailable", { message: errorMessage(error) })),
  );

  // The panels follow a point drag when it ends, not on each move (view2d/dragActivity.ts).
  const panels = new DeferredWhileDragging();
  let lastView = store.view;
  // While points move, only the changed segments' part of the picture is built again (core).
  const drawings = new PathDrawingBuilder();
  const render = () => {
    const { scene, view } = store;
    const segments = segmentCountFor(scene.path.points.length, scene.path.closed);
    interaction.clampTo(scene.path.points.length, segments);
    const { selected, hover } = interaction;
    const is3d = scene.path.dimension === 3;
    view2d.element.style.display = is3d ? "none" : "";
    const shown3d = view3d.loaded;
    if (shown3d) shown3d.element.style.display = is3d ? "" : "none";
    if (is3d) {
      const target = view3d.get();
      if (target) {
        target.update(scene, selected, hover?.segment ?? null, refit3d || view !== lastView);
        refit3d = false;
        lastView = view;
      }
    } else {
      const drawing = drawings.draw(
        scene,
        {
          view,
          currentOnTop: true,
          ...(hover ? { highlightSegment: hover.segment } : {}),
          ...(selected !== null ? { selectedPoint: selected } : {}),
        },
        // The curve the view's hover search built for this path (state/curveOfScene.ts).
        curveOfPath(scene.path),
      );
      view2d.render(drawing);
      lastView = view;
    }
    deletePoint.update(selected, !is3d);
    panels.run(() => {
      parameters.update(scene, selected);
      explain.update(scene, hover);
    });
    const shown = sampleCount(segments, scene.path.grain, scene.path.closed);
    if (scene.display.showSamples && shown > MANY_SAMPLES && status.kind === null) {
      status.warning(t("path:manySamples", { shown: formatCount(shown) }));
    }
  };

  const lab = sceneLab(
    {
      kind: "path",
      title: t("labs.path.title"),
      summary: t("labs.path.summary"),
      hint: t("path:hint"),
      panels: { parameters: parameters.element, stage: viewHost, explain: explain.element },
      commands: actions,
      store,
      changed,
      render,
      load: (scene, from) => actions.load(scene, from),
    },
    status,
  );
  return { lab, ...restored };
}
