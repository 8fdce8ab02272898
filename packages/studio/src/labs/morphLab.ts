import {
  type Morph,
  type MorphMethodName,
  type MorphScene,
  morphSceneDrawing,
  parseSceneOfKind,
} from "@animlab/core";
import "../morph/morph.css";
import { t } from "../i18n/index.js";
import { readSavedDraft, writeSavedDraft } from "../morph/draftMemory.js";
import { DrawActions } from "../morph/drawActions.js";
import { DrawToolbar } from "../morph/drawToolbar.js";
import { featureSplineProblem } from "../morph/featureMarks.js";
import { featureMarksModel, shownMorphScene } from "../morph/featureMarksModel.js";
import { featureProblemText } from "../morph/featureMarksNotice.js";
import { MorphActions } from "../morph/morphActions.js";
import { type ExplainedMorphs, MorphExplainPanel } from "../morph/morphExplainPanel.js";
import { morphSceneModel, SceneMorphCache } from "../morph/morphSceneModel.js";
import { type CompareMethod, MORPH_METHODS, MorphSettingsPanel } from "../morph/morphSettingsPanel.js";
import { MorphTimelineMarks } from "../morph/morphTimelineMarks.js";
import { MorphCompareView, MorphView } from "../morph/morphView.js";
import { isSvgFile } from "../morph/svgShapeImport.js";
import { Timeline } from "../motion/timeline.js";
import { Emitter } from "../state/emitter.js";
import { InteractionState } from "../state/interaction.js";
import { clockPlayback, PlaybackClock } from "../state/playbackClock.js";
import { el } from "../ui/dom.js";
import { CheckboxField } from "../ui/fields.js";
import { installLabFileDrop } from "../ui/fileDrop.js";
import { formatFixed } from "../ui/format.js";
import { errorMessage } from "../ui/statusBar.js";
import { DeferredWhileDragging } from "../view2d/dragActivity.js";
import { sceneLab } from "./lab.js";
import type { LabContext, LabStartup } from "./labContext.js";
import { createLabStore } from "./labStore.js";

/**
 * Outlines of more points than this redraw the Explain panel's vertex-path figure when a drag
 * ends instead of on every pointer move (its 2 × 25 in-betweens would take most of a frame).
 */
const LIVE_FIGURE_POINTS = 200;

/** A triangle turning into another, should the bundled examples be unusable. */
function minimalMorphScene(): MorphScene {
  return parseSceneOfKind(
    {
      version: 1,
      kind: "morph",
      keyframes: [
        {
          time: 0,
          shape: {
            points: [
              [0, 0],
              [100, 0],
              [50, 80],
            ],
          },
        },
        {
          time: 1,
          shape: {
            points: [
              [200, 0],
              [300, 0],
              [250, -80],
            ],
          },
        },
      ],
    },
    "morph",
  );
}

/**
 * The Morph lab: 2D shape interpolation between keyframe outlines (the course's onion skin:
 * start pink, in-betweens grey, end blue). The keyframes are edited in the view; the method,
 * M and the options in the parameters; a timeline plays the morph (the view then shows the
 * single in-between at that time); the Explain panel gives the in-between's quality figures;
 * a second pane draws the same morph with another method. Everything drawn comes from core's
 * morphSceneDrawing, every number from core's Morph.
 */
export function createMorphLab(context: LabContext): LabStartup {
  const { status } = context;
  const cache = new SceneMorphCache();
  // A feature-spline scene whose feature points are still being marked is accepted and shown as
  // its keyframes with a message (featureMarksModel.ts), never morphed by another method silently.
  const model = featureMarksModel(morphSceneModel(cache));
  const { store, restored } = createLabStore(model, context, minimalMorphScene);
  const interaction = new InteractionState();
  const clock = new PlaybackClock();
  const range = (scene: MorphScene) => {
    const t0 = scene.keyframes[0]!.time;
    return { t0, t1: scene.keyframes[scene.keyframes.length - 1]!.time };
  };
  const syncDuration = () => {
    const { t0, t1 } = range(store.scene);
    clock.setDuration(t1 - t0);
  };
  syncDuration();
  // The exported picture is the one on screen: a feature-spline scene still being marked exports its keyframes.
  const actions = new MorphActions(store, interaction, status, () => {
    const shown = shownMorphScene(store.scene);
    return morphSceneDrawing(shown, { view: store.view, built: cache.get(shown) });
  });
  const draw = new DrawActions(actions, () => range(store.scene).t0 + clock.time);
  // A New scene with fewer than two outlines drawn is not a scene yet: its outlines are kept
  // beside the autosave and drawn on again after a reload (morph/draftMemory.ts).
  const { storage } = context;
  if (storage) {
    const saved = readSavedDraft(storage);
    if (saved) draw.resumeSceneDraft(saved);
    let kept = JSON.stringify(saved);
    draw.changed.on(() => {
      const draft = draw.draft;
      const shapes = draft?.kind === "scene" ? draft.shapes : null;
      const now = JSON.stringify(shapes);
      if (now !== kept && writeSavedDraft(storage, shapes)) kept = now;
    });
  }
  const changed = new Emitter<void>();
  draw.changed.on(() => changed.emit());
  store.changed.on(() => changed.emit());
  interaction.changed.on(() => changed.emit());
  actions.keyChanged.on(() => changed.emit());

  /**
   * The view shows the single in-between at the clock's time (else the onion skin). Playing or
   * scrubbing turns it on and says so in the status line, unless the user turned it off since
   * the scene was loaded: then the onion skin stays while the timeline moves.
   */
  let atTime = false;
  let atTimeTurnedOff = false;
  const atTimeBox = new CheckboxField({
    testId: "morph-at-time",
    label: t("morph:atTime"),
    onChange: (checked) => {
      atTime = checked;
      if (!checked) atTimeTurnedOff = true;
      changed.emit();
    },
  });
  const atTimeNote = el("span", { className: "hint morph-at-time-note", testId: "morph-at-time-note" });
  clock.changed.on(() => {
    if (!atTime && !atTimeTurnedOff && (clock.playing || clock.time > 0)) {
      atTime = true;
      status.info(clock.playing ? t("morph:playingAtTime") : t("morph:scrubbingAtTime"));
    }
    changed.emit();
  });

  let compare: CompareMethod = "none";
  const settings = new MorphSettingsPanel(actions, (method) => {
    compare = method;
    changed.emit();
  });
  const view = new MorphView(actions, draw, () => changed.emit());
  const toolbar = new DrawToolbar(draw);
  const marks = new MorphTimelineMarks({
    retimeKeyframe: (key, time) => draw.retimeKeyframe(key, time),
    endRetime: () => draw.endRetime(),
    nudgeKeyframe: (key, by) => {
      draw.retimeKeyframe(key, store.scene.keyframes[key]!.time + by / store.scene.morph.fps);
      draw.endRetime();
    },
    pickKeyframe: (key) => {
      actions.setActiveKey(key);
      clock.seek(store.scene.keyframes[key]!.time - range(store.scene).t0);
    },
  });
  /** Why the feature-spline method cannot morph the keyframes yet, and what to do (hidden otherwise). */
  const featureNotice = el("p", {
    className: "morph-feature-notice",
    testId: "morph-feature-notice",
    attrs: { role: "status" },
  });
  const explainNotice = el("p", {
    className: "morph-feature-notice",
    testId: "morph-explain-feature-notice",
  });
  const compareView = new MorphCompareView();
  const compareTitle = el("div", { className: "morph-pane-title", testId: "morph-compare-title" });
  const mainTitle = el("div", { className: "morph-pane-title", testId: "morph-main-title" });
  const mainPane = el("div", { className: "morph-pane", testId: "morph-main-pane" }, [
    mainTitle,
    view.element,
  ]);
  const comparePane = el("div", { className: "morph-pane", testId: "morph-compare-pane" }, [
    compareTitle,
    compareView.element,
  ]);
  const paneList = el("div", { className: "morph-pane-list" }, [mainPane, comparePane]);
  const panes = el("div", { className: "view-host morph-panes", testId: "view-host" }, [paneList]);
  const timeline = new Timeline(clock, () => store.scene.morph.fps);
  const scrubber = timeline.element.querySelector<HTMLElement>('[data-testid="scrubber"]');
  if (scrubber) marks.attach(scrubber);
  const explain = new MorphExplainPanel();
  const labelOf = (method: string) => MORPH_METHODS.find((m) => m.value === method)?.label ?? method;

  /** The scene morphed by the compared method: built once per scene and method. */
  let compared: {
    base: MorphScene;
    method: MorphMethodName;
    result: { scene: MorphScene; morph: Morph } | { error: string };
  } | null = null;
  const comparedMorph = (scene: MorphScene, method: MorphMethodName) => {
    if (compared?.base !== scene || compared.method !== method) {
      // Only the method differs from a scene core accepted: the schema holds for it too, and
      // core's build says whether the method can morph these keyframes.
      const other: MorphScene = { ...scene, morph: { ...scene.morph, method } };
      const problem = featureSplineProblem(other);
      let result: { scene: MorphScene; morph: Morph } | { error: string };
      try {
        result = problem ? { error: featureProblemText(problem) } : { scene: other, morph: cache.get(other) };
      } catch (error) {
        result = { error: errorMessage(error) };
      }
      compared = { base: scene, method, result };
    }
    return compared.result;
  };

  const panels = new DeferredWhileDragging();
  const render = () => {
    const scene = store.scene;
    syncDuration();
    // A feature-spline scene without usable feature points is drawn as its keyframes alone.
    const problem = featureSplineProblem(scene);
    const drawn = shownMorphScene(scene);
    const built = cache.get(drawn);
    const key = actions.activeKey;
    interaction.clampTo(scene.keyframes[key]!.shape.points.length, scene.keyframes[key]!.shape.points.length);
    const time = range(scene).t0 + clock.time;
    const options = { view: store.view, ...(atTime && !problem ? { time } : {}) };
    view.render(morphSceneDrawing(drawn, { ...options, built }));
    const shown = atTime ? t("morph:shownAt", { time: formatFixed(time, 3) }) : t("morph:onionSkin");
    const draft = draw.draft;
    mainTitle.textContent =
      draft?.kind === "scene"
        ? t("morphDraw:titles.newScene", { key: draft.shapes.length + 1 })
        : problem
          ? t("morphDraw:titles.noFeatures", { method: labelOf(scene.morph.method) })
          : t("morph:paneTitle", { method: labelOf(scene.morph.method), shown });
    mainTitle.dataset.method = scene.morph.method;
    const problemText = problem ? featureProblemText(problem) : "";
    // A new scene's blank canvas is not the scene the message is about.
    featureNotice.hidden = !problem || draft?.kind === "scene";
    featureNotice.textContent = problemText;
    explainNotice.hidden = !problem;
    explainNotice.textContent = problemText;
    explain.element.hidden = problem !== null;
    toolbar.update(scene);
    marks.update(
      scene.keyframes.map((k) => k.time),
      key,
    );
    comparePane.hidden = compare === "none";
    panes.dataset.panes = compare === "none" ? "1" : "2";
    let explained: ExplainedMorphs["compare"] = null;
    if (compare !== "none") {
      const other = comparedMorph(scene, compare);
      compareTitle.dataset.method = compare;
      if ("morph" in other) {
        compareView.render(
          morphSceneDrawing(other.scene, { ...options, built: other.morph }),
          labelOf(compare),
        );
        compareTitle.textContent = t("morph:paneTitle", { method: labelOf(compare), shown });
        explained = { method: compare, morph: other.morph };
      } else {
        compareTitle.textContent = t("morph:paneError", { method: labelOf(compare), error: other.error });
        explained = {
          method: compare,
          error: t("morph:cannotMorph", { method: labelOf(compare), error: other.error }),
        };
      }
    }
    atTimeBox.setChecked(atTime);
    atTimeNote.textContent = atTime
      ? t("morph:atTimeOn")
      : atTimeTurnedOff
        ? t("morph:atTimeOff")
        : t("morph:atTimeAuto");
    timeline.update();
    // The panels and quality figures follow a point drag when it ends (view2d/dragActivity.ts).
    panels.run(() => {
      settings.update(scene);
      settings.compare.setValue(compare);
      // While a large outline is dragged, the vertex-path figure waits for the release.
      const stale = view.dragging && built.pointCount > LIVE_FIGURE_POINTS;
      if (!problem) explain.update({ scene, morph: built, compare: explained }, time, { stalePaths: stale });
    });
  };

  // An .svg file dropped on the stage is imported into the edited keyframe (other files go on
  // to the page's drop handler, which opens scenes).
  const stage = el("div", { className: "morph-stage", testId: "morph-stage" }, [
    panes,
    featureNotice,
    toolbar.element,
    timeline.element,
    el("div", { className: "morph-at-time-field" }, [atTimeBox.element, atTimeNote]),
  ]);
  const draggingSvg = (event: DragEvent) =>
    [...(event.dataTransfer?.items ?? [])].some(
      (item) => item.kind === "file" && item.type === "image/svg+xml",
    );
  stage.addEventListener("dragover", (event) => {
    if (!draggingSvg(event)) return;
    event.preventDefault();
    event.stopPropagation();
    if (event.dataTransfer) event.dataTransfer.dropEffect = "copy";
  });
  installLabFileDrop(stage, isSvgFile, (file) => void actions.importSvgShape(file));

  const lab = sceneLab(
    {
      kind: "morph",
      title: t("labs.morph.title"),
      summary: t("labs.morph.summary"),
      hint: t("morph:hint"),
      playback: clockPlayback(clock, () => store.scene.morph.fps),
      panels: {
        parameters: el("div", { className: "lab-parameters" }, [settings.element]),
        stage,
        explain: el("div", { className: "lab-explain" }, [explainNotice, explain.element]),
      },
      commands: actions,
      store,
      changed,
      render,
      load(scene, from) {
        if (!actions.load(scene, from)) return false;
        clock.pause();
        clock.seek(0);
        atTime = false;
        atTimeTurnedOff = false;
        return true;
      },
      hidden: () => clock.pause(),
    },
    status,
  );
  return { lab, ...restored };
}
