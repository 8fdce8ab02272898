import {
  type MotionScene,
  motionSceneDrawing,
  parseSceneOfKind,
  segmentCountFor,
  type ViewTransform,
} from "@animlab/core";
import { PathActions } from "../app/pathActions.js";
import { MotionExplainPanel } from "../motion/motionExplainPanel.js";
import { motionSceneModel } from "../motion/motionSceneModel.js";
import { MotionSettingsPanel } from "../motion/motionSettingsPanel.js";
import { pathSceneOf } from "../motion/pathSceneOf.js";
import { PlotReadout } from "../motion/plotReadout.js";
import { PlotsDock } from "../motion/plotsDock.js";
import { SceneMotionCache } from "../motion/sceneMotionCache.js";
import { SpeedPanel } from "../motion/speedPanel.js";
import { Timeline } from "../motion/timeline.js";
import { TimingKeysPanel } from "../motion/timingKeysPanel.js";
import { Emitter } from "../state/emitter.js";
import { InteractionState } from "../state/interaction.js";
import { clockPlayback, PlaybackClock } from "../state/playbackClock.js";
import { withDisplay } from "../state/sceneEdits.js";
import { readSavedTime, writeSavedTime } from "../state/timeMemory.js";
import { el } from "../ui/dom.js";
import { ExplainPanel } from "../ui/explainPanel.js";
import { panelSection } from "../ui/panelSection.js";
import { ParameterPanel } from "../ui/parameterPanel.js";
import { errorMessage } from "../ui/statusBar.js";
import { PathView2d } from "../view2d/pathView2d.js";
import type { MotionView3d } from "../view3d/motionView3d.js";
import { sceneLab } from "./lab.js";
import type { LabContext, LabStartup } from "./labContext.js";
import { createLabStore } from "./labStore.js";
import "../motion/motion.css";
import { t } from "../i18n/index.js";
import { LazyView } from "./lazyView.js";

/** A straight two-point motion with core's defaults, should the bundled examples be unusable. */
function minimalMotionScene(): MotionScene {
  return parseSceneOfKind(
    {
      version: 1,
      kind: "motion",
      path: {
        points: [
          [0, 0],
          [100, 100],
        ],
      },
    },
    "motion",
  );
}

/**
 * The Motion lab: an object moving along a path at a speed the user designs. The path is
 * edited with the Path lab's components; the lab adds the speed-curve editor with live s(t),
 * v(t), a(t) plots, a timeline (play, pause, scrub, loop), the markers of arc-length against
 * uniform-u sampling, and the numbers of the motion at the current time. Everything drawn
 * comes from core: motionSceneDrawing in 2D, the sampled motion frames in 3D.
 */
export function createMotionLab(context: LabContext): LabStartup {
  const { status, storage } = context;
  const cache = new SceneMotionCache();
  const { store, restored } = createLabStore(motionSceneModel(cache), context, minimalMotionScene);
  const interaction = new InteractionState();
  const clock = new PlaybackClock();
  clock.setDuration(store.scene.motion.duration);
  // A reload shows the instant that was shown (the time is saved whenever playback is paused).
  if (storage) {
    const saved = restored.restored === "restored" ? readSavedTime(storage, "motion") : null;
    if (saved !== null) clock.seek(saved);
    const save = () => writeSavedTime(storage, "motion", clock.time);
    clock.changed.on(() => {
      if (!clock.playing) save();
    });
    window.addEventListener("pagehide", save);
  }
  // Export SVG / PNG show the object where it is now.
  const actions = new PathActions(store, interaction, status, (scene, view) =>
    motionSceneDrawing(scene, { ...(view ? { view } : {}), time: clock.time, built: cache.get(scene) }),
  );
  const changed = new Emitter<void>();
  store.changed.on(() => changed.emit());
  interaction.changed.on(() => changed.emit());
  clock.changed.on(() => changed.emit());

  const settings = new MotionSettingsPanel(actions);
  const pathParameters = new ParameterPanel(actions);
  // The hover tooltip also shows s, the arc length to the point (core's parameterization).
  const view2d = new PathView2d(actions, {
    arcLengthAt: (segment, u) => cache.get(store.scene).arc.arcLengthAt(segment, u),
  });
  const viewHost = el("div", { className: "view-host", testId: "view-host" }, [view2d.element]);
  const timeline = new Timeline(clock, () => store.scene.motion.fps);
  const readout = new PlotReadout();
  const speed = new SpeedPanel(actions, {
    seek: (time) => {
      clock.pause();
      clock.seek(time);
    },
    readout,
  });
  const numbers = new MotionExplainPanel(actions, readout);
  const timingKeys = new TimingKeysPanel(actions, () => clock.time);
  const pathExplain = new ExplainPanel(t("motion:pathExplainTitle"), (show) =>
    actions.edit(show ? t("path:showTangents") : t("path:hideTangents"), (scene) =>
      withDisplay(scene, { showTangents: show }),
    ),
  );

  /** What was drawn last, so a playback frame only moves the object and the cursors. */
  let shown: {
    scene: MotionScene;
    selected: number | null;
    hover: number | null;
    view: ViewTransform;
  } | null = null;
  let refit3d = true;
  const view3d = new LazyView<MotionView3d>(
    async () => new (await import("../view3d/motionView3d.js")).MotionView3d(actions),
    (view) => {
      viewHost.append(view.element);
      refit3d = true;
      shown = null; // rebuild everything on first show
      changed.emit();
    },
    (error) =>
      status.error(t("path:view3dUnavailable", { message: errorMessage(error) }), t("motion:view3dFix")),
  );

  const render = () => {
    const { scene, view } = store;
    const built = cache.get(scene);
    clock.setDuration(scene.motion.duration);
    const segments = segmentCountFor(scene.path.points.length, scene.path.closed);
    interaction.clampTo(scene.path.points.length, segments);
    const { selected, hover } = interaction;
    const hoverSegment = hover?.segment ?? null;
    const sceneChanged = shown?.scene !== scene;
    const editChanged =
      sceneChanged || shown?.selected !== selected || shown?.hover !== hoverSegment || shown?.view !== view;
    const sample = built.motion.sampleAt(clock.time);

    const is3d = scene.path.dimension === 3;
    view2d.element.style.display = is3d ? "none" : "";
    const loaded3d = view3d.loaded;
    if (loaded3d) loaded3d.element.style.display = is3d ? "" : "none";
    if (is3d) {
      const target = view3d.get();
      if (target) {
        if (editChanged) target.update(scene, built, selected, hoverSegment, refit3d || shown?.view !== view);
        refit3d = false;
        target.place(built, clock.time);
      }
    } else {
      view2d.render(
        motionSceneDrawing(scene, {
          view,
          time: clock.time,
          built,
          ...(hover ? { highlightSegment: hover.segment } : {}),
          ...(selected !== null ? { selectedPoint: selected } : {}),
        }),
      );
    }
    if (selected !== null && selected !== shown?.selected) pathGroup.open = true;
    if (editChanged) {
      pathParameters.update(scene, selected);
      settings.update(scene, built);
      pathExplain.update(pathSceneOf(scene), hover);
    }
    if (sceneChanged) {
      speed.update(scene, built);
      timingKeys.update(scene, built);
      timeline.setKeyTimes(
        scene.motion.profile.type === "path-keys" ? scene.motion.profile.keys.map((key) => key.time) : [],
      );
    }
    timingKeys.setTime(clock.time);
    speed.setTime(clock.time, built.motion.duration);
    timeline.update();
    numbers.update(scene, built, sample);
    shown = { scene, selected, hover: hoverSegment, view };
  };

  const stage = el("div", { className: "motion-stage", testId: "motion-stage" }, [
    viewHost,
    timeline.element,
  ]);
  const plotsArea = el("div", { className: "motion-plots", testId: "motion-plots" }, [
    ...speed.plotElements,
    numbers.arcLengthPlot,
  ]);
  const dock = new PlotsDock(stage, t("motion:dockTitle"), [speed.element, plotsArea], readout.element);
  stage.append(dock.bar, dock.element);

  // The left column: the path's controls (the Path lab's panel) and the motion's own, each in a
  // group of its own. The path group comes first, closed until the student opens it or selects
  // a control point (its coordinates and Delete are there).
  const pathGroup = panelSection(
    {
      id: "motion.group.path",
      title: t("motion:pathGroup"),
      closed: true,
      testId: "motion-path-group",
      className: "panel-group",
    },
    [pathParameters.element],
  );
  const parameters = el("div", { className: "parameter-panel lab-parameters motion-parameters" }, [
    el("h2", { text: t("path:parameters.heading") }),
    pathGroup,
    panelSection(
      {
        id: "motion.group.motion",
        title: t("motion:motionGroup"),
        testId: "motion-settings-group",
        className: "panel-group",
      },
      [settings.element],
    ),
    panelSection(
      {
        id: "motion.group.timingKeys",
        title: t("motionKeys:title"),
        testId: "motion-timing-keys-group",
        className: "panel-group",
      },
      [timingKeys.element],
    ),
  ]);

  const lab = sceneLab(
    {
      kind: "motion",
      title: t("labs.motion.title"),
      summary: t("labs.motion.summary"),
      hint: t("motion:hint"),
      playback: clockPlayback(clock, () => store.scene.motion.fps),
      panels: {
        parameters,
        stage,
        explain: el("div", { className: "lab-explain" }, [numbers.element, pathExplain.element]),
      },
      commands: actions,
      store,
      changed,
      render,
      load(scene, from) {
        if (!actions.load(scene, from)) return false;
        clock.pause();
        clock.seek(0);
        return true;
      },
      hidden: () => clock.pause(),
    },
    status,
  );
  return { lab, ...restored };
}
